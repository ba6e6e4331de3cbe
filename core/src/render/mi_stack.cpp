// The micro-image stack (lfview/render/mi_stack.hpp), written as section 2 of
// docs/hexagonal-and-rotated-grids.md says, one MI pixel at a time: it is
// both the definition and, run in parallel, the fast path.
#include "lfview/render/mi_stack.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace lf {
namespace {

template <class T>
void fill(const LightField& lf, T* out, const T* in, bool transposed) {
  const LensletGrid& g = lf.grid;
  const int W = lf.image.width(), H = lf.image.height(), C = lf.image.channels();
  const int w = g.mi_width(), h = g.mi_height(), cc = g.center_col(), cr = g.center_row();
  const double t = g.spec().rotation * std::numbers::pi / 180, cs = std::cos(t), sn = std::sin(t);
  const bool turned = g.spec().rotation != 0;
  const int stack_w = (transposed ? g.rows() * h : g.cols() * w);
  tbb::parallel_for(0, g.rows(), [&](int i) {
    for (int j = 0; j < g.cols(); ++j) {
      const int left = g.mi_left(i, j), top = g.mi_top(i, j);
      for (int r = 0; r < h; ++r)
        for (int c = 0; c < w; ++c) {
          // Stack pixel of MI (i, j)'s pixel (r, c).
          const int sx = transposed ? i * h + r : j * w + c;
          const int sy = transposed ? j * w + c : i * h + r;
          T* dst = out + (size_t(sy) * stack_w + sx) * C;
          if (!turned) {
            const T* src = in + (size_t(top + r) * W + (left + c)) * C;
            for (int ch = 0; ch < C; ++ch) dst[ch] = src[ch];
            continue;
          }
          const double dx = c - cc, dy = r - cr;
          const double x = std::clamp(left + cc + cs * dx - sn * dy, 0.0, double(W - 1));
          const double y = std::clamp(top + cr + sn * dx + cs * dy, 0.0, double(H - 1));
          const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
          const int x1 = std::min(x0 + 1, W - 1), y1 = std::min(y0 + 1, H - 1);
          const double tx = x - x0, ty = y - y0;
          for (int ch = 0; ch < C; ++ch) {
            auto at = [&](int px, int py) { return double(in[(size_t(py) * W + px) * C + ch]); };
            const double v = (1 - ty) * ((1 - tx) * at(x0, y0) + tx * at(x1, y0)) +
                             ty * ((1 - tx) * at(x0, y1) + tx * at(x1, y1));
            dst[ch] = T(std::floor(v + 0.5));  // v lies between samples: in range
          }
        }
    }
  });
}

}  // namespace

bool stack_transposed(const LensletGrid& g) {
  return g.hexagonal() && g.spec().stagger == Stagger::Columns;
}

LightField build_mi_stack(const LightField& lf) {
  const LensletGrid& g = lf.grid;
  const bool tr = stack_transposed(g);
  const int rows = tr ? g.cols() : g.rows(), cols = tr ? g.rows() : g.cols();
  const int w = tr ? g.mi_height() : g.mi_width(), h = tr ? g.mi_width() : g.mi_height();
  LightField s;
  s.image = Image::uninitialized(cols * w, rows * h, lf.image.channels(), lf.image.bits());
  if (lf.image.bits() == 16)
    fill(lf, s.image.data16(), lf.image.data16(), tr);
  else
    fill(lf, s.image.data8(), lf.image.data8(), tr);
  s.grid = LensletGrid(s.image.width(), s.image.height(), GridSpec{double(w), double(h), 0, 0});
  s.flip = lf.flip;
  return s;
}

std::shared_ptr<const LightField> mi_stack(const LightField& lf) {
  if (lf.stack) return lf.stack;
  return std::make_shared<const LightField>(build_mi_stack(lf));
}

void attach_mi_stack(LightField& lf) {
  lf.stack.reset();
  if (!lf.grid.rectilinear()) lf.stack = std::make_shared<const LightField>(build_mi_stack(lf));
}

}  // namespace lf
