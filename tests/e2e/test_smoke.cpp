#include <doctest/doctest.h>

#include "support/run_command.hpp"

TEST_CASE("lfview --help exits 0") {
  auto r = lftest::run_lfview({"--help"});
  CHECK(r.exit_code == 0);
  CHECK(r.out.find("render") != std::string::npos);
}
