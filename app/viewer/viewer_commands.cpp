// The viewer's commands that scripts and the CLI use: parameters by name,
// zoom and pan, and saving the rendering with its JSON sidecar.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "lfview/util/error.hpp"
#include "lfview/util/format.hpp"
#include "lfview/image/image_io.hpp"
#include "lfview/render/param_ranges.hpp"
#include "viewer/viewer.hpp"

namespace lfapp {
namespace {

// The parameters each tab has, in the order the panel shows them.
std::vector<std::string> params_of(Tab t) {
  switch (t) {
    case Tab::LightField:
      return {};
    case Tab::AV:
      return {"pov", "flip"};
    case Tab::SSP:
      return {"pov", "flip", "ps"};
    case Tab::SSPB:
      return {"pov", "flip", "ps", "ws", "sigma", "sigma-x", "sigma-y"};
    case Tab::DM:
    case Tab::Depth:
      return {"pov", "flip", "block", "alpha"};
    case Tab::DB:
      return {"pov", "flip", "block", "alpha", "wsp", "sigma", "sigma-x", "sigma-y"};
  }
  return {};
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s.empty() ? "none" : s;
}

int parse_int(const std::string& what, const std::string& text) {
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end) throw lf::InputError(what + " '" + text + "': expected an integer");
  return int(v);
}

double parse_double(const std::string& what, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end || !std::isfinite(v))
    throw lf::InputError(what + " '" + text + "': expected a number");
  return v;
}

void check_int(const std::string& what, int v, const lf::IntRange& r) {
  if (!r.contains(v))
    throw lf::InputError(what + " " + std::to_string(v) + ": valid here " +
                         (r.odd ? "odd values " : "") + std::to_string(r.lo) + ".." +
                         std::to_string(r.hi));
}

double check_double(const std::string& what, const std::string& text, double lo, double hi) {
  const double v = parse_double(what, text);
  if (v < lo || v > hi)
    throw lf::InputError(what + " " + text + ": valid " + lf::fmt_num(lo) + ".." + lf::fmt_num(hi));
  return v;
}

}  // namespace

void Viewer::set_param(const std::string& name, const std::string& value) {
  LightFieldEntry* e = current();
  if (!e || e->state != LightFieldEntry::State::Loaded)
    throw lf::InputError("set " + name + ": no light field is loaded" + (e ? ": " + e->error : ""));
  const auto names = params_of(tab_);
  if (std::find(names.begin(), names.end(), name) == names.end())
    throw lf::InputError("set " + name + ": the " + tab_label(tab_) +
                         " tab has no such parameter; it has: " + join(names));
  const lf::LensletGrid& g = e->lf->grid;
  lf::RenderSettings s = settings(tab_);
  const lf::ParamRanges r = lf::param_ranges(g, s);
  const std::string what = "set " + name;
  if (name == "pov") {
    const size_t comma = value.find(',');
    if (comma == std::string::npos)
      throw lf::InputError(what + " '" + value + "': expected ROW,COL");
    const int row = parse_int(what, value.substr(0, comma)),
              col = parse_int(what, value.substr(comma + 1));
    check_int(what + " row", row, r.pov_row);
    s.view.pov_row = row;
    check_int(what + " column", col, lf::param_ranges(g, s).pov_col);
    s.view.pov_col = col;
  } else if (name == "flip") {
    if (value != "on" && value != "off")
      throw lf::InputError(what + " '" + value + "': expected on or off");
    s.view.flip = value == "on";
  } else if (name == "ps") {
    s.patch = parse_int(what, value);
    check_int(what, s.patch, r.patch);
  } else if (name == "ws") {
    if (value == "auto") {
      s.window = 0;
    } else {
      s.window = parse_int(what, value);
      lf::RenderSettings probe = s;
      probe.window = lf::default_window(g, s.view, s.patch);
      check_int(what, s.window, lf::param_ranges(g, probe).window);
    }
  } else if (name == "sigma" || name == "sigma-x" || name == "sigma-y") {
    const double v = check_double(what, value, lf::kSigmaMin, lf::kSigmaMax);
    if (name != "sigma-y") s.sigma_x = v;
    if (name != "sigma-x") s.sigma_y = v;
  } else if (name == "block") {
    s.block = parse_int(what, value);
    check_int(what, s.block, r.block);
  } else if (name == "alpha") {
    s.alpha = check_double(what, value, 0, lf::kAlphaMax);
  } else if (name == "wsp") {
    s.wsp = check_double(what, value, 1, lf::kWspMax);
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
  const lf::GridSpec& g = e->lf->grid.spec();
  j["mi_pitch"] = {g.pitch_x, g.pitch_y};
  j["grid_origin"] = {g.origin_x, g.origin_y};
  j["width"] = saved.width();
  j["height"] = saved.height();
  j["bits"] = bits;
  nlohmann::json p;
  p["pov"] = {s.view.pov_row, s.view.pov_col};
  p["flip"] = s.view.flip;
  const auto names = params_of(tab_);
  auto has = [&](const char* n) { return std::find(names.begin(), names.end(), n) != names.end(); };
  if (has("ps")) p["ps"] = s.patch;
  if (has("ws"))
    p["ws"] =
        lf::resolve(e->lf->grid, lf::SspbParams{s.view, s.patch, s.window, s.sigma_x, s.sigma_y})
            .window;
  if (has("sigma")) p["sigma"] = {s.sigma_x, s.sigma_y};
  if (has("block")) p["block"] = s.block;
  if (has("alpha")) p["alpha"] = s.alpha;
  if (has("wsp")) p["wsp"] = s.wsp;
  j["parameters"] = p;
  std::filesystem::path sidecar(path);
  sidecar.replace_extension(".json");
  lf::save_text_atomically(sidecar.string(), j.dump(2) + "\n");
  message_ = "saved " + path + " and " + sidecar.filename().string();
}

}  // namespace lfapp
