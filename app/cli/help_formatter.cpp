#include "cli/help_formatter.hpp"

namespace lfapp {

std::string HelpFormatter::make_option_opts(const CLI::Option* opt) const {
  if (!opt->get_option_text().empty()) return " " + opt->get_option_text();
  if (!opt->nonpositional() || opt->get_items_expected_max() == 0) return "";  // its name, a flag
  return opt->get_expected_max() == CLI::detail::expected_max_vector_size ? " VALUE ..." : " VALUE";
}

}  // namespace lfapp
