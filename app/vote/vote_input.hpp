#pragma once
// What a key does in the voting kiosk (the same table for the window and for
// scripted headless sessions): 1-7 pick a level of the scale (1 = -3 Much
// Worse ... 7 = +3 Much Better), Left/Right move along it, Enter starts, votes
// or retries. Leaving needs the chord Ctrl+Shift+Q; Esc alone does nothing.
#include <string>

#include "lfview/study/kiosk.hpp"

namespace lfapp::vote {

enum class Action { None, Start, Select, Nudge, Vote, Retry, Quit };

struct Command {
  Action action = Action::None;
  int value = 0;  // Select: the score; Nudge: -1 or +1
};

struct KeyPress {
  int key = 0;  // GLFW key code
  bool ctrl = false, shift = false, alt = false;
};

// The command a key press means in `state` (None when it means nothing).
Command command_for_key(const KeyPress& press, lf::KioskState state);
// Applies a command to the kiosk; returns whether anything changed. Quit is
// the caller's business and returns false here.
bool apply(lf::Kiosk& kiosk, const Command& command);

// "Enter", "Left", "5", "Ctrl+Shift+Q" -> a key press; false if unknown.
bool parse_key(const std::string& name, KeyPress& press);

inline constexpr const char* kQuitChord = "Ctrl+Shift+Q";

}  // namespace lfapp::vote
