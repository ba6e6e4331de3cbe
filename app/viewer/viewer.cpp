// The viewer's state: light fields, tabs, parameter changes, background
// loading and rendering, and the change-to-frame timing.
#include "viewer/viewer.hpp"

#include <algorithm>
#include <cmath>

#include "lfview/render/find_grid.hpp"
#include "lfview/render/param_ranges.hpp"
#include "lfview/util/error.hpp"

namespace lfapp {
namespace {

constexpr int kLoadSlot = 0;
int render_slot(Tab t) {
  return 1 + int(t);
}

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

Viewer::Viewer(const ViewerOptions& options, std::function<void()> wake)
    : options_(options),
      max_texture_(lfgl::max_texture_size()),
      wake_(std::move(wake)),
      worker_(std::make_unique<RenderWorker>(wake_, [this](int slot, const std::string& what) {
        std::lock_guard lock(mailbox_mutex_);
        failed_.push_back({slot, what});
      })) {}

Viewer::~Viewer() {
  worker_.reset();
}

LightFieldEntry* Viewer::current() {
  return selected_ >= 0 && selected_ < int(entries_.size()) ? &entries_[selected_] : nullptr;
}
const LightFieldEntry* Viewer::current() const {
  return const_cast<Viewer*>(this)->current();
}

lf::RenderSettings& Viewer::settings(Tab t) {
  return current()->settings[int(t)];
}

void Viewer::add_source(const lf::LightFieldSource& source, bool select_it) {
  LightFieldEntry e;
  e.source = source;
  e.label = source_label(source);
  if (!source.pitch.empty()) {  // the next file opened likely has the same camera
    pitch_input_ = source.pitch;
    origin_input_ = source.origin;
    flip_input_ = source.flip.value_or(false);
  }
  entries_.push_back(std::move(e));
  if (select_it || selected_ < 0) select(int(entries_.size()) - 1);
}

void Viewer::select(int index) {
  if (index < 0 || index >= int(entries_.size()))
    throw lf::InputError("select " + std::to_string(index) + ": no such light field; valid 0.." +
                         std::to_string(int(entries_.size()) - 1));
  selected_ = index;
  if (entries_[index].state == LightFieldEntry::State::Unloaded) start_load(index);
  fit_mode_ = true;
}

void Viewer::start_load(int index) {
  LightFieldEntry& e = entries_[index];
  e.state = LightFieldEntry::State::Loading;
  const lf::LightFieldSource source = e.source;
  const int max_texture = max_texture_;
  worker_->submit(kLoadSlot, [this, index, source, max_texture](const CancelToken&) {
    Loaded l{index, nullptr, {}, ""};
    try {
      l.lf = std::make_shared<const lf::LightField>(lf::open_light_field(source));
      l.raw = lfgl::prepare_texture(l.lf->image, max_texture);
    } catch (const lf::InputError& err) {
      l.error = err.what();
    } catch (const std::bad_alloc&) {
      l.error = "out of memory loading " + source.path;
    } catch (const std::exception& err) {
      l.error = "internal error loading " + source.path + ": " + err.what();
    }
    std::lock_guard lock(mailbox_mutex_);
    loaded_.push_back(std::move(l));
  });
}

void Viewer::on_loaded(int index, std::shared_ptr<const lf::LightField> lf) {
  LightFieldEntry& e = entries_[index];
  e.lf = std::move(lf);
  e.state = LightFieldEntry::State::Loaded;
  for (int t = 0; t < kTabCount; ++t)
    e.settings[t] = lf::default_settings(e.lf->grid, tab_algorithm(Tab(t)));
  if (index == selected_) fit_mode_ = true;
}

bool Viewer::loading() const {
  for (const LightFieldEntry& e : entries_)
    if (e.state == LightFieldEntry::State::Loading) return true;
  return false;
}

std::string Viewer::load_error() const {
  for (const LightFieldEntry& e : entries_)
    if (e.state == LightFieldEntry::State::Failed) return e.error;
  return {};
}

void Viewer::set_tab(Tab t) {
  tab_ = t;
  force_tab_ = true;
  if (is_algorithm(t) && t != Tab::DM && t != Tab::DB) overlay_tab_ = t;
  if (compare_ && compare_tab_ == t) compare_tab_ = t == Tab::DB ? Tab::SSPB : Tab::DB;
}

void Viewer::set_compare(bool on, Tab b) {
  compare_ = on;
  compare_tab_ = b;
}

void Viewer::set_divider(double f) {
  if (!(f >= 0.05 && f <= 0.95))
    throw lf::InputError("divider " + std::to_string(f) + ": must be 0.05..0.95");
  divider_ = f;
}

void Viewer::set_fullscreen(bool on) {
  fullscreen_ = on;
  fit_mode_ = fit_mode_ || on;
}

void Viewer::mark_changed(Tab t) {
  if (!changed_at_[int(t)]) changed_at_[int(t)] = Clock::now();
}

Viewer::Key Viewer::key_of(const LightFieldEntry& e, Tab t) const {
  return {e.lf.get(), e.settings[int(t)], shows_depth(t), t == Tab::Depth && show_confidence_};
}

void Viewer::request(Tab t) {
  LightFieldEntry* e = current();
  if (!e || e->state != LightFieldEntry::State::Loaded || !renders_image(t)) return;
  TabResult& r = results_[int(t)];
  const Key key = key_of(*e, t);
  if (r.requested ? *r.requested == key : r.shown == key) return;
  r.requested = key;
  mark_changed(t);
  std::shared_ptr<const lf::LightField> lf = e->lf;
  const int max_texture = max_texture_;
  worker_->submit(render_slot(t), [this, t, key, lf, max_texture](const CancelToken& cancel) {
    Finished f{t, key, {}, {}, {}, "", 0, 0};
    const auto t0 = Clock::now();
    try {
      const bool estimated = key.depth || key.settings.algorithm == lf::Algorithm::DM ||
                             key.settings.algorithm == lf::Algorithm::DB;
      lf::RenderSettings s = key.settings;
      if (estimated) {
        progress_ = 0;
        s.disparity = estimate_for_view(*lf, s, cancel, [this](float p) { progress_ = p; });
        progress_ = -1;
        if (!s.disparity) return;  // cancelled: a newer request replaces it
      }
      if (key.depth) {
        f.depth = key.confidence ? confidence_image(*s.disparity) : depth_image(*s.disparity);
        f.image = f.depth.colour;
      } else {
        // Straight into the texture's RGBA8 (its mipmaps are made by the GPU).
        f.pixels = lfgl::render_texture(*lf, s, max_texture);
      }
      f.render_ms = ms_since(t0);
      const auto t1 = Clock::now();
      if (key.depth && !cancel.cancelled()) f.pixels = lfgl::prepare_texture(f.image, max_texture);
      f.prepare_ms = ms_since(t1);
    } catch (const lf::InputError& err) {
      f.error = err.what();
    } catch (const std::bad_alloc&) {
      f.error = "out of memory rendering " + std::string(tab_label(t));
    } catch (const std::exception& err) {
      f.error = "internal error rendering " + std::string(tab_label(t)) + ": " + err.what();
    }
    progress_ = -1;
    if (cancel.cancelled()) return;  // abandoned: a newer request replaces it
    if (f.render_ms == 0) f.render_ms = ms_since(t0);
    std::lock_guard lock(mailbox_mutex_);
    finished_.push_back(std::move(f));
  });
}

void Viewer::apply_camera(const lf::Camera& camera) {
  LightFieldEntry* e = current();
  if (!e || e->state != LightFieldEntry::State::Loaded)
    throw lf::InputError("camera: no light field is loaded" + (e ? ": " + e->error : ""));
  if (camera == lf::camera_of(*e->lf)) return;
  auto lf = std::make_shared<const lf::LightField>(lf::with_camera(*e->lf, camera));
  if (raw_for_ == e->lf.get()) raw_for_ = lf.get();  // the same image: the texture stays
  e->lf = std::move(lf);
  // Every tab re-renders from the new camera, its parameters kept where they still fit.
  for (int t = 0; t < kTabCount; ++t) e->settings[t] = lf::make_valid(e->lf->grid, e->settings[t]);
  fit_mode_ = true;
}

void Viewer::set_camera(const std::string& key, const std::string& value) {
  const LightFieldEntry* e = current();
  if (!e || !e->lf) throw lf::InputError("camera " + key + ": no light field is loaded");
  lf::Camera c = lf::camera_of(*e->lf);
  if (key == "mi") {
    lf::parse_pitch(value, c.grid.pitch_x, c.grid.pitch_y, "camera mi");
  } else if (key == "offset") {
    lf::parse_origin(value, c.grid.origin_x, c.grid.origin_y, "camera offset");
  } else if (key == "rotation") {
    c.grid.rotation = lf::parse_rotation(value, "camera rotation");
  } else if (key == "flip") {
    if (value != "on" && value != "off")
      throw lf::InputError("camera flip '" + value + "': expected on or off");
    c.flip = value == "on";
  } else {
    throw lf::InputError("camera " + key + ": valid: mi, offset, rotation, flip, save, find");
  }
  apply_camera(c);
}

void Viewer::find_grid() {
  const LightFieldEntry* e = current();
  if (!e || !e->lf) throw lf::InputError("camera find: no light field is loaded");
  const lf::GridFinding f = lf::find_grid(e->lf->image, nullptr, "camera find");
  apply_camera(f.camera);
  char text[160];
  std::snprintf(text, sizeof text,
                "grid found: %s, pitch %.3f x %.3f, rotation %.3f, flip %s; "
                "confidence %.2f, residual %.2f px",
                lf::layout_word(f.camera.grid.layout).c_str(), f.camera.grid.pitch_x,
                f.camera.grid.pitch_y, f.camera.grid.rotation, f.camera.flip ? "on" : "off",
                f.confidence, f.residual);
  message_ = text;
}

void Viewer::save_camera(const std::string& path) {
  const LightFieldEntry* e = current();
  if (!e || !e->lf || e->source.path == "demo")
    throw lf::InputError("camera save: no light field file is loaded");
  const std::string to = path.empty() ? lf::camera_file_for(e->source.path) : path;
  lf::save_camera_file(to, lf::camera_of(*e->lf));
  message_ = "saved " + to;
}

bool Viewer::up_to_date(Tab t) const {
  const LightFieldEntry* e = current();
  if (!e || e->state != LightFieldEntry::State::Loaded || !renders_image(t)) return true;
  const TabResult& r = results_[int(t)];
  return !r.requested && r.shown == key_of(*e, t);
}

void Viewer::request_renders() {
  if (fullscreen_ || !compare_) {
    request(tab_);
  } else {
    request(tab_);
    request(compare_tab_);
  }
  if (compare_ && fullscreen_) request(compare_tab_);
}

// A rendering asked for less than this long ago is waited for before the
// frame is built, so that one this quick shows in that frame, not in the next
// (a frame of software GL costs 4-9 ms). Half a 60 Hz frame: a slower one
// never holds the interface longer, and a drag's later changes (whose change
// time is the first's) are not waited for.
constexpr double kFreshRenderWaitMs = 8;

void Viewer::wait_for_fresh_renders() {
  double since_change = -1;
  for (Tab t : {tab_, compare_tab_}) {
    if ((t == compare_tab_ && !compare_) || up_to_date(t) || !changed_at_[int(t)]) continue;
    since_change = std::max(since_change, ms_since(*changed_at_[int(t)]));
  }
  if (since_change < 0 || since_change >= kFreshRenderWaitMs) return;
  worker_->wait_idle_for(int(std::ceil(kFreshRenderWaitMs - since_change)));
}

void Viewer::collect_results() {
  std::vector<Finished> finished;
  std::vector<Loaded> loaded;
  std::vector<std::pair<int, std::string>> failed;
  {
    std::lock_guard lock(mailbox_mutex_);
    finished.swap(finished_);
    loaded.swap(loaded_);
    failed.swap(failed_);
  }
  // A task that ended in an exception it did not catch: its tab shows the
  // error (and stops waiting), a load marks the light field failed.
  for (const auto& [slot, what] : failed) {
    message_ = "internal error: " + what;
    if (slot == kLoadSlot) {
      for (LightFieldEntry& e : entries_)
        if (e.state == LightFieldEntry::State::Loading) {
          e.state = LightFieldEntry::State::Failed;
          e.error = message_;
        }
      continue;
    }
    TabResult& r = results_[slot - 1];
    if (!r.requested) continue;
    r.shown = r.requested;  // as shown, with its error: not requested again
    r.requested.reset();
    r.error = message_;
    r.image = {};
    r.texture.reset();
  }
  for (Loaded& l : loaded) {
    LightFieldEntry& e = entries_[l.index];
    if (l.lf) {
      if (l.index == selected_) {
        raw_texture_.upload(l.raw);
        raw_for_ = l.lf.get();
      }
      on_loaded(l.index, std::move(l.lf));
    } else {
      e.state = LightFieldEntry::State::Failed;
      e.error = l.error;
      message_ = l.error;
    }
  }
  for (Finished& f : finished) {
    TabResult& r = results_[int(f.tab)];
    if (!r.requested || !(*r.requested == f.key)) continue;  // superseded
    r.shown = f.key;
    r.requested.reset();
    r.error = f.error;
    r.render_ms = f.render_ms;
    r.depth = std::move(f.depth);
    const auto t0 = Clock::now();
    if (f.error.empty()) {
      r.image = std::move(f.image);
      r.texture.upload(f.pixels);
      r.pixels = f.pixels.rendered ? std::move(f.pixels.levels[0]) : lfgl::TextureLevel{};
    } else {
      r.image = {};
      r.pixels = {};
      r.texture.reset();
    }
    if (changed_at_[int(f.tab)])
      timing_pending_ = Timing{f.tab, f.render_ms, f.prepare_ms, ms_since(t0), 0, false};
  }
}

void Viewer::after_frame() {
  if (!timing_pending_) return;
  Timing t = *timing_pending_;
  timing_pending_.reset();
  auto& changed = changed_at_[int(t.tab)];
  if (!changed) return;
  t.change_to_frame_ms = ms_since(*changed);
  t.valid = true;
  changed.reset();
  timing_ = t;
}

bool Viewer::busy() const {
  if (!worker_->idle() || loading()) return true;
  if (!up_to_date(tab_) || (compare_ && !up_to_date(compare_tab_))) return true;
  std::lock_guard lock(mailbox_mutex_);
  return !finished_.empty() || !loaded_.empty() || timing_pending_.has_value();
}

double Viewer::wake_after() const {
  return progress_ >= 0 ? 0.1 : -1;
}

}  // namespace lfapp
