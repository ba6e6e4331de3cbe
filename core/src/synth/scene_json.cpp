// Scene files parsed strictly: every field checked, unknown keys refused.
#include "lfview/synth/scene_json.hpp"

#include <fstream>
#include <set>
#include <sstream>

#include "lfview/util/error.hpp"

namespace lf::synth {
namespace {

using nlohmann::json;

// Reads one JSON object strictly, with the path of every field for errors.
class Reader {
 public:
  Reader(const json& obj, std::string source, std::string path)
      : obj_(obj), source_(std::move(source)), path_(std::move(path)) {
    if (!obj.is_object()) fail("", "expected a JSON object");
  }
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    std::string field = path_.empty() ? key : key.empty() ? path_ : path_ + "." + key;
    throw InputError(source_ + ": " + (field.empty() ? "" : field + ": ") + what);
  }
  bool has(const std::string& key) {
    seen_.insert(key);
    return obj_.contains(key);
  }
  const json& at(const std::string& key) { return obj_.at(key); }
  double number(const std::string& key, double fallback) {
    if (!has(key)) return fallback;
    const json& v = obj_.at(key);
    if (!v.is_number()) fail(key, "expected a number, got " + v.dump());
    return v.get<double>();
  }
  long long integer(const std::string& key, long long fallback) {
    if (!has(key)) return fallback;
    const json& v = obj_.at(key);
    if (!v.is_number_integer() &&
        !(v.is_number_float() && v.get<double>() == std::floor(v.get<double>())))
      fail(key, "expected an integer, got " + v.dump());
    return v.get<long long>();
  }
  bool boolean(const std::string& key, bool fallback) {
    if (!has(key)) return fallback;
    const json& v = obj_.at(key);
    if (!v.is_boolean()) fail(key, "expected true or false, got " + v.dump());
    return v.get<bool>();
  }
  std::string text(const std::string& key, const std::string& fallback) {
    if (!has(key)) return fallback;
    const json& v = obj_.at(key);
    if (!v.is_string()) fail(key, "expected a string, got " + v.dump());
    return v.get<std::string>();
  }
  // A number or an array of exactly n numbers.
  std::vector<double> numbers(const std::string& key, size_t n) {
    const json& v = obj_.at(key);
    if (!v.is_array() || v.size() != n)
      fail(key, "expected an array of " + std::to_string(n) + " numbers, got " + v.dump());
    std::vector<double> out;
    for (const json& e : v) {
      if (!e.is_number()) fail(key, "expected numbers, got " + v.dump());
      out.push_back(e.get<double>());
    }
    return out;
  }
  void finish() const {  // unknown keys are errors: they are usually typos
    for (auto it = obj_.begin(); it != obj_.end(); ++it)
      if (!seen_.count(it.key())) fail(it.key(), "unknown key (see docs/scene-format.md)");
  }
  std::string child(const std::string& key) const {
    return path_.empty() ? key : path_ + "." + key;
  }
  const std::string& source() const { return source_; }

 private:
  const json& obj_;
  std::string source_, path_;
  std::set<std::string> seen_;
};

Shape read_shape(const json& j, const std::string& source, const std::string& path) {
  Reader r(j, source, path);
  Shape s;
  const std::string kind = r.text("shape", "");
  if (kind == "rect") {
    s.kind = ShapeKind::Rect;
    s.x0 = r.number("x0", 0), s.y0 = r.number("y0", 0), s.x1 = r.number("x1", 0),
    s.y1 = r.number("y1", 0);
  } else if (kind == "disc") {
    s.kind = ShapeKind::Disc;
    s.cx = r.number("cx", 0), s.cy = r.number("cy", 0), s.r = r.number("r", 0);
  } else if (kind == "silhouette") {
    s.kind = ShapeKind::Silhouette;
    s.cx = r.number("cx", 0), s.top = r.number("top", 0), s.height = r.number("height", 0);
  } else {
    r.fail("shape", "'" + kind + "': valid shapes are rect, disc and silhouette");
  }
  r.finish();
  return s;
}

Texture read_texture(const json& j, const std::string& source, const std::string& path,
                     double band_limit) {
  Reader r(j, source, path);
  Texture t;
  t.kind = parse_texture_kind(r.text("kind", "noise"), source + ": " + r.child("kind"));
  const long long seed = r.integer("seed", 1);
  if (seed < 0) r.fail("seed", "must be >= 0");
  t.seed = uint64_t(seed);
  t.max_frequency = r.number("max_frequency", band_limit);
  if (r.has("tint")) {
    const auto v = r.numbers("tint", 3);
    t.tint = {v[0], v[1], v[2]};
  }
  r.finish();
  return t;
}

Layer read_layer(const json& j, const std::string& source, const std::string& path) {
  Reader r(j, source, path);
  Layer L;
  const bool fronto = r.has("patch"), slanted = r.has("patch_left") || r.has("patch_right");
  if (fronto == slanted)
    r.fail("",
           "give either \"patch\" or both \"patch_left\" and \"patch_right\" (a slanted layer)");
  double lowest = 1;
  if (fronto) {
    const long long p = r.integer("patch", 0);
    if (p < 1 || p > 4096)
      r.fail("patch", std::to_string(p) + ": a patch size is an integer 1..4096");
    L.patch = int(p);
    lowest = p;
  } else {
    if (!r.has("patch_left") || !r.has("patch_right"))
      r.fail("", "a slanted layer needs both patch_left and patch_right");
    L.slanted = true;
    L.patch_left = r.number("patch_left", 0);
    L.patch_right = r.number("patch_right", 0);
    lowest = std::min(L.patch_left, L.patch_right);
  }
  L.texture.max_frequency = band_limit_for_patch(int(std::max(1.0, lowest)));
  if (r.has("texture"))
    L.texture = read_texture(r.at("texture"), source, r.child("texture"),
                             band_limit_for_patch(int(std::max(1.0, lowest))));
  if (r.has("mask")) {
    const json& m = r.at("mask");
    if (!m.is_array()) r.fail("mask", "expected an array of shapes");
    for (size_t k = 0; k < m.size(); ++k)
      L.mask.push_back(read_shape(m[k], source, r.child("mask[" + std::to_string(k) + "]")));
  }
  L.invert = r.boolean("invert", false);
  const std::string edge = r.text("edge", "soft");
  if (edge != "soft" && edge != "hard") r.fail("edge", "'" + edge + "': valid: soft, hard");
  L.edge = edge == "hard" ? Edge::Hard : Edge::Soft;
  r.finish();
  return L;
}

}  // namespace

