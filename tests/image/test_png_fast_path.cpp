// The fast PNG decoder (libdeflate + in-place unfiltering) against libspng on
// every PNG variant, and the fast encoder's output read back by libspng and
// by stb.
#include <doctest/doctest.h>
#include <libdeflate.h>
#include <spng.h>
#include <stb/stb_image.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <memory>
#include <random>
#include <vector>

#include "image/codecs.hpp"
#include "lfview/image/image_io.hpp"
#include "lfview/util/error.hpp"
#include "support/run_command.hpp"
#include "support/test_images.hpp"

using lftest::same;

namespace {

// Smooth gradients plus noise, so that every filter type gets chosen.
lf::Image test_image(int w, int h, int c, int bits, unsigned seed) {
  std::mt19937 rng(seed);
  lf::Image im(w, h, c, bits);
  const int max = bits == 16 ? 65535 : 255;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int k = 0; k < c; ++k) {
        const int region = (x / 7 + y / 5 + k) % 3;
        const int v = region == 0   ? int(rng() % (max + 1))
                      : region == 1 ? (x * 37 + y * 11 * (k + 1)) % (max + 1)
                                    : (y * 53) % (max + 1);
        if (bits == 16)
          im.data16()[(size_t(y) * w + x) * c + k] = uint16_t(v);
        else
          im.data8()[(size_t(y) * w + x) * c + k] = uint8_t(v);
      }
  return im;
}

std::string encode(const lf::Image& im, int level) {
  std::string out;
  lf::detail::encode_png(
      im, level, [&](const void* d, size_t n) { out.append(static_cast<const char*>(d), n); });
  return out;
}

lf::detail::ImageBytes bytes_of(const std::string& s, const std::string& name = "test.png") {
  return {reinterpret_cast<const uint8_t*>(s.data()), s.size(), s.size(), name};
}

// Both decoders, from a const buffer and from a writable one (which the fast
// path may rearrange), must give libspng's pixels.
void check_both_paths(const std::string& png, const std::string& what) {
  INFO(what);
  const lf::Image reference = lf::detail::decode_png_libspng(bytes_of(png), {});
  CHECK(same(lf::detail::decode_png(bytes_of(png), {}), reference));
  std::string copy = png;
  CHECK(same(lf::detail::decode_png(bytes_of(copy), {}, reinterpret_cast<uint8_t*>(copy.data())),
             reference));
}

// The same PNG with its IDAT data split into chunks of `piece` bytes.
std::string split_idat(const std::string& png, size_t piece) {
  auto be32 = [&](size_t at) {
    return uint32_t(uint8_t(png[at])) << 24 | uint32_t(uint8_t(png[at + 1])) << 16 |
           uint32_t(uint8_t(png[at + 2])) << 8 | uint8_t(png[at + 3]);
  };
  auto chunk = [](const std::string& type, const std::string& data) {
    std::string c(4, '\0');
    for (int i = 0; i < 4; ++i) c[i] = char(data.size() >> (24 - 8 * i));
    std::string body = type + data;
    const uint32_t crc = libdeflate_crc32(0, body.data(), body.size());
    std::string tail(4, '\0');
    for (int i = 0; i < 4; ++i) tail[i] = char(crc >> (24 - 8 * i));
    return c + body + tail;
  };
  std::string head = png.substr(0, 8), idat, rest;
  for (size_t at = 8; at + 12 <= png.size();) {
    const uint32_t len = be32(at);
    const std::string type = png.substr(at + 4, 4);
    if (type == "IDAT")
      idat += png.substr(at + 8, len);
    else if (idat.empty())
      head += png.substr(at, 12 + len);
    else
      rest += png.substr(at, 12 + len);
    at += 12 + len;
  }
  std::string out = head;
  for (size_t at = 0; at < idat.size(); at += piece) out += chunk("IDAT", idat.substr(at, piece));
  return out + rest;
}

// A PNG written by libspng's own encoder, with any header it allows.
std::string spng_encode(const spng_ihdr& ihdr, const std::vector<uint8_t>& raw,
                        const spng_plte* plte = nullptr, const spng_trns* trns = nullptr) {
  std::unique_ptr<spng_ctx, void (*)(spng_ctx*)> ctx(spng_ctx_new(SPNG_CTX_ENCODER), spng_ctx_free);
  spng_set_option(ctx.get(), SPNG_ENCODE_TO_BUFFER, 1);
  spng_ihdr h = ihdr;
  REQUIRE(spng_set_ihdr(ctx.get(), &h) == 0);
  spng_plte p{};
  spng_trns t{};
  if (plte) {
    p = *plte;
    REQUIRE(spng_set_plte(ctx.get(), &p) == 0);
  }
  if (trns) {
    t = *trns;
    REQUIRE(spng_set_trns(ctx.get(), &t) == 0);
  }
  REQUIRE(spng_encode_image(ctx.get(), raw.data(), raw.size(), SPNG_FMT_PNG,
                            SPNG_ENCODE_FINALIZE) == 0);
  size_t size = 0;
  int err = 0;
  void* out = spng_get_png_buffer(ctx.get(), &size, &err);
  REQUIRE(out);
  std::string s(static_cast<char*>(out), size);
  free(out);
  return s;
}

}  // namespace

