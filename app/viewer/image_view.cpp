// The centre of the viewer: the tab bar and the image view with zoom about the
// cursor, panning, the A/B split with its draggable divider, the micro-image
// grid overlay and the depth legend. Only the visible part of each texture is
// drawn; the GPU samples it at screen resolution.
#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "lfview/render/disparity_io.hpp"
#include "lfview/render/param_ranges.hpp"
#include "viewer/viewer.hpp"

namespace lfapp {
namespace {

constexpr double kWheelStep = 1.25;
constexpr float kDividerGrab = 6;  // pixels either side of the divider that grab it
const ImU32 kGridColour = IM_COL32(255, 220, 0, 110);
const ImU32 kPatchColour = IM_COL32(0, 230, 255, 200);
const ImU32 kWindowColour = IM_COL32(0, 230, 255, 90);

void centred_text(ImDrawList* dl, float x0, float x1, float y, const char* text) {
  const ImVec2 size = ImGui::CalcTextSize(text);
  dl->AddText(ImVec2(std::floor((x0 + x1 - size.x) / 2), std::floor(y - size.y / 2)),
              ImGui::GetColorU32(ImGuiCol_Text), text);
}

}  // namespace

void Viewer::ensure_raw_texture() {
  const LightFieldEntry* e = current();
  if (!e || !e->lf || raw_for_ == e->lf.get()) return;
  raw_texture_.upload(e->lf->image);  // once per light field: the GPU samples it at any zoom
  raw_for_ = e->lf.get();
}

Viewer::Placed Viewer::placed(Tab t) const {
  Placed p;
  const LightFieldEntry* e = current();
  if (!e || !e->lf) return p;
  const lf::LensletGrid& g = e->lf->grid;
  if (t == Tab::LightField) {
    if (raw_for_ != e->lf.get()) return p;
    p.texture = &raw_texture_;
    p.placement = lf::raw_placement(g);
    p.width = e->lf->image.width();
    p.height = e->lf->image.height();
    return p;
  }
  const TabResult& r = results_[int(t)];
  if (!r.shown || r.shown->lf != e->lf.get() || r.texture.empty()) return p;
  p.texture = &r.texture;
  p.width = r.texture.width();
  p.height = r.texture.height();
  p.placement =
      lf::cell_placement(double(p.width) / g.cols());  // AV 1, SSP/SSPB P, DM/DB M, depth 1
  return p;
}

void Viewer::draw_centre() {
  if (ImGui::BeginTabBar("##tabs", ImGuiTabBarFlags_NoTooltip)) {
    for (int i = 0; i < kTabCount; ++i) {
      const Tab t = Tab(i);
      const ImGuiTabItemFlags flags = force_tab_ && t == tab_ ? ImGuiTabItemFlags_SetSelected : 0;
      if (ImGui::BeginTabItem(tab_label(t), nullptr, flags)) {
        if (t == tab_)
          force_tab_ = false;
        else if (!force_tab_)
          set_tab(t), force_tab_ = false;
        ImGui::EndTabItem();
      }
    }
    ImGui::EndTabBar();
  }
  const ImVec2 p = ImGui::GetCursorScreenPos(), avail = ImGui::GetContentRegionAvail();
  draw_view(p.x, p.y, std::max(1.f, avail.x), std::max(1.f, avail.y));
}

void Viewer::draw_view(float x, float y, float w, float h) {
  if (tab_ == Tab::LightField || (compare_ && compare_tab_ == Tab::LightField))
    ensure_raw_texture();
  const lf::Vec2 size{w, h};
  if (fit_mode_ || view_size_.x <= 0) view_ = lf::fit_view(scene_size(), size);
  view_size_ = size;
  for (auto& op : pending_view_ops_) op();
  pending_view_ops_.clear();

  ImGui::SetCursorScreenPos(ImVec2(x, y));
  ImGui::InvisibleButton("##view", ImVec2(w, h));
  handle_view_input(x, y, w, h);

  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->PushClipRect(ImVec2(x, y), ImVec2(x + w, y + h), true);
  dl->AddRectFilled(ImVec2(x, y), ImVec2(x + w, y + h), IM_COL32(24, 24, 27, 255));
  const bool split = compare_ && compare_tab_ != tab_;
  const float divider_x = std::floor(x + float(divider_) * w);
  draw_image(dl, tab_, x, y, x + w, y + h, x, split ? divider_x : x + w);
  if (split) {
    draw_image(dl, compare_tab_, x, y, x + w, y + h, divider_x, x + w);
    dl->AddLine(ImVec2(divider_x, y), ImVec2(divider_x, y + h), IM_COL32(255, 255, 255, 230), 2);
    auto tag = [&](const std::string& text, float left) {
      const ImVec2 size = ImGui::CalcTextSize(text.c_str());
      dl->AddRectFilled(ImVec2(left - 4, y + 2), ImVec2(left + size.x + 4, y + size.y + 6),
                        IM_COL32(0, 0, 0, 170));
      dl->AddText(ImVec2(left, y + 4), IM_COL32(255, 255, 255, 255), text.c_str());
    };
    const std::string a = std::string("A: ") + tab_label(tab_),
                      b = std::string("B: ") + tab_label(compare_tab_);
    tag(a, divider_x - 8 - ImGui::CalcTextSize(a.c_str()).x);
    tag(b, divider_x + 8);
  }
  dl->PopClipRect();
}

void Viewer::draw_image(ImDrawList* dl, Tab t, float x0, float y0, float x1, float y1, float cx0,
                        float cx1) {
  dl->PushClipRect(ImVec2(cx0, y0), ImVec2(cx1, y1), true);
  const Placed p = placed(t);
  const LightFieldEntry* e = current();
  const TabResult& r = results_[int(t)];
  if (p.texture) {
    const lf::Vec2 view{double(x1 - x0), double(y1 - y0)};
    const lf::Rect v = lf::visible_image_rect(view_, p.placement, view, p.width, p.height);
    if (!v.empty()) {
      const lf::Vec2 a = view_.to_screen(p.placement.to_scene({v.x0, v.y0}));
      const lf::Vec2 b = view_.to_screen(p.placement.to_scene({v.x1, v.y1}));
      dl->AddImage(p.texture->id(), ImVec2(x0 + float(a.x), y0 + float(a.y)),
                   ImVec2(x0 + float(b.x), y0 + float(b.y)),
                   ImVec2(float(v.x0 / p.width), float(v.y0 / p.height)),
                   ImVec2(float(v.x1 / p.width), float(v.y1 / p.height)));
    }
    if (t == Tab::LightField && show_grid_) draw_grid_overlay(dl, x0, y0, x1, y1);
    if (r.shown && r.shown->depth && !r.shown->confidence && t != Tab::LightField)
      draw_depth_legend(dl, r.depth, cx1 - 84, y1 - 176);
  }
  // What is not (yet) there, in words.
  const char* text = nullptr;
  std::string owned;
  if (!e) {
    text = "No light field: open one on the left.";
  } else if (e->state == LightFieldEntry::State::Loading) {
    text = "Loading ...";
  } else if (e->state == LightFieldEntry::State::Failed) {
    text = e->error.c_str();
  } else if (t != Tab::LightField && r.requested && progress_ >= 0) {
    owned = "Estimating disparity " + std::to_string(int(progress_ * 100)) + "% ...";
    text = owned.c_str();
  } else if (t != Tab::LightField && r.requested) {
    text = p.texture ? nullptr : "Rendering ...";
  } else if (t != Tab::LightField && !r.error.empty()) {
    owned = std::string(tab_label(t)) + ": " + r.error;
    text = owned.c_str();
  }
  if (text) centred_text(dl, cx0, cx1, (y0 + y1) / 2, text);
  dl->PopClipRect();
}

void Viewer::draw_grid_overlay(ImDrawList* dl, float x0, float y0, float x1, float y1) {
  const LightFieldEntry* e = current();
  const lf::LensletGrid& g = e->lf->grid;
  const lf::ImagePlacement pl = lf::raw_placement(g);
  const double mi_on_screen = view_.zoom;  // one scene unit = one MI
  if (mi_on_screen < 8) return;            // closer lines would be a veil over the picture
  auto sx = [&](double image_x) {
    return x0 + float(view_.to_screen(pl.to_scene({image_x, 0})).x);
  };
  auto sy = [&](double image_y) {
    return y0 + float(view_.to_screen(pl.to_scene({0, image_y})).y);
  };
  const lf::Vec2 s0 = view_.to_scene({0, 0}),
                 s1 = view_.to_scene({double(x1 - x0), double(y1 - y0)});
  const int j0 = std::max(0, int(std::floor(s0.x)) - 1),
            j1 = std::min(g.cols() - 1, int(std::ceil(s1.x)) + 1);
  const int i0 = std::max(0, int(std::floor(s0.y)) - 1),
            i1 = std::min(g.rows() - 1, int(std::ceil(s1.y)) + 1);
  if (!g.rectilinear()) {
    // Hexagonal or turned: each visible MI's lens circle (diameter its pitch
    // along the staggered lines), coloured by lens type on multi-focus arrays.
    static const ImU32 kTypeColour[3] = {IM_COL32(255, 80, 80, 200), IM_COL32(80, 255, 80, 200),
                                         IM_COL32(90, 140, 255, 200)};
    const double d = g.spec().stagger == lf::Stagger::Columns && g.hexagonal()
                         ? g.spec().pitch_y
                         : std::min(g.spec().pitch_x, g.spec().pitch_y);
    const float radius = float(sx(d) - sx(0)) / 2;
    for (int i = 0; i < g.rows(); ++i)
      for (int j = 0; j < g.cols(); ++j) {
        const lf::PointD c = g.mi_centre(i, j);
        const float cx = sx(c.x + 0.5), cy = sy(c.y + 0.5);
        if (cx < x0 - radius || cx > x1 + radius || cy < y0 - radius || cy > y1 + radius) continue;
        const ImU32 colour =
            g.spec().lens_types == 3 ? kTypeColour[g.lens_type(i, j)] : kGridColour;
        dl->AddCircle(ImVec2(cx, cy), radius, colour, 0, 1.0f);
      }
    return;
  }
  if (j0 > j1 || i0 > i1) return;
  const float top = sy(g.mi_top(0)), bottom = sy(g.mi_top(g.rows() - 1) + g.mi_height());
  const float left = sx(g.mi_left(0)), right = sx(g.mi_left(g.cols() - 1) + g.mi_width());
  // Each block's left and right edge; with an integer pitch the right edge is the next block's
  // left.
  for (int j = j0; j <= j1; ++j) {
    const int l = g.mi_left(j), r = l + g.mi_width();
    dl->AddLine(ImVec2(sx(l), top), ImVec2(sx(l), bottom), kGridColour);
    if (j == g.cols() - 1 || g.mi_left(j + 1) != r)
      dl->AddLine(ImVec2(sx(r), top), ImVec2(sx(r), bottom), kGridColour);
  }
  for (int i = i0; i <= i1; ++i) {
    const int t = g.mi_top(i), b = t + g.mi_height();
    dl->AddLine(ImVec2(left, sy(t)), ImVec2(right, sy(t)), kGridColour);
    if (i == g.rows() - 1 || g.mi_top(i + 1) != b)
      dl->AddLine(ImVec2(left, sy(b)), ImVec2(right, sy(b)), kGridColour);
  }
  if (mi_on_screen < 40) return;
  // Zoomed in: the block the overlay tab's algorithm reads in every visible MI.
  const lf::RenderSettings& s = e->settings[int(overlay_tab_)];
  const int patch = overlay_tab_ == Tab::AV ? 1 : s.patch;
  const int window = overlay_tab_ == Tab::SSPB
                         ? (s.window ? s.window : lf::default_window(g, s.view, s.patch))
                         : 0;
  const lf::BlockOrigin po = lf::block_origin(g, s.view, patch);
  const lf::BlockOrigin wo = lf::block_origin(g, s.view, window);
  for (int i = i0; i <= i1; ++i)
    for (int j = j0; j <= j1; ++j) {
      const int L = g.mi_left(j), T = g.mi_top(i);
      if (window > 0)
        dl->AddRect(ImVec2(sx(L + wo.col), sy(T + wo.row)),
                    ImVec2(sx(L + wo.col + window), sy(T + wo.row + window)), kWindowColour);
      dl->AddRect(ImVec2(sx(L + po.col), sy(T + po.row)),
                  ImVec2(sx(L + po.col + patch), sy(T + po.row + patch)), kPatchColour);
    }
}

void Viewer::draw_depth_legend(ImDrawList* dl, const DepthImage& d, float x, float y) {
  constexpr int kSteps = 32;
  constexpr float kH = 160, kW = 14;
  dl->AddRectFilled(ImVec2(x - 6, y - 18), ImVec2(x + 78, y + kH + 8), IM_COL32(0, 0, 0, 170));
  dl->AddText(ImVec2(x - 2, y - 16), IM_COL32(255, 255, 255, 255), "K");
  for (int k = 0; k < kSteps; ++k) {
    double rgb[3];
    lf::disparity_colour(1.0 - (k + 0.5) / kSteps, rgb);  // near (large K) on top
    const ImU32 c =
        ImGui::ColorConvertFloat4ToU32(ImVec4(float(rgb[0]), float(rgb[1]), float(rgb[2]), 1));
    dl->AddRectFilled(ImVec2(x, y + kH * k / kSteps), ImVec2(x + kW, y + kH * (k + 1) / kSteps), c);
  }
  const std::string hi = std::to_string(d.k_max) + " near", lo = std::to_string(d.k_min) + " far";
  dl->AddText(ImVec2(x + kW + 4, y - 2), IM_COL32(255, 255, 255, 255), hi.c_str());
  dl->AddText(ImVec2(x + kW + 4, y + kH - 12), IM_COL32(255, 255, 255, 255), lo.c_str());
}

void Viewer::handle_view_input(float x, float y, float w, float h) {
  const ImGuiIO& io = ImGui::GetIO();
  const lf::Vec2 mouse{io.MousePos.x - x, io.MousePos.y - y};
  const bool split = compare_ && compare_tab_ != tab_;
  const float divider_x = std::floor(float(divider_) * w);
  // Hover: which side of the split, and which pixel of its image.
  hover_.active = ImGui::IsItemHovered() || ImGui::IsItemActive();
  if (hover_.active) {
    hover_.tab = split && mouse.x >= divider_x ? compare_tab_ : tab_;
    hover_.pixel = lf::pixel_under(view_, placed(hover_.tab).placement, mouse);
  }
  const double fit_zoom = lf::fit_view(scene_size(), {w, h}).zoom;
  const LightFieldEntry* e = current();
  const double pitch = e && e->lf ? e->lf->grid.spec().pitch_x : 1;
  if (ImGui::IsItemHovered() && io.MouseWheel != 0) {
    const double z = view_.zoom * std::pow(kWheelStep, io.MouseWheel);
    view_ = lf::zoom_about(view_, mouse, z, fit_zoom / 8,
                           64 * pitch);  // up to 64 screen px per raw pixel
    fit_mode_ = false;
  }
  if (ImGui::IsItemActivated()) {
    drag_ = split && std::abs(mouse.x - divider_x) <= kDividerGrab ? Drag::Divider : Drag::Pan;
    dragged_ = false;
  }
  if (ImGui::IsItemActive() && ImGui::IsMouseDragging(ImGuiMouseButton_Left, 2)) {
    dragged_ = true;
    if (drag_ == Drag::Divider) {
      divider_ = std::clamp(mouse.x / w, 0.05, 0.95);
    } else if (drag_ == Drag::Pan) {
      view_.pan.x += io.MouseDelta.x;
      view_.pan.y += io.MouseDelta.y;
      view_ = lf::keep_in_view(view_, scene_size(), {w, h}, 32);
      fit_mode_ = false;
    }
  }
  if (ImGui::IsItemDeactivated()) {
    // A click without a drag in an all-in-focus tab toggles its depth map (thesis 4.2.1).
    if (!dragged_ && drag_ == Drag::Pan && is_all_in_focus(hover_.tab)) show_depth_ = !show_depth_;
    drag_ = Drag::None;
  }
  if (split && (std::abs(mouse.x - divider_x) <= kDividerGrab || drag_ == Drag::Divider) &&
      (ImGui::IsItemHovered() || drag_ == Drag::Divider))
    ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeEW);
}

}  // namespace lfapp
