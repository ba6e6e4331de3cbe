#pragma once
// A tiny built-in 3x5 bitmap font (digits, '-', '.', 'K', '='), enough to
// label legends in pictures the core computes, with no font files.
#include <cstdint>
#include <string>

#include "lfview/image/image.hpp"

namespace lf::detail {

struct Rgb8 {
  uint8_t r, g, b;
};

// Width in pixels of `text` drawn at `scale` (each glyph 3 wide, 1 apart).
int text_width(const std::string& text, int scale);
constexpr int text_height(int scale) {
  return 5 * scale;
}

// Draws `text` with its top-left at (x, y) into an 8-bit RGB image, clipped.
void draw_text(Image& image, int x, int y, const std::string& text, int scale, Rgb8 colour);

// Fills a rectangle, clipped to the image.
void fill_rect(Image& image, int x, int y, int w, int h, Rgb8 colour);

}  // namespace lf::detail
