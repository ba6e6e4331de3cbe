#pragma once
// The one table of key names, read by the viewer's scripts (`key NAME` of
// shot/view --do) and the voting kiosk's (`key NAME...` of vote --script).
// Names are case-insensitive ("Escape" and "escape" are one key) and take
// modifiers joined with '+' ("Ctrl+S", "ctrl+shift+q"). Key codes are GLFW's,
// as in the window.
#include <optional>
#include <string>

namespace lfgl {

struct KeyChord {
  int key = 0;  // GLFW key code
  bool ctrl = false, shift = false, alt = false;
};

// "Enter", "escape", "Ctrl+Shift+Q", "F11", "5", "a", "plus", "[" -> the chord;
// nullopt when a name or modifier is unknown.
std::optional<KeyChord> parse_key_chord(const std::string& name);

// The valid names, for messages.
inline constexpr const char* kKeyNames =
    "a-z, 0-9, F1-F12, Enter, KPEnter, Escape, Space, Tab, Left, Right, Up, Down, Plus, Minus, "
    "[, ], each with Ctrl+, Shift+ or Alt+ before it";

}  // namespace lfgl
