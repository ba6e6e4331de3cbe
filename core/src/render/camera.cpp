// The camera model's texts, JSON and file (docs/camera-format.md).
#include "lfview/render/camera.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>

#include "lfview/image/image_io.hpp"
#include "lfview/util/error.hpp"
#include "lfview/util/format.hpp"

namespace lf {
namespace {

using nlohmann::json;

constexpr double kMaxPixels = 65535;  // the largest image side lfview accepts

// A finite number in [lo, hi], or nothing.
bool number_in(const std::string& s, double lo, double hi, double& out) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0' || !std::isfinite(v) || v < lo || v > hi) return false;
  out = v;
  return true;
}

}  // namespace

void parse_pitch(const std::string& text, double& px, double& py, const std::string& what) {
  const size_t x = text.find_first_of("xX");
  const bool ok = x == std::string::npos
                      ? number_in(text, 1, kMaxPixels, px) && number_in(text, 1, kMaxPixels, py)
                      : number_in(text.substr(0, x), 1, kMaxPixels, px) &&
                            number_in(text.substr(x + 1), 1, kMaxPixels, py);
  if (!ok)
    throw InputError(
        what + " '" + text +
        "': expected a pitch P or PxQ in pixels, each 1..65535 (e.g. 74 or 74.56x74.47)");
}

void parse_origin(const std::string& text, double& x, double& y, const std::string& what) {
  // Any finite numbers: the grid checks them against the image, naming the valid range.
  const size_t comma = text.find(',');
  const double big = std::numeric_limits<double>::max();
  if (comma == std::string::npos || !number_in(text.substr(0, comma), -big, big, x) ||
      !number_in(text.substr(comma + 1), -big, big, y))
    throw InputError(what + " '" + text +
                     "': expected the grid origin X,Y in pixels (e.g. 1.25,71)");
}

std::string pitch_text(const GridSpec& g) {
  return g.pitch_x == g.pitch_y ? fmt_num(g.pitch_x)
                                : fmt_num(g.pitch_x) + "x" + fmt_num(g.pitch_y);
}

std::string origin_text(const GridSpec& g) {
  return fmt_num(g.origin_x) + "," + fmt_num(g.origin_y);
}

GridLayout parse_layout(const std::string& word, const std::string& what) {
  if (word == "rectangular") return GridLayout::Rectangular;
  if (word == "hexagonal") return GridLayout::Hexagonal;
  throw InputError(what + " '" + word + "': unknown layout; valid: rectangular, hexagonal");
}

Stagger parse_stagger(const std::string& word, const std::string& what) {
  if (word == "rows") return Stagger::Rows;
  if (word == "columns") return Stagger::Columns;
  throw InputError(what + " '" + word +
                   "': which lines of a hexagonal grid are staggered; valid: rows, columns");
}

bool parse_shift_odd(const std::string& word, const std::string& what) {
  if (word == "odd") return true;
  if (word == "even") return false;
  throw InputError(what + " '" + word +
                   "': which rows (columns) are shifted by half a pitch; valid: odd, even");
}

std::string layout_word(GridLayout layout) {
  return layout == GridLayout::Hexagonal ? "hexagonal" : "rectangular";
}

std::string stagger_word(Stagger stagger) {
  return stagger == Stagger::Columns ? "columns" : "rows";
}

double parse_rotation(const std::string& text, const std::string& what) {
  double v = 0;
  if (!number_in(text, -45, 45, v))
    throw InputError(what + " '" + text +
                     "': the grid rotation in degrees, -45..45 (positive turns the rows "
                     "clockwise as displayed)");
  return v;
}

void regular_hex_pitch(Stagger stagger, double diameter, double& px, double& py) {
  const double across = diameter * std::sqrt(3.0) / 2;
  px = stagger == Stagger::Rows ? diameter : across;
  py = stagger == Stagger::Rows ? across : diameter;
}

