#include "lfview/image/measures.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "lfview/util/error.hpp"

namespace lf {
namespace {

void require_same_shape(const ImageF& a, const ImageF& b, const char* what) {
  if (a.width != b.width || a.height != b.height || a.channels != b.channels || a.empty())
    throw InputError(std::string(what) + ": images of different shapes (" +
                     std::to_string(a.width) + "x" + std::to_string(a.height) + "x" +
                     std::to_string(a.channels) + " and " + std::to_string(b.width) + "x" +
                     std::to_string(b.height) + "x" + std::to_string(b.channels) + ")");
}

// Planes are big: huge-page buffers keep first-touch page faults cheap.
using Plane = PixelVector<double>;

// One channel of an image as a double plane.
Plane plane(const ImageF& im, int ch) {
  Plane p(size_t(im.width) * im.height);
  for (size_t k = 0; k < p.size(); ++k) p[k] = im.pixels[k * im.channels + ch];
  return p;
}

// Separable Gaussian filtering of a plane, keeping only the positions where
// the whole window fits ("valid").
Plane filter_valid(const Plane& p, int w, int h, const std::vector<double>& g) {
  const int n = int(g.size()), ow = w - n + 1, oh = h - n + 1;
  Plane tmp(size_t(ow) * h), out(size_t(ow) * oh);
  tbb::parallel_for(0, h, [&](int y) {
    for (int x = 0; x < ow; ++x) {
      double s = 0;
      for (int k = 0; k < n; ++k) s += g[k] * p[size_t(y) * w + x + k];
      tmp[size_t(y) * ow + x] = s;
    }
  });
  tbb::parallel_for(0, oh, [&](int y) {
    for (int x = 0; x < ow; ++x) {
      double s = 0;
      for (int k = 0; k < n; ++k) s += g[k] * tmp[size_t(y + k) * ow + x];
      out[size_t(y) * ow + x] = s;
    }
  });
  return out;
}

}  // namespace

ImageF interior(const ImageF& im, int margin) {
  const int w = im.width - 2 * margin, h = im.height - 2 * margin;
  if (margin < 0 || w < 1 || h < 1)
    throw InputError("interior: a " + std::to_string(im.width) + "x" + std::to_string(im.height) +
                     " image has no interior with a margin of " + std::to_string(margin) +
                     " pixels");
  ImageF out(w, h, im.channels);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int ch = 0; ch < im.channels; ++ch) out.at(x, y, ch) = im.at(x + margin, y + margin, ch);
  return out;
}

ImageF resize_bilinear(const ImageF& im, int width, int height) {
  if (width < 1 || height < 1 || im.empty())
    throw InputError("resize: cannot resize a " + std::to_string(im.width) + "x" +
                     std::to_string(im.height) + " image to " + std::to_string(width) + "x" +
                     std::to_string(height));
  struct Tap {
    int i0, i1;
    double t;
  };
  auto taps = [](int in, int out) {
    std::vector<Tap> v(out);
    for (int x = 0; x < out; ++x) {
      const double s = std::clamp((x + 0.5) * in / out - 0.5, 0.0, double(in - 1));
      const int i0 = int(std::floor(s));
      v[x] = {i0, std::min(i0 + 1, in - 1), s - i0};
    }
    return v;
  };
  const std::vector<Tap> tx = taps(im.width, width), ty = taps(im.height, height);
  ImageF out(width, height, im.channels);
  tbb::parallel_for(0, height, [&](int y) {
    const Tap a = ty[y];
    for (int x = 0; x < width; ++x) {
      const Tap b = tx[x];
      for (int ch = 0; ch < im.channels; ++ch) {
        const double top = im.at(b.i0, a.i0, ch) * (1 - b.t) + im.at(b.i1, a.i0, ch) * b.t;
        const double bottom = im.at(b.i0, a.i1, ch) * (1 - b.t) + im.at(b.i1, a.i1, ch) * b.t;
        out.at(x, y, ch) = float(top * (1 - a.t) + bottom * a.t);
      }
    }
  });
  return out;
}

