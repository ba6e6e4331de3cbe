// The one strict JSON reader (docs/json-files.md): placed messages, checks
// before conversions, and no text of the JSON library in any message.
#include <doctest/doctest.h>

#include "lfview/util/error.hpp"
#include "lfview/util/json_reader.hpp"

using nlohmann::json;

namespace {

std::string parse_error_of(const std::string& text) {
  try {
    lf::parse_json(text, "f.json");
  } catch (const lf::InputError& e) {
    return e.what();
  }
  return "";
}

// The message of reading `text`'s member "v" with `read`.
template <class Read>
std::string read_error_of(const std::string& text, Read read) {
  const json doc = lf::parse_json(text, "f.json");
  lf::JsonProblems problems("f.json");
  try {
    read(lf::JsonPlace(doc, problems).member("v"));
  } catch (const lf::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("json reader: a number too large for a double is a placed error") {
  CHECK(parse_error_of(R"({"seed": 1e400})") ==
        "f.json: seed: the number 1e400 is too large (the limit is about 1.8e308) (line 1, column "
        "15)");
  CHECK(parse_error_of("{\"tests\": [{}, {\"images\": [1, -1e999]}]}")
            .find("f.json: tests[1].images[1]: the number -1e999 is too large") == 0);
  CHECK(parse_error_of("[[3, 1e400]]").find("f.json: [0][1]: the number 1e400") == 0);
}

TEST_CASE("json reader: syntax errors name the line and column, without the library's text") {
  const std::string e = parse_error_of("{\n  \"a\": 1,\n  oops\n}");
  CHECK(e.find("f.json: not valid JSON: line 3, column 3: syntax error") == 0);
  CHECK(e.find("json.exception") == std::string::npos);
  CHECK(parse_error_of("{} {}").find("f.json: not valid JSON: line 1, column 4") == 0);
  CHECK(parse_error_of("").find("f.json: not valid JSON: line 1, column 1") == 0);
}

TEST_CASE("json reader: a key given twice is refused, with its place") {
  CHECK(parse_error_of(R"({"a": {"b": 1, "b": 2}})") ==
        "f.json: a.b: the key \"b\" appears twice in this object");
}

TEST_CASE("json reader: documents nested too deeply are refused") {
  CHECK(parse_error_of(std::string(300, '[') + std::string(300, ']'))
            .find("nested deeper than 256 levels") != std::string::npos);
  CHECK_NOTHROW(lf::parse_json(std::string(200, '[') + std::string(200, ']'), "f.json"));
}

TEST_CASE("json reader: the document read back is the one written") {
  const json doc = lf::parse_json(R"({"a": [1, 2.5, "x", null, true, {"b": -3}], "c": {}})", "f");
  CHECK(doc == json::parse(R"({"a": [1, 2.5, "x", null, true, {"b": -3}], "c": {}})"));
}

TEST_CASE("json reader: integers are checked before any conversion") {
  auto integer = [](const lf::JsonPlace& p) { p.integer(1, 999); };
  CHECK(read_error_of(R"({"v": 3.5})", integer) ==
        "f.json: v: expected an integer 1..999, got 3.5");
  CHECK(read_error_of(R"({"v": 1e20})", integer) ==
        "f.json: v: expected an integer 1..999, got 1e+20");
  CHECK(read_error_of(R"({"v": 1e300})", integer).find("got 1e+300") != std::string::npos);
  CHECK(read_error_of(R"({"v": 4294967305})", integer) ==
        "f.json: v: expected an integer 1..999, got 4294967305");
  CHECK(read_error_of(R"({"v": 18446744073709551615})", integer).find("got 18446744073709551615") !=
        std::string::npos);
  CHECK(read_error_of(R"({"v": -9223372036854775808})", integer).find("expected an integer") !=
        std::string::npos);
  CHECK(read_error_of(R"({"v": "9"})", integer) ==
        "f.json: v: expected an integer 1..999, got \"9\"");
  CHECK(read_error_of(R"({"v": null})", integer) ==
        "f.json: v: expected an integer 1..999, got null");
  CHECK(read_error_of(R"({"v": [9]})", integer) ==
        "f.json: v: expected an integer 1..999, got an array");
  // One number type: 9 and 9.0 are the same integer.
  const json doc = lf::parse_json(R"({"a": 9, "b": 9.0, "c": 1e2})", "f.json");
  lf::JsonProblems problems("f.json");
  const lf::JsonPlace root(doc, problems);
  CHECK(*root.member("a").integer(1, 999) == 9);
  CHECK(*root.member("b").integer(1, 999) == 9);
  CHECK(*root.member("c").integer(1, 999) == 100);
  CHECK_FALSE(root.member("absent").integer(1, 999).has_value());  // optional: no problem
  CHECK_FALSE(problems.any());
}

TEST_CASE("json reader: unsigned integers (seeds) take the whole 64-bit range and nothing else") {
  const json doc =
      lf::parse_json(R"({"a": 18446744073709551615, "b": 0, "c": -1, "d": 2.5})", "f.json");
  lf::JsonProblems problems("f.json", lf::JsonProblems::Mode::Collect);
  const lf::JsonPlace root(doc, problems);
  CHECK(*root.member("a").unsigned_integer() == 18446744073709551615ull);
  CHECK(*root.member("b").unsigned_integer() == 0);
  CHECK_FALSE(root.member("c").unsigned_integer());
  CHECK_FALSE(root.member("d").unsigned_integer());
  CHECK_THROWS_WITH_AS(problems.throw_if_any(),
                       "f.json: c: expected an integer 0..18446744073709551615, got -1\n"
                       "f.json: d: expected an integer 0..18446744073709551615, got 2.5",
                       lf::InputError);
}

TEST_CASE("json reader: every wrong type is one placed problem, collected ones come together") {
  const json doc = lf::parse_json(
      R"({"name": 5, "flip": null, "list": {"a": 1}, "n": "x", "obj": [1], "extra": 1})", "p.json");
  lf::JsonProblems problems("p.json", lf::JsonProblems::Mode::Collect);
  const lf::JsonPlace root(doc, problems);
  CHECK_FALSE(root.object({"name", "flip", "list", "n", "obj", "missing"}));
  CHECK_FALSE(root.member("name").string());
  CHECK_FALSE(root.member("flip").boolean());
  CHECK_FALSE(root.member("list").array(2));
  CHECK_FALSE(root.member("n").number(0, 1));
  CHECK_FALSE(root.member("obj").object({"a"}));
  CHECK_FALSE(root.required("missing").string());  // one problem: "missing", not also "got nothing"
  CHECK_THROWS_WITH_AS(problems.throw_if_any(),
                       "p.json: extra: unknown key (valid: name, flip, list, n, obj, missing)\n"
                       "p.json: name: expected a string, got 5\n"
                       "p.json: flip: expected true or false, got null\n"
                       "p.json: list: expected an array of at least 2 elements, got an object\n"
                       "p.json: n: expected a number 0..1, got \"x\"\n"
                       "p.json: obj: expected an object, got an array\n"
                       "p.json: missing: missing",
                       lf::InputError);
}

TEST_CASE("json reader: arrays are checked for their size, elements placed by index") {
  const json doc = lf::parse_json(R"({"v": [1, "two"]})", "f.json");
  lf::JsonProblems problems("f.json", lf::JsonProblems::Mode::Collect);
  const lf::JsonPlace v = lf::JsonPlace(doc, problems).member("v");
  CHECK(*v.array(2, 2) == 2);
  CHECK_FALSE(v.array(3, 3));
  CHECK(*v[0].number() == 1);
  CHECK_FALSE(v[1].number());
  CHECK_FALSE(v[5].number());  // beyond the end: missing, no further problem
  CHECK_THROWS_WITH_AS(problems.throw_if_any(),
                       "f.json: v: expected an array of 3 elements, got an array of 2\n"
                       "f.json: v[1]: expected a number, got \"two\"",
                       lf::InputError);
}

TEST_CASE("json reader: a file that is missing or not a regular file is one line") {
  CHECK_THROWS_WITH_AS(lf::load_json_file("/nonexistent/x.json", "plan"),
                       "cannot open plan '/nonexistent/x.json': no such file", lf::InputError);
  CHECK_THROWS_WITH_AS(lf::load_json_file("/tmp", "plan"),
                       "cannot open plan '/tmp': not a regular file", lf::InputError);
}

TEST_CASE("json reader: a long string is cut for a message at a character, never inside one") {
  // 39 ASCII bytes, then a two-byte character across the 40-byte cut (the
  // fuzzer's finding: the cut one made nlohmann's dump() throw type_error 316).
  const std::string text = std::string(39, 'a') + "\xd0\x9c" + std::string(10, 'b');
  const std::string message =
      read_error_of("{\"v\": \"" + text + "\"}", [](const lf::JsonPlace& p) { p.number(0, 1); });
  CHECK(message == "f.json: v: expected a number 0..1, got \"" + std::string(39, 'a') + "\"...");
  const std::string whole =
      read_error_of("{\"v\": \"\xd0\x9c\"}", [](const lf::JsonPlace& p) { p.number(0, 1); });
  CHECK(whole == "f.json: v: expected a number 0..1, got \"\xd0\x9c\"");
}
