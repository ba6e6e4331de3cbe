#pragma once
// Small helpers to print numbers in error messages and reports.
#include <string>

namespace lf {

// Shortest readable form of a double: "74", "74.5", "1e-06", "nan".
std::string fmt_num(double value);

}  // namespace lf
