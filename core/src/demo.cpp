// The embedded demo: the forward model of shared/spec/synthetic.md for three
// fronto-parallel layers, front to back, flip off.
#include "lfview/demo.hpp"

#include <cmath>
#include <functional>
#include <vector>

#include "lfview/texture.hpp"

namespace lf {
namespace {

struct Layer {
  int patch;
  Texture texture;
  std::function<bool(double, double)> covers;  // coverage mask in world units
};

}  // namespace

LightField make_demo_light_field(const DemoSize& size) {
  const int n = size.mi, R = size.rows, Cc = size.cols;
  const double cx = Cc / 2.0, cy = R / 2.0;
  // The nearer a layer, the larger its patch size (its disparity).
  std::vector<Layer> layers = {
      {15, {TextureKind::Glyphs, 3, band_limit_for_patch(15), {1.0, 0.75, 0.55}},
       [=](double x, double y) { return std::hypot(x - cx * 1.35, y - cy * 0.95) < R * 0.26; }},
      {11, {TextureKind::Checker, 2, band_limit_for_patch(11), {0.55, 0.85, 1.0}},
       [=](double x, double y) { return x > Cc * 0.12 && x < Cc * 0.55 && y > R * 0.2 && y < R * 0.8; }},
      {7, {TextureKind::Noise, 1, band_limit_for_patch(7), {0.8, 1.0, 0.7}}, [](double, double) { return true; }},
  };
  LightField lf;
  lf.image = Image(Cc * n, R * n, 3, 8);
  lf.grid = LensletGrid(Cc * n, R * n, GridSpec{double(n), double(n), 0, 0});
  const int cr = n / 2, cc = n / 2;
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < Cc; ++j)
      for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c) {
          Rgb colour{};
          for (const Layer& L : layers) {  // front-most covering layer wins
            const int P = L.patch;
            const double X = j + (c - (cc - P / 2) + 0.5) / P, Y = i + (r - (cr - P / 2) + 0.5) / P;
            if (!L.covers(X, Y)) continue;
            colour = sample_texture(L.texture, X, Y);
            break;
          }
          for (int ch = 0; ch < 3; ++ch) lf.image.set(j * n + c, i * n + r, ch, colour[ch]);
        }
  return lf;
}

}  // namespace lf
