// The right-hand panel: the current tab's parameters, each control spanning
// exactly its valid range (lf::param_ranges) so an invalid value cannot be
// entered, with the default shown beside it and a button to restore it.
#include <imgui.h>
#include <imgui_stdlib.h>

#include <cmath>
#include <cstdio>

#include "lfview/render/camera.hpp"
#include "lfview/render/param_ranges.hpp"
#include "lfview/util/error.hpp"
#include "viewer/viewer.hpp"

namespace lfapp {
namespace {

// A heading with the default: "(default 7)" in grey while the value is the
// default, a "reset to 7" button otherwise. Returns true when reset.
bool heading(const char* title, bool is_default, const char* default_text, const char* id) {
  ImGui::TextUnformatted(title);
  ImGui::SameLine();
  if (is_default) {
    ImGui::TextDisabled("(default %s)", default_text);
    return false;
  }
  char label[96];
  std::snprintf(label, sizeof label, "reset to %s##%s", default_text, id);
  return ImGui::SmallButton(label);
}

bool int_slider(const char* id, int* v, const lf::IntRange& r) {
  int x = *v;
  ImGui::SetNextItemWidth(-1);
  if (!ImGui::SliderInt(id, &x, r.lo, r.hi, "%d", ImGuiSliderFlags_AlwaysClamp)) return false;
  x = r.clamp(x);
  if (x == *v) return false;
  *v = x;
  return true;
}

bool double_slider(const char* id, double* v, double lo, double hi, const char* format,
                   bool logarithmic) {
  float x = float(*v);
  ImGui::SetNextItemWidth(-1);
  const ImGuiSliderFlags flags =
      ImGuiSliderFlags_AlwaysClamp | (logarithmic ? ImGuiSliderFlags_Logarithmic : 0);
  if (!ImGui::SliderFloat(id, &x, float(lo), float(hi), format, flags)) return false;
  // Keep typed-in values exactly as the user gave them, inside the range.
  const double y = std::fmin(hi, std::fmax(lo, double(x)));
  if (y == *v) return false;
  *v = y;
  return true;
}

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

}  // namespace

const std::vector<std::string>& panel_controls() {
  static const std::vector<std::string> names = {"pov",    "ps",    "ws",    "sigma",
                                                 "method", "block", "alpha", "wsp"};
  return names;
}

void Viewer::draw_params_for(Tab t, const char* id) {
  LightFieldEntry* e = current();
  if (!e || e->state != LightFieldEntry::State::Loaded) {
    ImGui::TextDisabled("no light field loaded");
    return;
  }
  const lf::LensletGrid& g = e->lf->grid;
  lf::RenderSettings& s = e->settings[int(t)];
  const lf::RenderSettings d = lf::default_settings(g, s.algorithm);
  const lf::RenderSettings before = s;
  char buf[64];
  auto label = [&](const char* name) {
    std::snprintf(buf, sizeof buf, "##%s_%s", name, id);
    return buf;
  };
  // One control per row of the parameter table that applies to the tab, in the table's order.
  for (const lf::ParamDef* def : tab_params(t)) {
    const std::string& name = def->name;
    if (name == "pov") {
      // PoV (thesis eq. 22-23): offsets from the MI centre, limited so every block stays inside.
      const lf::ParamRanges r = lf::param_ranges(g, s);
      if (heading("PoV row", s.view.pov_row == 0, "0", label("rpov"))) s.view.pov_row = 0;
      int_slider(label("pov_row"), &s.view.pov_row, r.pov_row);
      if (heading("PoV column", s.view.pov_col == 0, "0", label("rpoc"))) s.view.pov_col = 0;
      int_slider(label("pov_col"), &s.view.pov_col, lf::param_ranges(g, s).pov_col);
    } else if (name == "ps") {
      // PS (eq. 24): SSP any size, SSPB odd.
      const std::string dp = std::to_string(d.patch);
      if (heading(t == Tab::SSP ? "Patch size PS" : "Patch size PS (odd)", s.patch == d.patch,
                  dp.c_str(), label("rps")))
        s.patch = d.patch;
      int_slider(label("ps"), &s.patch, lf::param_ranges(g, s).patch);
    } else if (name == "ws") {
      // WS (eq. 25): automatic = PS x 1.5 rounded down to odd (eq. 31), or a given odd size >= PS.
      bool automatic = s.window == 0;
      if (heading("Window size WS (odd)", automatic, "auto", label("rws"))) s.window = 0;
      if (ImGui::Checkbox(label("wsauto"), &automatic))
        s.window = automatic ? 0 : lf::default_window(g, s.view, s.patch);
      ImGui::SameLine();
      if (automatic) {
        ImGui::Text("automatic: %d (PS x 1.5, eq. 31)", lf::default_window(g, s.view, s.patch));
      } else {
        ImGui::SetNextItemWidth(-1);
        int_slider(label("ws"), &s.window, lf::param_ranges(g, s).window);
      }
    } else if (name == "method") {
      // The estimator (docs/robust-estimator.md); robust ignores alpha.
      ImGui::TextUnformatted("Estimator");
      for (lf::DisparityMethod m : {lf::DisparityMethod::Thesis, lf::DisparityMethod::Robust}) {
        ImGui::SameLine();
        if (ImGui::RadioButton((lf::disparity_method_name(m) + label("method")).c_str(),
                               s.method == m) &&
            s.method != m) {
          s.method = m;
          s.block = lf::method_default_block(g, m);  // each method's own default block
        }
      }
    } else if (name == "block") {
      // Block size (eq. 28) of the disparity estimation.
      const std::string db = std::to_string(d.block);
      if (heading("Block size (odd)", s.block == d.block, db.c_str(), label("rbs")))
        s.block = d.block;
      int_slider(label("block"), &s.block, lf::param_ranges(g, s).block);
    } else if (name == "alpha") {
      // Alpha (eq. 29), the estimation's regularisation.
      if (heading("Alpha", s.alpha == d.alpha, num(d.alpha).c_str(), label("ral")))
        s.alpha = d.alpha;
      double_slider(label("alpha"), &s.alpha, 0, lf::kAlphaMax, "%.4f", true);
    } else if (name == "wsp") {
      // WSP (eq. 30): window = patch x WSP.
      if (heading("Window size percentage", s.wsp == d.wsp, num(d.wsp).c_str(), label("rwsp")))
        s.wsp = d.wsp;
      double_slider(label("wsp"), &s.wsp, 1, lf::kWspMax, "%.3f", false);
    } else if (name == "sigma") {
      // Sigma x / y (eq. 26-27): any value > 0; the slider is logarithmic.
      const std::string ds = num(lf::kDefaultSigma);
      if (heading("Sigma x", s.sigma_x == d.sigma_x, ds.c_str(), label("rsx")))
        s.sigma_x = d.sigma_x;
      double_slider(label("sigma_x"), &s.sigma_x, lf::kSigmaMin, lf::kSigmaMax, "%.3g", true);
      if (heading("Sigma y", s.sigma_y == d.sigma_y, ds.c_str(), label("rsy")))
        s.sigma_y = d.sigma_y;
      double_slider(label("sigma_y"), &s.sigma_y, lf::kSigmaMin, lf::kSigmaMax, "%.3g", true);
    } else {
      ImGui::TextDisabled("%s: no control",
                          name.c_str());  // panel_controls() lacks it: a test fails
    }
  }
  ImGui::TextDisabled("Flip %s: the camera's", e->lf->flip ? "on" : "off");
  // A reset or a change of one value can narrow another's range: repair rather than render an
  // error.
  if (!(s == before) && !lf::settings_valid(g, s)) s = lf::make_valid(g, s);
}

void Viewer::draw_camera_editor() {
  LightFieldEntry* e = current();
  if (!e || !e->lf) return;
  if (camera_for_ != e->lf.get()) {  // another light field, or its camera changed
    camera_pitch_ = lf::pitch_text(e->lf->grid.spec());
    camera_origin_ = lf::origin_text(e->lf->grid.spec());
    camera_for_ = e->lf.get();
  }
  lf::Camera c = lf::camera_of(*e->lf);
  bool apply = false;
  ImGui::TextUnformatted("Camera (every tab)");
  ImGui::TextUnformatted("MI pitch");
  ImGui::SameLine(90);
  ImGui::SetNextItemWidth(-1);
  ImGui::InputText("##camera_pitch", &camera_pitch_);
  apply |= ImGui::IsItemDeactivatedAfterEdit();
  ImGui::TextUnformatted("Origin");
  ImGui::SameLine(90);
  ImGui::SetNextItemWidth(-1);
  ImGui::InputText("##camera_origin", &camera_origin_);
  apply |= ImGui::IsItemDeactivatedAfterEdit();
  ImGui::TextUnformatted("Rotation");
  ImGui::SameLine(90);
  ImGui::SetNextItemWidth(-1);
  apply |= ImGui::InputDouble("##camera_rotation", &c.grid.rotation, 0, 0, "%.4f deg",
                              ImGuiInputTextFlags_EnterReturnsTrue);
  if (c.grid.hexagonal())
    ImGui::TextDisabled("hexagonal, %s staggered (%s shifted)",
                        lf::stagger_word(c.grid.stagger).c_str(),
                        c.grid.shift_odd ? "odd" : "even");
  if (c.grid.lens_types == 3) ImGui::TextDisabled("3 lens types (overlay colours)");
  apply |= ImGui::Checkbox("Flip 180 deg (Keplerian)", &c.flip);
  if (apply) {
    try {
      lf::parse_pitch(camera_pitch_, c.grid.pitch_x, c.grid.pitch_y, "MI pitch");
      lf::parse_origin(camera_origin_, c.grid.origin_x, c.grid.origin_y, "origin");
      if (!(c.grid.rotation >= -45 && c.grid.rotation <= 45))
        throw lf::InputError("rotation: -45..45 degrees");
      apply_camera(c);
    } catch (const lf::InputError& err) {
      message_ = err.what();
      camera_for_ = nullptr;  // show the camera as it is
    }
  }
  // lfview calibrate on the open image: fills the fields, the overlay shows the result.
  if (ImGui::SmallButton("Find grid")) {
    try {
      find_grid();
      camera_for_ = nullptr;
    } catch (const lf::InputError& err) {
      message_ = err.what();
    }
  }
  ImGui::SameLine();
  if (e->source.path != "demo" && ImGui::SmallButton("Save camera file")) {
    try {
      save_camera("");
    } catch (const lf::InputError& err) {
      message_ = err.what();
    }
  }
}

void Viewer::draw_param_panel() {
  const LightFieldEntry* e = current();
  if (tab_ == Tab::LightField) {
    ImGui::TextUnformatted("Light field");
    ImGui::Separator();
    if (e && e->lf) {
      const lf::LensletGrid& g = e->lf->grid;
      const lf::Image& im = e->lf->image;
      ImGui::Text("%d x %d px, %d ch, %d-bit", im.width(), im.height(), im.channels(), im.bits());
      ImGui::Text("MI block %d x %d px", g.mi_width(), g.mi_height());
      ImGui::Text("grid %d rows x %d cols", g.rows(), g.cols());
      ImGui::Spacing();
      draw_camera_editor();
      ImGui::Spacing();
    }
    ImGui::Checkbox("Micro-image grid (G)", &show_grid_);
    ImGui::TextWrapped(
        "Zoomed in, each MI also shows the block the %s tab reads (patch, and window).",
        tab_label(overlay_tab_));
    return;
  }
  ImGui::Text("%s parameters", tab_label(tab_));
  ImGui::Separator();
  draw_params_for(tab_, "a");
  if (compare_ && compare_tab_ != tab_ && renders_image(compare_tab_)) {
    ImGui::Spacing();
    ImGui::Text("B: %s parameters", tab_label(compare_tab_));
    ImGui::Separator();
    draw_params_for(compare_tab_, "b");
  }
  if (progress_ >= 0) {
    ImGui::Spacing();
    ImGui::TextUnformatted("Estimating disparity");
    ImGui::ProgressBar(progress_);
  }
  ImGui::Spacing();
  ImGui::Separator();
  ImGui::TextUnformatted("Save rendering (Ctrl+S)");
  ImGui::SetNextItemWidth(-70);
  ImGui::InputText("##save_path", &save_input_);
  ImGui::SameLine();
  if (ImGui::Button("Save")) save_from_ui();
}

}  // namespace lfapp
