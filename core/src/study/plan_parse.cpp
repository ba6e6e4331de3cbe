// Parsing and expansion of plan files (docs/plan-format.md).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "lfview/util/error.hpp"
#include "lfview/util/format.hpp"
#include "lfview/image/image_io.hpp"
#include "lfview/study/plan.hpp"
#include "lfview/study/session.hpp"
#include "lfview/synth/synth.hpp"

namespace lf {
namespace {

using nlohmann::json;

// Collects every problem with its place in the file; throws them together.
class Problems {
 public:
  explicit Problems(std::string source) : source_(std::move(source)) {}
  void add(const std::string& place, const std::string& what) { lines_.push_back(source_ + ": " + place + ": " + what); }
  bool any() const { return !lines_.empty(); }
  void throw_if_any() const {
    if (lines_.empty()) return;
    std::string all;
    for (size_t i = 0; i < lines_.size(); ++i) all += (i ? "\n" : "") + lines_[i];
    throw InputError(all);
  }

 private:
  std::string source_;
  std::vector<std::string> lines_;
};

bool only_keys(const json& j, const std::set<std::string>& allowed, const std::string& place, Problems& p) {
  bool ok = true;
  for (auto it = j.begin(); it != j.end(); ++it)
    if (!allowed.count(it.key())) {
      std::string valid;
      for (const auto& k : allowed) valid += (valid.empty() ? "" : ", ") + k;
      p.add(place + "." + it.key(), "unknown key; valid: " + valid);
      ok = false;
    }
  return ok;
}


// A compact, identifier-safe number: 7, 0.0625, 1.5, 1e-06.
std::string id_number(double v) { return fmt_num(v); }

// The parameters an image spec may set, in the order they appear in ids.
const std::set<std::string> kParameterKeys = {"ps", "ws", "sigma", "sigma_x", "sigma_y", "block", "alpha", "method", "wsp", "pov"};

// Merges layers of image specs (later ones win), e.g. a rule's "a" and a case.
json merged(std::initializer_list<const json*> layers) {
  json out = json::object();
  for (const json* l : layers)
    if (l && l->is_object())
      for (auto it = l->begin(); it != l->end(); ++it)
        if (it.key() != "a" && it.key() != "b") out[it.key()] = it.value();
  return out;
}

class Expander {
 public:
  Expander(Plan& plan, Problems& problems) : plan_(plan), p_(problems) {}

  void contents(const json& j) {
    if (!j.is_object() || j.empty()) {
      p_.add("contents", "must be an object of content id -> content (at least one)");
      return;
    }
    for (auto it = j.begin(); it != j.end(); ++it) content(it.key(), it.value(), "contents." + it.key());
  }

  void tests(const json& j) {
    if (!j.is_array() || j.empty()) {
      p_.add("tests", "must be a list of at least one test");
      return;
    }
    for (size_t t = 0; t < j.size(); ++t) test(j[t], "tests[" + std::to_string(t) + "]");
  }

  void versions(const json* j) {
    size_t count = 1;
    if (j) {
      if (!j->is_number_unsigned() || j->get<int64_t>() < 1) {
        p_.add("versions", "must be a whole number >= 1 (version v shows group (v-1) mod G of each test, thesis table 8)");
        return;
      }
      count = j->get<size_t>();
    }
    // Thesis table 8: version v shows group (v-1) mod (number of groups).
    for (size_t v = 0; v < count; ++v) {
      std::map<std::string, std::string> shown;
      for (const PlanTest& t : plan_.tests) {
        auto g = t.groups.begin();
        std::advance(g, v % t.groups.size());
        shown[t.id] = g->first;
      }
      plan_.versions.push_back(shown);
    }
  }

