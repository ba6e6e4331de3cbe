#include "cli/number_options.hpp"

#include <string>

namespace lfapp {

CLI::Option* number_in(CLI::Option* opt, const lf::NumberRange& range) {
  const std::string name = opt->get_name();
  // An empty description keeps the option's help free of type labels.
  return opt->check(CLI::Validator(
      [name, range](std::string& text) {
        lf::parse_number(name, text, range);
        return std::string();
      },
      ""));
}

CLI::Option* integer_in(CLI::Option* opt, long long lo, long long hi) {
  const std::string name = opt->get_name();
  return opt->check(CLI::Validator(
      [name, lo, hi](std::string& text) {
        text = std::to_string(lf::parse_integer(name, text, lo, hi));  // what CLI11 then converts
        return std::string();
      },
      ""));
}

}  // namespace lfapp
