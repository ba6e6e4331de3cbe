// `lfview batch`: plan parsing and expansion, incremental rendering.
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "lfview/analysis/design.hpp"
#include "lfview/image/image_io.hpp"
#include "lfview/study/batch.hpp"
#include "lfview/study/schedule.hpp"
#include "lfview/study/session.hpp"
#include "lfview/util/error.hpp"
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

TEST_CASE("plan: a training section gives a session whose practice rows the analysis leaves out") {
  json j = tiny_plan();
  j["training"] = {{"random", 2}};
  const lf::Plan random = lf::parse_plan(j, "tiny.json", ".");
  REQUIRE(random.training.size() == 2);
  CHECK(random.training[0].id == "train-01");
  CHECK(random.images.size() == 7);  // drawn from the plan's own images
  CHECK(lf::parse_plan(j, "tiny.json", ".").training[1].b ==
        random.training[1].b);  // the seed's draw

  j["training"] =
      json::parse(R"({ "rule": "against", "a": { "algorithm": "av" }, "b": { "algorithm": "ssp" },
                                   "cases": [ { "content": "demo", "ps": 3 } ] })");
  const lf::Plan chosen = lf::parse_plan(j, "tiny.json", ".");
  REQUIRE(chosen.training.size() == 1);
  CHECK(chosen.training[0].a == "demo-av");
  CHECK(chosen.tests.size() == 3);  // the training is no test

  const lf::Session s = lf::parse_session(lf::session_json(chosen), "session.json", "");
  REQUIRE(s.training.size() == 1);
  const auto schedule = lf::build_schedule(s, 1, "P01");
  CHECK(schedule.front().label == "T1");
  // Votes for the whole schedule: the training row is counted and skipped.
  std::vector<lf::analysis::VoteRecord> votes;
  for (const auto& t : schedule) {
    lf::analysis::VoteRecord v;
    v.participant = "P01", v.session = s.name, v.version = "1", v.trial = t.label,
    v.pair_id = t.pair_id;
    v.order = t.order == lf::PairOrder::XY ? lf::analysis::Order::XY : lf::analysis::Order::YX;
    v.left = t.left->path, v.right = t.right->path, v.score = 1;
    votes.push_back(v);
  }
  const lf::analysis::Dataset d = lf::analysis::build_dataset(votes, nullptr);
  CHECK(d.training_votes == 1);
  CHECK(d.judgements.size() == schedule.size() - 1);

  j["training"] = {{"random", 99}};
  CHECK_THROWS_WITH(lf::parse_plan(j, "tiny.json", "."), doctest::Contains("training.random"));
}