 private:
  void content(const std::string& id, const json& j, const std::string& place) {
    if (!is_identifier(id)) p_.add(place, "content ids are 1..64 letters, digits, '_', '-' or '.'");
    if (!j.is_object()) {
      p_.add(place, "must be an object with \"demo\" or \"file\"");
      return;
    }
    PlanContent c;
    c.id = id;
    c.spec = j;
    if (j.contains("flip") && !j["flip"].is_boolean()) p_.add(place + ".flip", "must be true or false");
    c.flip = j.value("flip", false);
    if (j.contains("demo")) {
      only_keys(j, {"demo", "flip"}, place, p_);
      c.kind = "demo";
      const json& d = j["demo"];
      if (!d.is_object() || !only_keys(d, {"mi", "rows", "cols"}, place + ".demo", p_)) {
        p_.add(place + ".demo", "must be an object {mi, rows, cols}");
      } else {
        c.demo.mi = d.value("mi", c.demo.mi);
        c.demo.rows = d.value("rows", c.demo.rows);
        c.demo.cols = d.value("cols", c.demo.cols);
        if (c.demo.mi < 8 || c.demo.mi > 200 || c.demo.rows < 2 || c.demo.cols < 2 || c.demo.rows > 200 ||
            c.demo.cols > 200)
          p_.add(place + ".demo", "mi must be 8..200 pixels and rows, cols 2..200");
      }
    } else if (j.contains("preset")) {
      only_keys(j, {"preset", "mi", "rows", "cols", "seed", "flip"}, place, p_);
      c.kind = "preset";
      c.preset = j.value("preset", "");
      if (j.contains("mi") && j["mi"].is_number()) c.preset_mi = j["mi"].get<double>();
      c.preset_rows = j.value("rows", c.preset_rows);
      c.preset_cols = j.value("cols", c.preset_cols);
      if (j.contains("seed") && j["seed"].is_number_unsigned()) c.preset_seed = j["seed"].get<uint64_t>();
    } else if (j.contains("file")) {
      only_keys(j, {"file", "mi", "offset", "flip"}, place, p_);
      c.kind = "file";
      if (!j["file"].is_string()) {
        p_.add(place + ".file", "must be a path (relative to the plan's folder)");
        return;
      }
      std::filesystem::path path = j["file"].get<std::string>();
      c.path = path.is_absolute() ? path.string() : (std::filesystem::path(plan_.base_dir) / path).string();
      const json mi = j.value("mi", json());
      if (mi.is_number() && mi.get<double>() >= 1) {
        c.grid.pitch_x = c.grid.pitch_y = mi.get<double>();
      } else if (mi.is_array() && mi.size() == 2 && mi[0].is_number() && mi[1].is_number()) {
        c.grid.pitch_x = mi[0].get<double>();
        c.grid.pitch_y = mi[1].get<double>();
      } else {
        p_.add(place + ".mi", "required: the micro-image pitch in pixels, a number or [x, y] (e.g. 74 or [74.56, 74.47])");
      }
      if (j.contains("offset")) {
        const json& o = j["offset"];
        if (o.is_array() && o.size() == 2 && o[0].is_number() && o[1].is_number()) {
          c.grid.origin_x = o[0].get<double>();
          c.grid.origin_y = o[1].get<double>();
        } else {
          p_.add(place + ".offset", "must be [x, y] in pixels, each >= 0");
        }
      }
    } else {
      p_.add(place, "needs \"demo\": {mi, rows, cols}, \"preset\": NAME (lfview synth's) or \"file\": PATH");
      return;
    }
    try {
      grids_[id] = content_grid(c);
    } catch (const InputError& e) {
      p_.add(place, e.what());
    }
    plan_.contents.push_back(std::move(c));
  }

