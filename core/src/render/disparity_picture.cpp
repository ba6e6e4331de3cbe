// Pictures of a disparity map: colour-mapped cells with a legend of patch
// sizes (swatches and digits in DejaVu Sans), or raw
// 16-bit gray values.
#include <algorithm>
#include <cmath>
#include <string>

#include "lfview/render/disparity_io.hpp"
#include "render/legend_text.hpp"

namespace lf {
namespace {

using detail::Rgb8;

Rgb8 to_rgb8(const double c[3]) {
  auto q = [](double v) { return uint8_t(std::lround(std::clamp(v, 0.0, 1.0) * 255)); };
  return {q(c[0]), q(c[1]), q(c[2])};
}

Rgb8 colour_of(int k, int kmin, int kmax) {
  double rgb[3];
  disparity_colour(kmax > kmin ? double(k - kmin) / (kmax - kmin) : 0.5, rgb);
  return to_rgb8(rgb);
}

}  // namespace

void disparity_colour(double t, double rgb[3]) {
  // Dark indigo through blue and teal to pale yellow: luminance rises
  // monotonically, so far (small K) reads dark and near (large K) bright.
  static const double stops[6][3] = {{0.05, 0.03, 0.18}, {0.30, 0.08, 0.52}, {0.12, 0.36, 0.78},
                                     {0.06, 0.63, 0.55}, {0.62, 0.82, 0.18}, {1.00, 0.96, 0.58}};
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0) * 5;
  const int a = std::min(int(t), 4);
  const double f = t - a;
  for (int c = 0; c < 3; ++c) rgb[c] = stops[a][c] + f * (stops[a + 1][c] - stops[a][c]);
}

Image disparity_picture(const DisparityMap& map) {
  const DisparityStats st = disparity_stats(map);
  const int pad = 8, text_px = 16,
            cell = std::clamp(int(std::ceil(480.0 / std::max({map.rows, map.cols, 1}))), 1, 32);
  const int map_w = map.cols * cell, map_h = map.rows * cell;
  // Legend entries: every K of the range, or evenly spaced ticks on a bar
  // when the range is too long to list.
  const int span = st.max - st.min + 1;
  const bool discrete = span <= 20;
  const int entry_h = discrete ? std::clamp(map_h / std::max(span, 1), 14, 24) : 0;
  const int header = detail::text_height(text_px) + 8;
  const int legend_h = header + (discrete ? span * entry_h : std::max(map_h - header, 160));
  const int swatch_w = 18, label_x = pad + map_w + 16 + swatch_w + 6;
  const int width = label_x + detail::text_width(std::to_string(st.max), text_px) + pad + 4;
  const int height = std::max(map_h, legend_h) + 2 * pad;
  Image img(width, height, 3, 8);
  const Rgb8 background{28, 28, 32}, ink{225, 225, 225};
  detail::fill_rect(img, 0, 0, width, height, background);
  for (int i = 0; i < map.rows; ++i)
    for (int j = 0; j < map.cols; ++j)
      detail::fill_rect(img, pad + j * cell, pad + i * cell, cell, cell,
                        colour_of(map.at(i, j), st.min, st.max));
  const int lx = pad + map_w + 16, ly = pad;
  detail::draw_text(img, lx, ly, "K", text_px, ink);
  const int body = ly + header;
  if (discrete) {
    for (int v = st.min; v <= st.max; ++v) {
      const int y = body + (v - st.min) * entry_h;
      detail::fill_rect(img, lx, y, swatch_w, entry_h - 2, colour_of(v, st.min, st.max));
      detail::draw_text(img, label_x, y + (entry_h - 2 - detail::text_height(text_px)) / 2,
                        std::to_string(v), text_px, ink);
    }
  } else {
    const int bar_h = legend_h - header;
    for (int y = 0; y < bar_h; ++y) {
      double rgb[3];
      disparity_colour(double(y) / (bar_h - 1), rgb);
      detail::fill_rect(img, lx, body + y, swatch_w, 1, to_rgb8(rgb));
    }
    const int ticks = 6;
    for (int t = 0; t <= ticks; ++t) {
      const int v = st.min + int(std::lround(double(t) / ticks * (st.max - st.min)));
      const int y = body + int(std::lround(double(v - st.min) / (st.max - st.min) * (bar_h - 1)));
      detail::fill_rect(img, lx + swatch_w, y, 4, 1, ink);
      detail::draw_text(img, label_x,
                        std::clamp(y - detail::text_height(text_px) / 2, body,
                                   body + bar_h - detail::text_height(text_px)),
                        std::to_string(v), text_px, ink);
    }
  }
  return img;
}

Image disparity_raw_image(const DisparityMap& map) {
  Image img(map.cols, map.rows, 1, 16);
  for (size_t q = 0; q < map.k.size(); ++q)
    img.data16()[q] = uint16_t(std::clamp(map.k[q], 0, 65535));
  return img;
}

}  // namespace lf
