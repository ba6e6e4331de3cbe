#pragma once
// What a key does in the voting kiosk (the same table for the window and for
// scripted headless sessions): 1-7 pick a level of the scale (1 = -3 Much
// Worse ... 7 = +3 Much Better), Left/Right move along it, Enter starts, votes
// or retries. Leaving needs the chord Ctrl+Shift+Q; Esc alone does nothing.
#include "gl/key_names.hpp"
#include "lfview/study/kiosk.hpp"

namespace lfapp::vote {

enum class Action { None, Start, Select, Nudge, Vote, Retry, Quit };

struct Command {
  Action action = Action::None;
  int value = 0;  // Select: the score; Nudge: -1 or +1
};

// Key names are the one table of gl/key_names.hpp.
using KeyPress = lfgl::KeyChord;

// The command a key press means in `state` (None when it means nothing).
Command command_for_key(const KeyPress& press, lf::KioskState state);
// Applies a command to the kiosk; returns whether anything changed. Quit is
// the caller's business and returns false here.
bool apply(lf::Kiosk& kiosk, const Command& command);

inline constexpr const char* kQuitChord = "Ctrl+Shift+Q";

}  // namespace lfapp::vote
