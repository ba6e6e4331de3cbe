// The output's extension chooses its format (or is refused), and -o - writes
// the PNG to standard output, for every command that writes images.
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>

#include "lfview/image/image_io.hpp"
#include "support/run_command.hpp"

TEST_CASE(
    "render writes PNG or TIFF by extension, refuses others in one line, and -o - is stdout") {
  const std::string dir = lftest::scratch_dir("image_output_cli");
  for (const char* ext : {".jpg", ".bmp", ".PNGX", ""}) {
    const std::string out = dir + "/out" + ext;
    const auto r = lftest::run_lfview({"render", "demo", "--algo", "ssp", "-o", out});
    INFO(ext << ": " << r.err);
    CHECK(r.exit_code == 2);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK(r.err.find(".png, .tif or .tiff") != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(out));
  }
  const auto png = lftest::run_lfview({"render", "demo", "--algo", "ssp", "-o", dir + "/a.png"});
  REQUIRE(png.exit_code == 0);
  const auto tif = lftest::run_lfview({"render", "demo", "--algo", "ssp", "-o", dir + "/a.TIF"});
  REQUIRE(tif.exit_code == 0);
  CHECK(lftest::read_text(dir + "/a.TIF").substr(0, 2) == "II");
  const lf::Image a = lf::load_image(dir + "/a.png"), b = lf::load_image(dir + "/a.TIF");
  CHECK(a.width() == b.width());
  CHECK(std::equal(a.data8(), a.data8() + a.sample_count(), b.data8()));

  const auto piped =
      lftest::run_lfview({"render", "demo", "--algo", "ssp", "--png-level", "9", "-o", "-"});
  REQUIRE(piped.exit_code == 0);
  CHECK(piped.err.find("rendered") != std::string::npos);  // the status line moved to stderr
  const lf::Image c = lf::decode_image(reinterpret_cast<const uint8_t*>(piped.out.data()),
                                       piped.out.size(), {}, "stdout");
  CHECK(c.width() == a.width());
  CHECK(std::equal(a.data8(), a.data8() + a.sample_count(), c.data8()));
  const auto level =
      lftest::run_lfview({"render", "demo", "--png-level", "13", "-o", dir + "/l.png"});
  CHECK(level.exit_code == 2);
}

TEST_CASE("depth's picture, synth and shot follow the output's extension") {
  const std::string dir = lftest::scratch_dir("image_output_cli_others");
  auto r = lftest::run_lfview({"depth", "demo", "-o", dir + "/k.gif"});
  CHECK(r.exit_code == 2);
  CHECK(r.err.find(".png, .tif or .tiff") != std::string::npos);
  r = lftest::run_lfview({"depth", "demo", "-o", dir + "/k.tiff"});
  CHECK(r.exit_code == 0);
  CHECK(lf::probe_image(dir + "/k.tiff").channels == 3);

  r = lftest::run_lfview(
      {"synth", "portrait", "--grid", "3x4", "--mi", "13", "-o", dir + "/s.jpg"});
  CHECK(r.exit_code == 2);
  CHECK(r.err.find(".png, .tif or .tiff") != std::string::npos);
  r = lftest::run_lfview({"synth", "portrait", "--grid", "3x4", "--mi", "13", "-o", "-"});
  CHECK(r.exit_code == 2);
  r = lftest::run_lfview(
      {"synth", "portrait", "--grid", "3x4", "--mi", "13", "-o", dir + "/s.tif"});
  CHECK(r.exit_code == 0);
  CHECK(lf::probe_image(dir + "/s.tif").width == 4 * 13);
  CHECK(lf::probe_image(dir + "/s-gt.tif").width > 0);

  r = lftest::run_lfview({"shot", "demo", "-o", dir + "/shot.jpg"});
  CHECK(r.exit_code == 2);  // refused before any rendering
  CHECK(r.err.find(".png, .tif or .tiff") != std::string::npos);
}
