// Hexagonal and rotated grids: the micro-image stack, the transposition of a
// columns-staggered grid, and the choice of path (render/general_grid.hpp).
#include "render/general_grid.hpp"

#include <utility>

#include "lfview/render/mi_stack.hpp"
#include "lfview/render/reference.hpp"
#include "lfview/util/error.hpp"
#include "render/hex/hex_render.hpp"
#include "render/row_store.hpp"

namespace lf::general {
namespace {

struct Frame {
  std::shared_ptr<const LightField> stack;
  bool hexagonal = false, transposed = false;
  hex::Stagger stagger;
};

Frame frame_of(const LightField& lf) {
  Frame f;
  f.stack = mi_stack(lf);
  f.hexagonal = lf.grid.hexagonal();
  f.transposed = stack_transposed(lf.grid);
  const GridSpec& s = lf.grid.spec();
  f.stagger.rho = f.transposed ? s.pitch_x / s.pitch_y : s.pitch_y / s.pitch_x;
  f.stagger.shift0 = lf.grid.shifted(0);
  return f;
}

ViewParams stack_view(ViewParams v, bool transposed) {
  if (transposed) std::swap(v.pov_row, v.pov_col);
  return v;
}

ImageF transposed(const ImageF& in) {
  ImageF out = ImageF::uninitialized(in.height, in.width, in.channels);
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < in.width; ++x)
      for (int c = 0; c < in.channels; ++c) out.at(y, x, c) = in.at(x, y, c);
  return out;
}

ImageF back(ImageF image, bool t) {
  if (t) return transposed(image);
  return image;  // moved (a conditional expression would copy it)
}

DisparityMap transposed(const DisparityMap& k) {
  DisparityMap t(k.cols, k.rows);
  for (int i = 0; i < k.rows; ++i)
    for (int j = 0; j < k.cols; ++j) t.at(j, i) = k.at(i, j);
  auto swap_extra = [&](const std::vector<double>& v, std::vector<double>& out) {
    if (v.empty()) return;
    out.resize(v.size());
    for (int i = 0; i < k.rows; ++i)
      for (int j = 0; j < k.cols; ++j) out[size_t(j) * k.rows + i] = v[size_t(i) * k.cols + j];
  };
  swap_extra(k.subpixel, t.subpixel);
  swap_extra(k.confidence, t.confidence);
  t.search_lo = k.search_lo, t.search_hi = k.search_hi, t.textureless = k.textureless;
  return t;
}

DisparityMap stack_map(const DisparityMap& k, bool t) {
  return t ? transposed(k) : k;
}

// Stores a float rendering into a target of its size, as the kernels do.
void store(const ImageF& image, const RenderTarget& target, const char* algo) {
  detail::require_target(target, image.width, image.height, image.channels, algo);
  const detail::RowStore rows(target);
  for (int y = 0; y < image.height; ++y)
    rows.store(y, image.pixels.data() + size_t(y) * image.width * image.channels);
}

// Sub-pixel DM/DB and --region (docs/subpixel-rendering.md) are defined on
// the spec's raster of rows x cols cells: a rotated rectangular grid has it
// (its stack), a hexagonal one does not.
void require_cells(const LensletGrid& g, bool subpixel, const CellRegion& region) {
  if (!g.hexagonal()) return;
  if (subpixel)
    throw InputError(
        "--subpixel: defined on rectangular grids (rotated ones included); this grid is "
        "hexagonal: leave it out");
  if (!region.whole())
    throw InputError(
        "--region: defined on rectangular grids (rotated ones included); this grid is "
        "hexagonal: leave it out");
}

}  // namespace

ImageF render_av(const LightField& lf, const AvParams& p, bool ref) {
  validate(lf.grid, p);
  const Frame f = frame_of(lf);
  const AvParams q{stack_view(p.view, f.transposed)};
  // One sample per MI in lattice indices, on every layout (section 4).
  return back(ref ? reference::render_av(*f.stack, q) : lf::render_av(*f.stack, q), f.transposed);
}

ImageF render_ssp(const LightField& lf, const SspParams& p, bool ref) {
  validate(lf.grid, p);
  const Frame f = frame_of(lf);
  const SspParams q{stack_view(p.view, f.transposed), p.patch};
  if (!f.hexagonal) return ref ? reference::render_ssp(*f.stack, q) : lf::render_ssp(*f.stack, q);
  return back(ref ? hex::reference::render_ssp(*f.stack, f.stagger, q)
                  : hex::render_ssp(*f.stack, f.stagger, q),
              f.transposed);
}

