#pragma once
// Accuracy measures against ground truth (shared/spec/synthetic.md,
// "Measures"): PSNR and SSIM of images, exactness and error of patch-size maps.
#include <cstdint>
#include <vector>

#include "lfview/image/image.hpp"

namespace lf {

// The image without `margin` pixels on every side (one MI cell: margin = the
// scale S). Throws InputError when nothing would remain.
ImageF interior(const ImageF& image, int margin);

// Bilinear resize with pixel-centre alignment (source coordinate
// (x + 0.5) * in / out - 0.5, clamped to the image), so that outputs of
// different scales can be compared with one ground truth.
ImageF resize_bilinear(const ImageF& image, int width, int height);

// Mean squared error over the colour channels (an alpha channel, the 2nd of 2
// or 4th of 4, is not compared). Shapes must match (InputError otherwise).
// A NaN anywhere gives NaN: a broken rendering never scores well.
double mean_squared_error(const ImageF& a, const ImageF& b);

// PSNR in dB for values in [0, 1] (peak 1): 10 log10(1 / MSE), capped at
// kPsnrCap for identical images so that the value stays a finite number.
constexpr double kPsnrCap = 100.0;
double psnr(const ImageF& a, const ImageF& b);

// Mean SSIM (Wang et al. 2004): 11 x 11 Gaussian window, sigma 1.5,
// K1 = 0.01, K2 = 0.03, dynamic range 1, over the positions where the window
// fits (a smaller window for images under 11 pixels), averaged over the
// colour channels.
double ssim(const ImageF& a, const ImageF& b);

// Patch-size accuracy: share of MIs with K == K_true and the mean absolute
// error, over the textured MIs and over all. Shares and errors over an empty
// set are NaN (no textured MI in the scene).
struct PatchSizeAccuracy {
  double exact_textured = 0, mae_textured = 0;
  double exact_all = 0, mae_all = 0;
  int textured = 0, total = 0;
};
PatchSizeAccuracy patch_size_accuracy(const std::vector<int>& k, const std::vector<int>& k_true,
                                      const std::vector<uint8_t>& textured);

}  // namespace lf
