#pragma once
// The help's option column without CLI11's type labels ("TEXT", "INT:INT in
// [1 - 1000]", "FLOAT x 2", "=268435456", "REQUIRED"): an option shows the
// value name the project gave it (FILE, N, P|PxQ) or VALUE; its description
// says what is valid and the default.
#include <CLI/CLI.hpp>
#include <string>

namespace lfapp {

class HelpFormatter : public CLI::Formatter {
 public:
  std::string make_option_opts(const CLI::Option* opt) const override;
};

}  // namespace lfapp
