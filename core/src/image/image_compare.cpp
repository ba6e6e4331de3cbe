#include "lfview/image/image_compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "lfview/util/format.hpp"

namespace lf {

CompareResult compare_images(const Image& actual, const Image& reference,
                             const CompareTolerance& t) {
  CompareResult r;
  r.same_shape = actual.width() == reference.width() && actual.height() == reference.height() &&
                 actual.channels() == reference.channels();
  if (!r.same_shape) return r;
  r.pixels = size_t(actual.width()) * actual.height();
  for (int y = 0; y < actual.height(); ++y)
    for (int x = 0; x < actual.width(); ++x) {
      bool over = false;
      for (int c = 0; c < actual.channels(); ++c) {
        const double a = actual.get(x, y, c) * 255, b = reference.get(x, y, c) * 255;
        const double d = std::abs(a - b);
        if (d > t.threshold + 1e-9) over = true;
        if (d > r.worst_difference) {
          r.worst_difference = d;
          r.worst_x = x, r.worst_y = y, r.worst_channel = c;
          r.worst_actual = a, r.worst_reference = b;
        }
      }
      r.pixels_over += over;
    }
  r.share_over = r.pixels ? double(r.pixels_over) / r.pixels : 0;
  r.pass = r.share_over <= t.max_share_over && r.worst_difference <= t.ceiling + 1e-9;
  return r;
}

std::string CompareResult::summary() const {
  if (!same_shape) return "the images differ in size or channel count";
  char line[256];
  std::snprintf(
      line, sizeof line,
      "%zu of %zu pixels (%.4f%%) over the threshold; worst at (%d, %d) channel %d: actual %s, "
      "reference %s (difference %s 8-bit steps)",
      pixels_over, pixels, share_over * 100, worst_x, worst_y, worst_channel,
      fmt_num(worst_actual).c_str(), fmt_num(worst_reference).c_str(),
      fmt_num(worst_difference).c_str());
  return line;
}

Image difference_image(const Image& actual, const Image& reference, double threshold) {
  Image out(reference.width(), reference.height(), 3, 8);
  const int channels = std::min(actual.channels(), reference.channels());
  for (int y = 0; y < out.height(); ++y)
    for (int x = 0; x < out.width(); ++x) {
      double worst = 0;
      for (int c = 0; c < channels; ++c)
        worst = std::max(worst, std::abs(actual.get(x, y, c) - reference.get(x, y, c)) * 255);
      if (worst > threshold + 1e-9) {
        out.set(x, y, 0, 0.5 + std::min(0.5, worst / 64));
        out.set(x, y, 1, 0);
        out.set(x, y, 2, 0);
      } else {
        for (int c = 0; c < 3; ++c)
          out.set(x, y, c, reference.get(x, y, std::min(c, reference.channels() - 1)) / 4);
      }
    }
  return out;
}

}  // namespace lf