Scene scene_from_json(const json& doc, const std::string& source) {
  Reader r(doc, source, "");
  PresetSize size;
  if (r.has("mi")) {
    const json& v = r.at("mi");
    size.mi = v.is_array() ? r.numbers("mi", 2)[0] : r.number("mi", 37);
  }
  if (r.has("grid")) {
    const auto g = r.numbers("grid", 2);
    size.rows = int(g[0]), size.cols = int(g[1]);
    if (g[0] != size.rows || g[1] != size.cols || size.rows < 1 || size.cols < 1)
      r.fail("grid", "expected [rows, cols], integers >= 1");
  }
  Scene s;
  if (r.has("preset")) {
    s = make_preset(r.text("preset", ""), size);
  } else {
    s.grid = {size.mi, size.mi, 0, 0};
    s.rows = size.rows, s.cols = size.cols;
  }
  if (r.has("mi") && r.at("mi").is_array()) {
    const auto p = r.numbers("mi", 2);
    s.grid.pitch_x = p[0], s.grid.pitch_y = p[1];
  }
  if (r.has("offset")) {
    const auto o = r.numbers("offset", 2);
    s.grid.origin_x = o[0], s.grid.origin_y = o[1];
  }
  s.channels = int(r.integer("channels", s.channels));
  s.bits = int(r.integer("bits", s.bits));
  s.flip = r.boolean("flip", s.flip);
  const long long seed = r.integer("seed", (long long)s.seed);
  if (seed < 0) r.fail("seed", "must be >= 0");
  s.seed = uint64_t(seed);
  s.noise = r.number("noise", s.noise);
  s.vignetting = r.number("vignetting", s.vignetting);
  if (r.has("dead")) {
    const json& d = r.at("dead");
    if (!d.is_array()) r.fail("dead", "expected an array of [row, col] pairs");
    s.dead.clear();
    for (const json& e : d) {
      if (!e.is_array() || e.size() != 2 || !e[0].is_number_integer() || !e[1].is_number_integer())
        r.fail("dead", "expected [row, col] integer pairs, got " + e.dump());
      s.dead.emplace_back(e[0].get<int>(), e[1].get<int>());
    }
  }
  if (r.has("layers")) {
    const json& l = r.at("layers");
    if (!l.is_array()) r.fail("layers", "expected an array of layers, front to back");
    s.layers.clear();
    for (size_t k = 0; k < l.size(); ++k)
      s.layers.push_back(read_layer(l[k], source, "layers[" + std::to_string(k) + "]"));
  } else if (!r.has("preset")) {
    r.fail("layers", "missing: give the layers (front to back) or a \"preset\"");
  }
  r.has("generated");  // the sidecar's own section: not part of the scene
  r.finish();
  try {
    validate(s);
  } catch (const InputError& e) {
    throw InputError(source + ": " + e.what());
  }
  return s;
}

Scene parse_scene(const std::string& text, const std::string& source) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::parse_error& e) {
    std::string msg = e.what();
    throw InputError(source + ": not valid JSON (" + msg.substr(msg.find(']') + 2) + ")");
  }
  return scene_from_json(doc, source);
}

Scene load_scene(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the scene file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_scene(ss.str(), path);
}

}  // namespace lf::synth
