// `lfview simulate`: simulated votes go through `lfview analyze`; the design
// comparison prints its table.
#include <doctest/doctest.h>

#include "lfview/util/csv.hpp"
#include "support/run_command.hpp"

TEST_CASE(
    "cli simulate: a simulated panel's careless voters are recommended for review by analyze") {
  const std::string dir = lftest::scratch_dir("simulate-votes");
  const auto r = lftest::run_lfview({"simulate", "votes", "-o", dir + "/votes.csv", "--seed", "3"});
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  const auto a =
      lftest::run_lfview({"analyze", dir + "/votes.csv", "-o", dir + "/report", "--no-charts"});
  REQUIRE(a.exit_code == 0);
  const auto table = lf::parse_csv(lf::read_text_file(dir + "/report/tables/screening.csv"));
  REQUIRE(table.size() == 21);
  int review = 0;
  for (size_t i = 1; i < table.size(); ++i) {
    const bool careless =
        r.out.find(table[i].fields[0] + " is a careless voter") != std::string::npos;
    const bool flagged = table[i].fields.back() == "review";
    if (careless) CHECK(flagged);
    review += flagged;
  }
  CHECK(review <= 3);  // the two careless voters and at most one careful one
}

TEST_CASE("cli simulate: designs prints the RMSE table, bad input exits 2") {
  const auto r = lftest::run_lfview({"simulate", "designs", "--trials", "28,56", "--seeds", "2"});
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  for (const char* row : {"| adaptive / random | adaptive / full |", "\n| 28 | ", "\n| 56 | ",
                          "over 2 seeds (1..2)", "One adaptive choice (8 conditions, 56 votes in)"})
    CHECK_MESSAGE(r.out.find(row) != std::string::npos, row);
  CHECK(lftest::run_lfview({"simulate", "designs", "--trials", "0"}).exit_code == 2);
  const auto bad = lftest::run_lfview({"simulate", "designs", "--truth", "0,x"});
  CHECK(bad.exit_code == 2);
  CHECK(bad.err.find("'x' is not a number") != std::string::npos);
}
