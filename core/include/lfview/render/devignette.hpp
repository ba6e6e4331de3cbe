#pragma once
// Devignetting (docs/devignetting.md): a lenslet image divided by a white
// image or by the vignetting model, and the model's fit (lfview calibrate).
#include <string>

#include "lfview/image/image.hpp"
#include "lfview/render/geometry.hpp"
#include "lfview/render/render.hpp"

namespace lf {

// The synthetic camera's falloff, the model (section 2): at pixel (r, c) of a
// w x h block, 1 - strength (1 - cos^4(pi t / 2)), t = min(d / R, 1).
double vignetting_falloff(double strength, int w, int h, double r, double c);

// InputError "--white 'W': WxH, but the lenslet image 'I' is WxH; ..." unless
// the white image is the lenslet image's size (devignetting, calibrate --white).
void require_white_size(const Image& white, const Image& image, const std::string& white_name,
                        const std::string& image_name);

// Section 1. `white_name` and `image_name` name the files in messages;
// InputError (one line) for a size or channel mismatch or a black white.
Image divided_by_white(const Image& image, const Image& white, const std::string& white_name,
                       const std::string& image_name);

// Section 2, on a rectangular unrotated grid (InputError naming --white
// otherwise).
Image divided_by_model(const Image& image, const LensletGrid& grid, double strength);
// Section 2 on a light field of any grid: its image when the grid is
// rectilinear, else its micro-image stack (what every algorithm reads).
void divide_by_model(LightField& lf, double strength);

// Section 3: the strength fitted on a light field's image (a white image or
// the lenslet image), on its stack when the grid is not rectilinear, and the
// fit's relative RMS residual.
struct VignettingFit {
  double strength = 0, residual = 0;
};
VignettingFit fit_vignetting(const LightField& lf);

}  // namespace lf
