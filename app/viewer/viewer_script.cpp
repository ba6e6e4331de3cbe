#include "viewer/viewer_script.hpp"

#include <cstdio>
#include <cstdlib>
#include <map>
#include <optional>
#include <sstream>

#include "gl/key_names.hpp"
#include "lfview/util/error.hpp"

namespace lfapp {
namespace {

// Words each command takes: {min, max}.
const std::map<std::string, std::pair<int, int>>& arity() {
  static const std::map<std::string, std::pair<int, int>> a = {
      {"open", {1, 4}},  {"camera", {1, 2}},     {"open-field", {2, 2}},  {"select", {1, 1}},
      {"tab", {1, 1}},   {"set", {2, 2}},        {"grid", {1, 1}},        {"compare", {1, 2}},
      {"depth", {1, 1}}, {"confidence", {1, 1}}, {"fullscreen", {1, 1}},  {"fit", {0, 0}},
      {"zoom", {1, 1}},  {"pan", {2, 2}},        {"hover", {2, 2}},       {"wheel", {1, 1}},
      {"drag", {2, 2}},  {"click", {0, 0}},      {"key", {1, 1}},         {"frames", {1, 1}},
      {"wait", {0, 0}},  {"save", {1, 1}},       {"time-change", {2, 2}}, {"quit", {0, 0}}};
  return a;
}

bool on_off(const ScriptCommand& c) {
  const std::string& v = c.words[1];
  if (v == "on") return true;
  if (v == "off") return false;
  throw lf::InputError("script line " + std::to_string(c.line) + ": " + c.words[0] + " '" + v +
                       "': expected on or off");
}

double number(const ScriptCommand& c, size_t i) {
  char* end = nullptr;
  const double v = std::strtod(c.words[i].c_str(), &end);
  if (*end || c.words[i].empty())
    throw lf::InputError("script line " + std::to_string(c.line) + ": " + c.words[0] + " '" +
                         c.words[i] + "': expected a number");
  return v;
}

lfgl::KeyChord key_chord(const ScriptCommand& c, const std::string& name) {
  const std::optional<lfgl::KeyChord> chord = lfgl::parse_key_chord(name);
  if (!chord)
    throw lf::InputError("script line " + std::to_string(c.line) + ": key '" + name + "': valid " +
                         lfgl::kKeyNames);
  return *chord;
}

}  // namespace

std::vector<ScriptCommand> parse_script(const std::string& text, const std::string& origin) {
  std::vector<ScriptCommand> out;
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    line = line.substr(0, line.find('#'));
    std::istringstream parts(line);
    std::string piece;
    while (std::getline(parts, piece, ';')) {
      std::istringstream words(piece);
      ScriptCommand c{{}, n};
      for (std::string w; words >> w;) c.words.push_back(w);
      if (c.words.empty()) continue;
      auto it = arity().find(c.words[0]);
      const int args = int(c.words.size()) - 1;
      if (it == arity().end())
        throw lf::InputError(origin + " line " + std::to_string(n) + ": unknown command '" +
                             c.words[0] + "'");
      if (args < it->second.first || args > it->second.second)
        throw lf::InputError(origin + " line " + std::to_string(n) + ": '" + c.words[0] +
                             "' takes " + std::to_string(it->second.first) +
                             (it->second.second > it->second.first
                                  ? " to " + std::to_string(it->second.second)
                                  : "") +
                             " values, got " + std::to_string(args));
      out.push_back(std::move(c));
    }
  }
  return out;
}

ScriptRunner::ScriptRunner(std::vector<ScriptCommand> commands, bool headless)
    : commands_(std::move(commands)), headless_(headless) {}

lfgl::HeadlessInput ScriptRunner::before_frame(Viewer& v) {
  lfgl::HeadlessInput idle;
  idle.mouse_x = mouse_x_;
  idle.mouse_y = mouse_y_;
  if (!script_input_.empty()) {
    lfgl::HeadlessInput in = script_input_.front();
    script_input_.erase(script_input_.begin());
    mouse_x_ = in.mouse_x, mouse_y_ = in.mouse_y;
    return in;
  }
  if (frames_left_ > 0) {
    --frames_left_;
    return idle;
  }
  while (next_ < commands_.size() && frames_left_ == 0 && script_input_.empty()) {
    if (v.busy()) {
      if (headless_) v.wait_for_worker(100);  // no frames while nothing can change
      return idle;
    }
    if (!execute(v, commands_[next_])) return idle;
    ++next_;
    if (quit_) break;
  }
  idle.mouse_x = mouse_x_;
  idle.mouse_y = mouse_y_;
  return idle;
}