  // Resolves one image spec into a unique PlanImage; returns its id ("" on error).
  std::string image(const json& spec, const std::string& place) {
    if (!spec.is_object()) {
      p_.add(place, "must be an object {content, algorithm, ps, ws, sigma, block, alpha, wsp, pov}");
      return "";
    }
    std::set<std::string> allowed = kParameterKeys;
    allowed.insert({"content", "algorithm"});
    if (!only_keys(spec, allowed, place, p_)) return "";
    const std::string content_id = spec.value("content", "");
    auto grid = grids_.find(content_id);
    if (content_id.empty() || !plan_has_content(content_id)) {
      p_.add(place + ".content", "'" + content_id + "' is not one of the plan's contents");
      return "";
    }
    RenderSettings s;
    try {
      s.algorithm = parse_algorithm(spec.value("algorithm", ""));
    } catch (const InputError&) {
      p_.add(place + ".algorithm", "'" + spec.value("algorithm", "") + "': valid: av, ssp, sspb, dm, db");
      return "";
    }
    auto integer = [&](const char* key, int& out) {
      if (!spec.contains(key)) return;
      if (!spec[key].is_number_integer()) p_.add(place + "." + key, "must be a whole number");
      else out = spec[key].get<int>();
    };
    auto real = [&](const char* key, double& out) {
      if (!spec.contains(key)) return;
      if (!spec[key].is_number()) p_.add(place + "." + key, "must be a number");
      else out = spec[key].get<double>();
    };
    integer("ps", s.patch);
    integer("ws", s.window);
    integer("block", s.block);
    double sigma = kDefaultSigma;
    real("sigma", sigma);
    s.sigma_x = s.sigma_y = sigma;
    real("sigma_x", s.sigma_x);
    real("sigma_y", s.sigma_y);
    real("alpha", s.alpha);
    real("wsp", s.wsp);
    if (spec.contains("method")) {  // the disparity estimator (docs/robust-estimator.md)
      const json& m = spec["method"];
      if (m.is_string() && (m == "thesis" || m == "robust"))
        s.method = parse_disparity_method(m.get<std::string>());
      else
        p_.add(place + ".method", "must be \"thesis\" (the default) or \"robust\"");
    }
    if (spec.contains("pov")) {
      const json& v = spec["pov"];
      if (v.is_array() && v.size() == 2 && v[0].is_number_integer() && v[1].is_number_integer()) {
        s.view.pov_row = v[0].get<int>();
        s.view.pov_col = v[1].get<int>();
      } else {
        p_.add(place + ".pov", "must be [row, col] offsets from the MI centre");
      }
    }
    s.view.flip = plan_.content(content_id).flip;
    if (grid == grids_.end()) return "";  // the content itself is broken: reported there
    try {
      if (s.patch == 0 && (s.algorithm == Algorithm::SSP || s.algorithm == Algorithm::SSPB))
        s.patch = default_patch(grid->second);
      if (s.algorithm == Algorithm::SSPB) s.window = resolve(grid->second, SspbParams{s.view, s.patch, s.window, s.sigma_x, s.sigma_y}).window;
      validate_settings(grid->second, s);
    } catch (const InputError& e) {
      p_.add(place, e.what());
      return "";
    }
    return add_image(content_id, s);
  }

