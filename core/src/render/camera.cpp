// The camera model's texts, JSON and file (docs/camera-format.md).
#include "lfview/render/camera.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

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

bool json_number_in(const json& j, double lo, double hi, double& out) {
  if (!j.is_number()) return false;
  const double v = j.get<double>();
  if (!std::isfinite(v) || v < lo || v > hi) return false;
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

// A string-valued camera key, parsed by `parse`; absent: `fallback`.
template <class Parse, class T>
T word_key(const json& j, const char* key, const std::string& at, Parse parse, T fallback) {
  if (!j.contains(key)) return fallback;
  const std::string what = at + key;
  if (!j[key].is_string()) return parse("(not a string)", what);
  return parse(j[key].get<std::string>(), what);
}

Camera camera_from_json(const json& j, const std::string& where, bool pitch_required) {
  Camera c;
  const std::string& at = where;
  if (!j.is_object()) throw InputError(at + "a camera is a JSON object (docs/camera-format.md)");
  GridSpec& g = c.grid;
  g.layout = word_key(j, "layout", at, parse_layout, GridLayout::Rectangular);
  g.stagger = word_key(j, "stagger", at, parse_stagger, Stagger::Rows);
  g.shift_odd = word_key(j, "shifted", at, parse_shift_odd, true);
  if (!g.hexagonal())
    for (const char* key : {"stagger", "shifted"})
      if (j.contains(key))
        throw InputError(at + key +
                         ": only for \"layout\": \"hexagonal\" (this camera is "
                         "rectangular)");
  if (j.contains("mi_pitch")) {
    const json& p = j["mi_pitch"];
    // One number: both pitches, or for a hexagonal array its diameter D (the
    // pitch across the staggered lines then D * sqrt(3) / 2).
    const bool ok =
        json_number_in(p, 1, kMaxPixels, c.grid.pitch_x)
            ? (g.hexagonal() ? regular_hex_pitch(g.stagger, g.pitch_x, g.pitch_x, g.pitch_y)
                             : void(c.grid.pitch_y = c.grid.pitch_x),
               true)
            : p.is_array() && p.size() == 2 &&
                  json_number_in(p[0], 1, kMaxPixels, c.grid.pitch_x) &&
                  json_number_in(p[1], 1, kMaxPixels, c.grid.pitch_y);
    if (!ok)
      throw InputError(at +
                       "mi_pitch: must be a pitch in pixels 1..65535, a number or [x, y] "
                       "(e.g. [74.56, 74.47])");
  } else if (pitch_required) {
    throw InputError(at + "mi_pitch: required: the micro-image pitch in pixels, [x, y]");
  }
  if (j.contains("grid_origin")) {
    const json& o = j["grid_origin"];
    if (!(o.is_array() && o.size() == 2 &&
          json_number_in(o[0], -kMaxPixels, kMaxPixels, c.grid.origin_x) &&
          json_number_in(o[1], -kMaxPixels, kMaxPixels, c.grid.origin_y)))
      throw InputError(at + "grid_origin: must be [x, y] in pixels, each 0..65535" +
                       " (-65535..65535 for a hexagonal or rotated grid)");
  }
  if (j.contains("flip")) {
    if (!j["flip"].is_boolean()) throw InputError(at + "flip: must be true or false");
    c.flip = j["flip"].get<bool>();
  }
  if (j.contains("rotation") && !json_number_in(j["rotation"], -45, 45, g.rotation))
    throw InputError(at +
                     "rotation: must be the grid rotation in degrees, -45..45 (positive turns "
                     "the rows clockwise as displayed)");
  if (j.contains("lens_types")) {
    const json& t = j["lens_types"];
    std::array<int, 3> seen{};
    bool ok = t.is_array() && t.size() == 3;
    for (size_t k = 0; ok && k < 3; ++k) {
      ok = t[k].is_number_integer() && t[k].get<long>() >= 0 && t[k].get<long>() <= 2 &&
           seen[t[k].get<int>()]++ == 0;
      if (ok) g.first_types[k] = t[k].get<int>();
    }
    if (!ok)
      throw InputError(at +
                       "lens_types: must be the types of MIs (0, 0), (0, 1), (0, 2) of a "
                       "three-type array, a permutation of 0, 1, 2 (e.g. [0, 1, 2])");
    g.lens_types = 3;
  }
  if (j.contains("grid_size")) {
    const json& n = j["grid_size"];
    if (!(n.is_array() && n.size() == 2 && n[0].is_number_integer() && n[1].is_number_integer() &&
          n[0].get<long>() >= 0 && n[0].get<long>() <= 65535 && n[1].get<long>() >= 0 &&
          n[1].get<long>() <= 65535))
      throw InputError(at +
                       "grid_size: must be [rows, cols], the most MIs the grid holds, integers "
                       "0..65535 (0: as many as fit)");
    g.grid_rows = n[0].get<int>();
    g.grid_cols = n[1].get<int>();
  }
  if (g.rectilinear() && (g.origin_x < 0 || g.origin_y < 0))
    throw InputError(at + "grid_origin: must be [x, y] in pixels, each 0..65535");
  return c;
}

std::string camera_file_for(const std::string& image_path) {
  std::filesystem::path p(image_path);
  return (p.parent_path() / (p.stem().string() + ".camera.json")).string();
}

Camera parse_camera_file(const std::string& text, const std::string& source) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception&) {
    throw InputError(source + ": not valid JSON");
  }
  if (!j.is_object() || !j.contains("lfview_camera") || j["lfview_camera"] != 1)
    throw InputError(source + ": \"lfview_camera\": 1 is required (docs/camera-format.md)");
  for (auto it = j.begin(); it != j.end(); ++it) {
    const auto& keys = camera_keys();
    if (it.key() != "lfview_camera" && std::find(keys.begin(), keys.end(), it.key()) == keys.end())
      throw InputError(source + ": " + it.key() + ": unknown key; valid: lfview_camera, " +
                       join(camera_keys()));
  }
  return camera_from_json(j, source + ": ");
}

Camera load_camera_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("camera file '" + path + "': cannot read it");
  std::stringstream text;
  text << in.rdbuf();
  return parse_camera_file(text.str(), "camera file '" + path + "'");
}

void save_camera_file(const std::string& path, const Camera& camera) {
  json j = {{"lfview_camera", 1}};
  j.update(camera_to_json(camera));
  save_text_atomically(path, j.dump(2) + "\n");
}

}  // namespace lf
