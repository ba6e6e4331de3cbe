#include "cli/size_option.hpp"

#include "lfview/util/error.hpp"
#include "lfview/util/numbers.hpp"

namespace lfapp {

void parse_size(const std::string& text, const SizeLimits& l, int& w, int& h, const char* example) {
  const size_t x = text.find('x');
  const std::string why = ": expected WxH, W " + std::to_string(l.min_w) + ".." +
                          std::to_string(l.max_w) + " and H " + std::to_string(l.min_h) + ".." +
                          std::to_string(l.max_h) + " pixels (e.g. " + example + ")";
  try {
    if (x == std::string::npos) throw lf::InputError("");
    w = int(lf::parse_integer("--size", text.substr(0, x), l.min_w, l.max_w));
    h = int(lf::parse_integer("--size", text.substr(x + 1), l.min_h, l.max_h));
  } catch (const lf::InputError&) {
    throw lf::InputError("--size " + text + why);
  }
}

}  // namespace lfapp
