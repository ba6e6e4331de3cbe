#pragma once
// Synthetic focused-plenoptic light fields with ground truth: the forward
// model of shared/spec/synthetic.md. A scene is a stack of layers, front to
// back; each layer has a patch size (its disparity), a procedural texture and
// a coverage mask in world units (one unit = one micro-image pitch).
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "lfview/image/image.hpp"
#include "lfview/render/geometry.hpp"
#include "lfview/synth/texture.hpp"

namespace lf::synth {

enum class ShapeKind { Rect, Disc, Silhouette };

// One piece of a coverage mask, in world units. A layer's mask is the union
// of its shapes.
struct Shape {
  ShapeKind kind = ShapeKind::Rect;
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // Rect: [x0, x1) x [y0, y1)
  double cx = 0, cy = 0, r = 0;           // Disc: centre and radius
  // Silhouette: a head-and-shoulders bust centred on cx whose head top is at
  // `top`; `height` is head top to shoulder line; the body runs on downwards.
  double top = 0, height = 0;
};

// Soft edges are a linear ramp one lenslet pixel wide (1/P world units), so
// that the lenslet image of a mask edge does not alias; hard edges are binary.
enum class Edge { Soft, Hard };

struct Layer {
  int patch = 0;  // P: pixels per world unit in the lenslet (larger is nearer)
  // A slanted layer: its patch size runs linearly from patch_left at X = 0 to
  // patch_right at X = cols (spec "Forward model"); `patch` is then unused.
  bool slanted = false;
  double patch_left = 0, patch_right = 0;
  Texture texture;          // its seed is mixed with the scene seed
  std::vector<Shape> mask;  // empty: covers everything
  bool invert = false;      // coverage becomes 1 - mask
  Edge edge = Edge::Soft;
};

struct Scene {
  GridSpec grid{37, 37, 0, 0};  // pitch and origin in pixels (fractional allowed)
  int rows = 24, cols = 32;     // the micro-image grid
  int channels = 3;             // 1 (grey), 2 (grey + alpha), 3 (RGB), 4 (RGBA)
  int bits = 8;                 // 8 or 16
  bool flip = false;            // Keplerian: every MI upside down
  uint64_t seed = 1;            // noise seed; also offsets every texture seed (1: as written)
  double noise = 0;             // Gaussian noise, standard deviation in 8-bit steps
  double vignetting = 0;        // 0 (off) .. 1 (full cos^4 falloff, dark beyond min(w, h)/2)
  std::vector<std::pair<int, int>> dead;  // (row, col) of micro images set to black
  std::vector<Layer> layers;              // front to back; the last one covers everything
};

// The largest noise (8-bit steps) and vignetting validate() accepts: the
// bounds of scene files and of the --noise / --vignetting options too.
inline constexpr double kMaxNoise = 1e4;
inline constexpr double kMaxVignetting = 1;
// The most micro-image rows or columns a scene may have.
inline constexpr int kMaxGridSide = 100000;

// Throws InputError naming the field and what is valid.
void validate(const Scene& scene);

// The lenslet image size in pixels: the last MI's block ends the image.
int image_width(const Scene& scene);
int image_height(const Scene& scene);

// Which reference blocks count as textured: the B x B block at the MI centre
// (B = the estimator's default block, spec section 5) of the clean lenslet
// image (no noise, no vignetting) has a standard deviation, averaged over the
// colour channels, of at least this (normalised units; 5 8-bit steps).
constexpr double kTexturedStd = 0.02;

struct GroundTruth {
  int rows = 0, cols = 0;
  std::vector<int> k;             // K_true, row-major (spec "Ground truth")
  std::vector<double> k_real;     // unrounded (a slanted layer's P at the MI's middle)
  std::vector<uint8_t> textured;  // 1 where the reference block is textured
  int block = 0;                  // B used for `textured`
  int at(int i, int j) const { return k[size_t(i) * cols + j]; }
};

struct SynthResult {
  LightField lf;
  GroundTruth truth;
};

// The lenslet image by the forward model (multi-threaded, deterministic: the
// same scene gives the same bytes on any schedule) and its ground truth.
// `progress`, when given, gets the done share 0..1 from any thread.
SynthResult generate(const Scene& scene, const std::function<void(double)>& progress = {});
GroundTruth ground_truth(const Scene& scene);
// The white image of the scene's camera: the lenslet image of a uniform white
// scene, with its vignetting and dead MIs and no noise (what devignetting and
// `calibrate --white` read).
Image white_image(const Scene& scene);

// Where the forward model centres MI (i, j), averaged over the rounding of
// its block's corner: it draws each MI as its whole w x h block (floor of the
// pitch) at the lattice point's nearest pixel, so its rims and vignetting
// are centred on L(i, j) + ((w - 1) / 2, (h - 1) / 2), up to the rotation,
// while a physical lens spans the fractional pitch (LensletGrid::mi_centre,
// L + ((px - 1) / 2, ...)). The truth that `calibrate` is measured against
// (docs/calibrate.md, "Accuracy").
PointD drawn_mi_centre(const LensletGrid& grid, int i, int j);
// The largest distance from a drawn MI centre of `truth` to the nearest MI
// centre of the lattice `found` (extended past its own grid of MIs).
double worst_centre_error(const LensletGrid& truth, const GridSpec& found);

// The all-in-focus ground truth at `scale` output pixels per MI, float [0, 1],
// the scene's channels, (cols * scale) x (rows * scale) (hexagonal grids: the
// output raster at cell size `scale`, docs/hexagonal-and-rotated-grids.md 3). No noise, no
// vignetting, no dead MIs: the ideal image the renderers aim for.
ImageF render_all_in_focus(const Scene& scene, int scale,
                           const std::function<void(double)>& progress = {});

// The largest patch size that ground truth K can take in the scene.
int max_patch(const Scene& scene);

// The patch-size map (or any integer map) as CSV: one line per MI row,
// comma-separated integers.
std::string format_map_csv(int rows, int cols, const std::vector<int>& values);

// Presets. Every preset takes its size from here; patch sizes scale with the
// MI size (except the demo's, fixed at 7, 11 and 15 as in the foundation).
struct PresetSize {
  double mi = 37;  // pitch in pixels (x and y)
  int rows = 24, cols = 32;
};
const std::vector<std::string>& preset_names();  // plane, two-planes, portrait, slanted, demo
const std::string& preset_description(const std::string& name);
Scene make_preset(const std::string& name, const PresetSize& size = {});  // InputError if unknown

// The odd patch size nearest `fraction * mi` (at least 1): how presets scale.
int preset_patch(double mi, double fraction);

}  // namespace lf::synth