TEST_CASE("fast PNG decoding gives libspng's pixels: our encoder, every level, split IDAT") {
  for (int bits : {8, 16})
    for (int c = 1; c <= 4; ++c)
      for (int level : {0, 1, 2, 6, 12}) {
        const lf::Image im = test_image(37, 23, c, bits, unsigned(bits + c + level));
        const std::string png = encode(im, level);
        const std::string what = std::to_string(bits) + "-bit, " + std::to_string(c) +
                                 " channels, level " + std::to_string(level);
        check_both_paths(png, what);
        check_both_paths(split_idat(png, 97), what + ", IDAT in 97-byte chunks");
        CHECK(same(lf::detail::decode_png(bytes_of(png), {}), im));
      }
}

TEST_CASE("the fast encoder's PNGs are read back exactly by libspng and by stb") {
  for (int bits : {8, 16})
    for (int c = 1; c <= 4; ++c) {
      INFO(bits << "-bit, " << c << " channels");
      const lf::Image im = test_image(41, 19, c, bits, unsigned(7 * bits + c));
      const std::string png = encode(im, lf::kDefaultPngLevel);
      CHECK(same(lf::detail::decode_png_libspng(bytes_of(png), {}), im));
      int w = 0, h = 0, n = 0;
      const auto* data = reinterpret_cast<const stbi_uc*>(png.data());
      void* pixels =
          bits == 16
              ? static_cast<void*>(stbi_load_16_from_memory(data, int(png.size()), &w, &h, &n, 0))
              : static_cast<void*>(stbi_load_from_memory(data, int(png.size()), &w, &h, &n, 0));
      REQUIRE(pixels);
      CHECK(w == 41);
      CHECK(h == 19);
      CHECK(n == c);
      CHECK(std::memcmp(pixels,
                        bits == 16 ? static_cast<const void*>(im.data16())
                                   : static_cast<const void*>(im.data8()),
                        im.byte_size()) == 0);
      stbi_image_free(pixels);
    }
}

TEST_CASE(
    "interlaced, palette, low-bit gray and libspng-filtered PNGs load as libspng reads them") {
  const int w = 19, h = 13;
  std::mt19937 rng(5);
  for (uint8_t interlace : {0, 1}) {
    // 16-bit RGBA and 8-bit gray+alpha from libspng's encoder.
    for (auto [type, depth, channels] :
         {std::tuple{6, 16, 4}, std::tuple{4, 8, 2}, std::tuple{2, 8, 3}}) {
      spng_ihdr ihdr{uint32_t(w), uint32_t(h), uint8_t(depth), uint8_t(type), 0, 0, interlace};
      std::vector<uint8_t> raw(size_t(w) * h * channels * (depth / 8));
      for (auto& v : raw) v = uint8_t(rng() % 7 * 40);
      check_both_paths(spng_encode(ihdr, raw), "type " + std::to_string(type) + " depth " +
                                                   std::to_string(depth) + " interlace " +
                                                   std::to_string(interlace));
    }
    for (uint8_t depth : {1, 2, 4}) {
      spng_ihdr ihdr{uint32_t(w), uint32_t(h), depth, 0, 0, 0, interlace};
      const size_t row = (size_t(w) * depth + 7) / 8;
      std::vector<uint8_t> raw(row * h);
      for (auto& v : raw) v = uint8_t(rng());
      const std::string png = spng_encode(ihdr, raw);
      check_both_paths(png, "gray " + std::to_string(depth) + "-bit");
      CHECK(lf::detail::decode_png(bytes_of(png), {}).channels() == 1);
    }
    spng_plte plte{};
    plte.n_entries = 16;
    for (int i = 0; i < 16; ++i)
      plte.entries[i] = {uint8_t(i * 16), uint8_t(255 - i), uint8_t(i), 255};
    spng_ihdr ihdr{uint32_t(w), uint32_t(h), 8, 3, 0, 0, interlace};
    std::vector<uint8_t> raw(size_t(w) * h);
    for (auto& v : raw) v = uint8_t(rng() % 16);
    const std::string rgb = spng_encode(ihdr, raw, &plte);
    CHECK(lf::detail::decode_png(bytes_of(rgb), {}).channels() == 3);
    check_both_paths(rgb, "palette");
    spng_trns trns{};
    trns.n_type3_entries = 4;
    for (int i = 0; i < 4; ++i) trns.type3_alpha[i] = uint8_t(i * 60);
    const std::string rgba = spng_encode(ihdr, raw, &plte, &trns);
    CHECK(lf::detail::decode_png(bytes_of(rgba), {}).channels() == 4);
    check_both_paths(rgba, "palette with transparency");
  }
}

TEST_CASE("every PNG in the repository decodes identically through both paths") {
  int count = 0;
  for (const char* folder : {"screenshots", "examples", "docs"})
    for (const auto& e : std::filesystem::recursive_directory_iterator(
             std::string(LFVIEW_SOURCE_DIR) + "/" + folder)) {
      if (e.path().extension() != ".png") continue;
      check_both_paths(lftest::read_text(e.path().string()), e.path().string());
      ++count;
    }
  CHECK(count >= 10);  // the screenshots
}

TEST_CASE("a corrupt or truncated PNG is an error on the fast path too") {
  const lf::Image im = test_image(30, 20, 3, 8, 1);
  const std::string png = split_idat(encode(im, 6), 200);
  for (size_t cut : {png.size() - 1, png.size() - 12, png.size() / 2, size_t(60)}) {
    INFO("cut at " << cut);
    std::string s = png.substr(0, cut);
    CHECK_THROWS_AS(lf::detail::decode_png(bytes_of(s), {}, reinterpret_cast<uint8_t*>(s.data())),
                    lf::InputError);
  }
  std::string bad = png;
  bad[png.size() / 2] ^= 0x20;
  CHECK_THROWS_AS(lf::detail::decode_png(bytes_of(bad), {}), lf::InputError);
}
