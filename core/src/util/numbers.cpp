#include "lfview/util/numbers.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>

#include "lfview/util/error.hpp"

namespace lf {

std::string fmt_exact(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, value);
  return std::string(buf, r.ptr);
}

bool NumberRange::contains(double v) const {
  return std::isfinite(v) && (lo_open ? v > lo : v >= lo) && v <= hi &&
         (!integer || v == std::floor(v));
}

std::string NumberRange::describe() const {
  const std::string kind = integer ? "an integer " : "a number ";
  // Integer bounds in full ("1000000", not "1e+06").
  auto fmt_exact = [this](double v) {
    return integer && std::abs(v) < 9e18 ? std::to_string(static_cast<long long>(v))
                                         : lf::fmt_exact(v);
  };
  if (std::isinf(hi) && std::isinf(lo)) return integer ? "an integer" : "a number";
  if (std::isinf(hi)) return kind + (lo_open ? "> " : ">= ") + fmt_exact(lo);
  if (lo_open) return kind + "> " + fmt_exact(lo) + " and <= " + fmt_exact(hi);
  return kind + fmt_exact(lo) + ".." + fmt_exact(hi);
}

double parse_number(const std::string& option, const std::string& text, const NumberRange& range) {
  auto bad = [&] { return InputError(option + " " + text + ": must be " + range.describe()); };
  // strtod accepts leading blanks, hex floats, "nan" and "inf": blanks and hex
  // are refused here, nan and inf by the range check below.
  if (text.empty() || std::isspace(static_cast<unsigned char>(text[0])) ||
      text.find_first_of("xXpP") != std::string::npos)
    throw bad();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (*end != '\0' || (errno == ERANGE && std::abs(v) > 1) || !range.contains(v)) throw bad();
  return v;
}

long long parse_integer(const std::string& option, const std::string& text, long long lo,
                        long long hi) {
  const NumberRange range{double(lo), double(hi), true};
  // Plain digits are read exactly (seeds go beyond 2^53); "1e3" goes through
  // parse_number and is converted only once it is known to be in range.
  const char* first = text.c_str() + (text.size() > 1 && text[0] == '+' ? 1 : 0);
  long long v = 0;
  const auto r = std::from_chars(first, text.c_str() + text.size(), v);
  if (r.ec == std::errc() && r.ptr == text.c_str() + text.size()) {
    if (v < lo || v > hi) throw InputError(option + " " + text + ": must be " + range.describe());
    return v;
  }
  if (r.ec == std::errc::result_out_of_range)
    throw InputError(option + " " + text + ": must be " + range.describe());
  const double d = parse_number(option, text, range);
  if (d < -9.2e18 || d > 9.2e18)
    throw InputError(option + " " + text + ": must be " + range.describe());
  return static_cast<long long>(d);
}

}  // namespace lf