  std::string add_image(const std::string& content_id, const RenderSettings& s) {
    // The id names only what matters to the algorithm.
    json params = json::object();
    std::string id = content_id + "-" + algorithm_name(s.algorithm);
    auto put = [&](const char* key, const char* tag, json value, const std::string& text) {
      params[key] = value;
      id += std::string("-") + tag + text;
    };
    const bool blends = s.algorithm == Algorithm::SSPB || s.algorithm == Algorithm::DB;
    const bool texture = s.algorithm == Algorithm::SSP || s.algorithm == Algorithm::SSPB;
    const bool disparity = s.algorithm == Algorithm::DM || s.algorithm == Algorithm::DB;
    if (texture) put("ps", "ps", s.patch, std::to_string(s.patch));
    if (s.algorithm == Algorithm::SSPB) put("ws", "ws", s.window, std::to_string(s.window));
    if (disparity) {
      if (s.block) put("block", "b", s.block, std::to_string(s.block));
      put("alpha", "a", s.alpha, id_number(s.alpha));
      if (s.method != DisparityMethod::Thesis)
        put("method", "m", disparity_method_name(s.method), disparity_method_name(s.method));
    }
    if (s.algorithm == Algorithm::DB) put("wsp", "wsp", s.wsp, id_number(s.wsp));
    if (blends) {
      params["sigma_x"] = s.sigma_x;
      params["sigma_y"] = s.sigma_y;
      if (s.sigma_x != kDefaultSigma || s.sigma_y != kDefaultSigma)
        id += "-s" + id_number(s.sigma_x) + (s.sigma_y != s.sigma_x ? "x" + id_number(s.sigma_y) : "");
    }
    if (s.view.pov_row || s.view.pov_col) {
      params["pov"] = {s.view.pov_row, s.view.pov_col};
      id += "-pov" + std::to_string(s.view.pov_row) + "_" + std::to_string(s.view.pov_col);
    }
    if (s.view.flip) params["flip"] = true;
    for (const PlanImage& im : plan_.images)
      if (im.id == id) return id;  // the same image, rendered once
    if (!is_identifier(id)) id = id.substr(0, 48) + "-" + std::to_string(plan_.images.size());
    PlanImage im{id, content_id, s, params, ""};
    // Everything that changes the pixels: the content as written, the full
    // settings and the presentation height.
    json key = {{"format", 1},
                      {"content", plan_.content(content_id).spec},
                      {"algorithm", algorithm_name(s.algorithm)},
                      {"settings", {s.patch, s.window, s.sigma_x, s.sigma_y, s.block, s.alpha, s.wsp,
                                    s.view.pov_row, s.view.pov_col, s.view.flip}},
                      {"height", plan_.image_height}};
    if (s.method != DisparityMethod::Thesis) key["method"] = disparity_method_name(s.method);
    uint64_t h = 14695981039346656037ull;  // FNV-1a of the canonical JSON
    for (unsigned char c : key.dump()) h = (h ^ c) * 1099511628211ull;
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
    im.key = hex;
    plan_.images.push_back(std::move(im));
    return id;
  }

  bool plan_has_content(const std::string& id) const {
    for (const auto& c : plan_.contents)
      if (c.id == id) return true;
    return false;
  }

