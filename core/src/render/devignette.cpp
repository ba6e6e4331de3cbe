// Devignetting (docs/devignetting.md): lfview/render/devignette.hpp.
#include "lfview/render/devignette.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "lfview/render/mi_stack.hpp"
#include "lfview/util/error.hpp"
#include "render/parallel_rows.hpp"

namespace lf {
namespace {

constexpr double kMinGain = 1.0 / 32;  // g_min: below it a pixel received no light

std::string size_text(const Image& im) {
  return std::to_string(im.width()) + "x" + std::to_string(im.height());
}

uint32_t sample(const Image& im, size_t i) {
  return im.bits() == 16 ? im.data16()[i] : im.data8()[i];
}

// Every colour sample S of pixel (x, y) replaced by divide(x, y, ch, S), in place.
template <class Divide>
void divide_colour(Image& im, Divide divide) {
  const int W = im.width(), C = im.channels(), colour = colour_channels(C);
  const bool wide = im.bits() == 16;
  uint8_t* p8 = wide ? nullptr : im.data8();
  uint16_t* p16 = wide ? im.data16() : nullptr;
  detail::parallel_rows(
      im.height(),
      [&](int y) {
        for (int x = 0; x < W; ++x)
          for (int ch = 0; ch < colour; ++ch) {
            const size_t i = (size_t(y) * W + x) * C + ch;
            const uint32_t S = wide ? p16[i] : p8[i];
            const uint32_t out = divide(x, y, ch, S);
            if (wide)
              p16[i] = uint16_t(out);
            else
              p8[i] = uint8_t(out);
          }
      },
      size_t(W) * C);
}

// The model's shape at block pixel (r, c): u = 1 - cos^4(pi t / 2) (section 2).
double falloff_shape(int w, int h, double r, double c) {
  const double radius = std::min(w, h) / 2.0;
  const double d = std::hypot(r - (h - 1) / 2.0, c - (w - 1) / 2.0);
  const double t = std::min(d / radius, 1.0);
  return 1.0 - std::pow(std::cos(M_PI / 2 * t), 4);
}

void require_model_grid(const LensletGrid& grid) {
  if (!grid.rectilinear())
    throw InputError(
        "--devignette: the vignetting model is defined on rectangular, unrotated grids; this "
        "grid is " +
        std::string(grid.hexagonal() ? "hexagonal" : "rotated") + ": use --white FILE");
}

}  // namespace

double vignetting_falloff(double strength, int w, int h, double r, double c) {
  if (strength <= 0) return 1.0;
  return 1.0 - strength * falloff_shape(w, h, r, c);
}

void require_white_size(const Image& white, const Image& image, const std::string& white_name,
                        const std::string& image_name) {
  if (white.width() != image.width() || white.height() != image.height())
    throw InputError("--white '" + white_name + "': " + size_text(white) +
                     ", but the lenslet image '" + image_name + "' is " + size_text(image) +
                     "; a white image of the same camera and size");
}

Image divided_by_white(const Image& image, const Image& white, const std::string& white_name,
                       const std::string& image_name) {
  require_white_size(white, image, white_name, image_name);
  const int colour = colour_channels(image.channels()), wc = colour_channels(white.channels());
  if (wc != colour && wc != 1)
    throw InputError("--white '" + white_name + "': " + std::to_string(wc) +
                     " colour channels, but the lenslet image '" + image_name + "' has " +
                     std::to_string(colour) + "; a white of as many colour channels, or grey");
  const int WC = white.channels();
  std::vector<uint64_t> wmax(size_t(wc), 0);
  for (size_t p = 0; p < size_t(white.width()) * white.height(); ++p)
    for (int ch = 0; ch < wc; ++ch)
      wmax[ch] = std::max<uint64_t>(wmax[ch], sample(white, p * WC + ch));
  for (int ch = 0; ch < wc; ++ch)
    if (wmax[ch] == 0)
      throw InputError("--white '" + white_name + "': channel " + std::to_string(ch) +
                       " is black everywhere; a white image is bright inside the micro lenses");
  Image out = image;
  const uint64_t M = uint64_t(image.max_value());
  divide_colour(out, [&](int x, int y, int ch, uint32_t S) -> uint32_t {
    const int wch = wc == 1 ? 0 : ch;
    const uint64_t wv = sample(white, (size_t(y) * white.width() + x) * WC + wch);
    if (double(wv) < kMinGain * double(wmax[wch])) return 0;
    return uint32_t(std::min(M, (2 * S * wmax[wch] + wv) / (2 * wv)));
  });
  return out;
}

Image divided_by_model(const Image& image, const LensletGrid& grid, double strength) {
  require_model_grid(grid);
  const int w = grid.mi_width(), h = grid.mi_height();
  // One gain per block pixel: the model is common to all MIs.
  std::vector<double> gain(size_t(w) * h);
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) gain[size_t(r) * w + c] = vignetting_falloff(strength, w, h, r, c);
  // The block (and its row, column) that holds each image column and row; -1 outside.
  auto owners = [](int n, int count, int size, auto start) {
    std::vector<int> at(size_t(n), -1);
    for (int k = 0; k < count; ++k)
      for (int u = 0; u < size; ++u) at[size_t(start(k) + u)] = u;
    return at;
  };
  const std::vector<int> col_in =
      owners(image.width(), grid.cols(), w, [&](int j) { return grid.mi_left(j); });
  const std::vector<int> row_in =
      owners(image.height(), grid.rows(), h, [&](int i) { return grid.mi_top(i); });
  Image out = image;
  const double M = image.max_value();
  divide_colour(out, [&](int x, int y, int, uint32_t S) -> uint32_t {
    if (col_in[x] < 0 || row_in[y] < 0) return S;
    const double g = gain[size_t(row_in[y]) * w + col_in[x]];
    if (g < kMinGain) return 0;
    return uint32_t(std::min(M, std::floor(S / g + 0.5)));
  });
  return out;
}

