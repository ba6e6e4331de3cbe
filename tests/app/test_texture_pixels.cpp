// The viewer's texture pixels: a rendering made straight into RGBA8 with its
// mipmaps equals preparing the quantised rendering; every mipmap level is the
// 2x2 box mean of the level above (an odd last row or column dropped, a side
// of one repeated).
#include <doctest/doctest.h>

#include <random>

#include "gl/texture_pixels.hpp"
#include "lfview/render/algorithms.hpp"
#include "support/light_fields.hpp"

namespace {

// The box mean, written plainly: texel (x, y) of level n+1 averages texels
// (2x..2x+1, 2y..2y+1) of level n, coordinates clamped to it.
lfgl::TextureLevel naive_half(const lfgl::TextureLevel& l) {
  lfgl::TextureLevel n{std::max(1, l.width / 2), std::max(1, l.height / 2), {}};
  n.rgba.resize(size_t(n.width) * n.height * 4);
  auto at = [&](int x, int y, int c) {
    return int(
        l.rgba[(size_t(std::min(y, l.height - 1)) * l.width + std::min(x, l.width - 1)) * 4 + c]);
  };
  for (int y = 0; y < n.height; ++y)
    for (int x = 0; x < n.width; ++x)
      for (int c = 0; c < 4; ++c)
        n.rgba[(size_t(y) * n.width + x) * 4 + c] =
            uint8_t((at(2 * x, 2 * y, c) + at(2 * x + 1, 2 * y, c) + at(2 * x, 2 * y + 1, c) +
                     at(2 * x + 1, 2 * y + 1, c) + 2) /
                    4);
  return n;
}

bool same_levels(const lfgl::TexturePixels& a, const lfgl::TexturePixels& b) {
  if (a.levels.size() != b.levels.size()) return false;
  for (size_t i = 0; i < a.levels.size(); ++i)
    if (a.levels[i].width != b.levels[i].width || a.levels[i].height != b.levels[i].height ||
        !std::equal(a.levels[i].rgba.begin(), a.levels[i].rgba.end(), b.levels[i].rgba.begin()))
      return false;
  return true;
}

}  // namespace

TEST_CASE("texture pixels: every mipmap level is the box mean of the one above, odd sizes too") {
  std::mt19937 rng(5);
  for (const std::pair<int, int>& size : {std::pair{37, 23}, {64, 1}, {1, 9}, {2, 2}, {97, 54}}) {
    const int w = size.first, h = size.second;  // not a structured binding: CAPTURE (clang 14)
    CAPTURE(w);
    CAPTURE(h);
    lf::Image im(w, h, 3, 8);
    for (size_t i = 0; i < im.sample_count(); ++i) im.data8()[i] = uint8_t(rng());
    const lfgl::TexturePixels t = lfgl::prepare_texture(im);
    REQUIRE(t.levels.size() > 1);
    CHECK(t.levels.back().width == 1);
    CHECK(t.levels.back().height == 1);
    for (size_t i = 1; i < t.levels.size(); ++i) {
      CAPTURE(i);
      const lfgl::TextureLevel expected = naive_half(t.levels[i - 1]);
      CHECK(t.levels[i].width == expected.width);
      CHECK(t.levels[i].height == expected.height);
      CHECK(std::equal(t.levels[i].rgba.begin(), t.levels[i].rgba.end(), expected.rgba.begin()));
    }
  }
}

TEST_CASE("texture pixels: a rendering straight into RGBA8 equals preparing its quantised image") {
  std::mt19937 rng(17);
  for (int k = 0; k < 10; ++k) {
    const int channels = k % 2 ? 3 : 1, bits = k % 3 ? 8 : 16;
    lf::LightField lf = lftest::random_light_field(rng, 3, 4, 13, 13, channels, bits);
    lf.flip = k % 4 == 1;
    lf::RenderSettings s;
    s.algorithm = lf::Algorithm(k % 5);
    s.patch = 3;
    auto map = std::make_shared<lf::DisparityMap>(3, 4, 3);
    s.disparity = map;
    CAPTURE(k);
    const lfgl::TexturePixels direct = lfgl::render_texture(lf, s);
    CHECK(direct.rendered);
    const lfgl::TexturePixels prepared = lfgl::prepare_texture(lf::quantize(lf::render(lf, s), 8));
    CHECK(same_levels(direct, prepared));
  }
}
