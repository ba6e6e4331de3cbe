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
  cmd->add_option(
      "--mi", o.mi,
      "Micro-image pitch of the files in pixels, P or PxQ (74.5x74.47). Required for files.");
  cmd->add_option("--offset", o.offset, "Grid origin X,Y in pixels for the files. Default 0,0.")
      ->delimiter(',')
      ->expected(2);
  integer_in(cmd->add_option("--demo-size", o.demo_size,
                             "Size of the demo: MI pixels, rows, columns. Default 37,24,32; the "
                             "thesis's is 74,72,96."),
             3, 4096)
      ->delimiter(',')
      ->expected(3);
  integer_in(cmd->add_option("--max-pixels", o.max_pixels,
                             "Refuse images with more pixels than this. Default 2^28."),
             1, 1000000000000);
  cmd->add_option("--tab", o.tab,
                  "Tab to show: lightfield, av, ssp, sspb, dm, db or depth. Default sspb.");
  integer_in(
      cmd->add_option("--pov", o.pov,
                      "Point of view R,C of the tab: offsets from the MI centre. Default 0,0."),
      -kMaxPixelSize, kMaxPixelSize)
      ->delimiter(',')
      ->expected(2);
  cmd->add_flag("--flip", o.flip, "Rotate every patch of the tab by 180 degrees. Default off.");
  cmd->add_option("--ps", o.ps,
                  "Patch size PS of the tab (SSP, SSPB). Default the largest odd size <= MI/5.");
  cmd->add_option("--ws", o.ws,
                  "SSPB window size WS, odd, or 'auto' (PS x 1.5, eq. 31). Default auto.");
  cmd->add_option("--sigma", o.sigma,
                  "Gaussian sigma of the blending, both axes (SSPB, DB). Default 8.");
  cmd->add_option("--sigma-x", o.sigma_x, "Horizontal sigma (SSPB, DB). Default 8.");
  cmd->add_option("--sigma-y", o.sigma_y, "Vertical sigma (SSPB, DB). Default 8.");
  cmd->add_option("--block", o.block,
                  "Disparity block size, odd (DM, DB, depth). Default largest odd <= 3 MI/8.");
  cmd->add_option("--alpha", o.alpha,
                  "Disparity regularisation alpha >= 0 (DM, DB, depth). Default 0.0625.");
  cmd->add_option("--wsp", o.wsp, "DB window size percentage, a factor >= 1. Default 2.");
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

std::vector<LightFieldSource> viewer_sources(const ViewerCliOptions& o) {
  if (!o.mi.empty()) {  // checked here, not first where a file loads in the viewer
    double px = 0, py = 0;
    parse_pitch(o.mi, px, py);
  }
  std::vector<std::string> files = o.files.empty() ? std::vector<std::string>{"demo"} : o.files;
  std::vector<LightFieldSource> out;
  for (const std::string& f : files) {
    LightFieldSource s;
    s.path = f;
    s.max_pixels = o.max_pixels;
    if (f != "demo") {
      lf::require_input_file("FILE", f);
      if (o.mi.empty())
        throw lf::InputError("--mi is required for '" + f +
                             "': the micro-image pitch in pixels (P or PxQ)");
      s.pitch = o.mi;
      if (o.offset.size() == 2) s.origin_x = o.offset[0], s.origin_y = o.offset[1];
    } else if (o.demo_size.size() == 3) {
      for (int v : o.demo_size)
        if (v < 3 || v > 4096)
          throw lf::InputError("--demo-size: each of MI, rows and columns must be 3..4096");
      s.demo_size = lf::DemoSize{o.demo_size[0], o.demo_size[1], o.demo_size[2]};
    }
    out.push_back(s);
  }
  return out;
}

std::vector<ScriptCommand> viewer_script(const ViewerCliOptions& o) {
  std::ostringstream s;
  s << "select 0\n";
  if (!o.tab.empty()) s << "tab " << o.tab << "\n";
  if (o.pov.size() == 2) s << "set pov " << o.pov[0] << "," << o.pov[1] << "\n";
  if (o.flip) s << "set flip on\n";
  for (auto [name, value] : {std::pair{"ps", &o.ps},
                             {"ws", &o.ws},
                             {"sigma", &o.sigma},
                             {"sigma-x", &o.sigma_x},
                             {"sigma-y", &o.sigma_y},
                             {"block", &o.block},
                             {"alpha", &o.alpha},
                             {"wsp", &o.wsp}})
    if (!value->empty()) s << "set " << name << " " << *value << "\n";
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
