#pragma once
// The options `lfview view` and `lfview shot` share: the light fields to open
// and the state to start in. They become a script (viewer/viewer_script.hpp)
// that runs before any --script file, so options and scripts mean the same.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "cli/light_field_options.hpp"
#include "cli/param_options.hpp"
#include "viewer/viewer_script.hpp"

namespace lfapp {

struct ViewerCliOptions {
  std::vector<std::string> files;  // default: the demo
  LightFieldOptions camera;        // for every file (over each one's camera file)
  std::vector<int> demo_size;      // MI,ROWS,COLS
  std::string tab, grid, compare, fullscreen, depth;
  ParamOptions params;  // of the first tab, from the parameter table
  double divider = 0.5;
  double zoom = 0;
  std::vector<double> pan, hover;
  std::string script_file, script_text;
};

// Adds the options to a command; `headless` adds --hover (a window has a mouse).
void add_viewer_options(CLI::App* cmd, ViewerCliOptions& o, bool headless);

// The script the options stand for, followed by the --script file and --do text.
std::vector<ScriptCommand> viewer_script(const ViewerCliOptions& o);

// Light field sources for the files (the demo when none is given).
std::vector<lf::LightFieldSource> viewer_sources(const ViewerCliOptions& o);

}  // namespace lfapp
