// The camera model's texts, JSON and file (docs/camera-format.md).
#include "lfview/render/camera.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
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

json camera_to_json(const Camera& c) {
  return {{"mi_pitch", {c.grid.pitch_x, c.grid.pitch_y}},
          {"grid_origin", {c.grid.origin_x, c.grid.origin_y}},
          {"flip", c.flip}};
}

const std::vector<std::string>& camera_keys() {
  static const std::vector<std::string> keys = {"mi_pitch", "grid_origin", "flip"};
  return keys;
}

Camera camera_from_json(const json& j, const std::string& where, bool pitch_required) {
  Camera c;
  const std::string& at = where;
  if (!j.is_object()) throw InputError(at + "a camera is a JSON object (docs/camera-format.md)");
  if (j.contains("mi_pitch")) {
    const json& p = j["mi_pitch"];
    const bool ok = json_number_in(p, 1, kMaxPixels, c.grid.pitch_x)
                        ? (c.grid.pitch_y = c.grid.pitch_x, true)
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
    if (!(o.is_array() && o.size() == 2 && json_number_in(o[0], 0, kMaxPixels, c.grid.origin_x) &&
          json_number_in(o[1], 0, kMaxPixels, c.grid.origin_y)))
      throw InputError(at + "grid_origin: must be [x, y] in pixels, each 0..65535");
  }
  if (j.contains("flip")) {
    if (!j["flip"].is_boolean()) throw InputError(at + "flip: must be true or false");
    c.flip = j["flip"].get<bool>();
  }
  return c;
}

std::string camera_file_for(const std::string& image_path) {
  std::filesystem::path p(image_path);
  return (p.parent_path() / (p.stem().string() + ".camera.json")).string();
}

Camera load_camera_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("camera file '" + path + "': cannot read it");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::exception&) {
    throw InputError("camera file '" + path + "': not valid JSON");
  }
  if (!j.is_object() || !j.contains("lfview_camera") || j["lfview_camera"] != 1)
    throw InputError("camera file '" + path +
                     "': \"lfview_camera\": 1 is required (docs/camera-format.md)");
  for (auto it = j.begin(); it != j.end(); ++it) {
    const auto& keys = camera_keys();
    if (it.key() != "lfview_camera" && std::find(keys.begin(), keys.end(), it.key()) == keys.end())
      throw InputError("camera file '" + path + "': " + it.key() +
                       ": unknown key; valid: lfview_camera, mi_pitch, grid_origin, flip");
  }
  return camera_from_json(j, "camera file '" + path + "': ");
}

void save_camera_file(const std::string& path, const Camera& camera) {
  json j = {{"lfview_camera", 1}};
  j.update(camera_to_json(camera));
  save_text_atomically(path, j.dump(2) + "\n");
}

}  // namespace lf
