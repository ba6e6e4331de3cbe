// The parameter table seen from outside: every command's options, the
// viewer's `set` and its sidecars come from the same rows, and old spellings
// still work with a note.
#include <doctest/doctest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "lfview/render/param_table.hpp"
#include "support/run_command.hpp"

using lftest::run_lfview;

TEST_CASE(
    "param table: render, depth, view and shot have an option for each of their rows, with its "
    "default") {
  const std::string render = run_lfview({"render", "--help"}).out;
  const std::string depth = run_lfview({"depth", "--help"}).out;
  const std::string shot = run_lfview({"shot", "--help"}).out;
  const std::string view = run_lfview({"view", "--help"}).out;
  for (const lf::ParamDef& d : lf::param_table()) {
    CAPTURE(d.name);
    const std::string opt = "--" + d.name + " ";
    CHECK(render.find(opt) != std::string::npos);
    CHECK((depth.find(opt) != std::string::npos) == d.estimator);
    CHECK((shot.find(opt) != std::string::npos) == d.viewer);
    CHECK((view.find(opt) != std::string::npos) == d.viewer);
  }
  // Defaults from the table, no parser type labels.
  CHECK(render.find("Default " + lf::param_table()[0].default_text) != std::string::npos);
  CHECK(render.find("TEXT") == std::string::npos);
  CHECK(render.find("INT") == std::string::npos);
}

TEST_CASE(
    "param table: a saved sidecar holds exactly the rows of the tab's algorithm, and the camera") {
  const std::string dir = lftest::scratch_dir("param_sidecar");
  for (const char* tab : {"av", "ssp", "sspb", "dm", "db"}) {
    CAPTURE(tab);
    const auto r =
        run_lfview({"shot", "--size", "320x200", "--demo-size", "15,4,5", "--tab", tab, "--do",
                    std::string("save ") + dir + "/" + tab + ".png", "-o", dir + "/a.png"});
    REQUIRE(r.exit_code == 0);
    std::ifstream in(dir + "/" + tab + ".json");
    const nlohmann::json j = nlohmann::json::parse(in);
    std::set<std::string> keys, expected;
    for (auto it = j["parameters"].begin(); it != j["parameters"].end(); ++it)
      keys.insert(it.key());
    for (const lf::ParamDef& d : lf::param_table())
      if (d.viewer && d.applies_to(lf::parse_algorithm(tab))) expected.insert(d.json_key);
    CHECK(keys == expected);
    CHECK(j["camera"]["mi_pitch"] == nlohmann::json::array({15.0, 15.0}));
    CHECK(j["camera"]["flip"] == false);
  }
}

TEST_CASE(
    "param table: a viewer script with the old spellings still runs, the old per-tab flip names "
    "the camera") {
  const std::string dir = lftest::scratch_dir("param_old");
  auto r =
      run_lfview({"shot", "--size", "320x200", "--tab", "sspb", "--do",
                  "set sigma-x 3; set sigma-y 5; save " + dir + "/r.png", "-o", dir + "/a.png"});
  REQUIRE(r.exit_code == 0);
  std::ifstream in(dir + "/r.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  CHECK(j["parameters"]["sigma"] == nlohmann::json::array({3.0, 5.0}));
  r = run_lfview(
      {"shot", "--size", "320x200", "--tab", "sspb", "--do", "set flip on", "-o", dir + "/a.png"});
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("camera flip on") != std::string::npos);
  // On the command line: a note, and the value used.
  r = run_lfview({"render", "demo", "--algo", "sspb", "--sigma-x", "3", "-o", dir + "/o.png"});
  CHECK(r.exit_code == 0);
  CHECK(r.err.find("--sigma-x is deprecated: use sigma SX,SY") != std::string::npos);
}

TEST_CASE("camera: the viewer's camera command re-grids the light field for every tab") {
  const std::string dir = lftest::scratch_dir("viewer_camera");
  const auto r =
      run_lfview({"shot", "--size", "320x200", "--demo-size", "16,4,5", "--tab", "ssp", "--do",
                  "camera mi 8; camera flip on; set ps 3; save " + dir + "/r.png; tab av; save " +
                      dir + "/av.png",
                  "-o", dir + "/a.png"});
  REQUIRE(r.exit_code == 0);
  std::ifstream in(dir + "/r.json"), av(dir + "/av.json");
  const nlohmann::json j = nlohmann::json::parse(in), k = nlohmann::json::parse(av);
  CHECK(j["camera"]["mi_pitch"] == nlohmann::json::array({8.0, 8.0}));
  CHECK(j["camera"]["flip"] == true);
  CHECK(k["camera"]["flip"] == true);  // the same camera in every tab
  CHECK(j["width"] == 10 * 3);         // 80 / 8 columns of MIs
}

TEST_CASE("camera: the viewer's Find grid (camera find) fills the camera from the image") {
  const std::string dir = lftest::scratch_dir("viewer_find_grid");
  REQUIRE(run_lfview({"synth", "two-planes", "-q", "--mi", "31.3", "--grid", "26x32", "--rotation",
                      "1.2", "--offset", "24.3,19.6", "--vignetting", "0.5", "-o", dir + "/t.png"})
              .exit_code == 0);
  const auto r = run_lfview({"shot", dir + "/t.png", "--size", "320x200", "--tab", "ssp", "--do",
                             "camera mi 30; camera rotation 0; camera find; save " + dir + "/r.png",
                             "-o", dir + "/a.png"});
  REQUIRE(r.exit_code == 0);
  std::ifstream in(dir + "/r.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  CHECK(j["camera"]["mi_pitch"][0].get<double>() == doctest::Approx(31.3).epsilon(0.002));
  CHECK(j["camera"]["rotation"].get<double>() == doctest::Approx(1.2).epsilon(0.05));
}
