#pragma once
// The hexagonal renderers and estimator (docs/hexagonal-and-rotated-grids.md
// sections 3-6), on a micro-image stack with staggered rows (columns are
// transposed before, lfview/render/mi_stack.hpp): `stack` is that stack,
// with its rectangular w x h grid and the camera's flip. Fast paths here,
// double-precision references in hex::reference; parameters are validated as
// on rectangular grids (lfview/render.hpp, all_in_focus.hpp, disparity.hpp).
#include <array>
#include <cmath>

#include "lfview/render/all_in_focus.hpp"
#include "lfview/render/disparity.hpp"
#include "lfview/render/hex_raster.hpp"
#include "lfview/render/render.hpp"

namespace lf::hex {

// The stagger of the stack's rows: row spacing over row pitch, and s(0).
struct Stagger {
  double rho = 0.8660254037844386;
  int shift0 = 0;
};

inline HexRaster raster(const LightField& stack, const Stagger& st, int cell) {
  return HexRaster(stack.grid.rows(), stack.grid.cols(), st.rho, st.shift0, cell);
}

ImageF render_ssp(const LightField& stack, const Stagger& st, const SspParams& p);
ImageF render_sspb(const LightField& stack, const Stagger& st, const SspbParams& p);
ImageF render_dm(const LightField& stack, const Stagger& st, const DisparityMap& k,
                 const DmParams& p);
ImageF render_db(const LightField& stack, const Stagger& st, const DisparityMap& k,
                 const DbParams& p);
// The thesis's estimator with the six neighbours (section 6); `p` resolved.
DisparityMap estimate_disparity(const LightField& stack, const Stagger& st,
                                const DisparityParams& p, const EstimateHooks& hooks = {});
// The robust estimator (section 6.1); `p` resolved.
DisparityMap estimate_disparity_robust(const LightField& stack, const Stagger& st,
                                       const DisparityParams& p, const EstimateHooks& hooks = {});

namespace reference {
ImageF render_ssp(const LightField& stack, const Stagger& st, const SspParams& p);
ImageF render_sspb(const LightField& stack, const Stagger& st, const SspbParams& p);
ImageF render_dm(const LightField& stack, const Stagger& st, const DisparityMap& k,
                 const DmParams& p);
ImageF render_db(const LightField& stack, const Stagger& st, const DisparityMap& k,
                 const DbParams& p);
DisparityMap estimate_disparity(const LightField& stack, const Stagger& st,
                                const DisparityParams& p);
DisparityMap estimate_disparity_robust(const LightField& stack, const Stagger& st,
                                       const DisparityParams& p);
}  // namespace reference

// The six neighbours of MI (i, j) (section 6), in a fixed order: left,
// right, the two above, the two below, those inside the grid. (dx, dy) is the
// baseline over the row pitch, lambda * e of section 6: (+-1, 0) in the row,
// (+-1/2, +-rho) to the rows above and below.
struct Neighbour {
  int i = 0, j = 0;
  double dx = 0, dy = 0;
};
int hex_neighbours(const LensletGrid& stack_grid, const Stagger& st, int i, int j,
                   Neighbour out[6]);
// All six in that order, inside the grid or not; `shifted` is s(i).
std::array<Neighbour, 6> hex_directions(const Stagger& st, int i, int j, int shifted);

// Where the candidate block at step t along a neighbour's baseline lies
// (section 6): at the fractional offset t (dy, dx) from the reference block,
// read bilinearly with weights in sixteenths: whole offset (dr, dc) and
// fractions (qy, qx) in 0..15 sixteenths of a pixel, each rounded half up.
struct CandidatePosition {
  int dr = 0, dc = 0, qy = 0, qx = 0;
};
inline int sixteenths(double v, int& whole) {
  const long q = long(std::floor(v * 16 + 0.5));
  whole = int(q >= 0 ? q / 16 : -((-q + 15) / 16));
  return int(q - 16L * whole);
}
inline CandidatePosition candidate_position(const Neighbour& n, int t) {
  CandidatePosition c;
  c.qy = sixteenths(t * n.dy, c.dr);
  c.qx = sixteenths(t * n.dx, c.dc);
  return c;
}
// The candidate's samples are in 1/256 of a native step; the reference
// block's are scaled by 256 to match.
constexpr int kBilinearScale = 256;

// The robust estimator's candidate of disparity d along a neighbour's
// baseline (section 6.1): the offset t (dy, dx) with t = -d, or +d for a
// flipped camera; whether it (and the row or column its fractions read) lies
// in the w x h block within the limit; and D, the largest d that fits in any
// of the six directions.
inline CandidatePosition robust_candidate(const Neighbour& n, int d, bool flip) {
  return candidate_position(n, flip ? d : -d);
}
inline bool robust_candidate_fits(const CandidatePosition& cp, const DisparityGeometry& geo, int d,
                                  int w, int h, int limit) {
  const int r0 = geo.row + cp.dr, c0 = geo.col + cp.dc;
  return d <= limit && r0 >= 0 && c0 >= 0 && r0 + geo.block + (cp.qy > 0) <= h &&
         c0 + geo.block + (cp.qx > 0) <= w;
}
int robust_max_disparity(const DisparityGeometry& geo, const Stagger& st, bool flip, int w, int h,
                         int limit);

}  // namespace lf::hex
