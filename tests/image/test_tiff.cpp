// TIFF through libtiff: 8/16-bit gray, gray+alpha, RGB, RGBA; uncompressed,
// deflate, LZW; strips, tiles and separate planes; bad files are one line.
#include <doctest/doctest.h>
#include <tiffio.h>

#include <algorithm>
#include <cstring>
#include <random>

#include "lfview/image/image_io.hpp"
#include "lfview/util/error.hpp"
#include "support/run_command.hpp"
#include "support/test_images.hpp"

using lftest::same;

namespace {

lf::Image random_image(int w, int h, int c, int bits, unsigned seed) {
  std::mt19937 rng(seed);
  lf::Image im(w, h, c, bits);
  for (size_t i = 0; i < im.sample_count(); ++i)
    if (bits == 16)
      im.data16()[i] = uint16_t(rng() % 300 + (i % 7) * 9000);
    else
      im.data8()[i] = uint8_t(rng() % 5 + i % 200);
  return im;
}

enum class Layout { strips, tiles, planes };

// Writes `im` with libtiff directly (not through lfview's writer).
void write_tiff(const std::string& path, const lf::Image& im, uint16_t compression, Layout layout) {
  TIFF* t = TIFFOpen(path.c_str(), "w");
  REQUIRE(t);
  const uint32_t w = uint32_t(im.width()), h = uint32_t(im.height());
  const uint16_t c = uint16_t(im.channels()), bits = uint16_t(im.bits()), bytes = bits / 8;
  TIFFSetField(t, TIFFTAG_IMAGEWIDTH, w);
  TIFFSetField(t, TIFFTAG_IMAGELENGTH, h);
  TIFFSetField(t, TIFFTAG_BITSPERSAMPLE, bits);
  TIFFSetField(t, TIFFTAG_SAMPLESPERPIXEL, c);
  TIFFSetField(t, TIFFTAG_PHOTOMETRIC, c >= 3 ? PHOTOMETRIC_RGB : PHOTOMETRIC_MINISBLACK);
  TIFFSetField(t, TIFFTAG_COMPRESSION, compression);
  if (c == 2 || c == 4) {
    const uint16_t extra = EXTRASAMPLE_ASSOCALPHA;
    TIFFSetField(t, TIFFTAG_EXTRASAMPLES, 1, &extra);
  }
  const auto* data = im.bits() == 16 ? reinterpret_cast<const uint8_t*>(im.data16()) : im.data8();
  const size_t px = size_t(c) * bytes;
  if (layout == Layout::tiles) {
    TIFFSetField(t, TIFFTAG_PLANARCONFIG, PLANARCONFIG_CONTIG);
    TIFFSetField(t, TIFFTAG_TILEWIDTH, 16);
    TIFFSetField(t, TIFFTAG_TILELENGTH, 16);
    std::vector<uint8_t> tile(16 * 16 * px);
    for (uint32_t ty = 0; ty < h; ty += 16)
      for (uint32_t tx = 0; tx < w; tx += 16) {
        std::fill(tile.begin(), tile.end(), 0);
        for (uint32_t y = ty; y < std::min(h, ty + 16); ++y)
          for (uint32_t x = tx; x < std::min(w, tx + 16); ++x)
            std::memcpy(&tile[((y - ty) * 16 + (x - tx)) * px], data + (size_t(y) * w + x) * px,
                        px);
        REQUIRE(TIFFWriteTile(t, tile.data(), tx, ty, 0, 0) >= 0);
      }
  } else if (layout == Layout::planes) {
    TIFFSetField(t, TIFFTAG_PLANARCONFIG, PLANARCONFIG_SEPARATE);
    TIFFSetField(t, TIFFTAG_ROWSPERSTRIP, 3);
    std::vector<uint8_t> row(size_t(w) * bytes);
    for (uint16_t s = 0; s < c; ++s)
      for (uint32_t y = 0; y < h; ++y) {
        for (uint32_t x = 0; x < w; ++x)
          std::memcpy(&row[x * bytes], data + (size_t(y) * w + x) * px + s * bytes, bytes);
        REQUIRE(TIFFWriteScanline(t, row.data(), y, s) >= 0);
      }
  } else {
    TIFFSetField(t, TIFFTAG_PLANARCONFIG, PLANARCONFIG_CONTIG);
    TIFFSetField(t, TIFFTAG_ROWSPERSTRIP, 5);
    for (uint32_t y = 0; y < h; ++y)
      REQUIRE(TIFFWriteScanline(t, const_cast<uint8_t*>(data + size_t(y) * w * px), y, 0) >= 0);
  }
  TIFFClose(t);
}

std::string load_error(const std::string& path) {
  try {
    lf::load_image(path);
  } catch (const lf::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE(
    "8/16-bit gray, gray+alpha, RGB and RGBA TIFFs load exactly, any compression and layout") {
  const std::string dir = lftest::scratch_dir("tiff_load");
  for (int bits : {8, 16})
    for (int c = 1; c <= 4; ++c)
      for (uint16_t comp : {COMPRESSION_NONE, COMPRESSION_ADOBE_DEFLATE, COMPRESSION_LZW})
        for (Layout layout : {Layout::strips, Layout::tiles, Layout::planes}) {
          const lf::Image im = random_image(35, 21, c, bits, unsigned(bits * c + comp));
          const std::string path = dir + "/t.tif";
          write_tiff(path, im, comp, layout);
          INFO(bits << "-bit, " << c << " channels, compression " << comp << ", layout "
                    << int(layout));
          CHECK(same(lf::load_image(path), im));
          const lf::ImageHeader h = lf::probe_image(path);
          CHECK(h.width == 35);
          CHECK(h.height == 21);
          CHECK(h.channels == c);
          CHECK(h.bits == bits);
        }
}

TEST_CASE("lfview's own TIFF output round-trips") {
  const std::string dir = lftest::scratch_dir("tiff_save");
  for (int bits : {8, 16})
    for (int c : {1, 3, 4})
      for (int level : {0, 6}) {
        const lf::Image im = random_image(33, 17, c, bits, unsigned(c + bits));
        lf::save_image(dir + "/o.tiff", im, lf::SaveOptions{level});
        CHECK(same(lf::load_image(dir + "/o.tiff"), im));
      }
}

TEST_CASE(
    "a truncated or malformed TIFF is a one-line error, and the CLI exits 2 saying nothing else") {
  const std::string dir = lftest::scratch_dir("tiff_bad");
  const lf::Image im = random_image(64, 40, 3, 8, 2);
  write_tiff(dir + "/good.tif", im, COMPRESSION_ADOBE_DEFLATE, Layout::strips);
  const std::string good = lftest::read_text(dir + "/good.tif");
  lftest::write_text(dir + "/cut.tif", good.substr(0, good.size() / 2));
  std::string bad = good;
  for (size_t i = 8; i < bad.size() / 2; i += 3) bad[i] = char(bad[i] ^ 0x5a);
  lftest::write_text(dir + "/garbled.tif", bad);
  lftest::write_text(dir + "/header.tif", good.substr(0, 8));
  for (const char* name : {"cut.tif", "garbled.tif", "header.tif"}) {
    INFO(name);
    const std::string e = load_error(dir + "/" + name);
    CHECK(e.find(name) != std::string::npos);
    CHECK(e.find('\n') == std::string::npos);
    const lftest::CommandResult r =
        lftest::run_lfview({"render", dir + "/" + name, "--mi", "8", "-o", dir + "/out.png"});
    CHECK(r.exit_code == 2);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  }
}