json camera_to_json(const Camera& c) {
  json j = {{"mi_pitch", {c.grid.pitch_x, c.grid.pitch_y}},
            {"grid_origin", {c.grid.origin_x, c.grid.origin_y}},
            {"flip", c.flip}};
  const GridSpec& g = c.grid;
  if (g.hexagonal()) {
    j["layout"] = layout_word(g.layout);
    j["stagger"] = stagger_word(g.stagger);
    j["shifted"] = g.shift_odd ? "odd" : "even";
  }
  if (g.rotation != 0) j["rotation"] = g.rotation;
  if (g.lens_types == 3) j["lens_types"] = g.first_types;
  if (g.grid_rows > 0 || g.grid_cols > 0) j["grid_size"] = {g.grid_rows, g.grid_cols};
  return j;
}

const std::vector<std::string>& camera_keys() {
  static const std::vector<std::string> keys = {"mi_pitch", "grid_origin", "flip",
                                                "layout",   "stagger",     "shifted",
                                                "rotation", "lens_types",  "grid_size"};
  return keys;
}

// A string-valued camera key read by `parse`, the words of --layout, --stagger
// and --shifted; its message names the place ("SOURCE: layout 'hex': unknown
// layout; valid: ..."). Absent or wrong: `fallback`.
template <class Parse, class T>
T word_member(const JsonPlace& place, const char* key, Parse parse, T fallback, bool& ok) {
  const JsonPlace m = place.member(key);
  if (m.missing()) return fallback;
  const auto word = m.string();
  if (!word) return ok = false, fallback;
  try {
    return parse(*word, m.where());
  } catch (const InputError& e) {
    m.problems().add("", e.what());
    return ok = false, fallback;
  }
}

