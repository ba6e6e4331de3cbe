#include "vote/vote_script.hpp"

#include <cerrno>
#include <charconv>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>

#include "lfview/util/error.hpp"

namespace lfapp::vote {
namespace {

bool to_int(const std::string& s, int64_t& v) {
  const char* b = s.data() + (!s.empty() && s[0] == '+' ? 1 : 0);
  auto [p, ec] = std::from_chars(b, s.data() + s.size(), v);
  return !s.empty() && ec == std::errc() && p == s.data() + s.size();
}

}  // namespace

std::vector<ScriptStep> parse_script(const std::string& text, const std::string& source) {
  std::vector<ScriptStep> steps;
  std::istringstream in(text);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (const size_t hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::istringstream words(line);
    std::string cmd;
    if (!(words >> cmd)) continue;
    std::vector<std::string> args;
    for (std::string w; words >> w;) args.push_back(w);
    auto fail = [&](const std::string& why) -> void {
      throw lf::InputError(source + ":" + std::to_string(n) + ": " + why);
    };
    auto one_arg = [&](const char* what) {
      if (args.size() != 1) fail("'" + cmd + "' takes one argument: " + what);
      return args[0];
    };
    ScriptStep s{ScriptStep::Kind::Pause, n, {}, {}, 0};
    if (cmd == "key") {
      s.kind = ScriptStep::Kind::Key;
      if (args.empty()) fail("'key' needs at least one key name");
      for (const auto& a : args) {
        const std::optional<KeyPress> p = lfgl::parse_key_chord(a);
        if (!p) fail("unknown key '" + a + "' (valid: " + lfgl::kKeyNames + ")");
        s.keys.push_back(*p);
      }
    } else if (cmd == "click") {
      s.kind = ScriptStep::Kind::Click;
      s.text = one_arg("start, vote, retry, continue or score:N");
      int64_t v = 0;
      const bool ok =
          s.text == "start" || s.text == "vote" || s.text == "retry" || s.text == "continue" ||
          (s.text.rfind("score:", 0) == 0 && to_int(s.text.substr(6), v) && v >= -3 && v <= 3);
      if (!ok)
        fail("cannot click '" + s.text +
             "' (valid: start, vote, retry, continue, score:-3 .. score:3)");
    } else if (cmd == "vote") {
      s.kind = ScriptStep::Kind::Vote;
      if (!to_int(one_arg("a score in -3..3"), s.number) || s.number < -3 || s.number > 3)
        fail("'vote " + args[0] + "': the score must be an integer in -3..3");
    } else if (cmd == "wait") {
      s.kind = ScriptStep::Kind::Wait;
      if (!to_int(one_arg("milliseconds"), s.number) || s.number < 0 || s.number > 86400000)
        fail("'wait " + args[0] + "': expected milliseconds, 0..86400000");
    } else if (cmd == "shot") {
      s.kind = ScriptStep::Kind::Shot;
      s.text = one_arg("a PNG file");
    } else if (cmd == "pause") {
      if (!args.empty()) fail("'pause' takes no argument");
    } else if (cmd == "fsize-limit") {
      s.kind = ScriptStep::Kind::FsizeLimit;
      const std::string a = one_arg("bytes or none");
      if (a == "none")
        s.number = -1;
      else if (!to_int(a, s.number) || s.number < 0)
        fail("'fsize-limit " + a + "': expected a number of bytes or 'none'");
    } else if (cmd == "fail-writes") {
      s.kind = ScriptStep::Kind::FailWrites;
      const std::string a = one_arg("a count or always");
      if (a == "always")
        s.number = -1;
      else if (!to_int(a, s.number) || s.number < 0)
        fail("'fail-writes " + a + "': expected a number of writes or 'always'");
    } else {
      fail("unknown command '" + cmd +
           "' (valid: key, click, vote, wait, shot, pause, fsize-limit, fail-writes)");
    }
    steps.push_back(std::move(s));
  }
  return steps;
}

ssize_t ScriptedFaults::write(int fd, const void* data, size_t size) {
  if (failures_left == 0) return lf::FileSystemCalls::write(fd, data, size);
  if (failures_left > 0) --failures_left;
  errno = ENOSPC;
  return -1;
}

std::vector<ScriptStep> load_script(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw lf::InputError("cannot open script '" + path + "': " + std::strerror(errno));
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_script(ss.str(), path);
}

}  // namespace lfapp::vote
