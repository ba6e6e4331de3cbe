#pragma once
// The camera of a light field (docs/camera-format.md): where the micro images
// lie (pitch and origin) and how each is oriented (flip). It belongs to the
// light field, not to an algorithm: every command, the viewer, plans,
// sidecars and the camera file NAME.camera.json read and write it the same way.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "lfview/render/geometry.hpp"
#include "lfview/util/json_reader.hpp"

namespace lf {

struct Camera {
  // MI pitch (x, y) and grid origin in fractional pixels, the layout
  // (rectangular or hexagonal), its rotation and the lens types
  // (docs/hexagonal-and-rotated-grids.md).
  GridSpec grid;
  bool flip = false;  // Keplerian: every MI upside down (patches rotated 180 degrees)
  // The vignetting model's strength 0..1 that calibrate fitted; 0: none
  // (docs/devignetting.md section 2; used with --devignette).
  double vignetting = 0;
  bool operator==(const Camera&) const = default;
};

// The camera of a loaded light field (its grid's spec, flip and vignetting model).
inline Camera camera_of(const LightField& lf) {
  return {lf.grid.spec(), lf.flip, lf.vignetting};
}

// "P" or "PxQ" (pitch x by y in pixels, fractional, each 1..65535); throws
// InputError naming `what` ("--mi").
void parse_pitch(const std::string& text, double& px, double& py, const std::string& what = "--mi");
// "X,Y" (grid origin in pixels, any finite numbers: the grid checks them
// against the image); throws InputError naming `what`.
void parse_origin(const std::string& text, double& x, double& y,
                  const std::string& what = "--offset");
// "74.56x74.47" / "74" and "1.25,71": the texts parse_pitch and parse_origin read.
std::string pitch_text(const GridSpec& g);
std::string origin_text(const GridSpec& g);

// The camera as JSON: {"mi_pitch": [x, y], "grid_origin": [x, y], "flip": b},
// and "layout", "stagger", "shifted", "rotation", "lens_types" where they are
// not the defaults (so a rectangular camera writes what it always wrote).
nlohmann::json camera_to_json(const Camera& camera);
// Reads those keys from an object (a camera file, a plan content, a sidecar)
// with the one JSON reader (util/json_reader.hpp): keys it does not know are
// left to the caller, "mi_pitch" may be one number, and each problem goes to
// the place's JsonProblems ("plan.json: contents.a.mi_pitch: expected ...").
// nullopt when there was one. A missing pitch is a problem unless
// `pitch_required` is false (then it stays 0).
std::optional<Camera> camera_from_json(const JsonPlace& place, bool pitch_required = true);
// The same on a bare object; the first problem is thrown as
// "SOURCE: KEY: problem".
Camera camera_from_json(const nlohmann::json& j, const std::string& source,
                        bool pitch_required = true);
// The keys camera_from_json reads.
const std::vector<std::string>& camera_keys();

// The camera file beside an image: DIR/NAME.camera.json for DIR/NAME.EXT.
std::string camera_file_for(const std::string& image_path);
// A camera file: {"lfview_camera": 1, ...camera_to_json}. Throws InputError.
Camera load_camera_file(const std::string& path);
// The same from the file's text; `source` starts every message ("camera file 'x.json'").
Camera parse_camera_file(const std::string& text, const std::string& source);
// "rectangular" | "hexagonal", "rows" | "columns", "odd" | "even": the words
// of the camera file and of --layout, --stagger, --shifted; parse throws
// InputError naming `what` and the valid words.
GridLayout parse_layout(const std::string& word, const std::string& what = "--layout");
Stagger parse_stagger(const std::string& word, const std::string& what = "--stagger");
bool parse_shift_odd(const std::string& word, const std::string& what = "--shifted");
std::string layout_word(GridLayout layout);
std::string stagger_word(Stagger stagger);
// "--rotation DEG": degrees, -45..45.
double parse_rotation(const std::string& text, const std::string& what = "--rotation");
// A regular hexagonal array of micro-lens diameter D: the pitch along the
// staggered lines is D, across them D * sqrt(3) / 2.
void regular_hex_pitch(Stagger stagger, double diameter, double& px, double& py);
void save_camera_file(const std::string& path, const Camera& camera);

}  // namespace lf
