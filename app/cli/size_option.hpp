#pragma once
// The one parser of --size WxH (view, shot, vote): whole pixels, each side in
// its command's range, one message.
#include <string>

namespace lfapp {

struct SizeLimits {
  int min_w, min_h, max_w = 8192, max_h = 8192;
};

// Throws lf::InputError "--size TEXT: expected WxH, W 320..8192 and H 240..8192 pixels (e.g.
// EXAMPLE)".
void parse_size(const std::string& text, const SizeLimits& limits, int& w, int& h,
                const char* example);

}  // namespace lfapp
