// The camera model's texts, JSON and file (docs/camera-format.md).
#include "lfview/render/camera.hpp"

#include <algorithm>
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

json camera_to_json(const Camera& c) {
  return {{"mi_pitch", {c.grid.pitch_x, c.grid.pitch_y}},
          {"grid_origin", {c.grid.origin_x, c.grid.origin_y}},
          {"flip", c.flip}};
}

const std::vector<std::string>& camera_keys() {
  static const std::vector<std::string> keys = {"mi_pitch", "grid_origin", "flip"};
  return keys;
}

std::optional<Camera> camera_from_json(const JsonPlace& place, bool pitch_required) {
  Camera c;
  if (!place.value().is_object()) {
    place.fail("expected a camera, an object (docs/camera-format.md), got " + place.got());
    return std::nullopt;
  }
  bool ok = true;
  const JsonPlace pitch = place.member("mi_pitch");
  if (pitch.missing()) {
    if (pitch_required) {
      pitch.fail("missing: the micro-image pitch in pixels, [x, y] or one number");
      ok = false;
    }
  } else if (pitch.value().is_number()) {
    const auto p = pitch.number(1, kMaxPixels);
    if (p) c.grid.pitch_x = c.grid.pitch_y = *p;
    ok = ok && p;
  } else if (pitch.value().is_array()) {
    const auto n = pitch.array(2, 2);
    const auto x = n ? pitch[0].number(1, kMaxPixels) : std::nullopt;
    const auto y = n ? pitch[1].number(1, kMaxPixels) : std::nullopt;
    if (x && y) c.grid.pitch_x = *x, c.grid.pitch_y = *y;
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
    const auto x = n ? origin[0].number(0, kMaxPixels) : std::nullopt;
    const auto y = n ? origin[1].number(0, kMaxPixels) : std::nullopt;
    if (x && y) c.grid.origin_x = *x, c.grid.origin_y = *y;
    ok = ok && x && y;
  }
  const JsonPlace flip = place.member("flip");
  if (!flip.missing()) {
    const auto f = flip.boolean();
    if (f) c.flip = *f;
    ok = ok && f;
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

Camera load_camera_file(const std::string& path) {
  const json j = load_json_file(path, "camera file");
  JsonProblems problems(path);  // throws at the first problem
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

void save_camera_file(const std::string& path, const Camera& camera) {
  json j = {{"lfview_camera", 1}};
  j.update(camera_to_json(camera));
  save_text_atomically(path, j.dump(2) + "\n");
}

}  // namespace lf
