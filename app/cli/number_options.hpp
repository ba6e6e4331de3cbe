#pragma once
// Range checks for numeric command-line options, attached to the CLI11 option
// so they run on the text as typed, before CLI11 converts it: the checking
// itself is lf::parse_number (core), the one place every command uses.
#include <CLI/CLI.hpp>
#include <cmath>

#include "lfview/util/numbers.hpp"

namespace lfapp {

// Every value `opt` receives must be a finite number in `range` (hi may be
// +inf); otherwise lf::InputError "--noise nan: must be a number 0..10000".
CLI::Option* number_in(CLI::Option* opt, const lf::NumberRange& range);

// Every value must be an integer in [lo, hi]; "1e3" is accepted as 1000.
CLI::Option* integer_in(CLI::Option* opt, long long lo, long long hi);

// Upper bound of every size in pixels (patch, window, block, MI): larger
// than any side of an image lfview accepts.
constexpr long long kMaxPixelSize = 65535;

// A finite number > 0 (sigma).
constexpr lf::NumberRange kPositive{0, HUGE_VAL, false, true};

}  // namespace lfapp
