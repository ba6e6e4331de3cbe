// Every invalid input of `lfview info` / `lfview render` gives one line on
// stderr naming the parameter, the value and the valid range, exit status 2,
// and no output file.
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "lfview/image/image_io.hpp"
#include "lfview/synth/demo.hpp"
#include "support/run_command.hpp"

namespace {

struct BadCase {
  std::vector<std::string> args;
  std::vector<std::string> message_has;  // each must appear in stderr
};

void check_rejected(const BadCase& c, const std::string& out_path) {
  std::string cmdline;
  for (const auto& a : c.args) cmdline += a + " ";
  INFO("lfview " << cmdline);
  std::filesystem::remove(out_path);
  const auto r = lftest::run_lfview(c.args);
  INFO("stderr: " << r.err);
  CHECK(r.exit_code == 2);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);  // exactly one line
  for (const auto& s : c.message_has) CHECK(r.err.find(s) != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(out_path));
}

}  // namespace

TEST_CASE("render: invalid parameters are one-line errors with exit status 2") {
  const std::string dir = lftest::scratch_dir("cli_errors");
  const std::string out = dir + "/out.png";
  const std::string png = dir + "/lf.png";
  lf::save_png(png, lf::make_demo_light_field({10, 3, 4}).image);  // 40x30, 10-pixel MIs
  const std::vector<BadCase> cases = {
      {{"render", "demo", "--algo", "sspb", "--ps", "8", "-o", out}, {"--ps 8", "odd", "1..37"}},
      {{"render", "demo", "--algo", "ssp", "--ps", "40", "-o", out}, {"--ps 40", "1..37"}},
      {{"render", "demo", "--algo", "ssp", "--ps", "0", "-o", out}, {"--ps 0", "1..65535"}},
      {{"render", "demo", "--algo", "ssp", "--ps", "-3", "-o", out}, {"--ps -3", "1..65535"}},
      {{"render", "demo", "--algo", "sspb", "--ps", "7", "--ws", "8", "-o", out},
       {"--ws 8", "odd", "7 (the patch"}},
      {{"render", "demo", "--algo", "sspb", "--ps", "7", "--ws", "5", "-o", out},
       {"--ws 5", "7 (the patch", "37"}},
      {{"render", "demo", "--algo", "sspb", "--ps", "7", "--ws", "39", "-o", out}, {"--ws 39"}},
      {{"render", "demo", "--algo", "sspb", "--sigma", "0", "-o", out}, {"--sigma 0", "> 0"}},
      {{"render", "demo", "--algo", "sspb", "--sigma", "8,0", "-o", out}, {"--sigma 0", "> 0"}},
      {{"render", "demo", "--algo", "av", "--ps", "9", "-o", out},
       {"--ps applies to ssp and sspb only, not av"}},
      {{"render", "demo", "--algo", "ssp", "--sigma", "3", "-o", out},
       {"--sigma applies to sspb and db only, not ssp"}},
      {{"render", "demo", "--algo", "dm", "--wsp", "3", "-o", out},
       {"--wsp applies to db only, not dm"}},
      {{"render", "demo", "--algo", "sspb", "--sigma-y", "-2", "-o", out}, {"--sigma-y -2", "> 0"}},
      {{"render", "demo", "--algo", "sspb", "--sigma-x", "0", "-o", out}, {"--sigma-x 0", "> 0"}},
      {{"render", "demo", "--algo", "sspb", "--sigma", "nan", "-o", out}, {"--sigma", "nan"}},
      {{"render", "demo", "--algo", "ssp", "--ps", "7", "--pov", "16,0", "-o", out},
       {"--pov 16,0", "leaves the micro image", "valid rows -15..15"}},
      {{"render", "demo", "--algo", "av", "--pov", "0,-19", "-o", out},
       {"--pov 0,-19", "columns -18..18"}},
      {{"render", "demo", "--algo", "foo", "-o", out}, {"--algo foo", "av, ssp, sspb, dm, db"}},
      {{"render", "demo", "--mi", "2000", "-o", out},
       {"--mi 2000:", "1..1184 x 1..888", "1184x888 image"}},
      {{"render", "demo", "--mi", "abc", "-o", out}, {"--mi 'abc'", "P or PxQ"}},
      {{"render", "demo", "--mi", "0.5", "-o", out}, {"--mi '0.5'", "1..65535"}},
      {{"render", "demo", "--offset", "-1,0", "-o", out}, {"--offset -1,0", "0..1147, 0..851"}},
      {{"render", "demo", "--bits", "12", "-o", out}, {"--bits", "12"}},
      // Numbers beyond int: refused before any conversion (issue 16, finding 6), not a hang.
      {{"render", "demo", "--mi", "3e9", "-o", out}, {"--mi '3e9'", "1..65535"}},
      {{"render", "demo", "--mi", "2147483648", "-o", out}, {"--mi '2147483648'", "1..65535"}},
      {{"render", "demo", "--mi", "1e300", "-o", out}, {"--mi '1e300'", "1..65535"}},
      {{"render", "demo", "--mi", "1500", "-o", out}, {"--mi 1500:", "1..1184 x 1..888"}},
      {{"render", "demo", "--offset", "3e9,0", "-o", out}, {"--offset 3e+09,0", "0..1147"}},
      {{"render", "demo", "--ps", "3e9", "-o", out}, {"--ps 3e9: must be an integer 1..65535"}},
      {{"render", "demo", "--ps", "2147483648", "-o", out},
       {"--ps 2147483648: must be an integer 1..65535"}},
      {{"render", "demo", "--pov", "0,3e9", "-o", out}, {"--pov 3e9", "-65535..65535"}},
      {{"render", "demo", "--algo", "db", "--wsp", "64.0000001", "-o", out},
       {"--wsp 64.0000001: must be a number 1..64"}},
      {{"render", "demo", "--algo", "db", "--sigma", "1e400", "-o", out},
       {"--sigma 1e400: must be a number > 0"}},
      {{"render", "demo", "--algo", "dm", "--alpha", "inf", "-o", out},
       {"--alpha inf: must be a number >= 0"}},
      {{"render", "demo", "--max-pixels", "-1", "-o", out},
       {"--max-pixels -1", "1..1000000000000"}},
      {{"render", png, "-o", out}, {"--mi is required", png}},
      {{"render", png, "--mi", "11", "--algo", "ssp", "--ps", "12", "-o", out},
       {"--ps 12", "1..11"}},
      {{"render", dir + "/missing.png", "--mi", "10", "-o", out},
       {"cannot open", dir + "/missing.png"}},
      {{"render", "demo", "-o", dir + "/no/such/dir/x.png"},
       {"cannot write", dir + "/no/such/dir/x.png"}},
      {{"render", "demo", "--algo", "sspb"}, {"--output"}},
      {{"info", dir + "/missing.png", "--mi", "10"}, {"cannot open"}},
      {{"info", "demo", "--mi", "9", "--offset", "3e9,0"}, {"--offset 3e+09,0", "0..1175"}},
      {{"info", "demo", "--mi", "1e300"}, {"--mi '1e300'"}},
  };
  for (const auto& c : cases) check_rejected(c, out);
  CHECK_FALSE(std::filesystem::exists(dir + "/no"));

  // A truncated and a corrupt file.
  std::ifstream in(png, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), {});
  std::ofstream(dir + "/truncated.png", std::ios::binary) << bytes.substr(0, bytes.size() / 3);
  check_rejected({{"render", dir + "/truncated.png", "--mi", "10", "-o", out},
                  {dir + "/truncated.png", "PNG"}},
                 out);
  bytes[bytes.size() / 2] ^= 0x5A;
  std::ofstream(dir + "/corrupt.png", std::ios::binary) << bytes;
  check_rejected(
      {{"render", dir + "/corrupt.png", "--mi", "10", "-o", out}, {dir + "/corrupt.png"}}, out);
}

