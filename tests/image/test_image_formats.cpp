// Untrusted image files: only the documented formats, chosen by magic bytes;
// headers checked against the file's size before allocating; truncation is
// an error in every format; only regular files are read.
#include <doctest/doctest.h>
#include <stb/stb_image_write.h>
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <random>

#include "lfview/image/image_io.hpp"
#include "lfview/util/error.hpp"
#include "support/run_command.hpp"
#include "support/test_images.hpp"

using lftest::random_image;
using lftest::same;

namespace {

// The message of the InputError that loading `path` gives ("" if none).
std::string load_error(const std::string& path, const lf::LoadOptions& o = {}) {
  try {
    lf::load_image(path, o);
  } catch (const lf::InputError& e) {
    return e.what();
  }
  return "";
}

std::string probe_error(const std::string& path) {
  try {
    lf::probe_image(path);
  } catch (const lf::InputError& e) {
    return e.what();
  }
  return "";
}

void put16(std::string& s, size_t at, uint32_t v) {
  s[at] = char(v & 0xff);
  s[at + 1] = char(v >> 8);
}
void put32(std::string& s, size_t at, uint32_t v) {
  put16(s, at, v & 0xffff);
  put16(s, at + 2, v >> 16);
}

// A 54-byte BMP header (BITMAPINFOHEADER, 24-bit) and no pixels.
std::string bmp_header(int32_t w, int32_t h) {
  std::string s(54, '\0');
  s[0] = 'B';
  s[1] = 'M';
  put32(s, 2, 54);
  put32(s, 10, 54);
  put32(s, 14, 40);
  put32(s, 18, uint32_t(w));
  put32(s, 22, uint32_t(h));
  put16(s, 26, 1);
  put16(s, 28, 24);
  return s;
}

// An 18-byte TGA header (uncompressed or RLE truecolour, 24-bit).
std::string tga_header(int w, int h, bool rle) {
  std::string s(18, '\0');
  s[2] = char(rle ? 10 : 2);
  put16(s, 12, uint32_t(w));
  put16(s, 14, uint32_t(h));
  s[16] = 24;
  return s;
}

}  // namespace

TEST_CASE("formats lfview does not read are refused by name, whatever the file is called") {
  const std::string dir = lftest::scratch_dir("refused_formats");
  const std::pair<const char*, std::string> cases[] = {
      {"GIF", "GIF89a\x01\x00\x01\x00\x80\x00\x00"},
      {"PSD", std::string("8BPS\0\x01", 6) + std::string(20, '\0')},
      {"HDR", "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 1 +X 1\n\x02\x02\x00\x01"},
      {"PNM", "P6\n1 1\n255\n\x01\x02\x03"},
      {"PNM", "P5 1 1 255 \x01"},
  };
  for (const auto& c : cases) {
    const std::string &name = c.first,
                      &bytes = c.second;  // INFO captures: no structured binding (clang 14)
    const std::string path = dir + "/looks-fine.png";
    lftest::write_text(path, bytes);
    const std::string e = load_error(path);
    INFO(name << ": " << e);
    CHECK(e.find(name) != std::string::npos);
    CHECK(e.find("PNG, JPEG, TIFF, BMP or TGA") != std::string::npos);
    CHECK(probe_error(path).find(name) != std::string::npos);
  }
  lftest::write_text(dir + "/junk.bin", "no image at all");
  CHECK(load_error(dir + "/junk.bin").find("unknown format") != std::string::npos);
}