  void test(const json& j, const std::string& place) {
    if (!j.is_object()) {
      p_.add(place, "must be an object {id, title, rule, ...}");
      return;
    }
    only_keys(j, {"id", "title", "rule", "images", "pairs", "a", "b", "cases", "groups"}, place, p_);
    PlanTest t;
    t.id = j.value("id", "");
    t.title = j.value("title", t.id);
    if (!is_identifier(t.id)) p_.add(place + ".id", "required: an identifier (letters, digits, '_', '-', '.')");
    for (const PlanTest& other : plan_.tests)
      if (other.id == t.id) p_.add(place + ".id", "'" + t.id + "' is used by another test");
    const std::string rule = j.value("rule", "");
    std::vector<std::pair<std::string, std::string>> pairs;
    if (rule == "combinations") {
      // All pairs of images of the same content (thesis tests 2, 3 and 5).
      std::vector<std::string> ids;
      const json images = j.value("images", json::array());
      if (!images.is_array() || images.size() < 2) p_.add(place + ".images", "needs a list of at least two images");
      for (size_t i = 0; i < images.size(); ++i) ids.push_back(image(images[i], place + ".images[" + std::to_string(i) + "]"));
      for (size_t a = 0; a < ids.size(); ++a)
        for (size_t b = a + 1; b < ids.size(); ++b)
          if (!ids[a].empty() && !ids[b].empty() && plan_.image(ids[a]).content == plan_.image(ids[b]).content)
            pairs.push_back({ids[a], ids[b]});
    } else if (rule == "against") {
      // Algorithm a against b, case by case (thesis tests 1, 4 and 6).
      const json a = j.value("a", json::object()), b = j.value("b", json::object());
      const json cases = j.value("cases", json::array());
      if (!cases.is_array() || cases.empty()) p_.add(place + ".cases", "needs a list of at least one case {content, ...}");
      for (size_t k = 0; k < cases.size(); ++k) {
        const std::string cp = place + ".cases[" + std::to_string(k) + "]";
        const json* ca = cases[k].contains("a") ? &cases[k]["a"] : nullptr;
        const json* cb = cases[k].contains("b") ? &cases[k]["b"] : nullptr;
        const std::string ia = image(merged({&a, &cases[k], ca}), cp + " (a)");
        const std::string ib = image(merged({&b, &cases[k], cb}), cp + " (b)");
        if (!ia.empty() && !ib.empty()) pairs.push_back({ia, ib});
      }
    } else if (rule == "pairs") {
      // Named images and explicit pairs.
      const json images = j.value("images", json::object());
      std::map<std::string, std::string> named;
      if (!images.is_object() || images.empty()) p_.add(place + ".images", "needs an object name -> image");
      for (auto it = images.begin(); it != images.end(); ++it)
        named[it.key()] = image(it.value(), place + ".images." + it.key());
      const json list = j.value("pairs", json::array());
      if (!list.is_array() || list.empty()) p_.add(place + ".pairs", "needs a list of [name, name] pairs");
      for (size_t k = 0; k < list.size(); ++k) {
        const std::string pp = place + ".pairs[" + std::to_string(k) + "]";
        if (!list[k].is_array() || list[k].size() != 2 || !list[k][0].is_string() || !list[k][1].is_string()) {
          p_.add(pp, "must be [name, name] of two images of this test");
          continue;
        }
        const std::string na = list[k][0], nb = list[k][1];
        for (const std::string& n : {na, nb})
          if (!named.count(n)) p_.add(pp, "'" + n + "' is not one of this test's images");
        if (named.count(na) && named.count(nb) && !named[na].empty() && !named[nb].empty()) {
          if (plan_.image(named[na]).content != plan_.image(named[nb]).content)
            p_.add(pp, "both images of a pair must show the same content");
          else
            pairs.push_back({named[na], named[nb]});
        }
      }
    } else {
      p_.add(place + ".rule", "'" + rule + "': valid: combinations, against, pairs");
      return;
    }
    for (size_t k = 0; k < pairs.size(); ++k) {
      char num[24];
      std::snprintf(num, sizeof num, "%02zu", k + 1);
      t.pairs.push_back({t.id + "-" + num, pairs[k].first, pairs[k].second});
    }
    if (pairs.empty() && !p_.any()) p_.add(place, "the rule gives no pairs");
    groups(j, t, place);
    plan_.tests.push_back(std::move(t));
  }

  // "groups": N splits the pairs into N consecutive blocks A, B, ... (thesis
  // 5.7: "divided into two groups A and B").
  void groups(const json& j, PlanTest& t, const std::string& place) {
    int n = 1;
    if (j.contains("groups")) {
      if (!j["groups"].is_number_integer() || j["groups"].get<int>() < 1 || j["groups"].get<int>() > 26)
        p_.add(place + ".groups", "must be a whole number of groups, 1..26");
      else
        n = j["groups"].get<int>();
    }
    if (t.pairs.empty()) {
      t.groups["A"] = {};
      return;
    }
    if (size_t(n) > t.pairs.size()) {
      p_.add(place + ".groups", std::to_string(n) + " groups for " + std::to_string(t.pairs.size()) + " pairs");
      n = int(t.pairs.size());
    }
    for (size_t k = 0; k < t.pairs.size(); ++k) {
      const char name = char('A' + k * n / t.pairs.size());
      t.groups[std::string(1, name)].push_back(t.pairs[k].id);
    }
  }

