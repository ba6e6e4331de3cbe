#include "lfview/util/format.hpp"

#include <cstdio>

namespace lf {

std::string fmt_num(double value) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", value);
  return buf;
}

}  // namespace lf
