#pragma once
// Numbers typed by the user (command-line options, viewer script values):
// parsed and range-checked here, before any conversion to an integer type, so
// that no command converts 3e9, 1e300, inf or nan into undefined behaviour.
// Every command uses these; each failure is one lf::InputError line that
// names the option, the text as given and the valid range.
#include <string>

namespace lf {

// The range [lo, hi] ((lo, hi] when lo_open); `integer` admits whole numbers
// only; hi may be +inf.
struct NumberRange {
  double lo, hi;
  bool integer = false;
  bool lo_open = false;
  bool contains(double v) const;
  // "an integer 1..4096", "a number 0..1", "a number >= 0", "a number > 0".
  std::string describe() const;
};

// Parses `text` (decimal or exponent notation, nothing after it) and checks
// it against `range`; nan, inf, out-of-range and trailing junk are errors:
// "--noise inf: must be a number 0..1e+06".
double parse_number(const std::string& option, const std::string& text, const NumberRange& range);

// parse_number for integer ranges, converted once the range is checked.
long long parse_integer(const std::string& option, const std::string& text, long long lo,
                        long long hi);

// Shortest text that reads back as exactly `value` ("64.0000001", "1e-160"):
// how messages print a number the user typed.
std::string fmt_exact(double value);

}  // namespace lf
