#pragma once
// A test that cannot test here (data in ../shared absent, no Xvfb) says so
// and is reported as skipped, never as passed: the line it prints matches
// the SKIP_REGULAR_EXPRESSION that tests/CMakeLists.txt gives every CTest test.
#include <doctest/doctest.h>

#define LFTEST_SKIP(reason)           \
  do {                                \
    MESSAGE("SKIPPED: " << (reason)); \
    return;                           \
  } while (0)