double mean_squared_error(const ImageF& a, const ImageF& b) {
  require_same_shape(a, b, "mean squared error");
  const int C = a.channels, colour = colour_channels(C);
  double sum = 0;
  const size_t n = size_t(a.width) * a.height;
  for (size_t k = 0; k < n; ++k)
    for (int ch = 0; ch < colour; ++ch) {
      const double d = double(a.pixels[k * C + ch]) - b.pixels[k * C + ch];
      sum += d * d;
    }
  return sum / (double(n) * colour);
}

double psnr(const ImageF& a, const ImageF& b) {
  const double mse = mean_squared_error(a, b);
  if (std::isnan(mse)) return mse;
  return std::min(kPsnrCap, 10.0 * std::log10(1.0 / std::max(mse, 1e-300)));
}

double ssim(const ImageF& a, const ImageF& b) {
  require_same_shape(a, b, "SSIM");
  const int w = a.width, h = a.height, colour = colour_channels(a.channels);
  int n = std::min({11, w, h});
  if (n % 2 == 0) --n;
  const double sigma = 1.5 * n / 11.0;  // a smaller window keeps its shape
  std::vector<double> g(n);
  double gs = 0;
  for (int k = 0; k < n; ++k)
    gs += g[k] = std::exp(-0.5 * std::pow((k - (n - 1) / 2.0) / sigma, 2));
  for (double& v : g) v /= gs;
  const double c1 = 0.01 * 0.01, c2 = 0.03 * 0.03;
  double total = 0;
  for (int ch = 0; ch < colour; ++ch) {
    const Plane x = plane(a, ch), y = plane(b, ch);
    Plane xx(x.size()), yy(x.size()), xy(x.size());
    for (size_t k = 0; k < x.size(); ++k)
      xx[k] = x[k] * x[k], yy[k] = y[k] * y[k], xy[k] = x[k] * y[k];
    const auto mx = filter_valid(x, w, h, g), my = filter_valid(y, w, h, g);
    const auto sxx = filter_valid(xx, w, h, g), syy = filter_valid(yy, w, h, g),
               sxy = filter_valid(xy, w, h, g);
    double sum = 0;
    for (size_t k = 0; k < mx.size(); ++k) {
      const double vx = sxx[k] - mx[k] * mx[k], vy = syy[k] - my[k] * my[k],
                   cxy = sxy[k] - mx[k] * my[k];
      sum += ((2 * mx[k] * my[k] + c1) * (2 * cxy + c2)) /
             ((mx[k] * mx[k] + my[k] * my[k] + c1) * (vx + vy + c2));
    }
    total += sum / double(mx.size());
  }
  return total / colour;
}

PatchSizeAccuracy patch_size_accuracy(const std::vector<int>& k, const std::vector<int>& k_true,
                                      const std::vector<uint8_t>& textured) {
  if (k.size() != k_true.size() || textured.size() != k.size())
    throw InputError("patch-size accuracy: maps of different sizes (" + std::to_string(k.size()) +
                     ", " + std::to_string(k_true.size()) + ", " + std::to_string(textured.size()) +
                     ")");
  PatchSizeAccuracy a;
  double exact_t = 0, err_t = 0, exact = 0, err = 0;
  for (size_t m = 0; m < k.size(); ++m) {
    const double e = std::abs(k[m] - k_true[m]);
    exact += e == 0, err += e;
    if (textured[m]) exact_t += e == 0, err_t += e, ++a.textured;
  }
  a.total = int(k.size());
  a.exact_all = a.total ? exact / a.total : NAN;
  a.mae_all = a.total ? err / a.total : NAN;
  a.exact_textured = a.textured ? exact_t / a.textured : NAN;
  a.mae_textured = a.textured ? err_t / a.textured : NAN;
  return a;
}

}  // namespace lf
