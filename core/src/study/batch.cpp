#include "lfview/study/batch.hpp"

#include <tbb/global_control.h>
#include <tbb/parallel_for_each.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>

#include "lfview/image/image_io.hpp"
#include "lfview/image/resize.hpp"
#include "lfview/render/light_field_source.hpp"
#include "lfview/study/session.hpp"
#include "lfview/synth/synth.hpp"
#include "lfview/util/atomic_file.hpp"
#include "lfview/util/error.hpp"
#include "lfview/util/json_reader.hpp"

namespace lf {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string image_path(const PlanImage& im) {
  return "images/" + im.id + ".png";
}

// The manifest of an earlier run: image id -> key of what was rendered. A
// manifest is input like any other file: an id that is not an identifier
// (a plan id never contains '/', so "../x" is forged or corrupt) makes the
// whole manifest untrusted, and then nothing is kept or removed.
std::map<std::string, std::string> read_manifest(const fs::path& path, std::string& warning) {
  std::map<std::string, std::string> keys;
  std::error_code ec;
  if (!fs::exists(path, ec)) return keys;
  try {
    const json j = load_json_file(path.string(), "manifest");
    for (const json& im : j.at("images")) {
      const std::string id = im.at("id").get<std::string>();
      if (!is_identifier(id)) {
        warning = "ignoring '" + path.string() + "': image id \"" + id +
                  "\" is not an identifier (letters, digits, '_', '-', '.'); every image is "
                  "rendered again";
        return {};
      }
      keys[id] = im.at("key").get<std::string>();
    }
  } catch (const std::exception&) {
    warning = "ignoring unreadable '" + path.string() + "'; every image is rendered again";
    return {};  // unreadable: render everything again
  }
  return keys;
}

// Removes images/<id>.png of an earlier run, only where it is a plain file in
// the real images/ folder of this output (never through a link).
bool remove_stale_image(const fs::path& out, const std::string& id) {
  std::error_code ec;
  if (!is_identifier(id) || !fs::is_directory(fs::symlink_status(out / "images", ec))) return false;
  const fs::path file = out / "images" / (id + ".png");
  if (!fs::is_regular_file(fs::symlink_status(file, ec))) return false;
  return fs::remove(file, ec);
}

json manifest_json(const Plan& plan, const std::map<std::string, std::string>& finished) {
  json images = json::array();
  for (const PlanImage& im : plan.images) {
    auto it = finished.find(im.id);
    if (it == finished.end()) continue;
    images.push_back({{"id", im.id},
                      {"path", image_path(im)},
                      {"content", im.content},
                      {"algorithm", algorithm_name(im.settings.algorithm)},
                      {"parameters", im.parameters},
                      {"key", it->second}});
  }
  return {{"lfview_manifest", 1}, {"plan", plan.source}, {"images", images}};
}

LightField load_content(const PlanContent& c) {
  if (c.kind == "demo") return make_demo_light_field(c.demo);
  if (c.kind == "preset") return synth::generate(content_scene(c)).lf;
  LightField lf;
  lf.image = load_image(c.path);
  return with_camera(std::move(lf), c.camera);
}

}  // namespace

json session_json(const Plan& plan) {
  json images = json::array();
  for (const PlanImage& im : plan.images)
    images.push_back({{"id", im.id},
                      {"path", image_path(im)},
                      {"content", im.content},
                      {"algorithm", algorithm_name(im.settings.algorithm)},
                      {"parameters", im.parameters}});
  json tests = json::array();
  for (const PlanTest& t : plan.tests) {
    json pairs = json::array();
    for (const PlanPair& p : t.pairs) pairs.push_back({{"id", p.id}, {"a", p.a}, {"b", p.b}});
    tests.push_back({{"id", t.id}, {"title", t.title}, {"pairs", pairs}, {"groups", t.groups}});
  }
  json versions = json::array();
  for (size_t v = 0; v < plan.versions.size(); ++v)
    versions.push_back({{"version", v + 1}, {"groups", plan.versions[v]}});
  json presentation = plan.presentation;
  presentation["image_height"] = plan.image_height;
  json session = {{"lfview_session", 1},          {"name", plan.name}, {"seed", plan.seed},
                  {"presentation", presentation}, {"images", images},  {"tests", tests},
                  {"versions", versions}};
  if (plan.design == "adaptive") session["design"] = plan.design, session["budget"] = plan.budget;
  if (!plan.training.empty()) {
    json training = json::array();
    for (const PlanPair& p : plan.training)
      training.push_back({{"id", p.id}, {"a", p.a}, {"b", p.b}});
    session["training"] = training;
  }
  return session;
}

