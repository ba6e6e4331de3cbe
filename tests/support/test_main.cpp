#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>

#include <cstdio>
#include <cstring>

#include "lfview/util/thread_limit.hpp"

namespace {

// How many test cases the run's filters selected. ctest runs each test case
// as `lfview_tests --test-case=NAME`; a name that ctest splits (at a ';') or
// otherwise mangles selects nothing, and doctest calls that a success. Counted
// here so that main can call it a failure instead.
int selected_test_cases = -1;

struct SelectionCounter : doctest::IReporter {
  explicit SelectionCounter(const doctest::ContextOptions&) {}
  void report_query(const doctest::QueryData&) override {}
  void test_run_start() override {}
  void test_run_end(const doctest::TestRunStats& s) override {
    selected_test_cases = int(s.numTestCasesPassingFilters);
  }
  void test_case_start(const doctest::TestCaseData&) override {}
  void test_case_reenter(const doctest::TestCaseData&) override {}
  void test_case_end(const doctest::CurrentTestCaseStats&) override {}
  void test_case_exception(const doctest::TestCaseException&) override {}
  void subcase_start(const doctest::SubcaseSignature&) override {}
  void subcase_end() override {}
  void log_assert(const doctest::AssertData&) override {}
  void log_message(const doctest::MessageData&) override {}
  void test_case_skipped(const doctest::TestCaseData&) override {}
};
REGISTER_LISTENER("selection_counter", 1, SelectionCounter);

bool names_one_test_case(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::strncmp(argv[i], "--test-case=", 12) == 0) return true;
  return false;
}

}  // namespace

// The tests honour LFVIEW_THREADS like the binary (the ThreadSanitizer run sets it).
int main(int argc, char** argv) {
  const auto thread_limit = lf::thread_limit_from_environment();
  doctest::Context context(argc, argv);
  const int status = context.run();
  if (status == 0 && context.shouldExit()) return status;  // --help, --list-test-cases, ...
  if (status == 0 && selected_test_cases == 0 && names_one_test_case(argc, argv)) {
    std::fprintf(stderr,
                 "lfview_tests: no test case matches the --test-case filter (a test name must "
                 "not contain ';', which ctest splits)\n");
    return 1;
  }
  return status;
}
