#pragma once
// The one place that knows where lfview's font is: DejaVu Sans from Debian's
// fonts-dejavu-core (scripts/setup.sh), used by the kiosk (ImGui) and by the
// legends the core draws into pictures (stb_truetype).
#include <string>

namespace lf {

inline constexpr const char* kDejaVuSansPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

// The font file's path when it is there, else "".
std::string dejavu_sans_path();

}  // namespace lf
