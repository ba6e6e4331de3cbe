// `lfview batch`: plan parsing and expansion, incremental rendering.
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "lfview/study/batch.hpp"
#include "lfview/util/error.hpp"
#include "lfview/image/image_io.hpp"
#include "support/run_command.hpp"

using nlohmann::json;

namespace {

json tiny_plan() {
  return json::parse(R"({
    "lfview_plan": 1, "name": "tiny", "seed": 7, "image_height": 60,
    "contents": { "demo": { "demo": { "mi": 15, "rows": 4, "cols": 5 } },
                  "two": { "preset": "two-planes", "mi": 15, "rows": 4, "cols": 5, "seed": 3 } },
    "tests": [
      { "id": "t1", "rule": "against", "a": { "algorithm": "ssp" }, "b": { "algorithm": "sspb" },
        "cases": [ { "content": "demo", "ps": 3 }, { "content": "demo", "ps": 5 } ], "groups": 2 },
      { "id": "t2", "rule": "combinations",
        "images": [ { "content": "demo", "algorithm": "sspb", "ps": 3 },
                    { "content": "demo", "algorithm": "sspb", "ps": 5 },
                    { "content": "demo", "algorithm": "sspb", "ps": 7 } ], "groups": 3 },
      { "id": "t3", "rule": "against", "a": { "algorithm": "dm" }, "b": { "algorithm": "db" },
        "cases": [ { "content": "two", "alpha": 0 } ] }
    ],
    "versions": 3 })");
}

std::filesystem::file_time_type mtime(const std::string& p) {
  return std::filesystem::last_write_time(p);
}

}  // namespace

TEST_CASE(
    "plan: rules expand to pairs, shared images are unique, groups and versions follow table 8") {
  const lf::Plan plan = lf::parse_plan(tiny_plan(), "tiny.json", ".");
  REQUIRE(plan.tests.size() == 3);
  CHECK(plan.tests[0].pairs.size() == 2);
  CHECK(plan.tests[1].pairs.size() == 3);  // C(3, 2)
  // t1's SSPB images are t2's first two: 2 SSP + 3 SSPB images in all.
  CHECK(plan.images.size() == 7);  // and a DM and a DB image of the synthetic preset
  CHECK(plan.tests[2].pairs[0].a == "two-dm-a0");
  CHECK(plan.tests[0].pairs[0].a == "demo-ssp-ps3");
  CHECK(plan.tests[0].pairs[0].b == "demo-sspb-ps3-ws3");
  CHECK(plan.tests[1].pairs[2].a == "demo-sspb-ps5-ws7");
  CHECK(plan.tests[1].pairs[2].b == "demo-sspb-ps7-ws9");
  CHECK(plan.tests[0].groups.at("A") == std::vector<std::string>{"t1-01"});
  CHECK(plan.tests[0].groups.at("B") == std::vector<std::string>{"t1-02"});
  REQUIRE(plan.versions.size() == 3);
  CHECK(plan.versions[0].at("t1") == "A");
  CHECK(plan.versions[1].at("t1") == "B");
  CHECK(plan.versions[2].at("t1") == "A");  // (v-1) mod 2
  CHECK(plan.versions[2].at("t2") == "C");
  const json session = lf::session_json(plan);
  CHECK(session["lfview_session"] == 1);
  CHECK(session["images"].size() == 7);
  CHECK(session["versions"][1]["groups"]["t2"] == "B");
  CHECK(session["versions"][1]["groups"]["t3"] == "A");
}

TEST_CASE("plan: every problem is reported before rendering, with its place") {
  json p = tiny_plan();
  p["tests"][0]["a"]["algorithm"] = "foo";
  p["tests"][1]["images"][1]["ps"] = 4;               // even SSPB patch
  p["tests"][1]["images"][2]["ws"] = 17;              // larger than the 15-pixel MI
  p["tests"][1]["images"][0]["content"] = "missing";  // no such content
  p["tests"][1]["images"][0]["colour"] = 1;           // unknown key
  p["contents"]["file"] = {{"file", "no-such-file.png"}, {"mi", 10}};
  try {
    lf::parse_plan(p, "bad.json", ".");
    FAIL("a bad plan was accepted");
  } catch (const lf::InputError& e) {
    const std::string m = e.what();
    INFO(m);
    CHECK(m.find("bad.json: tests[0].cases[0] (a).algorithm: 'foo'") != std::string::npos);
    CHECK(m.find("tests[1].images[1]: --ps 4") != std::string::npos);
    CHECK(m.find("tests[1].images[2]: --ws 17") != std::string::npos);
    CHECK(m.find("tests[1].images[0].colour: unknown key") != std::string::npos);
    CHECK(m.find("contents.file: cannot open") != std::string::npos);
    CHECK(std::count(m.begin(), m.end(), '\n') >= 4);  // one line per problem
  }
}

