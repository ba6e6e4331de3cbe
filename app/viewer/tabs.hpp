#pragma once
// The viewer's centre tabs: the raw lenslet image, one per algorithm, and the
// disparity (depth) map.
#include <string>
#include <vector>

#include "lfview/render/param_table.hpp"

namespace lfapp {

enum class Tab { LightField, AV, SSP, SSPB, DM, DB, Depth };
constexpr int kTabCount = 7;

const char* tab_label(Tab t);  // "Light field", "SSPB", "Depth"
const char* tab_key(Tab t);    // "lightfield", "sspb", "depth": for options and scripts
// Throws lf::InputError naming the valid keys.
Tab parse_tab(const std::string& key);

inline bool renders_image(Tab t) {
  return t != Tab::LightField;
}
inline bool is_algorithm(Tab t) {
  return t != Tab::LightField && t != Tab::Depth;
}
// DM and DB: the all-in-focus tabs, where a click toggles the depth map.
inline bool is_all_in_focus(Tab t) {
  return t == Tab::DM || t == Tab::DB;
}
// The algorithm whose parameters the tab edits (Depth: the estimator's, as DM).
lf::Algorithm tab_algorithm(Tab t);
// The parameters the tab has, in the table's order: the rows of
// lf::param_table() for its algorithm that the viewer shows.
std::vector<const lf::ParamDef*> tab_params(Tab t);
// The parameter names the right-hand panel has a control for (param_panel.cpp).
const std::vector<std::string>& panel_controls();

}  // namespace lfapp
