#pragma once
// Everything `lfview analyze` computes from a data set: the thesis's tables
// per test, and beyond the thesis, per test and content, Scheffe's ANOVA
// (Ura) and Thurstone Case V scales in JOD with bootstrap CIs, plus observer
// screening (XY/YX consistency, pwcmp's leave-one-out outlier analysis).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "lfview/analysis/design.hpp"
#include "lfview/analysis/scheffe.hpp"
#include "lfview/analysis/test_tables.hpp"
#include "lfview/analysis/thurstone.hpp"

namespace lf::analysis {

struct AnalysisOptions {
  int bootstrap = 1000;          // resamples of participants for the JOD CIs
  std::uint64_t seed = 1;        // of the bootstrap
  double min_consistency = 0.5;  // flag participants below this XY/YX consistency
  double outlier_dist = 1.5;     // flag participants with dist_L above this
};

// A set of conditions scaled together: the images of one content (or one
// connected part of it), or, in an algorithm comparison, the algorithms of a
// content or of all contents of the test.
struct Unit {
  int test = 0;
  int content = -1;  // -1: all contents of the test
  std::string name;  // "Fredo", "Fredo (part 2)", "all contents"
  bool algorithms = false;
  std::vector<std::string> conditions;  // labels
  std::vector<int> stimuli;             // image units: the stimulus of each condition
};

struct JodScale {
  int unit = 0;
  int observers = 0;
  BootstrapResult result;
  bool unanimous_only = false;  // no split pair: the distances are only bounded by the prior
};

struct ScheffeUnit {
  int unit = 0;
  std::string subjects;  // what one "subject" is: "participant" or "participant x pair"
  std::vector<int> subject_participants;  // participant of each subject ("participant" only)
  int excluded = 0;                       // participants left out for an incomplete design
  std::optional<ScheffeResult> result;
  std::string skipped;  // why there is no result
};

struct ParticipantScreening {
  std::string participant;
  int votes = 0;
  int both_orders = 0;        // pairs seen in both orders
  int consistent = 0;         // ... whose two presentations got the same sign
  double consistency = 0;     // consistent / both_orders (NaN when none)
  double log_likelihood = 0;  // pwcmp L per compared pair (NaN: no data)
  double dist_l = 0;
  bool inconsistent = false, outlier = false;
};

struct Analysis {
  AnalysisOptions options;
  std::vector<TestTables> tests;
  std::vector<Unit> units;
  std::vector<JodScale> jod;
  std::vector<ScheffeUnit> scheffe;
  std::vector<ParticipantScreening> screening;
};

// The units of a test (see Unit); exposed for tests.
std::vector<Unit> analysis_units(const Dataset& data, int test);

// Per-observer comparison matrices of a unit (wins(i, j): i preferred over
// j; a 0 vote counts 1/2 to each); index = participant, empty matrices for
// participants without votes in the unit.
std::vector<ComparisonMatrix> unit_matrices(const Dataset& data, const Unit& unit);

Analysis analyze(const Dataset& data, const AnalysisOptions& options = {});

}  // namespace lf::analysis
