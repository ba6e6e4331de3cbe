#pragma once
// Pieces of the bench report shared by its files (report.cpp,
// report_estimator.cpp): number formatting and the estimator's outputs.
#include <sstream>
#include <string>
#include <vector>

#include "bench/bench.hpp"

namespace lfapp::bench::report {

// Shortest form with `digits` significant digits; "nan", "inf" as such.
std::string num(double v, int digits = 3);
// Fixed decimals.
std::string fixed(double v, int decimals);

// bench-estimator.csv, and the estimator's tables of bench.md.
std::string estimator_csv(const Report& rep);
void estimator_tables(std::ostringstream& md, const Report& rep,
                      const std::vector<std::string>& groups);

}  // namespace lfapp::bench::report
