#pragma once
// Scripted sessions (`lfview vote ... --script FILE`): a headless run whose
// input and clock come from a file, for tests and for checking a session
// before participants come. One command per line, '#' starts a comment:
//
//   key NAME...       press keys in turn: 1-7, Left, Right, Enter, Escape,
//                     Ctrl+Shift+Q, ... (gl/key_names.hpp, any case)
//   click WIDGET      click with the mouse: start, vote, retry, continue, or
//                     score:N (N in -3..3)
//   vote N            select N (-3..3) with its key, then press Enter
//   wait MS           let MS milliseconds pass on the simulated clock
//                     (deadlines on the way are met exactly)
//   shot FILE.png     save the screen as it is now
//   pause             stop here until killed (crash-safety tests)
//   fsize-limit N     limit files this process writes to N bytes
//                     (RLIMIT_FSIZE), so the kernel refuses writes as on a
//                     full disk; `fsize-limit none` lifts it (it also limits
//                     stdout and stderr when they are files)
//   fail-writes N     the votes file's next N write() calls fail with ENOSPC
//                     (an injected failure); `fail-writes always` until
//                     `fail-writes 0`
#include <cstdint>
#include <string>
#include <vector>

#include "lfview/study/votes_file.hpp"
#include "vote/vote_input.hpp"

namespace lfapp::vote {

struct ScriptStep {
  enum class Kind { Key, Click, Vote, Wait, Shot, Pause, FsizeLimit, FailWrites } kind;
  int line = 0;
  std::vector<KeyPress> keys;  // Key
  std::string text;            // Click: widget; Shot: path
  int64_t number =
      0;  // Vote: score; Wait: ms; FsizeLimit: bytes (-1 = none); FailWrites: count (-1 = always)
};

// Throws lf::InputError "FILE:LINE: ..." for an unknown command or argument.
std::vector<ScriptStep> parse_script(const std::string& text, const std::string& source);
std::vector<ScriptStep> load_script(const std::string& path);

// The votes file's system calls with failures a script can switch on.
class ScriptedFaults : public lf::FileSystemCalls {
 public:
  int64_t failures_left = 0;  // -1: every write fails
  ssize_t write(int fd, const void* data, size_t size) override;
};

}  // namespace lfapp::vote
