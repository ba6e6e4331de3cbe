// Parsing and expansion of plan files (docs/plan-format.md).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "lfview/image/image_io.hpp"
#include "lfview/render/param_table.hpp"
#include "lfview/study/plan.hpp"
#include "lfview/study/schedule.hpp"
#include "lfview/study/session.hpp"
#include "lfview/synth/synth.hpp"
#include "lfview/util/error.hpp"
#include "lfview/util/format.hpp"
#include "lfview/util/json_reader.hpp"

namespace lf {
namespace {

using nlohmann::json;

// A plan lists all its problems at once, each with its place in the file.
using Problems = JsonProblems;

// A compact, identifier-safe number: 7, 0.0625, 1.5, 1e-06.
std::string id_number(double v) {
  return fmt_num(v);
}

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

  void contents(const JsonPlace& j) {
    if (j.missing()) return;  // reported as missing
    if (!j.value().is_object() || j.value().empty()) {
      p_.add("contents", "must be an object of content id -> content (at least one)");
      return;
    }
    for (const std::string& id : j.keys()) content(id, j.member(id));
  }

  void tests(const JsonPlace& j) {
    const size_t n = j.array(1).value_or(0);
    for (size_t t = 0; t < n; ++t) test(j[t]);
  }

  // Practice pairs: {"random": N} draws N pairs of the plan's own images (two
  // images of one content) with the plan's seed; otherwise the object is a
  // test (any rule) whose pairs become the training pairs train-01, ...
  void training(const JsonPlace& j) {
    if (!j.value().is_object()) {
      j.fail("must be an object: {\"random\": N} or a test's rule and images, got " + j.got());
      return;
    }
    if (j.has("random")) {
      j.object({"random"});
      std::vector<PlanPair> all;
      for (size_t a = 0; a < plan_.images.size(); ++a)
        for (size_t b = a + 1; b < plan_.images.size(); ++b)
          if (plan_.images[a].content == plan_.images[b].content)
            all.push_back({"", plan_.images[a].id, plan_.images[b].id});
      if (all.empty()) {
        j.fail("the plan has no two images of one content to draw practice pairs from");
        return;
      }
      const auto n = j["random"].integer(1, int64_t(all.size()));
      if (!n) return;
      Shuffler shuffler(splitmix64(plan_.seed ^ fnv1a64("training")));
      shuffler.shuffle(all);
      all.resize(size_t(*n));
      for (PlanPair& p : all)
        p.id = training_pair_id(plan_.training.size()), plan_.training.push_back(p);
      return;
    }
    nlohmann::json as_test = j.value();
    as_test["id"] = "train";
    const size_t before = plan_.tests.size();
    test(JsonPlace(as_test, p_, j.where()));
    if (plan_.tests.size() == before) return;
    for (const PlanPair& p : plan_.tests.back().pairs)
      plan_.training.push_back({training_pair_id(plan_.training.size()), p.a, p.b});
    plan_.tests.pop_back();
  }

  static std::string training_pair_id(size_t k) {
    char num[24];
    std::snprintf(num, sizeof num, "train-%02zu", k + 1);
    return num;
  }

