// Image I/O: formats, bit depths, channel counts, and every way a file can be bad.
#include <doctest/doctest.h>
#include <stb/stb_image_write.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "lfview/image/image_io.hpp"
#include "lfview/util/error.hpp"
#include "support/run_command.hpp"
#include "support/test_images.hpp"

using lftest::random_image;
using lftest::same;

TEST_CASE("PNG round trip keeps 8- and 16-bit samples exactly, 1 to 4 channels") {
  const std::string dir = lftest::scratch_dir("png_round_trip");
  for (int bits : {8, 16})
    for (int c = 1; c <= 4; ++c) {
      const lf::Image im = random_image(13, 7, c, bits, unsigned(bits * 10 + c));
      const std::string path =
          dir + "/im" + std::to_string(bits) + "_" + std::to_string(c) + ".png";
      lf::save_png(path, im);
      const lf::Image back = lf::load_image(path);
      INFO("bits " << bits << " channels " << c);
      CHECK(same(im, back));
    }
}

TEST_CASE("JPEG, BMP and TGA load with their channel counts") {
  const std::string dir = lftest::scratch_dir("formats");
  const lf::Image im = random_image(16, 8, 3, 8, 5);
  REQUIRE(stbi_write_bmp((dir + "/a.bmp").c_str(), 16, 8, 3, im.data8()));
  REQUIRE(stbi_write_tga((dir + "/a.tga").c_str(), 16, 8, 3, im.data8()));
  REQUIRE(stbi_write_jpg((dir + "/a.jpg").c_str(), 16, 8, 3, im.data8(), 95));
  const lf::Image gray_alpha =
      random_image(16, 8, 2, 8, 6);  // stb writes JPEGs as 3 channels always
  REQUIRE(stbi_write_tga((dir + "/ga.tga").c_str(), 16, 8, 2, gray_alpha.data8()));
  CHECK(same(lf::load_image(dir + "/a.bmp"), im));
  CHECK(same(lf::load_image(dir + "/a.tga"), im));
  const lf::Image jpg = lf::load_image(dir + "/a.jpg");
  CHECK(jpg.width() == 16);
  CHECK(jpg.channels() == 3);
  CHECK(jpg.bits() == 8);
  CHECK(lf::load_image(dir + "/ga.tga").channels() == 2);
}

TEST_CASE("bad image files are InputErrors that name the file") {
  const std::string dir = lftest::scratch_dir("bad_files");
  lf::save_png(dir + "/good.png", random_image(40, 30, 3, 8, 1));
  const std::string png = lftest::read_text(dir + "/good.png");
  REQUIRE(stbi_write_jpg((dir + "/good.jpg").c_str(), 40, 30, 3,
                         random_image(40, 30, 3, 8, 2).data8(), 90));
  const std::string jpg = lftest::read_text(dir + "/good.jpg");

  lftest::write_text(dir + "/truncated.png", png.substr(0, png.size() / 2));
  lftest::write_text(dir + "/truncated.jpg", jpg.substr(0, jpg.size() * 2 / 3));
  std::string flipped = png;
  flipped[png.size() / 2] ^= 0x55;  // a corrupt byte inside the image data: the CRC fails
  lftest::write_text(dir + "/corrupt.png", flipped);
  lftest::write_text(dir + "/text.png", "this is not an image\n");
  lftest::write_text(dir + "/empty.png", "");

  for (const char* name :
       {"truncated.png", "truncated.jpg", "corrupt.png", "text.png", "empty.png", "missing.png"}) {
    const std::string path = dir + "/" + name;
    INFO(name);
    try {
      lf::load_image(path);
      FAIL("no error for " << name);
    } catch (const lf::InputError& e) {
      CHECK(std::string(e.what()).find(path) != std::string::npos);
    }
  }
}

TEST_CASE("the pixel limit refuses a large image before allocating it") {
  const std::string dir = lftest::scratch_dir("pixel_limit");
  lf::save_png(dir + "/im.png", random_image(64, 32, 1, 8, 3));
  CHECK_THROWS_AS(lf::load_image(dir + "/im.png", lf::LoadOptions{64 * 32 - 1}), lf::InputError);
  CHECK(lf::load_image(dir + "/im.png", lf::LoadOptions{64 * 32}).width() == 64);
  // A PNG header that claims 100000 x 100000 pixels: refused from the header alone.
  std::string png = lftest::read_text(dir + "/im.png");
  const unsigned char huge[8] = {0x00, 0x01, 0x86, 0xA0, 0x00, 0x01, 0x86, 0xA0};
  png.replace(16, 8, reinterpret_cast<const char*>(huge), 8);
  lftest::write_text(dir + "/huge.png", png);
  try {
    lf::load_image(dir + "/huge.png");
    FAIL("a 10^10-pixel header was accepted");
  } catch (const lf::InputError& e) {
    CHECK(std::string(e.what()).find("limit") != std::string::npos);
  }
}

TEST_CASE("a failed save leaves no file behind") {
  const std::string dir = lftest::scratch_dir("atomic_save");
  CHECK_THROWS_AS(lf::save_png(dir + "/no/such/dir/x.png", random_image(4, 4, 1, 8, 1)),
                  lf::InputError);
  CHECK_THROWS_AS(lf::save_png(dir + "/empty.png", lf::Image()), lf::InputError);
  CHECK(std::filesystem::is_empty(dir));
}

// Security: the temporary beside the target must never be a file that someone
// else could have planted (a symlink at a predictable name).
TEST_CASE("saving follows no link planted in the folder and keeps the target's mode") {
  const std::string dir = lftest::scratch_dir("atomic_links");
  const std::string victim = dir + "/victim.txt";
  lftest::write_text(victim, "keep");
  // The old code's temporary name for this process, for both writers.
  for (const std::string& name :
       {"x.png.tmp-" + std::to_string(getpid()), "m.csv.tmp-" + std::to_string(getpid())})
    std::filesystem::create_symlink(victim, dir + "/" + name);
  const lf::Image im = random_image(5, 3, 3, 8, 2);
  lf::save_png(dir + "/x.png", im);
  lf::save_text_atomically(dir + "/m.csv", "a,b\n");
  CHECK(lftest::read_text(victim) == "keep");
  CHECK(same(lf::load_image(dir + "/x.png"), im));
  CHECK(lftest::read_text(dir + "/m.csv") == "a,b\n");

  // Replacing a file keeps its permission bits.
  std::filesystem::permissions(dir + "/x.png", std::filesystem::perms(0640));
  lf::save_png(dir + "/x.png", im);
  CHECK((std::filesystem::status(dir + "/x.png").permissions() & std::filesystem::perms::all) ==
        std::filesystem::perms(0640));
  // No temporary is left behind, and a directory as target is a clear error.
  for (const auto& e : std::filesystem::directory_iterator(dir))
    CHECK(e.path().filename().string()[0] != '.');  // temporaries are ".NAME.tmp-XXXXXX"
  std::filesystem::create_directory(dir + "/d.png");
  CHECK_THROWS_WITH_AS(lf::save_png(dir + "/d.png", im), doctest::Contains("is a directory"),
                       lf::InputError);
}
