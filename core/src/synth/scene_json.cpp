// Scene files parsed strictly: every field checked, unknown keys refused.
#include "lfview/synth/scene_json.hpp"

#include <set>

#include "lfview/render/camera.hpp"
#include "lfview/util/error.hpp"
#include "lfview/util/json_reader.hpp"

namespace lf::synth {
namespace {

using nlohmann::json;

// One object of a scene file, read through the strict reader: unknown keys
// are errors (they are usually typos), reported by finish().
class Reader {
 public:
  explicit Reader(const JsonPlace& place) : place_(place) {
    if (!place.value().is_object()) place.fail("expected an object, got " + place.got());
  }
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    (key.empty() ? place_ : place_.member(key)).fail(what);
    throw InputError(what);  // not reached: the problems throw at the first
  }
  bool has(const std::string& key) {
    seen_.insert(key);
    return place_.has(key);
  }
  JsonPlace at(const std::string& key) {
    seen_.insert(key);
    return place_.member(key);
  }
  double number(const std::string& key, double fallback, double lo = -1e300, double hi = 1e300) {
    return has(key) ? *place_.member(key).number(lo, hi) : fallback;
  }
  int64_t integer(const std::string& key, int64_t fallback, int64_t lo, int64_t hi) {
    return has(key) ? *place_.member(key).integer(lo, hi) : fallback;
  }
  uint64_t unsigned_integer(const std::string& key, uint64_t fallback) {
    return has(key) ? *place_.member(key).unsigned_integer() : fallback;
  }
  bool boolean(const std::string& key, bool fallback) {
    return has(key) ? *place_.member(key).boolean() : fallback;
  }
  std::string text(const std::string& key, const std::string& fallback) {
    return has(key) ? *place_.member(key).string() : fallback;
  }
  // An array of exactly n numbers.
  std::vector<double> numbers(const std::string& key, size_t n) {
    const JsonPlace v = at(key);
    v.array(n, n);
    std::vector<double> out;
    for (size_t i = 0; i < n; ++i) out.push_back(*v[i].number());
    return out;
  }
  void finish() const {
    std::vector<std::string> keys(seen_.begin(), seen_.end());
    place_.object(keys);
  }
  const JsonPlace& place() const { return place_; }