  // Refused up front with its bound: a plan's versions are all expanded here.
  void versions(const JsonPlace& j) {
    size_t count = 1;
    if (!j.missing()) {
      const auto v = j.integer(1, kMaxVersions);
      if (!v) return;
      count = size_t(*v);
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

  static constexpr int64_t kMaxVersions = 1000;

 private:
  std::string resolved(const std::string& file) const {
    const std::filesystem::path path = file;
    return path.is_absolute() ? path.string()
                              : (std::filesystem::path(plan_.base_dir) / path).string();
  }

  void note(const std::string& where, const std::string& what) {
    plan_.notes.push_back(plan_.source + ": " + where + ": " + what);
  }

  // A file content's camera (docs/camera-format.md): its camera file (the
  // image's NAME.camera.json, or "camera": FILE), then mi_pitch, grid_origin
  // and flip written in the plan; the old "mi" and "offset" with a note.
  bool file_camera(const JsonPlace& j, PlanContent& c) {
    json written = json::object();
    for (const std::string& k : camera_keys())
      if (j.has(k)) written[k] = j.value()[k];
    for (auto [old, key] : {std::pair{"mi", "mi_pitch"}, std::pair{"offset", "grid_origin"}})
      if (j.has(old)) {
        note(j.member(old).where(),
             std::string("deprecated: use \"") + key + "\" (docs/camera-format.md)");
        if (!written.contains(key)) written[key] = j.value()[old];
      }
    std::string file;
    if (j.has("camera")) {
      const auto f = j.member("camera").string();
      if (!f) return false;
      file = resolved(*f);
    } else {
      std::error_code ec;
      if (std::filesystem::is_regular_file(camera_file_for(c.path), ec))
        file = camera_file_for(c.path);
    }
    try {
      if (!file.empty()) c.camera = load_camera_file(file);
      const Camera w = camera_from_json(written, "", file.empty());
      if (written.contains("mi_pitch"))
        c.camera.grid.pitch_x = w.grid.pitch_x, c.camera.grid.pitch_y = w.grid.pitch_y;
      if (written.contains("grid_origin"))
        c.camera.grid.origin_x = w.grid.origin_x, c.camera.grid.origin_y = w.grid.origin_y;
      if (written.contains("flip")) c.camera.flip = w.flip;
    } catch (const InputError& e) {
      j.fail(e.what());
      return false;
    }
    c.flip = c.camera.flip;
    return true;
  }

  void content(const std::string& id, const JsonPlace& j) {
    if (!is_identifier(id)) j.fail("content ids are 1..64 letters, digits, '_', '-' or '.'");
    if (!j.value().is_object()) {
      j.fail("must be an object with \"demo\", \"preset\" or \"file\"");
      return;
    }
    PlanContent c;
    c.id = id;
    c.spec = j.value();
    c.flip = j.member("flip").boolean().value_or(false);
    bool ok = true;
    auto take = [](const auto& value, auto& out) {
      if (value) out = std::decay_t<decltype(out)>(*value);
    };
    if (j.has("demo")) {
      j.object({"demo", "flip"});
      c.kind = "demo";
      const JsonPlace d = j.member("demo");
      if (d.object({"mi", "rows", "cols"})) {
        const JsonPlace mi = d.member("mi"), rows = d.member("rows"), cols = d.member("cols");
        const auto m = mi.integer(8, 200), r = rows.integer(2, 200), k = cols.integer(2, 200);
        if ((!mi.missing() && !m) || (!rows.missing() && !r) || (!cols.missing() && !k)) ok = false;
        take(m, c.demo.mi), take(r, c.demo.rows), take(k, c.demo.cols);
      } else {
        ok = false;
      }
    } else if (j.has("preset")) {
      j.object({"preset", "mi", "rows", "cols", "seed", "flip"});
      c.kind = "preset";
      c.preset = j.member("preset").string().value_or("");
      const JsonPlace mi = j.member("mi"), rows = j.member("rows"), cols = j.member("cols"),
                      seed = j.member("seed");
      const auto m = mi.number(1, 4096);
      const auto r = rows.integer(1, 100000), k = cols.integer(1, 100000);
      const auto sd = seed.unsigned_integer();
      if ((!mi.missing() && !m) || (!rows.missing() && !r) || (!cols.missing() && !k) ||
          (!seed.missing() && !sd))
        ok = false;
      take(m, c.preset_mi), take(r, c.preset_rows), take(k, c.preset_cols), take(sd, c.preset_seed);
    } else if (j.has("file")) {
      j.object({"file", "camera", "mi_pitch", "grid_origin", "flip", "mi", "offset"});
      c.kind = "file";
      const auto file = j.member("file").string();
      if (!file) return;
      c.path = resolved(*file);
      if (!file_camera(j, c)) ok = false;
    } else {
      j.fail(
          "needs \"demo\": {mi, rows, cols}, \"preset\": NAME (lfview synth's) or \"file\": PATH");
      return;
    }
    if (ok) {
      try {
        grids_[id] = content_grid(c);
      } catch (const InputError& e) {
        j.fail(e.what());
      }
    }
    plan_.contents.push_back(std::move(c));
  }

  // Resolves one image spec into a unique PlanImage; returns its id ("" on error).
  std::string image(const JsonPlace& spec) {
    if (!spec.value().is_object()) {
      spec.fail("must be an object {content, algorithm, ps, ws, sigma, block, alpha, wsp, pov}");
      return "";
    }
    // The keys: content, algorithm, and the parameter table's (or an old spelling).
    std::vector<std::string> allowed = {"content", "algorithm"};
    for (const ParamDef& d : param_table()) allowed.push_back(d.json_key);
    for (const OldSpelling& o : old_spellings())
      if (o.old_name.find('_') != std::string::npos) allowed.push_back(o.old_name);
    if (!spec.object(allowed)) return "";
    const std::string content_id = spec.member("content").string().value_or("");
    auto grid = grids_.find(content_id);
    if (content_id.empty() || !plan_has_content(content_id)) {
      spec.member("content").fail("'" + content_id + "' is not one of the plan's contents");
      return "";
    }
    RenderSettings s;
    const auto algorithm = spec.required("algorithm").string();
    if (!algorithm) return "";
    try {
      s.algorithm = parse_algorithm(*algorithm);
    } catch (const InputError&) {
      spec.member("algorithm").fail("'" + *algorithm + "': valid: av, ssp, sspb, dm, db");
      return "";
    }
    bool ok = true;
    for (const std::string& key : spec.keys()) {
      const ParamDef* def = key == "content" || key == "algorithm" ? nullptr : find_param(key);
      if (def && !def->applies_to(s.algorithm)) {
        spec.member(key).fail(def->not_applicable(s.algorithm, key));
        ok = false;
      }
    }
    if (!ok) return "";
    // Each value through its row's one check (old spellings after, as on the command line).
    auto read = [&](const std::string& key, auto reader) {
      const JsonPlace v = spec.member(key);
      if (v.missing()) return;
      try {
        reader(s, json_param_text(v.value(), key), key);
      } catch (const InputError& e) {
        v.fail(e.what());
        ok = false;
      }
    };
    for (const ParamDef& d : param_table()) read(d.json_key, d.read);
    for (const OldSpelling& o : old_spellings())
      if (spec.has(o.old_name)) {
        note(spec.member(o.old_name).where(), o.note);
        read(o.old_name, o.read);
      }
    s.view.flip = plan_.content(content_id).flip;
    if (!ok || grid == grids_.end()) return "";  // a broken content is reported there
    try {
      if (s.patch == 0 && (s.algorithm == Algorithm::SSP || s.algorithm == Algorithm::SSPB))
        s.patch = default_patch(grid->second);
      if (s.algorithm == Algorithm::SSPB)
        s.window =
            resolve(grid->second, SspbParams{s.view, s.patch, s.window, s.sigma_x, s.sigma_y})
                .window;
      validate_settings(grid->second, s);
    } catch (const InputError& e) {
      spec.fail(e.what());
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
        id += "-s" + id_number(s.sigma_x) +
              (s.sigma_y != s.sigma_x ? "x" + id_number(s.sigma_y) : "");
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
                {"settings",
                 {s.patch, s.window, s.sigma_x, s.sigma_y, s.block, s.alpha, s.wsp, s.view.pov_row,
                  s.view.pov_col, s.view.flip}},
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

  void test(const JsonPlace& j) {
    if (!j.value().is_object()) {
      j.fail("must be an object {id, title, rule, ...}");
      return;
    }
    j.object({"id", "title", "rule", "images", "pairs", "a", "b", "cases", "groups"});
    PlanTest t;
    const JsonPlace id = j.required("id");
    t.id = id.string().value_or("");
    if (!t.id.empty() && !is_identifier(t.id))
      id.fail("'" + t.id + "' is not an identifier (letters, digits, '_', '-', '.')");
    t.title = j.member("title").string().value_or(t.id);
    for (const PlanTest& other : plan_.tests)
      if (!t.id.empty() && other.id == t.id) id.fail("'" + t.id + "' is used by another test");
    const JsonPlace rule_place = j.required("rule");
    const std::optional<std::string> rule = rule_place.string();
    if (!rule) return;
    std::vector<std::pair<std::string, std::string>> pairs;
    if (*rule == "combinations") {
      // All pairs of images of the same content (thesis tests 2, 3 and 5).
      std::vector<std::string> ids;
      const JsonPlace images = j.required("images");
      const size_t n = images.array(2).value_or(0);
      for (size_t i = 0; i < n; ++i) ids.push_back(image(images[i]));
      for (size_t a = 0; a < ids.size(); ++a)
        for (size_t b = a + 1; b < ids.size(); ++b)
          if (!ids[a].empty() && !ids[b].empty() &&
              plan_.image(ids[a]).content == plan_.image(ids[b]).content)
            pairs.push_back({ids[a], ids[b]});
    } else if (*rule == "against") {
      // Algorithm a against b, case by case (thesis tests 1, 4 and 6).
      const JsonPlace a = j.member("a"), b = j.member("b");
      for (const JsonPlace& side : {a, b})
        if (!side.missing() && !side.value().is_object())
          side.fail("expected an object (an image spec without content), got " + side.got());
      const JsonPlace cases = j.required("cases");
      const size_t n = cases.array(1).value_or(0);
      for (size_t k = 0; k < n; ++k) {
        const JsonPlace c = cases[k];
        if (!c.value().is_object()) {
          c.fail("must be an object {content, ...} with optional \"a\" and \"b\"");
          continue;
        }
        const json* ca = c.has("a") ? &c.value()["a"] : nullptr;
        const json* cb = c.has("b") ? &c.value()["b"] : nullptr;
        const json spec_a = merged({&a.value(), &c.value(), ca}),
                   spec_b = merged({&b.value(), &c.value(), cb});
        const std::string ia = image(JsonPlace(spec_a, p_, c.where() + " (a)"));
        const std::string ib = image(JsonPlace(spec_b, p_, c.where() + " (b)"));
        if (!ia.empty() && !ib.empty()) pairs.push_back({ia, ib});
      }
    } else if (*rule == "pairs") {
      // Named images and explicit pairs.
      const JsonPlace images = j.required("images");
      std::map<std::string, std::string> named;
      if (!images.missing() && (!images.value().is_object() || images.value().empty()))
        images.fail("expected an object name -> image, got " +
                    (images.value().is_object() ? std::string("an empty object") : images.got()));
      for (const std::string& name : images.keys()) named[name] = image(images.member(name));
      const JsonPlace list = j.required("pairs");
      const size_t n = list.array(1).value_or(0);
      for (size_t k = 0; k < n; ++k) {
        const JsonPlace pp = list[k];
        if (!pp.value().is_array() || pp.value().size() != 2 || !pp.value()[0].is_string() ||
            !pp.value()[1].is_string()) {
          pp.fail("must be [name, name] of two images of this test");
          continue;
        }
        const std::string na = pp.value()[0], nb = pp.value()[1];
        for (const std::string& name : {na, nb})
          if (!named.count(name)) pp.fail("'" + name + "' is not one of this test's images");
        if (named.count(na) && named.count(nb) && !named[na].empty() && !named[nb].empty()) {
          if (plan_.image(named[na]).content != plan_.image(named[nb]).content)
            pp.fail("both images of a pair must show the same content");
          else
            pairs.push_back({named[na], named[nb]});
        }
      }
    } else {
      rule_place.fail("'" + *rule + "': valid: combinations, against, pairs");
      return;
    }
    for (size_t k = 0; k < pairs.size(); ++k) {
      char num[24];
      std::snprintf(num, sizeof num, "%02zu", k + 1);
      t.pairs.push_back({t.id + "-" + num, pairs[k].first, pairs[k].second});
    }
    if (pairs.empty() && !p_.any()) j.fail("the rule gives no pairs");
    groups(j, t);
    plan_.tests.push_back(std::move(t));
  }

  // "groups": N splits the pairs into N consecutive blocks A, B, ... (thesis
  // 5.7: "divided into two groups A and B").
  void groups(const JsonPlace& j, PlanTest& t) {
    const JsonPlace g = j.member("groups");
    int n = int(g.integer(1, 26).value_or(1));
    if (t.pairs.empty()) {
      t.groups["A"] = {};
      return;
    }
    if (size_t(n) > t.pairs.size()) {
      g.fail(std::to_string(n) + " groups for " + std::to_string(t.pairs.size()) + " pairs");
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
  synth::Scene scene =
      synth::make_preset(c.preset, synth::PresetSize{c.preset_mi, c.preset_rows, c.preset_cols});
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
  if (c.kind == "demo")
    return LensletGrid(c.demo.cols * c.demo.mi, c.demo.rows * c.demo.mi,
                       {double(c.demo.mi), double(c.demo.mi), 0, 0});
  const ImageHeader h = probe_image(c.path);
  return LensletGrid(h.width, h.height, c.camera.grid);
}

Plan parse_plan(const json& j, const std::string& source, const std::string& base_dir) {
  Problems problems(source, Problems::Mode::Collect);
  Plan plan;
  plan.source = source;
  plan.base_dir = base_dir;
  const JsonPlace root(j, problems);
  if (!j.is_object()) {
    root.fail("a plan is a JSON object (docs/plan-format.md), got " + root.got());
    problems.throw_if_any();
  }
  root.object({"lfview_plan", "name", "seed", "image_height", "presentation", "contents", "tests",
               "training", "design", "budget", "versions"});
  const JsonPlace design = root.member("design");
  plan.design = design.string().value_or("full");
  if (plan.design != "full" && plan.design != "adaptive")
    design.fail("'" + plan.design +
                "': valid: full (every pair in both orders), adaptive (with \"budget\")");
  if (plan.design == "adaptive") {
    const JsonPlace budget = root.required("budget");
    plan.budget = int(budget.integer(1, 100000).value_or(0));
  } else if (root.has("budget")) {
    root["budget"].fail("a budget belongs to \"design\": \"adaptive\"");
  }
  const JsonPlace format = root.member("lfview_plan");
  if (format.missing())
    format.fail("required: the format version, 1");
  else
    format.integer(1, 1);
  const JsonPlace name = root.required("name");
  plan.name = name.string().value_or("");
  if (!plan.name.empty() && !is_identifier(plan.name))
    name.fail("'" + plan.name + "' is not an identifier (letters, digits, '_', '-', '.')");
  plan.seed = root.member("seed").unsigned_integer().value_or(1);
  plan.image_height =
      int(root.member("image_height").integer(16, 4320).value_or(plan.image_height));
  // Checked as vote will check the session's, so batch never writes a
  // session that vote refuses.
  const JsonPlace presentation = root.member("presentation");
  if (!presentation.missing()) {
    parse_presentation(presentation);
    if (presentation.value().is_object()) plan.presentation = presentation.value();
  }
  Expander x(plan, problems);
  x.contents(root.required("contents"));
  x.tests(root.required("tests"));
  if (root.has("training") && !problems.any()) x.training(root["training"]);
  const JsonPlace versions = root.member("versions");
  if (!problems.any())
    x.versions(versions);
  else if (!versions.missing())
    versions.integer(1, Expander::kMaxVersions);
  problems.throw_if_any();
  return plan;
}

Plan load_plan(const std::string& path) {
  const json j = load_json_file(path, "plan");
  const std::string dir = std::filesystem::path(path).parent_path().string();
  return parse_plan(j, path, dir.empty() ? "." : dir);
}

}  // namespace lf