TEST_CASE(
    "batch: renders once, re-running renders nothing, a changed parameter re-renders only its "
    "images") {
  const std::string dir = lftest::scratch_dir("batch_incremental");
  const std::string plan_path = dir + "/plan.json";
  json p = tiny_plan();
  std::ofstream(plan_path) << p.dump(2);
  auto r = lftest::run_lfview({"batch", plan_path, "-o", dir + "/out"});
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("7 images: 7 rendered, 0 unchanged kept") != std::string::npos);
  const lf::Image first = lf::load_image(dir + "/out/images/demo-sspb-ps5-ws7.png");
  CHECK(first.height() == 60);
  CHECK(first.width() == 75);  // 5 x 4 MIs at any patch size: 5:4 kept
  const auto kept_time = mtime(dir + "/out/images/demo-ssp-ps3.png");

  r = lftest::run_lfview({"batch", plan_path, "-o", dir + "/out"});
  CHECK(r.out.find("7 images: 0 rendered, 7 unchanged kept") != std::string::npos);

  // A wider window for the PS 7 image: exactly that image changes.
  p["tests"][1]["images"][2]["ws"] = 11;
  std::ofstream(plan_path) << p.dump(2);
  r = lftest::run_lfview({"batch", plan_path, "-o", dir + "/out"});
  CHECK(r.out.find("7 images: 1 rendered, 6 unchanged kept, 1 stale removed") != std::string::npos);
  CHECK(std::filesystem::exists(dir + "/out/images/demo-sspb-ps7-ws11.png"));
  CHECK_FALSE(std::filesystem::exists(dir + "/out/images/demo-sspb-ps7-ws9.png"));
  CHECK(mtime(dir + "/out/images/demo-ssp-ps3.png") == kept_time);

  // A changed content (its size) re-renders everything of it, and only that.
  p["contents"]["demo"]["demo"]["rows"] = 5;
  std::ofstream(plan_path) << p.dump(2);
  r = lftest::run_lfview({"batch", plan_path, "-o", dir + "/out"});
  CHECK(r.out.find("7 images: 5 rendered, 2 unchanged kept") != std::string::npos);
  const json session = json::parse(std::ifstream(dir + "/out/session.json"));
  CHECK(session["images"].size() == 7);
  CHECK(session["tests"][1]["pairs"].size() == 3);
}

TEST_CASE("batch: a bad plan exits 2 and renders nothing") {
  const std::string dir = lftest::scratch_dir("batch_bad");
  json p = tiny_plan();
  p["tests"][1]["images"][1]["algorithm"] = "dx";
  std::ofstream(dir + "/plan.json") << p.dump();
  const auto r = lftest::run_lfview({"batch", dir + "/plan.json", "-o", dir + "/out"});
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("tests[1].images[1].algorithm: 'dx'") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir + "/out"));
  std::ofstream(dir + "/broken.json") << "{ \"lfview_plan\": 1, ";
  CHECK(lftest::run_lfview({"batch", dir + "/broken.json", "-o", dir + "/out"}).exit_code == 2);
}

// Security: a manifest is input. Its ids must not reach outside images/.
TEST_CASE("batch: a forged manifest id with ../ deletes nothing outside the output folder") {
  const std::string dir = lftest::scratch_dir("batch_manifest_forged");
  std::filesystem::create_directories(dir + "/a/b/out/images");
  lftest::write_text(dir + "/a/victim.png", "keep");
  lftest::write_text(dir + "/a/b/out/images/stale.png", "old");
  std::filesystem::create_symlink(dir + "/a/victim.png", dir + "/a/b/out/images/link.png");
  const json forged = {{"lfview_manifest", 1},
                       {"images", json::array({{{"id", "../../victim"}, {"key", "k"}},
                                               {{"id", "stale"}, {"key", "k"}}})}};
  lftest::write_text(dir + "/a/b/out/manifest.json", forged.dump());
  json p = tiny_plan();
  p["tests"] = json::array({p["tests"][0]});
  lftest::write_text(dir + "/plan.json", p.dump());
  auto r = lftest::run_lfview({"batch", dir + "/plan.json", "-o", dir + "/a/b/out", "-q"});
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.err.find("\"../../victim\" is not an identifier") != std::string::npos);
  CHECK(lftest::read_text(dir + "/a/victim.png") == "keep");
  CHECK(std::filesystem::exists(
      dir + "/a/b/out/images/stale.png"));  // untrusted manifest: nothing removed

  // A valid manifest naming a link: the link is not a stale image of ours.
  const json linked = {
      {"lfview_manifest", 1},
      {"images", json::array({{{"id", "link"}, {"key", "k"}}, {{"id", "stale"}, {"key", "k"}}})}};
  lftest::write_text(dir + "/a/b/out/manifest.json", linked.dump());
  r = lftest::run_lfview({"batch", dir + "/plan.json", "-o", dir + "/a/b/out", "-q"});
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("1 stale removed") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir + "/a/b/out/images/stale.png"));
  CHECK(std::filesystem::is_symlink(dir + "/a/b/out/images/link.png"));
  CHECK(lftest::read_text(dir + "/a/victim.png") == "keep");
}

TEST_CASE("plan: \"method\": \"robust\" chooses the robust estimator for DM/DB and names the image") {
  json p = tiny_plan();
  p["tests"][2]["cases"][0]["method"] = "robust";
  const lf::Plan plan = lf::parse_plan(p, "tiny.json", ".");
  CHECK(plan.tests[2].pairs[0].a == "two-dm-a0-mrobust");
  for (const lf::PlanImage& im : plan.images)
    if (im.id == "two-dm-a0-mrobust") CHECK(im.settings.method == lf::DisparityMethod::Robust);
  CHECK(lf::parse_plan(tiny_plan(), "tiny.json", ".").tests[2].pairs[0].a == "two-dm-a0");
  p["tests"][2]["cases"][0]["method"] = "sgm";
  try {
    lf::parse_plan(p, "bad.json", ".");
    FAIL("a bad method was accepted");
  } catch (const lf::InputError& e) {
    CHECK(std::string(e.what()).find(".method: must be \"thesis\"") != std::string::npos);
  }
}