BatchReport run_batch(const Plan& plan, const BatchOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const fs::path out(options.out_dir);
  std::error_code ec;
  fs::create_directories(out / "images", ec);
  if (ec) throw InputError("cannot create '" + (out / "images").string() + "': " + ec.message());

  BatchReport report;
  report.images = int(plan.images.size());
  std::map<std::string, std::string> finished;  // id -> key, images on disk and current
  const std::map<std::string, std::string> previous =
      read_manifest(out / "manifest.json", report.warning);
  std::vector<const PlanImage*> todo;
  for (const PlanImage& im : plan.images) {
    auto it = previous.find(im.id);
    if (it != previous.end() && it->second == im.key && fs::exists(out / image_path(im))) {
      finished[im.id] = im.key;
      ++report.kept;
    } else {
      todo.push_back(&im);
    }
  }
  // New images are rendered into a staging folder and published with the
  // manifest and session at the end, so that the folder always holds one
  // complete set: the earlier one until the new one is whole.
  StagingFolder staging((out / "images").string());
  // Contents are loaded once, by the first image that needs them, and dropped
  // when their last image is done.
  std::map<std::string, int> pending;
  for (const PlanImage* im : todo) ++pending[im->content];
  std::map<std::string, std::shared_ptr<LightField>> loaded;
  std::map<std::string, std::unique_ptr<std::once_flag>> once;
  for (const auto& [id, n] : pending) once[id] = std::make_unique<std::once_flag>();

  std::unique_ptr<tbb::global_control> limit;
  if (options.jobs > 0)
    limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                  options.jobs);
  std::mutex mutex;  // guards finished, loaded, pending and progress
  int done = 0;
  std::string first_error;
  tbb::parallel_for_each(todo.begin(), todo.end(), [&](const PlanImage* im) {
    try {
      std::shared_ptr<LightField> lf;
      std::call_once(*once.at(im->content), [&] {
        auto l = std::make_shared<LightField>(load_content(plan.content(im->content)));
        std::lock_guard<std::mutex> lock(mutex);
        loaded[im->content] = l;
      });
      {
        std::lock_guard<std::mutex> lock(mutex);
        lf = loaded.at(im->content);
      }
      const ImageF rendered = render(*lf, im->settings);
      const ImageF shown = resize_to_height(rendered, plan.image_height);
      save_png(staging.path(im->id + ".png"), quantize(shown, 8));
      std::lock_guard<std::mutex> lock(mutex);
      finished[im->id] = im->key;
      ++done;
      ++report.rendered;
      if (--pending[im->content] == 0) loaded.erase(im->content);
      if (options.progress) {
        BatchProgress p;
        p.done = done;
        p.total = int(todo.size());
        p.elapsed_s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        p.remaining_s = p.elapsed_s / done * (p.total - done);
        p.last_image = im->id;
        options.progress(p);
      }
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> lock(mutex);
      if (first_error.empty()) first_error = im->id + ": " + e.what();
    }
  });
  if (!first_error.empty()) throw InputError("batch stopped: " + first_error);  // nothing published
  {
    PublishGroup files;
    save_text_atomically((out / "manifest.json").string(),
                         manifest_json(plan, finished).dump(2) + "\n");
    save_text_atomically((out / "session.json").string(), session_json(plan).dump(2) + "\n");
    // Without a session the folder is no test at all until the set is whole
    // (also if the process is killed between the renames below).
    fs::remove(out / "session.json", ec);
    std::vector<std::string> names;
    for (const PlanImage* im : todo) names.push_back(im->id + ".png");
    staging.publish(names);
    // Images of an earlier plan that this one no longer has (until the new
    // manifest is in, the old one still lists them for a later run).
    for (const auto& [id, key] : previous) {
      bool used = false;
      for (const PlanImage& im : plan.images) used = used || im.id == id;
      if (!used && remove_stale_image(out, id)) ++report.removed;
    }
    files.publish();  // the manifest, then the session
  }
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace lf
