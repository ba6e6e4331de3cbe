// Scenes written out as JSON: every field, so that scene_from_json gives
// the same scene back (the sidecar of `lfview synth`).
#include "lfview/render/camera.hpp"
#include "lfview/synth/scene_json.hpp"

namespace lf::synth {
namespace {

using nlohmann::json;

std::string shape_name(ShapeKind k) {
  return k == ShapeKind::Rect ? "rect" : k == ShapeKind::Disc ? "disc" : "silhouette";
}

}  // namespace

json scene_to_json(const Scene& s) {
  json j;
  j["mi"] = s.grid.pitch_x == s.grid.pitch_y ? json(s.grid.pitch_x)
                                             : json::array({s.grid.pitch_x, s.grid.pitch_y});
  j["offset"] = {s.grid.origin_x, s.grid.origin_y};
  if (s.grid.hexagonal()) {
    j["mi"] = json::array({s.grid.pitch_x, s.grid.pitch_y});
    j["layout"] = layout_word(s.grid.layout);
    j["stagger"] = stagger_word(s.grid.stagger);
    j["shifted"] = s.grid.shift_odd ? "odd" : "even";
  }
  if (s.grid.rotation != 0) j["rotation"] = s.grid.rotation;
  if (s.grid.lens_types == 3) j["lens_types"] = s.grid.first_types;
  j["grid"] = {s.rows, s.cols};
  j["channels"] = s.channels;
  j["bits"] = s.bits;
  j["flip"] = s.flip;
  j["seed"] = s.seed;
  j["noise"] = s.noise;
  j["vignetting"] = s.vignetting;
  j["dead"] = json::array();
  for (const auto& [i, k] : s.dead) j["dead"].push_back({i, k});
  j["layers"] = json::array();
  for (const Layer& L : s.layers) {
    json l;
    if (L.slanted) {
      l["patch_left"] = L.patch_left;
      l["patch_right"] = L.patch_right;
    } else {
      l["patch"] = L.patch;
    }
    l["texture"] = {{"kind", texture_kind_name(L.texture.kind)},
                    {"seed", L.texture.seed},
                    {"max_frequency", L.texture.max_frequency},
                    {"tint", {L.texture.tint[0], L.texture.tint[1], L.texture.tint[2]}}};
    if (!L.mask.empty()) {
      l["mask"] = json::array();
      for (const Shape& sh : L.mask) {
        json m{{"shape", shape_name(sh.kind)}};
        if (sh.kind == ShapeKind::Rect)
          m.update({{"x0", sh.x0}, {"y0", sh.y0}, {"x1", sh.x1}, {"y1", sh.y1}});
        if (sh.kind == ShapeKind::Disc) m.update({{"cx", sh.cx}, {"cy", sh.cy}, {"r", sh.r}});
        if (sh.kind == ShapeKind::Silhouette)
          m.update({{"cx", sh.cx}, {"top", sh.top}, {"height", sh.height}});
        l["mask"].push_back(m);
      }
    }
    if (L.invert) l["invert"] = true;
    l["edge"] = L.edge == Edge::Hard ? "hard" : "soft";
    j["layers"].push_back(l);
  }
  return j;
}

}  // namespace lf::synth
