#include "render/legend_text.hpp"

#include <stb/stb_truetype.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <vector>

#include "lfview/util/font_file.hpp"

namespace lf::detail {
namespace {

// The font file and stb_truetype's view of it, loaded once per process.
struct Font {
  std::vector<unsigned char> bytes;
  stbtt_fontinfo info{};
  Font() {
    const std::string path = dejavu_sans_path();
    if (path.empty())
      throw std::runtime_error(std::string("the legend font ") + kDejaVuSansPath +
                               " is missing (apt-get install fonts-dejavu-core)");
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
    if (bytes.empty() ||
        !stbtt_InitFont(&info, bytes.data(), stbtt_GetFontOffsetForIndex(bytes.data(), 0)))
      throw std::runtime_error(path + " is not a TrueType font stb_truetype can read");
  }
};

const Font& font() {
  static const Font f;
  return f;
}

// Where each character's pen position lands (advance widths and kerning, in
// pixels), plus the end of the last advance.
std::vector<float> pen_positions(const stbtt_fontinfo& info, const std::string& text, float scale) {
  std::vector<float> x(text.size() + 1, 0.f);
  for (size_t k = 0; k < text.size(); ++k) {
    int advance = 0, bearing = 0;
    stbtt_GetCodepointHMetrics(&info, (unsigned char)text[k], &advance, &bearing);
    float step = advance * scale;
    if (k + 1 < text.size())
      step += scale * stbtt_GetCodepointKernAdvance(&info, (unsigned char)text[k],
                                                    (unsigned char)text[k + 1]);
    x[k + 1] = x[k] + step;
  }
  return x;
}

float scale_for(const stbtt_fontinfo& info, int pixel_height) {
  return stbtt_ScaleForPixelHeight(&info, float(pixel_height));
}

void blend(Image& image, int x, int y, Rgb8 c, int coverage) {
  if (x < 0 || y < 0 || x >= image.width() || y >= image.height() || coverage <= 0) return;
  uint8_t* p = image.data8() + (size_t(y) * image.width() + x) * image.channels();
  const uint8_t ink[3] = {c.r, c.g, c.b};
  for (int i = 0; i < 3; ++i)
    p[i] = uint8_t(std::lround(p[i] + (ink[i] - p[i]) * (coverage / 255.0)));
}

}  // namespace

int text_width(const std::string& text, int pixel_height) {
  if (text.empty()) return 0;
  const Font& f = font();
  return int(std::ceil(pen_positions(f.info, text, scale_for(f.info, pixel_height)).back()));
}

void draw_text(Image& image, int x, int y, const std::string& text, int pixel_height, Rgb8 colour) {
  const Font& f = font();
  const float scale = scale_for(f.info, pixel_height);
  int ascent = 0, descent = 0, gap = 0;
  stbtt_GetFontVMetrics(&f.info, &ascent, &descent, &gap);
  const int baseline = y + int(std::lround(ascent * scale));
  const std::vector<float> pen = pen_positions(f.info, text, scale);
  for (size_t k = 0; k < text.size(); ++k) {
    const float shift = pen[k] - std::floor(pen[k]);
    int w = 0, h = 0, xoff = 0, yoff = 0;
    unsigned char* bitmap = stbtt_GetCodepointBitmapSubpixel(
        &f.info, scale, scale, shift, 0.f, (unsigned char)text[k], &w, &h, &xoff, &yoff);
    const int gx = x + int(std::floor(pen[k])) + xoff, gy = baseline + yoff;
    for (int r = 0; r < h; ++r)
      for (int c = 0; c < w; ++c) blend(image, gx + c, gy + r, colour, bitmap[r * w + c]);
    stbtt_FreeBitmap(bitmap, nullptr);
  }
}

void fill_rect(Image& image, int x, int y, int w, int h, Rgb8 colour) {
  for (int yy = std::max(y, 0); yy < std::min(y + h, image.height()); ++yy)
    for (int xx = std::max(x, 0); xx < std::min(x + w, image.width()); ++xx)
      blend(image, xx, yy, colour, 255);
}

}  // namespace lf::detail
