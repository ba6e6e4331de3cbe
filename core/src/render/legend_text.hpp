#pragma once
// Text and boxes for legends in pictures the core computes (the depth
// picture's K scale): DejaVu Sans rasterised by stb_truetype, anti-aliased.
#include <cstdint>
#include <string>

#include "lfview/image/image.hpp"

namespace lf::detail {

struct Rgb8 {
  uint8_t r, g, b;
};

// Width in pixels of `text` set at `pixel_height` (the font's ascent to descent).
// Throws std::runtime_error when the font file is missing (fonts-dejavu-core).
int text_width(const std::string& text, int pixel_height);
constexpr int text_height(int pixel_height) {
  return pixel_height;
}

// Draws `text` with its line box's top-left at (x, y) into an 8-bit RGB
// image, blended by the glyphs' coverage and clipped to the image.
void draw_text(Image& image, int x, int y, const std::string& text, int pixel_height, Rgb8 colour);

// Fills a rectangle, clipped to the image.
void fill_rect(Image& image, int x, int y, int w, int h, Rgb8 colour);

}  // namespace lf::detail