bool ScriptRunner::execute(Viewer& v, const ScriptCommand& c) {
  const std::string& cmd = c.words[0];
  auto word = [&](size_t i) { return c.words[i]; };
  const bool input =
      cmd == "hover" || cmd == "wheel" || cmd == "drag" || cmd == "click" || cmd == "key";
  if (input && !headless_)
    throw lf::InputError(
        "script line " + std::to_string(c.line) + ": '" + cmd +
        "' works only in lfview shot; in a window the real mouse and keyboard are used");
  if (cmd == "open") {
    // open PATH [mi=P] [offset=X,Y] [flip=on|off]: the Open panel's fields, then its button.
    v.set_open_field("path", word(1));
    for (size_t i = 2; i < c.words.size(); ++i) {
      const std::string& w = c.words[i];
      const size_t eq = w.find('=');
      if (eq == std::string::npos)
        v.set_open_field("mi", w);  // open PATH PITCH, as before
      else
        v.set_open_field(w.substr(0, eq), w.substr(eq + 1));
    }
    v.open_from_panel();
  } else if (cmd == "open-field") {
    v.set_open_field(word(1), word(2));
  } else if (cmd == "camera") {
    // camera mi P | offset X,Y | rotation DEG | flip on|off | save [PATH] | find
    if (word(1) == "save")
      v.save_camera(c.words.size() > 2 ? word(2) : "");
    else if (word(1) == "find")
      v.find_grid();
    else if (c.words.size() < 3)
      throw lf::InputError(
          "script line " + std::to_string(c.line) + ": camera " + word(1) +
          ": expected a value (camera mi P, offset X,Y, rotation DEG, flip on|off, save "
          "[PATH], find)");
    else
      v.set_camera(word(1), word(2));
  } else if (cmd == "select") {
    v.select(int(number(c, 1)));
  } else if (cmd == "tab") {
    v.set_tab(parse_tab(word(1)));
  } else if (cmd == "set") {
    v.set_param(word(1), word(2));
  } else if (cmd == "grid") {
    v.set_grid(on_off(c));
  } else if (cmd == "compare") {
    if (word(1) == "off") {
      v.set_compare(false, Tab::DB);
    } else {
      v.set_compare(true, parse_tab(word(1)));
      if (c.words.size() > 2) v.set_divider(number(c, 2));
    }
  } else if (cmd == "depth") {
    v.set_show_depth(on_off(c));
  } else if (cmd == "confidence") {
    v.set_show_confidence(on_off(c));
  } else if (cmd == "fullscreen") {
    v.set_fullscreen(on_off(c));
  } else if (cmd == "fit") {
    v.fit();
  } else if (cmd == "zoom") {
    v.zoom_to(number(c, 1));
  } else if (cmd == "pan") {
    v.pan_by(number(c, 1), number(c, 2));
  } else if (cmd == "hover") {
    mouse_x_ = float(number(c, 1));
    mouse_y_ = float(number(c, 2));
  } else if (cmd == "wheel" || cmd == "click" || cmd == "drag") {
    lfgl::HeadlessInput in;
    in.mouse_x = mouse_x_, in.mouse_y = mouse_y_;
    if (cmd == "wheel") {
      in.wheel = float(number(c, 1));
      script_input_.push_back(in);
    } else {
      in.mouse_down[0] = true;
      script_input_.push_back(in);  // press
      if (cmd == "drag") {
        const float dx = float(number(c, 1)), dy = float(number(c, 2));
        for (int k = 1; k <= 4; ++k) {
          in.mouse_x = mouse_x_ + dx * k / 4, in.mouse_y = mouse_y_ + dy * k / 4;
          script_input_.push_back(in);
        }
      }
      in.mouse_down[0] = false;
      script_input_.push_back(in);  // release where the pointer ended
    }
  } else if (cmd == "key") {
    lfgl::HeadlessInput in;
    in.mouse_x = mouse_x_, in.mouse_y = mouse_y_;
    const lfgl::KeyChord chord = key_chord(c, word(1));
    in.keys_down.push_back(chord.key);
    in.ctrl = chord.ctrl, in.shift = chord.shift, in.alt = chord.alt;
    script_input_.push_back(in);
    in.keys_down.clear();
    in.ctrl = in.shift = in.alt = false;
    script_input_.push_back(in);  // released
  } else if (cmd == "frames") {
    frames_left_ = int(number(c, 1));
  } else if (cmd == "wait") {
    // Nothing: every command waits for idle before it runs.
  } else if (cmd == "save") {
    v.save(word(1));
  } else if (cmd == "time-change") {
    if (!time_change_.active) {
      v.set_param(word(1), word(2));
      time_change_ = {true, word(1) + " " + word(2)};
      return false;  // wait for the new frame
    }
    const Viewer::Timing t = v.last_timing();
    char line[256];
    std::snprintf(line, sizeof line,
                  "time-change %s on %s: render %.1f ms, texture %.1f + upload %.1f ms, change to "
                  "frame %.1f ms",
                  time_change_.what.c_str(), tab_label(t.tab), t.render_ms, t.prepare_ms,
                  t.upload_ms, t.change_to_frame_ms);
    if (print) print(line);
    time_change_ = {};
  } else if (cmd == "quit") {
    quit_ = true;
  }
  return true;
}

}  // namespace lfapp