  Plan& plan_;
  Problems& p_;
  std::map<std::string, LensletGrid> grids_;
};

}  // namespace

const PlanContent& Plan::content(const std::string& id) const {
  for (const auto& c : contents)
    if (c.id == id) return c;
  throw std::out_of_range("no content " + id);
}

const PlanImage& Plan::image(const std::string& id) const {
  for (const auto& im : images)
    if (im.id == id) return im;
  throw std::out_of_range("no image " + id);
}

synth::Scene content_scene(const PlanContent& c) {
  synth::Scene scene = synth::make_preset(c.preset, synth::PresetSize{c.preset_mi, c.preset_rows, c.preset_cols});
  scene.seed = c.preset_seed;
  scene.flip = c.flip;
  synth::validate(scene);
  return scene;
}

LensletGrid content_grid(const PlanContent& c) {
  if (c.kind == "preset") {
    const synth::Scene scene = content_scene(c);
    return LensletGrid(synth::image_width(scene), synth::image_height(scene), scene.grid);
  }
  if (c.kind == "demo") return LensletGrid(c.demo.cols * c.demo.mi, c.demo.rows * c.demo.mi, {double(c.demo.mi), double(c.demo.mi), 0, 0});
  const ImageHeader h = probe_image(c.path);
  return LensletGrid(h.width, h.height, c.grid);
}

Plan parse_plan(const json& j, const std::string& source, const std::string& base_dir) {
  Problems problems(source);
  Plan plan;
  plan.source = source;
  plan.base_dir = base_dir;
  if (!j.is_object()) {
    problems.add("(top)", "a plan is a JSON object (docs/plan-format.md)");
    problems.throw_if_any();
  }
  only_keys(j, {"lfview_plan", "name", "seed", "image_height", "presentation", "contents", "tests", "versions"}, "(top)",
            problems);
  if (j.value("lfview_plan", 0) != 1) problems.add("lfview_plan", "required: the format version, 1");
  plan.name = j.value("name", "");
  if (!is_identifier(plan.name)) problems.add("name", "required: an identifier (letters, digits, '_', '-', '.')");
  if (j.contains("seed") && !j["seed"].is_number_unsigned()) problems.add("seed", "must be a whole number >= 0");
  plan.seed = j.value("seed", uint64_t(1));
  if (j.contains("image_height")) {
    if (!j["image_height"].is_number_integer() || j["image_height"].get<int>() < 16 || j["image_height"].get<int>() > 4320)
      problems.add("image_height", "must be a whole number of pixels, 16..4320 (default 720)");
    else
      plan.image_height = j["image_height"].get<int>();
  }
  plan.presentation = j.value("presentation", json::object());
  Expander x(plan, problems);
  x.contents(j.value("contents", json()));
  x.tests(j.value("tests", json()));
  if (!problems.any()) x.versions(j.contains("versions") ? &j["versions"] : nullptr);
  problems.throw_if_any();
  return plan;
}

Plan load_plan(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("cannot open plan '" + path + "'");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::parse_error& e) {
    throw InputError(path + ": not valid JSON: " + e.what());
  }
  const std::string dir = std::filesystem::path(path).parent_path().string();
  return parse_plan(j, path, dir.empty() ? "." : dir);
}

void validate_settings(const LensletGrid& grid, const RenderSettings& s) {
  switch (s.algorithm) {
    case Algorithm::AV: validate(grid, AvParams{s.view}); return;
    case Algorithm::SSP: validate(grid, SspParams{s.view, s.patch ? s.patch : default_patch(grid)}); return;
    case Algorithm::SSPB: resolve(grid, SspbParams{s.view, s.patch ? s.patch : default_patch(grid), s.window, s.sigma_x, s.sigma_y}); return;
    case Algorithm::DM:
    case Algorithm::DB:
      // The estimator's and DB's own checks; whether each MI's patch fits
      // depends on the estimated map and is checked when rendering.
      resolve(grid, disparity_params(s));
      if (s.algorithm == Algorithm::DB) validate(DbParams{s.view, s.wsp, s.sigma_x, s.sigma_y});
      return;
  }
}

}  // namespace lf
