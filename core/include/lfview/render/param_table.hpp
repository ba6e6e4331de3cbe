#pragma once
// One row per rendering parameter (the f3d style): its name, JSON key, the
// algorithms it applies to, default, valid range, help text and the one check
// with its one message. The CLI options (render, depth, view, shot), the
// viewer's `set` command and sliders, sidecars and plan files are generated
// from or validated by this table; tests/render/test_param_table.cpp fails
// when a parameter is added in one place and forgotten in another.
// The camera (pitch, origin, flip) is not here: it belongs to the light field
// (lfview/render/camera.hpp).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "lfview/render/algorithms.hpp"

namespace lf {

struct ParamDef {
  std::string name;                   // --NAME on the command line and `set NAME` in viewer scripts
  std::string json_key;               // in plans and sidecars
  std::vector<Algorithm> algorithms;  // those it applies to
  bool estimator = false;             // a disparity-estimation parameter (lfview depth has it too)
  bool viewer = true;                 // the viewer has a control for it
  std::string value_name;             // in --help: "N", "R,C", "S or SX,SY"
  std::string default_text;
  std::string help;  // what it is and its valid range, without the default

  // Checks `text` and stores it in `s`; throws InputError "WHAT TEXT: message".
  void (*read)(RenderSettings& s, const std::string& text, const std::string& what) = nullptr;
  // The value as JSON (sidecars, session parameters); `grid` resolves "auto".
  nlohmann::json (*write)(const RenderSettings& s, const LensletGrid& grid) = nullptr;

  bool applies_to(Algorithm a) const;
  // "--ps applies to ssp and sspb only, not av" (with `what` for "--ps").
  std::string not_applicable(Algorithm a, const std::string& what) const;
  // The --help line: help text and "Default D."
  std::string help_line() const;
};

const std::vector<ParamDef>& param_table();

// An old spelling still read (plans, sidecars, scripts, options) and what it now is.
struct OldSpelling {
  std::string old_name;  // "sigma-x", "sigma_x"
  std::string name;      // the parameter it sets: "sigma"
  std::string note;      // "deprecated: use sigma X,Y"
  // Stores the old form's value (sigma-x sets only the x sigma).
  void (*read)(RenderSettings& s, const std::string& text, const std::string& what) = nullptr;
};
const std::vector<OldSpelling>& old_spellings();

// The row for a name or JSON key; null when unknown. An old spelling gives
// its row through `old` (non-null then) instead.
const ParamDef* find_param(const std::string& name_or_key, const OldSpelling** old = nullptr);

// Throws InputError unless `def` applies to `a`.
void require_applies(const ParamDef& def, Algorithm a, const std::string& what);

// A JSON value as the text `read` takes: 9 -> "9", 9.5 -> "9.5", [8, 4] ->
// "8,4", "auto" -> "auto"; anything else throws InputError naming `what`.
std::string json_param_text(const nlohmann::json& value, const std::string& what);

// "av, ssp" for a list of algorithms.
std::string algorithm_list(const std::vector<Algorithm>& algorithms);

}  // namespace lf