void divide_by_model(LightField& lf, double strength) {
  if (lf.grid.rectilinear()) {
    lf.image = divided_by_model(lf.image, lf.grid, strength);
    return;
  }
  LightField stack = *mi_stack(lf);
  stack.image = divided_by_model(stack.image, stack.grid, strength);
  lf.stack = std::make_shared<const LightField>(std::move(stack));
}

VignettingFit fit_vignetting(const LightField& lf) {
  if (!lf.grid.rectilinear()) return fit_vignetting(*mi_stack(lf));
  const Image& image = lf.image;
  const LensletGrid& grid = lf.grid;
  const int w = grid.mi_width(), h = grid.mi_height(), C = image.channels();
  const int colour = colour_channels(C);
  const double M = image.max_value();
  auto value = [&](int x, int y) {
    double v = 0;
    for (int ch = 0; ch < colour; ++ch)
      v += sample(image, (size_t(y) * image.width() + x) * C + ch);
    return v / (colour * M);
  };
  std::vector<double> mean(size_t(grid.rows()) * grid.cols(), 0);
  for (int i = 0; i < grid.rows(); ++i)
    for (int j = 0; j < grid.cols(); ++j) {
      double sum = 0;
      for (int r = 0; r < h; ++r)
        for (int c = 0; c < w; ++c) sum += value(grid.mi_left(j) + c, grid.mi_top(i) + r);
      mean[size_t(i) * grid.cols() + j] = sum / (double(w) * h);
    }
  const double bright = mean.empty() ? 0 : *std::max_element(mean.begin(), mean.end());
  std::vector<double> shape(size_t(w) * h);
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) shape[size_t(r) * w + c] = falloff_shape(w, h, r, c);
  // Least squares v ~ a + b u over the pixels of the bright MIs.
  double n = 0, su = 0, sv = 0, suu = 0, suv = 0, svv = 0;
  for (int i = 0; i < grid.rows(); ++i)
    for (int j = 0; j < grid.cols(); ++j) {
      if (mean[size_t(i) * grid.cols() + j] < bright / 4) continue;
      for (int r = 0; r < h; ++r)
        for (int c = 0; c < w; ++c) {
          const double u = shape[size_t(r) * w + c],
                       v = value(grid.mi_left(j) + c, grid.mi_top(i) + r);
          n += 1, su += u, sv += v, suu += u * u, suv += u * v, svv += v * v;
        }
    }
  VignettingFit fit;
  const double det = n * suu - su * su;
  if (n == 0 || det <= 0) return fit;
  const double b = (n * suv - su * sv) / det, a = (sv - b * su) / n;
  if (a <= 0) return fit;
  fit.strength = std::clamp(-b / a, 0.0, 1.0);
  // Sum of squared residuals of the least-squares line, from the sums.
  const double sse = svv - a * sv - b * suv;
  fit.residual = std::sqrt(std::max(0.0, sse) / n) / a;
  return fit;
}

}  // namespace lf
