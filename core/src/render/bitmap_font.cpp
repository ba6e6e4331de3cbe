#include "render/bitmap_font.hpp"

namespace lf::detail {
namespace {

// 15-bit glyph masks, row-major from the top-left, 3 pixels per row.
struct Glyph {
  char c;
  uint16_t bits;
};
constexpr Glyph kGlyphs[] = {
    {'0', 0b111'101'101'101'111}, {'1', 0b010'110'010'010'111}, {'2', 0b111'001'111'100'111},
    {'3', 0b111'001'011'001'111}, {'4', 0b101'101'111'001'001}, {'5', 0b111'100'111'001'111},
    {'6', 0b111'100'111'101'111}, {'7', 0b111'001'001'010'010}, {'8', 0b111'101'111'101'111},
    {'9', 0b111'101'111'001'111}, {'-', 0b000'000'111'000'000}, {'.', 0b000'000'000'000'010},
    {'=', 0b000'111'000'111'000}, {'K', 0b101'101'110'101'101},
};

uint16_t glyph(char c) {
  for (const Glyph& g : kGlyphs)
    if (g.c == c) return g.bits;
  return 0;  // unknown characters are blank
}

void put(Image& image, int x, int y, Rgb8 c) {
  if (x < 0 || y < 0 || x >= image.width() || y >= image.height()) return;
  uint8_t* p = image.data8() + (size_t(y) * image.width() + x) * image.channels();
  p[0] = c.r;
  p[1] = c.g;
  p[2] = c.b;
}

}  // namespace

int text_width(const std::string& text, int scale) {
  return text.empty() ? 0 : int(text.size()) * 4 * scale - scale;
}

void draw_text(Image& image, int x, int y, const std::string& text, int scale, Rgb8 colour) {
  for (size_t k = 0; k < text.size(); ++k) {
    const uint16_t g = glyph(text[k]);
    const int gx = x + int(k) * 4 * scale;
    for (int r = 0; r < 5; ++r)
      for (int c = 0; c < 3; ++c)
        if (g & (1u << (14 - (r * 3 + c))))
          fill_rect(image, gx + c * scale, y + r * scale, scale, scale, colour);
  }
}

void fill_rect(Image& image, int x, int y, int w, int h, Rgb8 colour) {
  for (int yy = y; yy < y + h; ++yy)
    for (int xx = x; xx < x + w; ++xx) put(image, xx, yy, colour);
}

}  // namespace lf::detail
