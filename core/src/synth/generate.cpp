// The lenslet image and its ground truth (shared/spec/synthetic.md).
#include <tbb/parallel_for.h>

#include <atomic>
#include <cmath>
#include <sstream>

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

// cos^4 falloff from the MI centre, reaching 0 at min(w, h) / 2 and staying dark beyond.
double vignetting_factor(double strength, int w, int h, int r, int c) {
  if (strength <= 0) return 1.0;
  const double radius = std::min(w, h) / 2.0;
  const double d = std::hypot(r - (h - 1) / 2.0, c - (w - 1) / 2.0);
  const double t = std::min(d / radius, 1.0), f = std::pow(std::cos(M_PI / 2 * t), 4);
  return 1.0 - strength * (1.0 - f);
}

int estimator_block(int w, int h) {
  return std::max(1, floor_to_odd(3.0 * std::min(w, h) / 8.0));
}

}  // namespace

GroundTruth ground_truth(const Scene& scene) {
  validate(scene);
  const detail::Model model(scene);
  const int w = int(scene.grid.pitch_x), h = int(scene.grid.pitch_y);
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

SynthResult generate(const Scene& scene, const std::function<void(double)>& progress) {
  SynthResult out;
  out.truth = ground_truth(scene);  // validates
  const detail::Model model(scene);
  const int W = image_width(scene), H = image_height(scene), C = scene.channels;
  const int colour = detail::colour_channels(C);
  out.lf.image = Image(W, H, C, scene.bits);
  out.lf.grid = LensletGrid(W, H, scene.grid);
  out.lf.flip = scene.flip;
  const LensletGrid& g = out.lf.grid;
  const int w = g.mi_width(), h = g.mi_height();
  const double sigma = scene.noise / 255.0;
  std::vector<uint8_t> dead(size_t(scene.rows) * scene.cols, 0);
  for (const auto& [i, j] : scene.dead) dead[size_t(i) * scene.cols + j] = 1;
  std::vector<double> vig(size_t(w) * h);
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c)
      vig[size_t(r) * w + c] = vignetting_factor(scene.vignetting, w, h, r, c);
  Image& img = out.lf.image;
  std::atomic<int> rows_done{0};
  tbb::parallel_for(0, scene.rows, [&](int i) {
    double v[4];
    for (int j = 0; j < scene.cols; ++j) {
      const bool is_dead = dead[size_t(i) * scene.cols + j];
      for (int r = 0; r < h; ++r)
        for (int c = 0; c < w; ++c) {
          const int x = g.mi_left(j) + c, y = g.mi_top(i) + r;
          if (is_dead) {  // a broken micro lens: black, opaque
            for (int ch = 0; ch < C; ++ch) img.set(x, y, ch, ch < colour ? 0.0 : 1.0);
            continue;
          }
          detail::to_channels(model.lenslet(i, j, r, c), C, v);
          const double f = vig[size_t(r) * w + c];
          for (int ch = 0; ch < C; ++ch) {
            double value = v[ch];
            if (ch < colour) {
              if (f != 1.0) value *= f;
              if (sigma > 0) value += sigma * gaussian(scene.seed, (uint64_t(y) * W + x) * C + ch);
            }
            img.set(x, y, ch, value);
          }
        }
    }
    if (progress) progress(double(++rows_done) / scene.rows);
  });
  return out;
}

ImageF render_all_in_focus(const Scene& scene, int scale,
                           const std::function<void(double)>& progress) {
  validate(scene);
  const detail::Model model(scene);
  const int S = std::max(1, scale), C = scene.channels;
  ImageF out(scene.cols * S, scene.rows * S, C);
  std::atomic<int> rows_done{0};
  tbb::parallel_for(0, out.height, [&](int y) {
    double v[4];
    const double wy = detail::world(y / S, y % S, S);
    for (int x = 0; x < out.width; ++x) {
      detail::to_channels(model.world_point(detail::world(x / S, x % S, S), wy), C, v);
      for (int ch = 0; ch < C; ++ch) out.at(x, y, ch) = float(std::clamp(v[ch], 0.0, 1.0));
    }
    if (progress) progress(double(++rows_done) / out.height);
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
