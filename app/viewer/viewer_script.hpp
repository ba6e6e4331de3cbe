#pragma once
// Scripts that drive the viewer the way a user would, for `lfview shot`, the
// windowed smoke test and measurements. One command per line (or separated by
// ';'), '#' starts a comment:
//   open PATH [PITCH]    select N        tab NAME        set PARAM VALUE
//   grid on|off          compare TAB|off [DIVIDER]        depth on|off
//   fullscreen on|off    fit             zoom Z          pan DX DY
//   hover X Y            wheel N         drag DX DY      click
//   key NAME             frames N        wait            save PATH
//   time-change PARAM VALUE              quit
// Every command first waits until loading and rendering are done, so a script
// gives the same pictures on every run. Input commands (hover, wheel, drag,
// click, key) act through ImGui's input like a mouse and keyboard; key names
// are the kiosk's too (gl/key_names.hpp: F11, Escape, Ctrl+S, any case).
#include <functional>
#include <string>
#include <vector>

#include "gl/imgui_driver.hpp"
#include "viewer/viewer.hpp"

namespace lfapp {

struct ScriptCommand {
  std::vector<std::string> words;
  int line = 0;
};

// Parses script text; throws lf::InputError naming the line of an unknown command.
std::vector<ScriptCommand> parse_script(const std::string& text, const std::string& origin);

class ScriptRunner {
 public:
  // `headless`: input commands are allowed (a window takes the real mouse).
  ScriptRunner(std::vector<ScriptCommand> commands, bool headless);

  // Before each frame: runs commands until one needs frames to pass, and
  // returns the input for the next frame. Throws lf::InputError on bad values.
  lfgl::HeadlessInput before_frame(Viewer& viewer);
  bool done() const {
    return next_ >= commands_.size() && frames_left_ == 0 && script_input_.empty();
  }
  bool quit() const { return quit_; }
  // What the last command printed (time-change), for the caller to show.
  std::function<void(const std::string&)> print;

 private:
  bool execute(Viewer& viewer, const ScriptCommand& c);  // false: wait and retry next frame
  std::vector<ScriptCommand> commands_;
  size_t next_ = 0;
  bool headless_;
  bool quit_ = false;
  int frames_left_ = 0;
  std::vector<lfgl::HeadlessInput> script_input_;  // queued frames of input
  float mouse_x_ = -1e6f, mouse_y_ = -1e6f;
  struct TimeChange {
    bool active = false;
    std::string what;
  } time_change_;
};

}  // namespace lfapp