ImageF render_sspb(const LightField& lf, const SspbParams& params, bool ref) {
  const SspbParams p = resolve(lf.grid, params);
  const Frame f = frame_of(lf);
  SspbParams q = p;
  q.view = stack_view(p.view, f.transposed);
  if (f.transposed) std::swap(q.sigma_x, q.sigma_y);
  if (!f.hexagonal) return ref ? reference::render_sspb(*f.stack, q) : lf::render_sspb(*f.stack, q);
  return back(ref ? hex::reference::render_sspb(*f.stack, f.stagger, q)
                  : hex::render_sspb(*f.stack, f.stagger, q),
              f.transposed);
}

ImageF render_dm(const LightField& lf, const DisparityMap& k, const DmParams& p, bool ref) {
  (void)dm_layout(lf.grid, k, p);  // the map and the patches checked in the camera's terms
  require_cells(lf.grid, p.subpixel, p.region);
  const Frame f = frame_of(lf);
  DmParams q = p;
  q.view = stack_view(p.view, f.transposed);
  const DisparityMap ks = stack_map(k, f.transposed);
  if (!f.hexagonal)
    return ref ? reference::render_dm(*f.stack, ks, q) : lf::render_dm(*f.stack, ks, q);
  return back(ref ? hex::reference::render_dm(*f.stack, f.stagger, ks, q)
                  : hex::render_dm(*f.stack, f.stagger, ks, q),
              f.transposed);
}

ImageF render_db(const LightField& lf, const DisparityMap& k, const DbParams& p, bool ref) {
  (void)db_layout(lf.grid, k, p);
  require_cells(lf.grid, p.subpixel, p.region);
  const Frame f = frame_of(lf);
  DbParams q = p;
  q.view = stack_view(p.view, f.transposed);
  if (f.transposed) std::swap(q.sigma_x, q.sigma_y);
  const DisparityMap ks = stack_map(k, f.transposed);
  if (!f.hexagonal)
    return ref ? reference::render_db(*f.stack, ks, q) : lf::render_db(*f.stack, ks, q);
  return back(ref ? hex::reference::render_db(*f.stack, f.stagger, ks, q)
                  : hex::render_db(*f.stack, f.stagger, ks, q),
              f.transposed);
}

DisparityMap estimate_disparity(const LightField& lf, const DisparityParams& params,
                                const EstimateHooks& hooks, bool ref) {
  const DisparityParams p = resolve(lf.grid, params);
  const Frame f = frame_of(lf);
  DisparityParams q = p;
  q.view = stack_view(p.view, f.transposed);
  if (!f.hexagonal)
    return ref ? reference::estimate_disparity(*f.stack, q)
               : lf::estimate_disparity(*f.stack, q, hooks);
  if (p.method == DisparityMethod::Robust)  // section 6.1
    return stack_map(ref ? hex::reference::estimate_disparity_robust(*f.stack, f.stagger, q)
                         : hex::estimate_disparity_robust(*f.stack, f.stagger, q, hooks),
                     f.transposed);
  return stack_map(ref ? hex::reference::estimate_disparity(*f.stack, f.stagger, q)
                       : hex::estimate_disparity(*f.stack, f.stagger, q, hooks),
                   f.transposed);
}

RenderSize output_size(const LensletGrid& g, int cell, const CellRegion& region) {
  require_cells(g, false, region);
  if (!g.hexagonal()) {
    const CellRegion r = resolve(g, region);
    return {r.cols * cell, r.rows * cell};
  }
  const HexRaster r = HexRaster::of(g, cell);
  return stack_transposed(g) ? RenderSize{r.height(), r.width()}
                             : RenderSize{r.width(), r.height()};
}

void render_av(const LightField& lf, const AvParams& p, const RenderTarget& target) {
  if (!lf.grid.hexagonal()) {
    validate(lf.grid, p);
    return lf::render_av(*mi_stack(lf), p, target);
  }
  store(render_av(lf, p, false), target, "AV");
}

void render_ssp(const LightField& lf, const SspParams& p, const RenderTarget& target) {
  if (!lf.grid.hexagonal()) {
    validate(lf.grid, p);
    return lf::render_ssp(*mi_stack(lf), p, target);
  }
  store(render_ssp(lf, p, false), target, "SSP");
}

void render_sspb(const LightField& lf, const SspbParams& p, const RenderTarget& target) {
  if (!lf.grid.hexagonal()) return lf::render_sspb(*mi_stack(lf), resolve(lf.grid, p), target);
  store(render_sspb(lf, p, false), target, "SSPB");
}

void render_dm(const LightField& lf, const DisparityMap& k, const DmParams& p,
               const RenderTarget& target) {
  if (!lf.grid.hexagonal()) return lf::render_dm(*mi_stack(lf), k, p, target);
  store(render_dm(lf, k, p, false), target, "DM");
}

void render_db(const LightField& lf, const DisparityMap& k, const DbParams& p,
               const RenderTarget& target) {
  if (!lf.grid.hexagonal()) return lf::render_db(*mi_stack(lf), k, p, target);
  store(render_db(lf, k, p, false), target, "DB");
}

}  // namespace lf::general