std::optional<Camera> camera_from_json(const JsonPlace& place, bool pitch_required) {
  Camera c;
  if (!place.value().is_object()) {
    place.fail("expected a camera, an object (docs/camera-format.md), got " + place.got());
    return std::nullopt;
  }
  bool ok = true;
  GridSpec& g = c.grid;
  g.layout = word_member(place, "layout", parse_layout, GridLayout::Rectangular, ok);
  g.stagger = word_member(place, "stagger", parse_stagger, Stagger::Rows, ok);
  g.shift_odd = word_member(place, "shifted", parse_shift_odd, true, ok);
  if (!g.hexagonal())
    for (const char* key : {"stagger", "shifted"})
      if (place.has(key)) {
        place.member(key).fail("only for \"layout\": \"hexagonal\" (this camera is rectangular)");
        ok = false;
      }
  const JsonPlace pitch = place.member("mi_pitch");
  if (pitch.missing()) {
    if (pitch_required) {
      pitch.fail("missing: the micro-image pitch in pixels, [x, y] or one number");
      ok = false;
    }
  } else if (pitch.value().is_number()) {
    // One number: both pitches, or for a hexagonal array its diameter D (the
    // pitch across the staggered lines then D * sqrt(3) / 2).
    const auto p = pitch.number(1, kMaxPixels);
    if (p && g.hexagonal()) regular_hex_pitch(g.stagger, *p, g.pitch_x, g.pitch_y);
    if (p && !g.hexagonal()) g.pitch_x = g.pitch_y = *p;
    ok = ok && p;
  } else if (pitch.value().is_array()) {
    const auto n = pitch.array(2, 2);
    const auto x = n ? pitch[0].number(1, kMaxPixels) : std::nullopt;
    const auto y = n ? pitch[1].number(1, kMaxPixels) : std::nullopt;
    if (x && y) g.pitch_x = *x, g.pitch_y = *y;
    ok = ok && x && y;
  } else {
    pitch.fail(
        "expected a pitch in pixels 1..65535, [x, y] or one number (e.g. [74.56, 74.47]), "
        "got " +
        pitch.got());
    ok = false;
  }
  const JsonPlace origin = place.member("grid_origin");
  if (!origin.missing()) {
    const auto n = origin.array(2, 2);
    // Negative only for a hexagonal or rotated grid (checked below, once the layout is known).
    const auto x = n ? origin[0].number(-kMaxPixels, kMaxPixels) : std::nullopt;
    const auto y = n ? origin[1].number(-kMaxPixels, kMaxPixels) : std::nullopt;
    if (x && y) c.grid.origin_x = *x, c.grid.origin_y = *y;
    ok = ok && x && y;
  }
  const JsonPlace rotation = place.member("rotation");
  if (!rotation.missing()) {
    // Degrees; positive turns the rows clockwise as displayed.
    const auto r = rotation.number(-45, 45);
    if (r) g.rotation = *r;
    ok = ok && r;
  }
  const JsonPlace types = place.member("lens_types");
  if (!types.missing()) {
    // The types of MIs (0, 0), (0, 1), (0, 2) of a three-type array.
    bool good = types.array(3, 3).has_value();
    std::array<int, 3> seen{};
    for (size_t k = 0; good && k < 3; ++k) {
      const auto t = types[k].integer(0, 2);
      good = t && seen[size_t(*t)]++ == 0;
      if (t && !good)
        types.fail("expected a permutation of 0, 1, 2 (e.g. [0, 1, 2]), got " + types.got());
      if (good) g.first_types[k] = int(*t);
    }
    if (good) g.lens_types = 3;
    ok = ok && good;
  }
  const JsonPlace size = place.member("grid_size");
  if (!size.missing()) {
    // [rows, cols], the most MIs the grid holds (0: as many as fit).
    const auto n = size.array(2, 2);
    const auto rows = n ? size[0].integer(0, 65535) : std::nullopt;
    const auto cols = n ? size[1].integer(0, 65535) : std::nullopt;
    if (rows && cols) g.grid_rows = int(*rows), g.grid_cols = int(*cols);
    ok = ok && rows && cols;
  }
  const JsonPlace flip = place.member("flip");
  if (!flip.missing()) {
    const auto f = flip.boolean();
    if (f) c.flip = *f;
    ok = ok && f;
  }
  if (ok && g.rectilinear() && (g.origin_x < 0 || g.origin_y < 0)) {
    origin.fail(
        "expected [x, y] in pixels, each 0..65535 (-65535..65535 for a hexagonal or "
        "rotated grid), got " +
        origin.got());
    ok = false;
  }
  if (!ok) return std::nullopt;
  return c;
}

Camera camera_from_json(const json& j, const std::string& source, bool pitch_required) {
  JsonProblems problems(source);  // throws at the first problem
  return *camera_from_json(JsonPlace(j, problems), pitch_required);
}

std::string camera_file_for(const std::string& image_path) {
  std::filesystem::path p(image_path);
  return (p.parent_path() / (p.stem().string() + ".camera.json")).string();
}

namespace {

Camera camera_file_from_json(const json& j, const std::string& source) {
  JsonProblems problems(source);  // throws at the first problem
  const JsonPlace root(j, problems);
  std::vector<std::string> keys = {"lfview_camera"};
  keys.insert(keys.end(), camera_keys().begin(), camera_keys().end());
  root.object(keys);
  const JsonPlace version = root.member("lfview_camera");
  if (version.missing())
    version.fail("missing: \"lfview_camera\": 1 is required (docs/camera-format.md)");
  version.integer(1, 1);
  return *camera_from_json(root);
}

}  // namespace

Camera parse_camera_file(const std::string& text, const std::string& source) {
  return camera_file_from_json(parse_json(text, source), source);
}

Camera load_camera_file(const std::string& path) {
  return camera_file_from_json(load_json_file(path, "camera file"), path);
}

void save_camera_file(const std::string& path, const Camera& camera) {
  json j = {{"lfview_camera", 1}};
  j.update(camera_to_json(camera));
  save_text_atomically(path, j.dump(2) + "\n");
}

}  // namespace lf
