// The viewer's commands that scripts and the CLI use: parameters by name,
// zoom and pan, and saving the rendering with its JSON sidecar.
#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "lfview/image/image_io.hpp"
#include "lfview/render/camera.hpp"
#include "lfview/render/param_ranges.hpp"
#include "lfview/render/param_table.hpp"
#include "lfview/util/error.hpp"
#include "lfview/util/format.hpp"
#include "lfview/util/numbers.hpp"
#include "viewer/viewer.hpp"

namespace lfapp {
namespace {

std::string join(const std::vector<const lf::ParamDef*>& v) {
  std::string s;
  for (const auto* d : v) s += (s.empty() ? "" : ", ") + d->name;
  return s.empty() ? "none" : s;
}

void check_int(const std::string& what, int v, const lf::IntRange& r) {
  if (!r.contains(v))
    throw lf::InputError(what + " " + std::to_string(v) + ": valid here " +
                         (r.odd ? "odd values " : "") + std::to_string(r.lo) + ".." +
                         std::to_string(r.hi));
}

void check_slider(const std::string& what, double v, double lo, double hi) {
  if (v < lo || v > hi)
    throw lf::InputError(what + " " + lf::fmt_num(v) + ": valid in the viewer " + lf::fmt_num(lo) +
                         ".." + lf::fmt_num(hi));
}

}  // namespace

void Viewer::set_param(const std::string& name, const std::string& value) {
  LightFieldEntry* e = current();
  if (!e || e->state != LightFieldEntry::State::Loaded)
    throw lf::InputError("set " + name + ": no light field is loaded" + (e ? ": " + e->error : ""));
  if (name == "flip")
    throw lf::InputError(
        "set flip: the flip belongs to the camera, the same for every tab: use "
        "'camera flip on' (or the Light field tab)");
  const auto defs = tab_params(tab_);
  const lf::OldSpelling* old = nullptr;
  const lf::ParamDef* def = lf::find_param(name, &old);
  if (!def || std::find(defs.begin(), defs.end(), def) == defs.end())
    throw lf::InputError("set " + name + ": the " + tab_label(tab_) +
                         " tab has no such parameter; it has: " + join(defs));
  const lf::LensletGrid& g = e->lf->grid;
  lf::RenderSettings s = settings(tab_);
  const lf::ParamRanges r = lf::param_ranges(g, s);
  const std::string what = "set " + name;
  if (old) {
    old->read(s, value, what);
    message_ = what + " is " + old->note;
  } else {
    def->read(s, value, what);
  }
  // The table checked the value's form; the grid and the viewer's controls limit it further.
  if (def->name == "pov") {
    check_int(what + " row", s.view.pov_row, r.pov_row);
    lf::RenderSettings row_only = settings(tab_);
    row_only.view.pov_row = s.view.pov_row;
    check_int(what + " column", s.view.pov_col, lf::param_ranges(g, row_only).pov_col);
  } else if (def->name == "ps") {
    check_int(what, s.patch, r.patch);
  } else if (def->name == "ws" && s.window != 0) {
    lf::RenderSettings probe = s;
    probe.window = lf::default_window(g, s.view, s.patch);
    check_int(what, s.window, lf::param_ranges(g, probe).window);
  } else if (def->name == "sigma") {
    check_slider(what, s.sigma_x, lf::kSigmaMin, lf::kSigmaMax);
    check_slider(what, s.sigma_y, lf::kSigmaMin, lf::kSigmaMax);
  } else if (def->name == "block") {
    check_int(what, s.block, r.block);
  } else if (def->name == "alpha") {
    check_slider(what, s.alpha, 0, lf::kAlphaMax);
  } else if (def->name == "method") {
    // Each method's own default block (robust's is smaller).
    if (s.method != settings(tab_).method) s.block = lf::method_default_block(g, s.method);
  } else if (def->name == "wsp") {
    check_slider(what, s.wsp, 1, lf::kWspMax);
  }
  if (!lf::settings_valid(g, s))
    throw lf::InputError(what + " " + value + ": out of range with the other parameters");
  settings(tab_) = s;
}

lf::Vec2 Viewer::scene_size() const {
  const LightFieldEntry* e = current();
  if (!e || !e->lf) return {1, 1};
  return {double(e->lf->grid.cols()), double(e->lf->grid.rows())};
}

void Viewer::fit() {
  fit_mode_ = true;
  if (view_size_.x > 0) view_ = lf::fit_view(scene_size(), view_size_);
}

void Viewer::zoom_to(double pixel_zoom) {
  if (!(pixel_zoom >= 1.0 / 64 && pixel_zoom <= 64))
    throw lf::InputError("zoom " + lf::fmt_num(pixel_zoom) +
                         ": valid 1/64..64 screen pixels per image pixel");
  pending_view_ops_.push_back([this, pixel_zoom] {
    const Placed p = placed(tab_);
    const lf::Vec2 centre{view_size_.x / 2, view_size_.y / 2};
    view_ = lf::zoom_about(view_, centre, pixel_zoom * p.placement.scale.x, 1e-9, 1e9);
    fit_mode_ = false;
  });
}

void Viewer::pan_by(double dx, double dy) {
  pending_view_ops_.push_back([this, dx, dy] {
    view_.pan.x += dx;
    view_.pan.y += dy;
    fit_mode_ = false;
  });
}

void Viewer::save(const std::string& path) {
  const LightFieldEntry* e = current();
  const TabResult& r = results_[int(tab_)];
  if (!renders_image(tab_) || !e || !r.shown || (r.image.empty() && r.pixels.rgba.empty()))
    throw lf::InputError("save " + path + ": the " + std::string(tab_label(tab_)) +
                         " tab has no rendering to save");
  const lf::RenderSettings& s = r.shown->settings;
  const int bits = r.shown->depth ? 8 : e->lf->image.bits();
  // A rendering is shown in 8 bits only: rendered again at the file's depth
  // (DM/DB from the cached map).
  const lf::Image saved =
      r.shown->depth ? lf::quantize(r.image, bits) : lf::render_image(*e->lf, s, bits);
  lf::save_png(path, saved);
  nlohmann::json j;
  j["image"] = std::filesystem::path(path).filename().string();
  j["source"] = e->source.path;
  j["content"] = r.shown->depth ? "depth" : "rendering";
  j["algorithm"] = tab_ == Tab::Depth ? "depth" : lf::algorithm_name(s.algorithm);
  j["camera"] = lf::camera_to_json(lf::camera_of(*e->lf));
  j["width"] = saved.width();
  j["height"] = saved.height();
  j["bits"] = bits;
  nlohmann::json p;
  for (const lf::ParamDef* d : tab_params(tab_)) p[d->json_key] = d->write(s, e->lf->grid);
  j["parameters"] = p;
  std::filesystem::path sidecar(path);
  sidecar.replace_extension(".json");
  lf::save_text_atomically(sidecar.string(), j.dump(2) + "\n");
  message_ = "saved " + path + " and " + sidecar.filename().string();
}

}  // namespace lfapp
