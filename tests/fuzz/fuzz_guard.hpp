#pragma once
// What a fuzz target may see: a parser may refuse any input with lf::InputError
// (a clear one-line message); every other exception, like every sanitizer
// report, crash, hang or leak, is a finding.
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "lfview/util/error.hpp"

namespace lffuzz {

template <class Body>
void expect_only_input_errors(Body body) {
  try {
    body();
  } catch (const lf::InputError& e) {
    if (!*e.what()) {
      std::fprintf(stderr, "fuzz: an InputError with an empty message\n");
      std::abort();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz: escaped as '%s' (expected lf::InputError)\n", e.what());
    std::abort();
  }
}

}  // namespace lffuzz
