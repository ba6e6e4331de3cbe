// The session file parser: what it accepts, and that every mistake is named
// with the file and its place in it.
#include <doctest/doctest.h>

#include <fstream>

#include "lfview/study/schedule.hpp"
#include "lfview/study/session.hpp"
#include "lfview/util/error.hpp"
#include "support/run_command.hpp"
#include "support/vote_fixture.hpp"

using nlohmann::json;

namespace {

std::string error_of(const json& j) {
  try {
    lf::parse_session(j, "s.json", "/base");
  } catch (const lf::InputError& e) {
    return e.what();
  }
  return "";
}

json valid() {
  return lftest::vote_fixture_json();
}

}  // namespace

TEST_CASE("session: the fixture parses with its tests, groups and versions") {
  const lf::Session s = lf::parse_session(valid(), "s.json", "/base");
  CHECK(s.name == "fixture");
  CHECK(s.seed == 42);
  REQUIRE(s.images.size() == 5);
  CHECK(s.images[0].resolved_path == "/base/img-a.png");
  CHECK(s.images[0].path == "img-a.png");
  CHECK(s.images[1].parameters["ws"] == 9);
  REQUIRE(s.tests.size() == 2);
  CHECK(s.tests[0].groups.at("B") == std::vector<std::string>{"p2"});
  CHECK(s.tests[1].groups.at("A") == std::vector<std::string>{"p3"});  // implicit single group
  REQUIRE(s.versions.size() == 2);
  CHECK(s.find_version(2)->groups.at("t1") == std::vector<std::string>{"B"});
  CHECK(s.training.size() == 1);
  CHECK(s.presentation.image_height == 720);
  CHECK(s.presentation.interstitial_ms == 500);
  const lf::SessionTest* test = nullptr;
  CHECK(s.find_pair("p3", &test)->b == "img-e");
  CHECK(test->id == "t2");
}

TEST_CASE("session: without versions there is one version showing every group") {
  json j = valid();
  j.erase("versions");
  const lf::Session s = lf::parse_session(j, "s.json", "");
  REQUIRE(s.versions.size() == 1);
  CHECK(s.versions[0].number == 1);
  CHECK(s.versions[0].groups.at("t1") == std::vector<std::string>{"A", "B"});
}

TEST_CASE("session: every mistake names the file, the place and what is valid") {
  struct Case {
    void (*edit)(json&);
    const char* expected;
  };
  const Case cases[] = {
      {[](json& j) { j["lfview_session"] = 2; },
       "s.json: lfview_session: format version 2 is not supported"},
      {[](json& j) { j.erase("seed"); }, "s.json: seed: missing"},
      {[](json& j) { j["seed"] = -1; },
       "s.json: seed: expected an integer 0..18446744073709551615, got -1"},
      {[](json& j) { j["name"] = "a b"; }, "s.json: name: \"a b\" is not an identifier"},
      {[](json& j) { j["colour"] = 1; },
       "s.json: colour: unknown key (valid: lfview_session, name, seed"},
      {[](json& j) { j["images"][1]["id"] = "img-a"; },
       "s.json: images[1].id: image id \"img-a\" is used twice"},
      {[](json& j) { j["images"][2]["path"] = "a,b.png"; },
       "s.json: images[2].path: \"a,b.png\" contains a comma"},
      {[](json& j) { j["images"][0]["parameters"]["ps"] = json::object(); },
       "s.json: images[0].parameters.ps:"},
      {[](json& j) { j["images"][0].erase("content"); }, "s.json: images[0].content: missing"},
      {[](json& j) { j["tests"][0]["pairs"][1]["b"] = "nope"; },
       "s.json: tests[0].pairs[1].b: unknown image \"nope\""},
      {[](json& j) { j["tests"][0]["pairs"][1]["b"] = "img-a"; },
       "tests[0].pairs[1].b: a pair needs two different"},
      {[](json& j) { j["tests"][1]["pairs"][0]["id"] = "p1"; },
       "tests[1].pairs[0].id: pair id \"p1\" is used twice"},
      {[](json& j) { j["training"][0]["id"] = "p1"; },
       "tests[0].pairs[0].id: pair id \"p1\" is used twice"},
      {[](json& j) { j["images"][4]["content"] = "other"; },
       "tests[1].pairs[0]: images \"img-d\" (content flat) and"},
      {[](json& j) { j["tests"][0]["groups"]["B"] = json::array({"p9"}); },
       "tests[0].groups.B[0]: \"p9\" is not a pair of test \"t1\""},
      {[](json& j) { j["tests"][0]["groups"].erase("B"); },
       "tests[0].groups: pair \"p2\" is in no group"},
      {[](json& j) { j["versions"][1]["groups"]["t1"] = "C"; },
       "versions[1].groups.t1: test \"t1\" has no group \"C\" (valid: A, B)"},
      {[](json& j) { j["versions"][1]["groups"]["t9"] = "A"; },
       "versions[1].groups.t9: unknown test \"t9\""},
      {[](json& j) { j["versions"][1]["version"] = 1; },
       "versions[1].version: version 1 is defined twice"},
      {[](json& j) { j["presentation"]["interstitial_ms"] = 20000; },
       "presentation.interstitial_ms: expected an integer 0..10000, got 20000"},
      {[](json& j) { j["presentation"]["order"] = "random"; },
       "presentation.order: \"random\" is not an order"},
      {[](json& j) { j["training"][0]["order"] = "ZZ"; },
       "training[0].order: \"ZZ\" is not an order (valid: XY, YX)"},
      {[](json& j) { j["tests"] = json::array(); },
       "s.json: tests: expected a non-empty array, got an empty array"},
      {[](json& j) { j["presentation"]["image_height"] = 720.5; },
       "s.json: presentation.image_height: expected an integer 16..16384, got 720.5"},
      {[](json& j) { j["lfview_session"] = 1e20; },
       "s.json: lfview_session: expected an integer 1..1000000, got 1e+20"},
      {[](json& j) { j["versions"][0]["version"] = 4294967297.0; },
       "s.json: versions[0].version: expected an integer 1..1000000, got 4294967297.0"},
      {[](json& j) { j["name"] = 5; }, "s.json: name: expected a string, got 5"},
  };
  for (const Case& c : cases) {
    json j = valid();
    c.edit(j);
    const std::string e = error_of(j);
    INFO("expected: " << std::string(c.expected) << "\ngot: " << e);
    CHECK(e.find(c.expected) != std::string::npos);
  }
}

TEST_CASE("session: a file that is not JSON names the line and column") {
  const std::string dir = lftest::scratch_dir("session-json");
  std::ofstream(dir + "/bad.json") << "{\n  \"name\": \"x\",\n  oops\n}\n";
  try {
    lf::load_session(dir + "/bad.json");
    FAIL("no error");
  } catch (const lf::InputError& e) {
    const std::string m = e.what();
    CHECK(m.find("bad.json: not valid JSON: line 3, column 3: syntax error") != std::string::npos);
  }
  CHECK_THROWS_WITH_AS(lf::load_session(dir + "/missing.json"),
                       doctest::Contains("cannot open session file"), lf::InputError);
}

TEST_CASE("session: the example session of the README is valid") {
  const lf::Session s =
      lf::load_session(std::string(LFVIEW_SOURCE_DIR) + "/examples/vote-demo/session.json");
  CHECK(s.tests.size() == 3);
  CHECK(s.versions.size() == 2);
  CHECK(s.training.size() == 1);
  for (int v : {1, 2}) CHECK(lf::build_schedule(s, v, "P001").size() == 11);
}
