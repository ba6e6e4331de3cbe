#pragma once
// Hexagonal and rotated grids (docs/hexagonal-and-rotated-grids.md): every
// public renderer and estimator sends a light field whose grid is not
// rectilinear here. A rotated rectangular grid is the spec on its
// micro-image stack (the spec's own fast and reference paths); a hexagonal
// one runs the hexagonal paths (render/hex/) on its stack, transposed when
// columns are staggered, and the outputs and K maps are transposed back.
#include "lfview/render/algorithms.hpp"
#include "lfview/render/render_target.hpp"

namespace lf::general {

ImageF render_av(const LightField& lf, const AvParams& p, bool reference);
ImageF render_ssp(const LightField& lf, const SspParams& p, bool reference);
ImageF render_sspb(const LightField& lf, const SspbParams& p, bool reference);
ImageF render_dm(const LightField& lf, const DisparityMap& k, const DmParams& p, bool reference);
ImageF render_db(const LightField& lf, const DisparityMap& k, const DbParams& p, bool reference);
DisparityMap estimate_disparity(const LightField& lf, const DisparityParams& p,
                                const EstimateHooks& hooks, bool reference);
// The fast paths straight into a target (a rotated rectangular grid's stack
// renders into it directly; hexagonal outputs are stored row by row).
void render_av(const LightField& lf, const AvParams& p, const RenderTarget& target);
void render_ssp(const LightField& lf, const SspParams& p, const RenderTarget& target);
void render_sspb(const LightField& lf, const SspbParams& p, const RenderTarget& target);
void render_dm(const LightField& lf, const DisparityMap& k, const DmParams& p,
               const RenderTarget& target);
void render_db(const LightField& lf, const DisparityMap& k, const DbParams& p,
               const RenderTarget& target);

// The output size at `cell` pixels per MI (SSP, SSPB: P; DM, DB: M): the
// spec's cols*cell x rows*cell (the region's cells only), or the hexagonal
// raster's. InputError naming --region for a region on a hexagonal grid.
RenderSize output_size(const LensletGrid& grid, int cell, const CellRegion& region = {});

}  // namespace lf::general
