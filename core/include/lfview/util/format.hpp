#pragma once
// Small helpers to print numbers in error messages and reports.
#include <string>
#include <vector>

namespace lf {

// Shortest readable form of a double: "74", "74.5", "1e-06", "nan".
std::string fmt_num(double value);

// "a, b, c": the valid names or keys an error message lists.
std::string join(const std::vector<std::string>& words);

}  // namespace lf
