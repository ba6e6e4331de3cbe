// lf::parse_number / parse_integer: the one check of every number typed on the
// command line, before any conversion (issue 16, finding 6).
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "lfview/util/error.hpp"
#include "lfview/util/numbers.hpp"

namespace {

std::string error_of(const std::string& text, const lf::NumberRange& range) {
  try {
    lf::parse_number("--x", text, range);
  } catch (const lf::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("parse_number accepts numbers in range, as typed") {
  const lf::NumberRange r{0, 10};
  CHECK(lf::parse_number("--x", "0", r) == 0);
  CHECK(lf::parse_number("--x", "10", r) == 10);
  CHECK(lf::parse_number("--x", "2.5", r) == 2.5);
  CHECK(lf::parse_number("--x", "1e-160", r) == 1e-160);
  CHECK(lf::parse_number("--x", "+3", r) == 3);
  CHECK(lf::parse_number("--x", "1e300", {0, HUGE_VAL}) == 1e300);
}

TEST_CASE("parse_number refuses nan, inf, overflow, junk and out-of-range values with the range") {
  const lf::NumberRange r{0, 10};
  for (const char* bad : {"nan", "-nan", "inf", "-inf", "infinity", "1e400", "", " 1", "1 ", "1x",
                          "0x1p3", "abc", "-1", "10.0000001", "3e9"}) {
    INFO(bad);
    const std::string e = error_of(bad, r);
    CHECK(e == std::string("--x ") + bad + ": must be a number 0..10");
  }
  CHECK(error_of("0", {0, HUGE_VAL, false, true}) == "--x 0: must be a number > 0");
  CHECK(error_of("-1", {0, HUGE_VAL}) == "--x -1: must be a number >= 0");
  CHECK(error_of("1.5", {1, 4, true}) == "--x 1.5: must be an integer 1..4");
}

TEST_CASE("parse_integer converts only values that are in range") {
  CHECK(lf::parse_integer("--x", "7", 1, 9) == 7);
  CHECK(lf::parse_integer("--x", "1e3", 1, 4096) == 1000);
  CHECK(lf::parse_integer("--x", "9223372036854775807", 0, 9223372036854775807LL) ==
        9223372036854775807LL);
  for (const char* bad :
       {"3e9", "2147483648", "1e300", "99999999999999999999", "0", "1.5", "nan", "inf", "0x10"}) {
    INFO(bad);
    CHECK_THROWS_WITH_AS(lf::parse_integer("--x", bad, 1, 4096),
                         (std::string("--x ") + bad + ": must be an integer 1..4096").c_str(),
                         lf::InputError);
  }
}

TEST_CASE("fmt_exact prints the shortest text that reads back exactly") {
  CHECK(lf::fmt_exact(64.0000001) == "64.0000001");
  CHECK(lf::fmt_exact(64) == "64");
  CHECK(lf::fmt_exact(1e-160) == "1e-160");
  CHECK(lf::fmt_exact(NAN) == "nan");
  CHECK(lf::fmt_exact(-INFINITY) == "-inf");
}

TEST_CASE("integer ranges are described in full") {
  CHECK(lf::NumberRange{500, 1e6, true}.describe() == "an integer 500..1000000");
  CHECK(lf::NumberRange{0, 1e4}.describe() == "a number 0..10000");
  CHECK(lf::NumberRange{0, HUGE_VAL, false, true}.describe() == "a number > 0");
  CHECK(lf::NumberRange{-HUGE_VAL, HUGE_VAL}.describe() == "a number");
}
