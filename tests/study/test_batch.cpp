// `lfview batch`: plan parsing and expansion, incremental rendering.
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>

#include "lfview/analysis/design.hpp"
#include "lfview/image/image_io.hpp"
#include "lfview/study/batch.hpp"
#include "lfview/study/schedule.hpp"
#include "lfview/study/session.hpp"
#include "lfview/util/error.hpp"
#include "support/run_command.hpp"
#include "support/test_images.hpp"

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

namespace {

std::string plan_error(const json& p) {
  try {
    lf::parse_plan(p, "plan.json", ".");
  } catch (const lf::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("plan: wrong types and out-of-range numbers join the problem list, before conversions") {
  struct Case {
    void (*edit)(json&);
    const char* expected;
  };
  const Case cases[] = {
      {[](json& p) { p["name"] = 5; }, "plan.json: name: expected a string, got 5"},
      {[](json& p) { p["tests"][0]["rule"] = 7; },
       "plan.json: tests[0].rule: expected a string, got 7"},
      {[](json& p) { p["contents"]["demo"]["flip"] = nullptr; },
       "plan.json: contents.demo.flip: expected true or false, got null"},
      {[](json& p) {
         p["tests"][1]["rule"] = "pairs";
         p["tests"][1]["pairs"] = json::array({json::array({"x", "y"})});
       },
       "plan.json: tests[1].images: expected an object name -> image, got an array"},
      {[](json& p) { p["lfview_plan"] = 1e20; },
       "plan.json: lfview_plan: expected an integer 1..1, got 1e+20"},
      {[](json& p) { p["contents"]["demo"]["demo"]["mi"] = 1e300; },
       "plan.json: contents.demo.demo.mi: expected an integer 8..200, got 1e+300"},
      // It wrapped to 9 and rendered silently.
      {[](json& p) { p["contents"]["demo"]["demo"]["mi"] = 4294967305u; },
       "plan.json: contents.demo.demo.mi: expected an integer 8..200, got 4294967305"},
      {[](json& p) { p["contents"]["two"]["mi"] = 1e300; },
       "plan.json: contents.two.mi: expected a number 1..4096, got 1e+300"},
      {[](json& p) { p["contents"]["two"]["rows"] = 1e20; },
       "plan.json: contents.two.rows: expected an integer 1..100000, got 1e+20"},
      {[](json& p) {
         p["contents"]["f"] = {{"file", "x.png"}, {"mi", 1e300}};
       },
       "plan.json: contents.f: mi_pitch: must be a pitch in pixels 1..65535"},  // the old "mi": the
                                                                                // camera's
      {[](json& p) { p["tests"][1]["images"][0]["ps"] = 3.5; },
       "plan.json: tests[1].images[0].ps: ps 3.5: must be an integer 1..65535"},  // the parameter
                                                                                  // table's check
      {[](json& p) { p["tests"][1]["images"][0]["ps"] = 1e20; },
       "plan.json: tests[1].images[0].ps: ps 1e+20: must be an integer 1..65535"},
      {[](json& p) { p["tests"][0]["groups"] = 1e300; },
       "plan.json: tests[0].groups: expected an integer 1..26, got 1e+300"},
      {[](json& p) { p["image_height"] = 1e300; },
       "plan.json: image_height: expected an integer 16..4320, got 1e+300"},
      {[](json& p) { p["seed"] = -1; }, "plan.json: seed: expected an integer 0.."},
      // Refused up front with its bound, not after running out of memory.
      {[](json& p) { p["versions"] = 100000000; },
       "plan.json: versions: expected an integer 1..1000, got 100000000"},
      // Refused exactly as lfview vote refuses it in the session batch writes.
      {[](json& p) {
         p["presentation"] = {{"colour", "red"}};
       },
       "plan.json: presentation.colour: unknown key (valid: image_height, interstitial_ms"},
      {[](json& p) {
         p["presentation"] = {{"interstitial_ms", 1e20}};
       },
       "plan.json: presentation.interstitial_ms: expected an integer 0..10000, got 1e+20"},
  };
  for (const Case& c : cases) {
    json p = tiny_plan();
    c.edit(p);
    const std::string e = plan_error(p);
    INFO("expected: " << c.expected << "\ngot: " << e);
    CHECK(e.find(c.expected) != std::string::npos);
    CHECK(e.find("json.exception") == std::string::npos);
  }
  // Several wrong types at once: all of them, one line each.
  json p = tiny_plan();
  p["name"] = 5;
  p["tests"][0]["rule"] = 7;
  p["contents"]["demo"]["flip"] = nullptr;
  const std::string all = plan_error(p);
  CHECK(std::count(all.begin(), all.end(), '\n') == 2);
  // An integral 3.0 is the integer 3, as in sessions and scenes.
  p = tiny_plan();
  p["tests"][1]["images"][0]["ps"] = 3.0;
  CHECK(plan_error(p).empty());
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

  j["training"] = json::parse(R"({ "rule": "against", "a": { "algorithm": "av" },
                      "b": { "algorithm": "ssp", "ps": 3 }, "cases": [ { "content": "demo" } ] })");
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

TEST_CASE(
    "plan: \"method\": \"robust\" chooses the robust estimator for DM/DB and names the image") {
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
    CAPTURE(std::string(e.what()));
    CHECK(std::string(e.what()).find(".method: method sgm: the estimator must be thesis") !=
          std::string::npos);
  }
}

namespace {

// Every file under `dir` (recursively, hidden ones too) with its bytes.
std::map<std::string, std::string> files_under(const std::string& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    out[std::filesystem::relative(e.path(), dir).string()] =
        e.is_regular_file() ? lftest::read_text(e.path().string()) : "(folder)";
  return out;
}

}  // namespace

TEST_CASE("batch: a run that fails while rendering leaves the earlier set exactly as it was") {
  const std::string dir = lftest::scratch_dir("batch_failed_run");
  lf::save_png(dir + "/lf.png", lftest::random_image(75, 60, 3, 8, 4));
  json p = json::parse(R"({
    "lfview_plan": 1, "name": "file", "seed": 1, "image_height": 40,
    "contents": { "lf": { "file": "lf.png", "mi": 15 },
                  "demo": { "demo": { "mi": 15, "rows": 4, "cols": 5 } } },
    "tests": [ { "id": "t", "rule": "combinations",
                 "images": [ { "content": "demo", "algorithm": "sspb", "ps": 3 },
                             { "content": "demo", "algorithm": "sspb", "ps": 5 },
                             { "content": "lf", "algorithm": "sspb", "ps": 3 },
                             { "content": "lf", "algorithm": "sspb", "ps": 5 } ] } ],
    "versions": 1 })");
  std::ofstream(dir + "/plan.json") << p.dump(2);
  auto r = lftest::run_lfview({"batch", dir + "/plan.json", "-o", dir + "/out", "-q"});
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  const auto before = files_under(dir + "/out");
  CHECK(before.count("session.json"));
  CHECK(before.count("manifest.json"));
  CHECK(before.count("images/demo-sspb-ps3-ws3.png"));
  // New demo images are rendered (and staged), then the light field file,
  // cut short, fails to decode: nothing of the new set may appear.
  p["tests"][0]["images"][0]["ps"] = 7;
  p["tests"][0]["images"][1]["ps"] = 9;
  p["tests"][0]["images"][3]["ps"] = 7;
  std::ofstream(dir + "/plan.json") << p.dump(2);
  const std::string png = lftest::read_text(dir + "/lf.png");
  lftest::write_text(dir + "/lf.png", png.substr(0, png.size() / 2));
  r = lftest::run_lfview({"batch", dir + "/plan.json", "-o", dir + "/out", "--jobs", "1"});
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("batch stopped: ") != std::string::npos);
  CHECK(files_under(dir + "/out") == before);  // no staged image, no temporary, old set whole
  // Fixed, the run publishes the whole new set and removes the images it replaced.
  lf::save_png(dir + "/lf.png", lftest::random_image(75, 60, 3, 8, 4));
  r = lftest::run_lfview({"batch", dir + "/plan.json", "-o", dir + "/out", "-q"});
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("4 images: 3 rendered, 1 unchanged kept, 3 stale removed") != std::string::npos);
  const auto after = files_under(dir + "/out");
  CHECK(after.count("images/demo-sspb-ps7-ws9.png"));
  CHECK_FALSE(after.count("images/demo-sspb-ps3-ws3.png"));
  CHECK(after.size() == 2 + 1 + 4);  // manifest, session, images/ and its 4 images
}
