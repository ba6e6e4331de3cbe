// End to end: `lfview depth` and `lfview render --algo dm|db`, their outputs
// and their one-line errors with exit status 2.
#include <doctest/doctest.h>

#include <fstream>
#include <sstream>

#include "lfview/image/image_io.hpp"
#include "lfview/render/disparity_io.hpp"
#include "lfview/util/error.hpp"
#include "support/run_command.hpp"
#include "support/scenes.hpp"

namespace {

std::string slurp(const std::string& path) {
  return lftest::read_text(path);
}

void write(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// A small light field file: 4 x 5 MIs of 11 pixels, constant disparity 2.
std::string small_light_field(const std::string& dir) {
  const std::string path = dir + "/lf.png";
  lf::save_png(path, lftest::shifted_scene(4, 5, 11, 2).image);
  return path;
}

void check_input_error(const std::vector<std::string>& args, const std::string& mentions) {
  CAPTURE(mentions);
  const lftest::CommandResult r = lftest::run_lfview(args);
  CHECK(r.exit_code == 2);
  CHECK(r.err.find(mentions) != std::string::npos);
  CHECK(r.err.find('\n') == r.err.size() - 1);  // exactly one line
}

}  // namespace

TEST_CASE("lfview depth demo: CSV, colour picture and raw 16-bit agree, statistics printed") {
  const std::string dir = lftest::scratch_dir("depth_demo");
  const auto csv = lftest::run_lfview({"depth", "demo", "--block", "7", "-o", dir + "/k.csv"});
  REQUIRE(csv.exit_code == 0);
  for (const char* word : {"min", "max", "mean", "median", "mode", "std"})
    CHECK(csv.out.find(word) != std::string::npos);
  const lf::DisparityMap k = lf::load_disparity_csv(dir + "/k.csv");
  CHECK(k.rows == 24);
  CHECK(k.cols == 32);
  CHECK(k.at(0, 0) == 7);
  REQUIRE(lftest::run_lfview({"depth", "demo", "--block", "7", "-o", dir + "/raw.png", "--raw"})
              .exit_code == 0);
  const lf::Image raw = lf::load_image(dir + "/raw.png");
  CHECK(raw.bits() == 16);
  CHECK(raw.channels() == 1);
  REQUIRE(raw.width() == 32);
  for (size_t q = 0; q < k.k.size(); ++q) CHECK(raw.data16()[q] == k.k[q]);
  REQUIRE(lftest::run_lfview({"depth", "demo", "--block", "7", "-o", dir + "/k.png"}).exit_code ==
          0);
  const lf::Image pic = lf::load_image(dir + "/k.png");
  CHECK(pic.channels() == 3);
  CHECK(pic.width() > 32 * 10);  // cells plus a legend
}

TEST_CASE("lfview render --kmap: renders from a saved map exactly as from the estimate") {
  const std::string dir = lftest::scratch_dir("render_kmap");
  const std::string file = small_light_field(dir);
  REQUIRE(lftest::run_lfview({"depth", file, "--mi", "11", "--block", "3", "-o", dir + "/k.csv"})
              .exit_code == 0);
  CHECK(slurp(dir + "/k.csv") == "2,2,2,2,2\n2,2,2,2,2\n2,2,2,2,2\n2,2,2,2,2\n");
  for (const char* algo : {"dm", "db"}) {
    const std::vector<std::string> wsp = std::string(algo) == "db"
                                             ? std::vector<std::string>{"--wsp", "1.5"}
                                             : std::vector<std::string>{};
    std::vector<std::string> ca = {"render", file,      "--mi", "11", "--algo",
                                   algo,     "--block", "3",    "-o", dir + "/a.png"};
    std::vector<std::string> cb = {"render", file,     "--mi",         "11", "--algo",
                                   algo,     "--kmap", dir + "/k.csv", "-o", dir + "/b.png"};
    ca.insert(ca.end(), wsp.begin(), wsp.end());
    cb.insert(cb.end(), wsp.begin(), wsp.end());
    const auto a = lftest::run_lfview(ca);
    const auto b = lftest::run_lfview(cb);
    REQUIRE(a.exit_code == 0);
    REQUIRE(b.exit_code == 0);
    CHECK(slurp(dir + "/a.png") == slurp(dir + "/b.png"));
  }
}

TEST_CASE("lfview depth and render dm/db: invalid input is one line on stderr and exit status 2") {
  const std::string dir = lftest::scratch_dir("depth_errors");
  const std::string file = small_light_field(dir);
  const std::vector<std::string> lf = {file, "--mi", "11"};
  auto with = [&](std::vector<std::string> head, std::vector<std::string> tail) {
    head.insert(head.end(), lf.begin(), lf.end());
    head.insert(head.end(), tail.begin(), tail.end());
    return head;
  };
  check_input_error(with({"depth"}, {"--block", "4", "-o", dir + "/k.csv"}), "--block 4");
  check_input_error(with({"depth"}, {"--block", "0", "-o", dir + "/k.csv"}), "--block 0");
  check_input_error(with({"depth"}, {"--alpha", "-1", "-o", dir + "/k.csv"}), "--alpha");
  check_input_error(with({"depth"}, {"--alpha", "nan", "-o", dir + "/k.csv"}), "--alpha");
  check_input_error(with({"depth"}, {"--pov", "0,5", "-o", dir + "/k.csv"}), "--pov 0,5");
  check_input_error(with({"depth"}, {"-o", dir + "/k.txt"}), ".csv");
  check_input_error(with({"depth"}, {"--raw", "-o", dir + "/k.csv"}), "--raw");
  check_input_error(with({"render"}, {"--algo", "db", "--wsp", "0.5", "-o", dir + "/o.png"}),
                    "--wsp 0.5");
  check_input_error(with({"render"}, {"--algo", "dm", "--block", "6", "-o", dir + "/o.png"}),
                    "--block 6");
  check_input_error(with({"render"}, {"--algo", "dm", "--alpha", "-0.1", "-o", dir + "/o.png"}),
                    "--alpha");
  write(dir + "/small.csv", "1,1,1\n1,1,1\n");
  check_input_error(
      with({"render"}, {"--algo", "dm", "--kmap", dir + "/small.csv", "-o", dir + "/o.png"}),
      "small.csv");
  write(dir + "/bad.csv", "1,1,1,1,1\n1,1,x,1,1\n1,1,1,1,1\n1,1,1,1,1\n");
  check_input_error(
      with({"render"}, {"--algo", "db", "--kmap", dir + "/bad.csv", "-o", dir + "/o.png"}),
      "line 2");
  write(dir + "/ragged.csv", "1,1,1,1,1\n1,1,1,1\n");
  check_input_error(
      with({"render"}, {"--algo", "db", "--kmap", dir + "/ragged.csv", "-o", dir + "/o.png"}),
      "line 2");
  write(dir + "/big.csv", "1,1,1,1,1\n1,1,1,1,1\n1,1,1,20,1\n1,1,1,1,1\n");
  check_input_error(
      with({"render"}, {"--algo", "dm", "--kmap", dir + "/big.csv", "-o", dir + "/o.png"}),
      "micro image (2, 3) has K 20");
  check_input_error(
      with({"render"}, {"--algo", "dm", "--kmap", dir + "/missing.csv", "-o", dir + "/o.png"}),
      "missing.csv");
  // A single micro image has no neighbours to estimate from...
  lf::save_png(dir + "/one.png", lftest::random_scene(1, 1, 11, 3, 8, 1).image);
  check_input_error({"depth", dir + "/one.png", "--mi", "11", "-o", dir + "/k.csv"}, "1x1");
  // ...but renders from a given map.
  write(dir + "/one.csv", "3\n");
  CHECK(lftest::run_lfview({"render", dir + "/one.png", "--mi", "11", "--algo", "db", "--kmap",
                            dir + "/one.csv", "-o", dir + "/one-db.png"})
            .exit_code == 0);
  // No partial output after an error.
  CHECK_FALSE(std::ifstream(dir + "/o.png").good());
}

TEST_CASE("disparity CSV parsing: whitespace and CRLF tolerated, malformed text refused") {
  const lf::DisparityMap k = lf::parse_disparity_csv("1, 2 ,3\r\n4,5,6\r\n\n", "k.csv");
  CHECK(k.rows == 2);
  CHECK(k.cols == 3);
  CHECK(k.k == std::vector<int>{1, 2, 3, 4, 5, 6});
  CHECK(lf::parse_disparity_csv(lf::disparity_csv(k), "k.csv") == k);
  for (const char* bad :
       {"", "\n\n", "1,2\n3\n", "1,,2\n", "1,2,\n", "1,-2\n", "1.5\n", "1\n\n2\n", "9999999999\n"})
    CHECK_THROWS_AS(lf::parse_disparity_csv(bad, "k.csv"), lf::InputError);
}

TEST_CASE(
    "lfview depth --method: robust writes the same map as its library call, thesis is the "
    "default, a bad name is one line with exit 2") {
  const std::string dir = lftest::scratch_dir("depth_method");
  const std::string lf_path = small_light_field(dir);
  const auto robust = lftest::run_lfview(
      {"depth", lf_path, "--mi", "11", "--method", "robust", "--block", "3", "-o", dir + "/r.csv"});
  REQUIRE(robust.exit_code == 0);
  CHECK(robust.out.find("robust") != std::string::npos);
  lf::DisparityParams p;
  p.method = lf::DisparityMethod::Robust;
  p.block = 3;
  CHECK(lf::load_disparity_csv(dir + "/r.csv").k ==
        lf::estimate_disparity(lftest::shifted_scene(4, 5, 11, 2), p).k);
  const auto plain =
      lftest::run_lfview({"depth", lf_path, "--mi", "11", "--block", "3", "-o", dir + "/t.csv"});
  const auto thesis = lftest::run_lfview({"depth", lf_path, "--mi", "11", "--method", "thesis",
                                          "--block", "3", "-o", dir + "/t2.csv"});
  REQUIRE(plain.exit_code == 0);
  REQUIRE(thesis.exit_code == 0);
  CHECK(slurp(dir + "/t.csv") == slurp(dir + "/t2.csv"));
  CHECK(plain.out.find("alpha 0.0625") != std::string::npos);
  check_input_error({"depth", lf_path, "--mi", "11", "--method", "sgm", "-o", dir + "/x.csv"},
                    "--method sgm: the estimator must be thesis");
}

TEST_CASE(
    "lfview render --subpixel and --region: a region's picture is that part of the whole one, "
    "bad use is one line with exit 2") {
  const std::string dir = lftest::scratch_dir("render_subpixel_region");
  const std::string file = small_light_field(dir);
  const std::vector<std::string> base = {"render", file,       "--mi",   "11",      "--algo",
                                         "db",     "--method", "robust", "--block", "3"};
  auto with = [&](std::vector<std::string> tail) {
    std::vector<std::string> a = base;
    a.insert(a.end(), tail.begin(), tail.end());
    return a;
  };
  REQUIRE(lftest::run_lfview(with({"--subpixel", "on", "-o", dir + "/sub.png"})).exit_code == 0);
  REQUIRE(lftest::run_lfview(with({"-o", dir + "/whole.png"})).exit_code == 0);
  REQUIRE(lftest::run_lfview(with({"--region", "1,2,2,3", "-o", dir + "/part.png"})).exit_code ==
          0);
  const lf::Image whole = lf::load_image(dir + "/whole.png"),
                  part = lf::load_image(dir + "/part.png");
  const int M = whole.width() / 5;
  REQUIRE(part.width() == 3 * M);
  REQUIRE(part.height() == 2 * M);
  int differ = 0;
  for (int y = 0; y < part.height(); ++y)
    for (int x = 0; x < part.width(); ++x)
      for (int ch = 0; ch < 3; ++ch)
        differ += part.get(x, y, ch) != whole.get(2 * M + x, M + y, ch);
  CHECK(differ == 0);
  check_input_error(
      {"render", file, "--mi", "11", "--algo", "db", "--subpixel", "on", "-o", dir + "/x.png"},
      "--subpixel on needs a map with sub-pixel patch sizes");
  check_input_error(with({"--region", "3,0,2,1", "-o", dir + "/x.png"}), "--region 3,0,2,1");
  check_input_error(with({"--region", "1,2", "-o", dir + "/x.png"}), "--region 1,2: expected");
  check_input_error(
      {"render", file, "--mi", "11", "--algo", "sspb", "--region", "0,0,1,1", "-o", dir + "/x.png"},
      "--region applies to dm and db only");
}
