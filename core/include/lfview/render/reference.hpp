#pragma once
// Slow, straightforward, double-precision reference implementations: the
// spec's definitions written out literally, one output pixel at a time.
// They exist to be obviously correct; the tests compare every fast path
// with them. Never call them on a hot path.
#include "lfview/render/all_in_focus.hpp"
#include "lfview/render/disparity.hpp"
#include "lfview/render/render.hpp"

namespace lf::reference {

ImageF render_av(const LightField& lf, const AvParams& p);
ImageF render_ssp(const LightField& lf, const SspParams& p);
ImageF render_sspb(const LightField& lf, const SspbParams& p);

// Disparity estimation in raster order, every candidate summed in full.
DisparityMap estimate_disparity(const LightField& lf, const DisparityParams& p);
// docs/robust-estimator.md literally (estimate_disparity dispatches to it).
DisparityMap estimate_disparity_robust(const LightField& lf, const DisparityParams& resolved);
// DM and DB from a map, in double, each patch resized and placed literally.
ImageF render_dm(const LightField& lf, const DisparityMap& k, const DmParams& p);
ImageF render_db(const LightField& lf, const DisparityMap& k, const DbParams& p);

// MI pixel (r, c) of block offset (u, v) in an n x n block at (r0, c0),
// with the 180-degree flip of spec section 1 applied when asked.
inline int flip_offset(int offset, int n, bool flip) {
  return flip ? n - 1 - offset : offset;
}

}  // namespace lf::reference