TEST_CASE("render and info succeed on valid input") {
  const std::string dir = lftest::scratch_dir("cli_ok");
  auto r =
      lftest::run_lfview({"render", "demo", "--algo", "sspb", "--ps", "7", "-o", dir + "/a.png"});
  CHECK(r.exit_code == 0);
  const lf::Image a = lf::load_image(dir + "/a.png");
  CHECK(a.width() == 32 * 7);
  CHECK(a.height() == 24 * 7);
  r = lftest::run_lfview({"render", "demo", "--algo", "ssp", "--ps", "6", "--bits", "16", "--flip",
                          "--pov", "-2,3", "-o", dir + "/b.png"});
  CHECK(r.exit_code == 0);
  CHECK(lf::load_image(dir + "/b.png").bits() == 16);
  r = lftest::run_lfview({"info", "demo"});
  CHECK(r.exit_code == 0);
  CHECK(r.out.find("24 rows x 32 cols") != std::string::npos);
  CHECK(r.out.find("37 x 37") != std::string::npos);
  r = lftest::run_lfview({"info", dir + "/a.png", "--mi", "10.5x9.25", "--offset", "1,2"});
  CHECK(r.exit_code == 0);
  CHECK(r.out.find("18 rows x 21 cols") !=
        std::string::npos);  // 224x168 with 10.5x9.25 from (1, 2)
}

TEST_CASE("render --algo db with a tiny sigma is the sigma -> 0 limit, not a black picture") {
  // Issue 16, finding 6: DB gave NaN (written as black) below sigma ~1e-154.
  const std::string dir = lftest::scratch_dir("cli_db_sigma");
  for (const char* s : {"1e-160", "1e-300", "1e-6"}) {
    const auto r = lftest::run_lfview(
        {"render", "demo", "--algo", "db", "--sigma", s, "-o", dir + "/" + s + ".png"});
    INFO(s << ": " << r.err);
    REQUIRE(r.exit_code == 0);
  }
  const lf::ImageF limit = lf::to_float(lf::load_image(dir + "/1e-6.png"));
  for (const char* s : {"1e-160", "1e-300"}) {
    INFO(s);
    CHECK(lf::max_abs_difference(lf::to_float(lf::load_image(dir + "/" + s + ".png")), limit) <=
          1.0 / 255);
  }
}

TEST_CASE("info --mi reads the header only: a PNG cut after its header still shows its grid") {
  const std::string dir = lftest::scratch_dir("cli_info_header");
  REQUIRE(lftest::run_lfview({"render", "demo", "--algo", "ssp", "--ps", "7", "--png-level", "0",
                              "-o", dir + "/a.png"})
              .exit_code == 0);
  const std::string png = lftest::read_text(dir + "/a.png");
  lftest::write_text(dir + "/cut.png", png.substr(0, 200));  // signature, IHDR, a little data
  // Decoding it fails (so the pixels are what info no longer reads)...
  const auto render =
      lftest::run_lfview({"render", dir + "/cut.png", "--mi", "7", "-o", dir + "/out.png"});
  CHECK(render.exit_code == 2);
  // ...while info describes it from the header.
  const auto r = lftest::run_lfview({"info", dir + "/cut.png", "--mi", "7"});
  CHECK(r.exit_code == 0);
  CHECK(r.out.find("224 x 168 pixels") != std::string::npos);
  CHECK(r.out.find("24 rows x 32 cols") != std::string::npos);
}
