// `lfview synth` end to end: the files it writes and its errors.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "lfview/image/image_io.hpp"
#include "lfview/render/disparity_io.hpp"
#include "support/run_command.hpp"

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST_CASE("synth cli: writes the lenslet, K map, textured map, ground truth and sidecar") {
  const std::string dir = lftest::scratch_dir("synth-cli");
  auto r = lftest::run_lfview({"synth", "two-planes", "--mi", "15", "--grid", "4x6", "--noise", "1",
                               "--dead", "1,2", "--flip", "-o", dir + "/x.png"});
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("4x6 micro images") != std::string::npos);
  const lf::Image lenslet = lf::load_image(dir + "/x.png");
  CHECK(lenslet.width() == 90);
  CHECK(lenslet.height() == 60);
  const std::string k = slurp(dir + "/x-k.csv");
  CHECK(std::count(k.begin(), k.end(), '\n') == 4);
  CHECK(k.substr(0, k.find('\n')) == "3,3,3,3,3,3");  // preset_patch(15, 0.19) at the top row
  CHECK(std::count(k.begin(), k.end(), ',') == 4 * 5);
  CHECK(slurp(dir + "/x-textured.csv").substr(12 + 4, 1) == "0");  // MI (1, 2) is dead
  const lf::Image gt = lf::load_image(dir + "/x-gt.png");
  CHECK(gt.width() == 6 * 5);  // the largest patch size, 5
  const auto side = nlohmann::json::parse(slurp(dir + "/x.json"));
  CHECK(side["mi"] == 15);
  CHECK(side["grid"] == nlohmann::json::array({4, 6}));
  CHECK(side["flip"] == true);
  CHECK(side["seed"] == 1);
  CHECK(side["layers"].size() == 2);
  CHECK(side["offset"] == nlohmann::json::array({0.0, 0.0}));
  CHECK(side["generated"]["ground_truth_scale"] == 5);
  // The K map is in the format of `lfview depth`: DM renders from it.
  const lf::DisparityMap truth = lf::load_disparity_csv(dir + "/x-k.csv");
  CHECK(truth.rows == 4);
  CHECK(lf::disparity_csv(truth) == k);
  auto dm = lftest::run_lfview({"render", dir + "/x.png", "--mi", "15", "--flip", "--algo", "dm",
                                "--kmap", dir + "/x-k.csv", "-o", dir + "/dm.png"});
  CHECK(dm.exit_code == 0);
  CHECK(lf::load_image(dir + "/dm.png").width() == 6 * 5);
  // The sidecar is a scene file: it regenerates the same bytes.
  auto again = lftest::run_lfview({"synth", dir + "/x.json", "-o", dir + "/y.png"});
  REQUIRE(again.exit_code == 0);
  CHECK(slurp(dir + "/x.png") == slurp(dir + "/y.png"));
  auto seeded = lftest::run_lfview({"synth", dir + "/x.json", "--seed", "9", "-o", dir + "/z.png"});
  REQUIRE(seeded.exit_code == 0);
  CHECK(slurp(dir + "/x.png") != slurp(dir + "/z.png"));
}

TEST_CASE("synth cli: 16-bit output, lists presets") {
  const std::string dir = lftest::scratch_dir("synth-cli-16");
  REQUIRE(lftest::run_lfview({"synth", "plane", "--mi", "9", "--grid", "2x3", "--bits", "16", "-o",
                              dir + "/p.png"})
              .exit_code == 0);
  CHECK(lf::load_image(dir + "/p.png").bits() == 16);
  CHECK(lf::load_image(dir + "/p-gt.png").bits() == 16);
  auto list = lftest::run_lfview({"synth", "--list"});
  CHECK(list.exit_code == 0);
  CHECK(list.out.find("portrait") != std::string::npos);
}

TEST_CASE("synth cli: bad input exits 2 with one line and writes nothing") {
  const std::string dir = lftest::scratch_dir("synth-cli-bad");
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"synth", "nonesuch", "-o", dir + "/a.png"},
           {"synth", "plane", "--grid", "0x5", "-o", dir + "/a.png"},
           {"synth", "plane", "--mi", "abc", "-o", dir + "/a.png"},
           {"synth", "plane", "--dead", "99,99", "-o", dir + "/a.png"},
           {"synth", "plane", "--vignetting", "2", "-o", dir + "/a.png"},
           {"synth", "plane", "--noise", "-1", "-o", dir + "/a.png"},
           {"synth", "plane", "--seed", "-3", "-o", dir + "/a.png"},
           {"synth", "plane", "-o", dir + "/a.jpg"},
           {"synth", "plane"}}) {
    auto r = lftest::run_lfview(args);
    CAPTURE(args[1]);
    CHECK(r.exit_code == 2);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  }
  CHECK(std::filesystem::is_empty(dir));
}

TEST_CASE("synth cli: the four files beside -o are checked before any work") {
  namespace fs = std::filesystem;
  const std::string dir = lftest::scratch_dir("synth-set");
  fs::create_directory(dir + "/s.json");  // the sidecar's name is taken by a folder
  const auto r = lftest::run_lfview_expecting_one_line_error(
      {"synth", "plane", "--mi", "5", "--grid", "4x4", "-o", dir + "/s.png"});
  CHECK(r.err.find("-o (s.json) '" + dir + "/s.json': cannot write: it is a directory") !=
        std::string::npos);
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(dir)) left.push_back(e.path().filename().string());
  CHECK(left == std::vector<std::string>{"s.json"});  // no image, map or temporary
}
