#pragma once
// The kiosk's look: mid-gray everywhere (spec voting.md), dark text, large
// type for reading from a chair. Needs a current ImGui context.
#include <cstdint>

struct ImFont;

namespace lfapp::vote {

// The background of every screen and the whole interstitial: sRGB 128.
inline constexpr uint8_t kMidGray = 128;

struct KioskFonts {
  ImFont* small = nullptr;
  ImFont* body = nullptr;
  ImFont* large = nullptr;
};

// Adds DejaVu Sans (fonts-dejavu-core) at sizes for a screen `screen_height`
// pixels high, or ImGui's built-in font at those sizes when the file is
// missing, and rebuilds the font texture if the renderer already made one.
KioskFonts load_kiosk_fonts(int screen_height);

// Colours and spacing for the kiosk screens.
void apply_kiosk_style(float scale);

}  // namespace lfapp::vote
