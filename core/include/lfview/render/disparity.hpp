#pragma once
// Patch-size (disparity) estimation, plain and alpha-regularised
// (shared/spec/algorithms.md section 5, thesis 3.3.1-3.3.2).
//
// Costs are decided exactly. The data term of a candidate is the sum of
// squared differences of the native 8/16-bit samples, an exact integer S; its
// normalised mean is S / D with D = B*B*channels*maxvalue^2. Two candidates
// are compared as the real numbers S/D + alpha*|d - n|/maxd (alpha taken as
// the exact binary value of the double), without rounding, and exact ties go
// to the smaller d. Both implementations (fast and reference) use this one
// comparison, so their maps are identical, and ties are decided by the spec's
// rule rather than by rounding noise.
#include <atomic>
#include <exception>
#include <functional>
#include <string>
#include <vector>

#include "lfview/render/geometry.hpp"

namespace lf {

constexpr double kDefaultAlpha = 0.0625;  // the thesis's best (appendix B)

// Which estimator: the thesis's (spec section 5, the default) or the robust
// one of docs/robust-estimator.md (flat-fielded, colour-weighted ZNCC against
// all neighbours, a coarse pass bounding the search, SGM over the MI grid,
// sub-pixel K and a confidence per MI).
enum class DisparityMethod { Thesis, Robust };
// The robust method's disparity range (docs/robust-estimator.md section 6):
// bounded by its coarse pass (the method as defined), or every disparity (the
// bench and the tests, to show what the bound saves and that K stays).
enum class DisparitySearch { Auto, Full };
const std::string& disparity_method_name(DisparityMethod m);  // "thesis" | "robust"
// InputError naming --method and the valid names for anything else.
DisparityMethod parse_disparity_method(const std::string& name);

struct DisparityParams {
  ViewParams view;  // PoV offsets; flip does not change the estimate (spec 5)
  int block = 0;    // odd block size B; 0 = default_block() or default_robust_block()
  double alpha = kDefaultAlpha;
  // < 0: every candidate (the spec). >= 0 limits the candidate disparities to
  // 0..max_disparity: faster, but it CHANGES the map wherever the scene has
  // larger disparities (those micro images get a wrong, smaller K).
  int max_disparity = -1;
  DisparityMethod method = DisparityMethod::Thesis;  // robust ignores alpha
  DisparitySearch search = DisparitySearch::Auto;    // robust only
  // Robust only, for the bench: false evaluates the candidates of textureless
  // MIs too and discards them (docs/robust-estimator.md section 5), to show
  // what the skip saves; the map is the same.
  bool skip_textureless = true;
};

// The largest odd size <= 3*min(w, h)/8 (27 for 74-pixel MIs, 13 for 37).
int default_block(const LensletGrid& grid);
// The robust method's: the largest odd size <= min(w, h)/6 (11 for 74-pixel
// MIs, 5 for 37): SGM supplies the robustness a large block buys the thesis's
// method, and a small block blurs occlusion edges less.
int default_robust_block(const LensletGrid& grid);
// default_block() or default_robust_block(), for method m.
int method_default_block(const LensletGrid& grid, DisparityMethod m);

// Validates (InputError naming the option) and resolves block == 0.
DisparityParams resolve(const LensletGrid& grid, DisparityParams params);

// Where the reference block and its candidates lie (resolved parameters).
struct DisparityGeometry {
  int block = 0;            // B
  int row = 0, col = 0;     // top-left of the reference block inside the MI
  int maxd = 0;             // eq. 19: min(row, col, h-1-row, w-1-col)
  int max_dh = 0;           // largest horizontal candidate disparity considered
  int max_dv = 0;           // largest vertical one
  int colour_channels = 0;  // all channels except an alpha channel
};
DisparityGeometry disparity_geometry(const LightField& lf, const DisparityParams& resolved);

// The rows x cols integer map K, row-major. The robust estimator also fills
// the sub-pixel map, the per-MI confidence (empty for the thesis's) and the
// disparities it searched.
struct DisparityMap {
  int rows = 0, cols = 0;
  std::vector<int> k;
  std::vector<double> subpixel;      // Ks in K-0.5 .. K+0.5 (docs/robust-estimator.md 8)
  std::vector<double> confidence;    // Q in 0..1
  int search_lo = 0, search_hi = 0;  // robust: the range lo..hi of section 6
  int textureless = 0;               // robust: MIs with omega = 0 (no data term)

  DisparityMap() = default;
  DisparityMap(int r, int c, int value = 0) : rows(r), cols(c), k(size_t(r) * c, value) {}
  int& at(int i, int j) { return k[size_t(i) * cols + j]; }
  int at(int i, int j) const { return k[size_t(i) * cols + j]; }
  bool operator==(const DisparityMap&) const = default;
};

// Optional hooks for a long estimation (the viewer's progress bar, and
// abandoning an estimate whose parameters changed). `progress` gets the done
// share 0..1, from any thread; `cancel` is polled between micro-image rows or
// wavefronts. They never change the map: a cancelled estimate throws.
struct EstimateHooks {
  std::function<void(double)> progress;
  const std::atomic<bool>* cancel = nullptr;
};
struct EstimationCancelled : std::exception {
  const char* what() const noexcept override { return "disparity estimation cancelled"; }
};

// Fast, multi-threaded estimation (raster-order semantics whatever the
// schedule). Throws InputError for invalid parameters or a 1x1 grid, and
// EstimationCancelled when hooks.cancel was set.
DisparityMap estimate_disparity(const LightField& lf, const DisparityParams& params,
                                const EstimateHooks& hooks = {});
// The robust method's fast path (estimate_disparity dispatches to it).
DisparityMap estimate_disparity_robust(const LightField& lf, const DisparityParams& resolved,
                                       const EstimateHooks& hooks = {});

// The statistics of thesis appendix B tables 43-48. The median of an even
// count is the mean of the two middle values; the mode is the smallest of the
// most frequent values; std is the population standard deviation.
struct DisparityStats {
  int min = 0, max = 0;
  double mean = 0, median = 0;
  int mode = 0;
  double std = 0;
};
DisparityStats disparity_stats(const DisparityMap& map);

}  // namespace lf
