#include "cli/viewer_options.hpp"

#include <fstream>
#include <sstream>

#include "cli/light_field_options.hpp"
#include "cli/number_options.hpp"
#include "lfview/util/error.hpp"
#include "lfview/util/paths.hpp"

namespace lfapp {

void add_viewer_options(CLI::App* cmd, ViewerCliOptions& o, bool headless) {
  cmd->add_option(
      "FILE", o.files,
      "Lenslet images to list on the left (PNG, JPEG, BMP, TGA), or 'demo'. Default: the demo.");
  add_camera_options(cmd, o.camera, "the files");
  integer_in(cmd->add_option("--demo-size", o.demo_size,
                             "Size of the demo: MI pixels, rows, columns. Default 37,24,32; the "
                             "thesis's is 74,72,96."),
             3, 4096)
      ->delimiter(',')
      ->expected(3);
  cmd->add_option("--tab", o.tab,
                  "Tab to show: lightfield, av, ssp, sspb, dm, db or depth. Default sspb.");
  add_param_options(cmd, o.params, [](const lf::ParamDef& d) { return d.viewer; });
  cmd->add_option("--grid", o.grid,
                  "Micro-image grid overlay in the light field tab: on or off. Default on.")
      ->check(CLI::IsMember({"on", "off"}));
  cmd->add_option("--compare", o.compare,
                  "Split the view between the tab (A) and this tab (B). Default off.");
  number_in(
      cmd->add_option("--divider", o.divider,
                      "Where the A/B divider sits, 0.05..0.95 of the view width. Default 0.5."),
      {0.05, 0.95});
  cmd->add_option("--depth", o.depth,
                  "Show the depth map in the DM and DB tabs: on or off. Default off.")
      ->check(CLI::IsMember({"on", "off"}));
  cmd->add_option("--fullscreen", o.fullscreen,
                  "Start in full screen (only the view): on or off. Default off.")
      ->check(CLI::IsMember({"on", "off"}));
  number_in(
      cmd->add_option("--zoom", o.zoom,
                      "Zoom in screen pixels per image pixel of the tab, 1/64..64. Default: fit."),
      {1.0 / 64, 64});
  number_in(cmd->add_option("--pan", o.pan,
                            "Pan the view by DX,DY screen pixels after the zoom. Default 0,0."),
            {-1e6, 1e6})
      ->delimiter(',')
      ->expected(2);
  if (headless)
    number_in(cmd->add_option(
                  "--hover", o.hover,
                  "Put the mouse at X,Y (window pixels), as for the status bar. Default: none."),
              {-1e6, 1e6})
        ->delimiter(',')
        ->expected(2);
  cmd->add_option("--script", o.script_file,
                  "Run the commands in this file after the options (see README).");
  cmd->add_option("--do", o.script_text, "Run these commands, separated by ';', after --script.");
}

std::vector<lf::LightFieldSource> viewer_sources(const ViewerCliOptions& o) {
  std::vector<std::string> files = o.files.empty() ? std::vector<std::string>{"demo"} : o.files;
  std::vector<lf::LightFieldSource> out;
  for (const std::string& f : files) {
    lf::LightFieldSource s = light_field_source(o.camera);
    s.path = f;
    if (f != "demo") {
      lf::require_input_file("FILE", f);
      lf::source_camera(s);  // a missing pitch or a bad value fails before the window opens
    } else {
      lf::source_camera(s);  // bad values are errors, though the demo keeps only --flip
      s.camera_file.clear(), s.pitch.clear(), s.origin.clear();
      if (o.demo_size.size() == 3) {
        for (int v : o.demo_size)
          if (v < 3 || v > 4096)
            throw lf::InputError("--demo-size: each of MI, rows and columns must be 3..4096");
        s.demo_size = lf::DemoSize{o.demo_size[0], o.demo_size[1], o.demo_size[2]};
      }
    }
    out.push_back(s);
  }
  return out;
}

std::vector<ScriptCommand> viewer_script(const ViewerCliOptions& o) {
  std::ostringstream s;
  s << "select 0\n";
  if (!o.tab.empty()) s << "tab " << o.tab << "\n";
  for (const auto& [name, value] : given_params(o.params))
    s << "set " << name << " " << value << "\n";
  if (!o.grid.empty()) s << "grid " << o.grid << "\n";
  if (!o.compare.empty()) s << "compare " << o.compare << " " << o.divider << "\n";
  if (!o.depth.empty()) s << "depth " << o.depth << "\n";
  if (!o.fullscreen.empty()) s << "fullscreen " << o.fullscreen << "\n";
  if (o.zoom != 0) s << "zoom " << o.zoom << "\n";
  if (o.pan.size() == 2) s << "pan " << o.pan[0] << " " << o.pan[1] << "\n";
  if (o.hover.size() == 2) s << "hover " << o.hover[0] << " " << o.hover[1] << "\n";
  std::vector<ScriptCommand> commands = parse_script(s.str(), "options");
  if (!o.script_file.empty()) {
    lf::require_input_file("--script", o.script_file);
    std::ifstream in(o.script_file);
    if (!in) throw lf::InputError("--script " + o.script_file + ": cannot read the file");
    std::stringstream text;
    text << in.rdbuf();
    auto more = parse_script(text.str(), o.script_file);
    commands.insert(commands.end(), more.begin(), more.end());
  }
  if (!o.script_text.empty()) {
    auto more = parse_script(o.script_text, "--do");
    commands.insert(commands.end(), more.begin(), more.end());
  }
  return commands;
}

}  // namespace lfapp