TEST_CASE("a BMP or TGA header claiming more pixels than the file holds is refused") {
  const std::string dir = lftest::scratch_dir("lying_headers");
  lftest::write_text(dir + "/big.bmp", bmp_header(16000, 16000));
  lftest::write_text(dir + "/big.tga", tga_header(16000, 16000, false));
  lftest::write_text(dir + "/big-rle.tga", tga_header(16000, 16000, true) + std::string(64, '\0'));
  for (const char* name : {"big.bmp", "big.tga", "big-rle.tga"}) {
    INFO(name);
    const std::string e = load_error(dir + "/" + name);
    CHECK(e.find("truncated") != std::string::npos);
    CHECK(e.find("16000x16000") != std::string::npos);
    CHECK(probe_error(dir + "/" + name).find("truncated") != std::string::npos);
  }
  // Zero pixels wide: refused, never a null copy.
  lftest::write_text(dir + "/zero.bmp", bmp_header(0, 5));
  CHECK(load_error(dir + "/zero.bmp").find("at least one pixel") != std::string::npos);
  lftest::write_text(dir + "/zero.tga", tga_header(4, 0, false));
  CHECK(load_error(dir + "/zero.tga").find("at least one pixel") != std::string::npos);
  // Pixel limit, from the header, before the size check.
  lftest::write_text(dir + "/limit.bmp", bmp_header(100, 100));
  CHECK(load_error(dir + "/limit.bmp", lf::LoadOptions{99 * 100}).find("limit") !=
        std::string::npos);
}

TEST_CASE("a truncated RLE TGA is an error, not zero-padded pixels") {
  const std::string dir = lftest::scratch_dir("tga_rle");
  // 300 pixels: three raw packets of 100 pixels each; the file cut after two.
  std::string tga = tga_header(30, 10, true);
  std::string packets;
  for (int p = 0; p < 3; ++p) {
    packets += char(99);  // raw packet of 100 pixels
    for (int i = 0; i < 300; ++i) packets += char(i + p);
  }
  lftest::write_text(dir + "/whole.tga", tga + packets);
  lftest::write_text(dir + "/cut.tga", tga + packets.substr(0, 2 * 301 + 5));
  const lf::Image whole = lf::load_image(dir + "/whole.tga");
  CHECK(whole.width() == 30);
  CHECK(whole.channels() == 3);
  CHECK(load_error(dir + "/cut.tga").find("truncated") != std::string::npos);
}

TEST_CASE("a top-down BMP (negative height) loads with its rows in order") {
  const std::string dir = lftest::scratch_dir("bmp_top_down");
  const int w = 5, h = 4;  // 15-byte rows padded to 16
  const lf::Image im = random_image(w, h, 3, 8, 9);
  REQUIRE(stbi_write_bmp((dir + "/up.bmp").c_str(), w, h, 3, im.data8()));
  const std::string up = lftest::read_text(dir + "/up.bmp");
  const size_t offset = uint8_t(up[10]) | uint8_t(up[11]) << 8, stride = 16;
  std::string down = up.substr(0, offset);
  for (int y = h - 1; y >= 0; --y) down += up.substr(offset + size_t(y) * stride, stride);
  put32(down, 22, uint32_t(-h));
  lftest::write_text(dir + "/down.bmp", down);
  CHECK(same(lf::load_image(dir + "/up.bmp"), im));
  CHECK(same(lf::load_image(dir + "/down.bmp"), im));
  const lf::ImageHeader head = lf::probe_image(dir + "/down.bmp");
  CHECK(head.height == h);
}

TEST_CASE(
    "JPEG through libjpeg-turbo: truncation, an appended end marker, 12-bit, a lying header") {
  const std::string dir = lftest::scratch_dir("jpeg_strict");
  const lf::Image im = random_image(64, 48, 3, 8, 4);
  REQUIRE(stbi_write_jpg((dir + "/good.jpg").c_str(), 64, 48, 3, im.data8(), 90));
  const std::string jpg = lftest::read_text(dir + "/good.jpg");
  const lf::Image good = lf::load_image(dir + "/good.jpg");
  CHECK(good.width() == 64);
  CHECK(good.height() == 48);
  CHECK(good.channels() == 3);

  const std::string cut = jpg.substr(0, jpg.size() * 2 / 3);
  lftest::write_text(dir + "/cut.jpg", cut);
  lftest::write_text(dir + "/cut-eoi.jpg", cut + "\xff\xd9");
  for (const char* name : {"cut.jpg", "cut-eoi.jpg"}) {
    INFO(name);
    const std::string e = load_error(dir + "/" + name);
    CHECK(e.find("not a valid JPEG") != std::string::npos);
    CHECK(e.find(dir) != std::string::npos);
  }
  // The SOF0 segment's precision byte set to 12.
  const size_t sof = jpg.find("\xff\xc0");
  REQUIRE(sof != std::string::npos);
  std::string twelve = jpg;
  twelve[sof + 4] = 12;
  lftest::write_text(dir + "/twelve.jpg", twelve);
  CHECK(load_error(dir + "/twelve.jpg").find("12-bit JPEG") != std::string::npos);
  // The header patched to claim 16000x16000: refused before allocating.
  std::string big = jpg;
  big[sof + 5] = char(16000 >> 8);
  big[sof + 6] = char(16000 & 0xff);
  big[sof + 7] = char(16000 >> 8);
  big[sof + 8] = char(16000 & 0xff);
  lftest::write_text(dir + "/big.jpg", big);
  CHECK(load_error(dir + "/big.jpg").find("16000x16000") != std::string::npos);
  CHECK(lf::probe_image(dir + "/good.jpg").width == 64);
}

