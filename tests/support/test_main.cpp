#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>

#include "lfview/util/thread_limit.hpp"

// The tests honour LFVIEW_THREADS like the binary (the ThreadSanitizer run sets it).
int main(int argc, char** argv) {
  const auto thread_limit = lf::thread_limit_from_environment();
  return doctest::Context(argc, argv).run();
}
