// The lenslet image and its ground truth (shared/spec/synthetic.md).
#include <tbb/parallel_for.h>

#include <atomic>
#include <cmath>
#include <optional>
#include <sstream>

#include "lfview/render/devignette.hpp"
#include "lfview/render/hex_raster.hpp"
#include "lfview/render/mi_stack.hpp"
#include "lfview/synth/synth.hpp"
#include "synth/model.hpp"

namespace lf::synth {
namespace {

uint64_t mix(uint64_t x) {  // splitmix64
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

// A standard normal sample that depends only on (seed, index): noise is the
// same whatever the thread schedule. Box-Muller on two hashed uniforms.
double gaussian(uint64_t seed, uint64_t index) {
  const uint64_t h1 = mix(seed ^ mix(index)), h2 = mix(h1 ^ 0x5851f42d4c957f2dull);
  const double u1 = (double(h1 >> 11) + 1.0) * (1.0 / 9007199254740992.0);  // (0, 1]
  const double u2 = double(h2 >> 11) * (1.0 / 9007199254740992.0);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2 * M_PI * u2);
}

int estimator_block(int w, int h) {
  return std::max(1, floor_to_odd(3.0 * std::min(w, h) / 8.0));
}

}  // namespace

GroundTruth ground_truth(const Scene& scene) {
  validate(scene);
  const detail::Model model(scene);
  int w = 0, h = 0;
  mi_block_size(scene.grid, w, h);
  const int C = scene.channels, colour = detail::colour_channels(C);
  GroundTruth gt;
  gt.rows = scene.rows;
  gt.cols = scene.cols;
  gt.block = estimator_block(w, h);
  gt.k.assign(size_t(gt.rows) * gt.cols, 0);
  gt.k_real.assign(gt.k.size(), 0.0);
  gt.textured.assign(gt.k.size(), 0);
  std::vector<uint8_t> dead(gt.k.size(), 0);
  for (const auto& [i, j] : scene.dead) dead[size_t(i) * gt.cols + j] = 1;
  const int B = gt.block, r0 = h / 2 - (B - 1) / 2, c0 = w / 2 - (B - 1) / 2;
  tbb::parallel_for(0, gt.rows, [&](int i) {
    for (int j = 0; j < gt.cols; ++j) {
      const size_t m = size_t(i) * gt.cols + j;
      gt.k[m] = detail::true_patch(scene, i, j);
      gt.k_real[m] = detail::true_patch_real(scene, i, j);
      if (dead[m]) continue;
      // Standard deviation of the clean reference block, per colour channel.
      double sum[4] = {}, sq[4] = {}, v[4];
      for (int r = r0; r < r0 + B; ++r)
        for (int c = c0; c < c0 + B; ++c) {
          detail::to_channels(model.lenslet(i, j, r, c), C, v);
          for (int ch = 0; ch < colour; ++ch) sum[ch] += v[ch], sq[ch] += v[ch] * v[ch];
        }
      double stdsum = 0;
      const double n = double(B) * B;
      for (int ch = 0; ch < colour; ++ch) {
        const double mean = sum[ch] / n;
        stdsum += std::sqrt(std::max(0.0, sq[ch] / n - mean * mean));
      }
      gt.textured[m] = stdsum / colour >= kTexturedStd;
    }
  });
  return gt;
}

namespace {

// The value of MI (i, j)'s pixel at fractional (r, c), every channel, with
// vignetting and noise at sensor pixel (x, y): what the forward model writes.
struct PixelWriter {
  const Scene& scene;
  const detail::Model& model;
  int w, h, W, C, colour;
  double sigma;
  bool white;  // the white image: a uniform white scene, no noise
  void write(Image& img, int x, int y, int i, int j, double r, double c, bool dead) const {
    if (dead) {  // a broken micro lens: black, opaque
      for (int ch = 0; ch < C; ++ch) img.set(x, y, ch, ch < colour ? 0.0 : 1.0);
      return;
    }
    double v[4];
    if (white)
      detail::to_channels(Rgb{1, 1, 1}, C, v);
    else
      detail::to_channels(model.lenslet(i, j, r, c), C, v);
    const double f = vignetting_falloff(scene.vignetting, w, h, r, c);
    for (int ch = 0; ch < C; ++ch) {
      double value = v[ch];
      if (ch < colour) {
        if (f != 1.0) value *= f;
        if (sigma > 0 && !white)
          value += sigma * gaussian(scene.seed, (uint64_t(y) * W + x) * C + ch);
      }
      img.set(x, y, ch, value);
    }
  }
};

// Rectangular unrotated grids: every pixel of MI (i, j)'s block, the spec's.
void write_blocks(const Scene& scene, const LensletGrid& g, const PixelWriter& px,
                  const std::vector<uint8_t>& dead, Image& img,
                  const std::function<void(double)>& progress) {
  std::atomic<int> rows_done{0};
  tbb::parallel_for(0, scene.rows, [&](int i) {
    for (int j = 0; j < scene.cols; ++j)
      for (int r = 0; r < g.mi_height(); ++r)
        for (int c = 0; c < g.mi_width(); ++c)
          px.write(img, g.mi_left(j) + c, g.mi_top(i) + r, i, j, r, c,
                   dead[size_t(i) * scene.cols + j]);
    if (progress) progress(double(++rows_done) / scene.rows);
  });
}

// Hexagonal or turned grids: each sensor pixel belongs to the MI whose centre
// pixel (its block's corner plus (cc, cr)) is nearest, ties to the smaller
// (i, j); it sees that MI at the MI-frame point the grid's rotation gives
// (docs/synthetic-hexagonal.md).
void write_cells(const Scene& scene, const LensletGrid& g, const PixelWriter& px,
                 const std::vector<uint8_t>& dead, Image& img,
                 const std::function<void(double)>& progress) {
  const int w = g.mi_width(), h = g.mi_height(), cc = g.center_col(), cr = g.center_row();
  const double t = scene.grid.rotation * M_PI / 180, cs = std::cos(t), sn = std::sin(t);
  // A lens's Voronoi cell lies within this distance of its centre: the
  // hexagon's corner (D / sqrt(3)) or the rectangle's (half its diagonal).
  const int reach =
      int(std::ceil(g.hexagonal() ? std::max(w, h) / std::sqrt(3.0) + 1 : std::hypot(w, h) / 2)) +
      1;
  auto centre = [&](int i, int j) {
    return std::pair<long, long>{g.mi_left(i, j) + cc, g.mi_top(i, j) + cr};
  };
  std::atomic<int> rows_done{0};
  tbb::parallel_for(0, scene.rows, [&](int i) {
    for (int j = 0; j < scene.cols; ++j) {
      const auto [cx, cy] = centre(i, j);
      for (long y = std::max(0L, cy - reach); y <= std::min(long(img.height()) - 1, cy + reach);
           ++y)
        for (long x = std::max(0L, cx - reach); x <= std::min(long(img.width()) - 1, cx + reach);
             ++x) {
          // Is (i, j) the nearest of its neighbours (the others own the pixel otherwise)?
          const long d = (x - cx) * (x - cx) + (y - cy) * (y - cy);
          bool mine = true;
          for (int a = std::max(0, i - 1); mine && a <= std::min(scene.rows - 1, i + 1); ++a)
            for (int b = std::max(0, j - 1); mine && b <= std::min(scene.cols - 1, j + 1); ++b) {
              if (a == i && b == j) continue;
              const auto [ox, oy] = centre(a, b);
              const long e = (x - ox) * (x - ox) + (y - oy) * (y - oy);
              mine = e > d || (e == d && (a > i || (a == i && b > j)));
            }
          if (!mine) continue;
          const double dx = double(x - cx), dy = double(y - cy);
          const double c = cc + cs * dx + sn * dy, r = cr - sn * dx + cs * dy;  // R(-theta)
          px.write(img, int(x), int(y), i, j, r, c, dead[size_t(i) * scene.cols + j]);
        }
    }
    if (progress) progress(double(++rows_done) / scene.rows);
  });
}

Image lenslet_image(const Scene& scene, const LensletGrid& g, const detail::Model& model,
                    bool white, const std::function<void(double)>& progress) {
  const int W = image_width(scene), H = image_height(scene), C = scene.channels;
  Image img(W, H, C, scene.bits);
  std::vector<uint8_t> dead(size_t(scene.rows) * scene.cols, 0);
  for (const auto& [i, j] : scene.dead) dead[size_t(i) * scene.cols + j] = 1;
  const PixelWriter px{scene,
                       model,
                       g.mi_width(),
                       g.mi_height(),
                       W,
                       C,
                       detail::colour_channels(C),
                       scene.noise / 255.0,
                       white};
  if (scene.grid.rectilinear())
    write_blocks(scene, g, px, dead, img, progress);
  else
    write_cells(scene, g, px, dead, img, progress);
  return img;
}

// The scene's grid as a camera: exactly its rows x cols MIs.
GridSpec generated_grid(const Scene& scene) {
  GridSpec g = scene.grid;
  if (!g.rectilinear()) g.grid_rows = scene.rows, g.grid_cols = scene.cols;
  return g;
}

}  // namespace

SynthResult generate(const Scene& scene, const std::function<void(double)>& progress) {
  SynthResult out;
  out.truth = ground_truth(scene);  // validates
  const detail::Model model(scene);
  const int W = image_width(scene), H = image_height(scene);
  out.lf.grid = LensletGrid(W, H, generated_grid(scene));
  out.lf.flip = scene.flip;
  out.lf.image = lenslet_image(scene, out.lf.grid, model, false, progress);
  attach_mi_stack(out.lf);
  return out;
}

Image white_image(const Scene& scene) {
  validate(scene);
  const detail::Model model(scene);
  const LensletGrid g(image_width(scene), image_height(scene), generated_grid(scene));
  return lenslet_image(scene, g, model, true, {});
}

ImageF render_all_in_focus(const Scene& scene, int scale,
                           const std::function<void(double)>& progress) {
  validate(scene);
  const detail::Model model(scene);
  const int S = std::max(1, scale), C = scene.channels;
  int out_w = scene.cols * S, out_h = scene.rows * S;
  const bool hexagonal = scene.grid.hexagonal(), rows = scene.grid.stagger == Stagger::Rows;
  std::optional<HexRaster> raster;
  if (hexagonal) {  // the hexagonal output raster at cell size S
    const LensletGrid g(image_width(scene), image_height(scene), generated_grid(scene));
    raster = HexRaster::of(g, S);
    out_w = rows ? raster->width() : raster->height();
    out_h = rows ? raster->height() : raster->width();
  }
  // Output pixel (x, y) of a hexagonal grid: what its owner MI shows there.
  auto hexagonal_point = [&](int x, int y) {
    const HexRaster& r = *raster;
    if (rows) {
      const auto [i, j] = r.owner(x, y);
      return model.cell_point(i, j, x - r.cell_left(i, j), y - r.cell_top(i), S);
    }
    const auto [j, i] = r.owner(y, x);  // the transposed raster
    return model.cell_point(i, j, x - r.cell_top(j), y - r.cell_left(j, i), S);
  };
  ImageF out(out_w, out_h, C);
  std::atomic<int> rows_done{0};
  auto fill_rows = [&](auto point) {  // point(x, y): the composite output pixel (x, y) shows
    tbb::parallel_for(0, out.height, [&](int y) {
      double v[4];
      for (int x = 0; x < out.width; ++x) {
        detail::to_channels(point(x, y), C, v);
        for (int ch = 0; ch < C; ++ch) out.at(x, y, ch) = float(std::clamp(v[ch], 0.0, 1.0));
      }
      if (progress) progress(double(++rows_done) / out.height);
    });
  };
  if (hexagonal)
    fill_rows(hexagonal_point);
  else
    fill_rows([&](int x, int y) {
      return model.world_point(detail::world(x / S, x % S, S), detail::world(y / S, y % S, S));
    });
  return out;
}

std::string format_map_csv(int rows, int cols, const std::vector<int>& values) {
  std::ostringstream s;
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < cols; ++j) s << (j ? "," : "") << values[size_t(i) * cols + j];
    s << "\n";
  }
  return s.str();
}

}  // namespace lf::synth