TEST_CASE("only regular files are read: a directory or a FIFO is refused at once") {
  const std::string dir = lftest::scratch_dir("not_regular");
  std::filesystem::create_directory(dir + "/d.png");
  CHECK(load_error(dir + "/d.png").find("is a directory") != std::string::npos);
  CHECK(probe_error(dir + "/d.png").find("is a directory") != std::string::npos);
  REQUIRE(mkfifo((dir + "/f.png").c_str(), 0600) == 0);
  // Would block for ever if it were opened for a blocking read.
  CHECK(load_error(dir + "/f.png").find("is a FIFO") != std::string::npos);
  CHECK(probe_error(dir + "/f.png").find("is a FIFO") != std::string::npos);
  CHECK(load_error("/dev/null").find("character device") != std::string::npos);
}

TEST_CASE("decode_image reads from memory, TGA only by its name") {
  const std::string dir = lftest::scratch_dir("decode_memory");
  const lf::Image im = random_image(6, 5, 3, 8, 3);
  REQUIRE(stbi_write_tga((dir + "/a.tga").c_str(), 6, 5, 3, im.data8()));
  const std::string tga = lftest::read_text(dir + "/a.tga");
  const auto* p = reinterpret_cast<const uint8_t*>(tga.data());
  CHECK(same(lf::decode_image(p, tga.size(), {}, "x.tga"), im));
  CHECK_THROWS_WITH_AS(lf::decode_image(p, tga.size()), doctest::Contains("unknown format"),
                       lf::InputError);
  CHECK_THROWS_WITH_AS(lf::decode_image(p, 0), doctest::Contains("empty"), lf::InputError);
}

TEST_CASE(
    "probe_image reads the header only: a PNG or JPEG cut after it probes but does not load") {
  const std::string dir = lftest::scratch_dir("probe_header_only");
  const lf::Image im = random_image(300, 200, 3, 16, 8);
  lf::save_png(dir + "/a.png", im);
  std::string png = lftest::read_text(dir + "/a.png");
  REQUIRE(png.size() > 100000);
  lftest::write_text(dir + "/cut.png", png.substr(0, png.size() / 3));
  const lf::ImageHeader h = lf::probe_image(dir + "/cut.png");
  CHECK(h.width == 300);
  CHECK(h.height == 200);
  CHECK(h.channels == 3);
  CHECK(h.bits == 16);
  CHECK_FALSE(load_error(dir + "/cut.png").empty());

  const lf::Image rgb = random_image(400, 300, 3, 8, 2);
  REQUIRE(stbi_write_jpg((dir + "/a.jpg").c_str(), 400, 300, 3, rgb.data8(), 95));
  const std::string jpg = lftest::read_text(dir + "/a.jpg");
  lftest::write_text(dir + "/cut.jpg", jpg.substr(0, jpg.size() / 2));
  CHECK(lf::probe_image(dir + "/cut.jpg").width == 400);
  CHECK_FALSE(load_error(dir + "/cut.jpg").empty());
}
