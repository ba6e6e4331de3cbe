#pragma once
// The texture-based renderers AV, SSP and SSPB (spec sections 2-4).
// Each has a fast implementation here and a slow double-precision reference
// in lfview/reference.hpp; tests hold the two together.
#include "lfview/image/image.hpp"
#include "lfview/render/geometry.hpp"
#include "lfview/render/render_target.hpp"

namespace lf {

constexpr double kDefaultSigma = 8.0;  // thesis appendix A

struct AvParams {
  ViewParams view;
};

struct SspParams {
  ViewParams view;
  int patch = 0;  // PS, 1..min(w, h), odd or even
};

struct SspbParams {
  ViewParams view;
  int patch = 0;   // PS, odd
  int window = 0;  // WS, odd, PS..min(w, h); 0 = default (eq. 31)
  double sigma_x = kDefaultSigma, sigma_y = kDefaultSigma;
};

// Throw InputError naming the parameter and its valid range.
void validate(const LensletGrid& grid, const AvParams& p);
void validate(const LensletGrid& grid, const SspParams& p);
// Also resolves window == 0 to the default.
SspbParams resolve(const LensletGrid& grid, SspbParams p);

// The default window: PS x 1.5 rounded down to odd, never more than the
// largest odd block that fits the MI around the PoV centre (spec section 4).
int default_window(const LensletGrid& grid, const ViewParams& view, int patch);

// Fast, multi-threaded renderers. Output is float in [0, 1], the input's
// channel count, rows*P x cols*P (AV: rows x cols). Parameters are validated.
ImageF render_av(const LightField& lf, const AvParams& p);
ImageF render_ssp(const LightField& lf, const SspParams& p);
ImageF render_sspb(const LightField& lf, const SspbParams& p);
// The same, straight into the caller's storage (of the rendering's size;
// std::invalid_argument otherwise). Integer targets hold exactly
// lf::quantize of the float rendering.
void render_av(const LightField& lf, const AvParams& p, const RenderTarget& target);
void render_ssp(const LightField& lf, const SspParams& p, const RenderTarget& target);
void render_sspb(const LightField& lf, const SspbParams& p, const RenderTarget& target);

}  // namespace lf