 private:
  JsonPlace place_;
  std::set<std::string> seen_;
};

Shape read_shape(const JsonPlace& place) {
  Reader r(place);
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

Texture read_texture(const JsonPlace& place, double band_limit) {
  Reader r(place);
  Texture t;
  t.kind = parse_texture_kind(r.text("kind", "noise"),
                              place.problems().source() + ": " + place.member("kind").where());
  t.seed = r.unsigned_integer("seed", 1);
  t.max_frequency = r.number("max_frequency", band_limit);
  if (r.has("tint")) {
    const auto v = r.numbers("tint", 3);
    t.tint = {v[0], v[1], v[2]};
  }
  r.finish();
  return t;
}

Layer read_layer(const JsonPlace& place) {
  Reader r(place);
  Layer L;
  const bool fronto = r.has("patch"), slanted = r.has("patch_left") || r.has("patch_right");
  if (fronto == slanted)
    r.fail("",
           "give either \"patch\" or both \"patch_left\" and \"patch_right\" (a slanted layer)");
  double lowest = 1;
  if (fronto) {
    L.patch = int(r.integer("patch", 0, 1, 4096));
    lowest = L.patch;
  } else {
    if (!r.has("patch_left") || !r.has("patch_right"))
      r.fail("", "a slanted layer needs both patch_left and patch_right");
    L.slanted = true;
    L.patch_left = r.number("patch_left", 0, 1, 4096);
    L.patch_right = r.number("patch_right", 0, 1, 4096);
    lowest = std::min(L.patch_left, L.patch_right);
  }
  L.texture.max_frequency = band_limit_for_patch(int(lowest));
  if (r.has("texture")) L.texture = read_texture(r.at("texture"), L.texture.max_frequency);
  if (r.has("mask")) {
    const JsonPlace m = r.at("mask");
    const size_t n = m.array().value_or(0);
    for (size_t k = 0; k < n; ++k) L.mask.push_back(read_shape(m[k]));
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
  JsonProblems problems(source);
  Reader r{JsonPlace(doc, problems)};
  // Ranges at reading, before any conversion; validate() gives the exact rules.
  PresetSize size;
  const bool pitch_pair = r.has("mi") && r.at("mi").value().is_array();
  if (r.has("mi")) size.mi = pitch_pair ? r.numbers("mi", 2)[0] : r.number("mi", 37, 1, 4096);
  if (r.has("grid")) {
    const JsonPlace g = r.at("grid");
    g.array(2, 2);
    size.rows = int(*g[0].integer(1, 100000));
    size.cols = int(*g[1].integer(1, 100000));
  }
  Scene s;
  if (r.has("preset")) {
    s = make_preset(r.text("preset", ""), size);
  } else {
    s.grid = {size.mi, size.mi, 0, 0};
    s.rows = size.rows, s.cols = size.cols;
  }
  if (pitch_pair) {
    const auto p = r.numbers("mi", 2);
    s.grid.pitch_x = p[0], s.grid.pitch_y = p[1];
  }
  if (r.has("offset")) {
    const auto o = r.numbers("offset", 2);
    s.grid.origin_x = o[0], s.grid.origin_y = o[1];
  }
  // The camera's layout (docs/camera-format.md's words); one "mi" number for
  // a hexagonal grid is its lens diameter.
  auto word = [&](const char* key, auto parse, auto fallback) {
    if (!r.has(key)) return fallback;
    const std::string w = r.text(key, "");
    try {
      return parse(w, key);
    } catch (const InputError& e) {
      r.fail(key, e.what());
    }
  };
  s.grid.layout = word("layout", parse_layout, s.grid.layout);
  s.grid.stagger = word("stagger", parse_stagger, s.grid.stagger);
  s.grid.shift_odd = word("shifted", parse_shift_odd, s.grid.shift_odd);
  if (s.grid.hexagonal() && !pitch_pair && (r.has("mi") || r.has("layout")))
    regular_hex_pitch(s.grid.stagger,
                      s.grid.stagger == Stagger::Rows ? s.grid.pitch_x : s.grid.pitch_y,
                      s.grid.pitch_x, s.grid.pitch_y);
  s.grid.rotation = r.number("rotation", s.grid.rotation, -45, 45);
  if (r.has("lens_types")) {
    const JsonPlace t = r.at("lens_types");
    t.array(3, 3);
    for (int k = 0; k < 3; ++k) s.grid.first_types[k] = int(*t[k].integer(0, 2));
    s.grid.lens_types = 3;
  }
  s.channels = int(r.integer("channels", s.channels, 1, 4));
  s.bits = int(r.integer("bits", s.bits, 1, 64));
  s.flip = r.boolean("flip", s.flip);
  s.seed = r.unsigned_integer("seed", s.seed);
  s.noise = r.number("noise", s.noise);
  s.vignetting = r.number("vignetting", s.vignetting);
  if (r.has("dead")) {
    const JsonPlace d = r.at("dead");
    const size_t n = d.array().value_or(0);
    s.dead.clear();
    for (size_t k = 0; k < n; ++k) {
      d[k].array(2, 2);
      s.dead.emplace_back(int(*d[k][0].integer(0, 100000)), int(*d[k][1].integer(0, 100000)));
    }
  }
  if (r.has("layers")) {
    const JsonPlace l = r.at("layers");
    const size_t n = l.array().value_or(0);
    s.layers.clear();
    for (size_t k = 0; k < n; ++k) s.layers.push_back(read_layer(l[k]));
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
  return scene_from_json(parse_json(text, source), source);
}

Scene load_scene(const std::string& path) {
  return scene_from_json(load_json_file(path, "scene file"), path);
}

}  // namespace lf::synth
