#pragma once
// Everything `lfview analyze` computes from a data set: the thesis's tables
// per test, and beyond the thesis, per test and content, Scheffe's ANOVA
// (Ura) and Thurstone Case V scales in JOD with bootstrap CIs, plus observer
// screening (XY/YX consistency, pwcmp's leave-one-out outlier analysis).
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "lfview/analysis/design.hpp"
#include "lfview/analysis/scheffe.hpp"
#include "lfview/analysis/test_tables.hpp"
#include "lfview/analysis/thurstone.hpp"

namespace lf::analysis {

// The smallest panels for which a statistic is reported (docs/analysis.md,
// "Small panels"); below them the report says "n/a (needs at least N
// participants)". Participants here are those with votes in the unit.
inline constexpr int kMinBootstrapParticipants = 5;  // bootstrap CIs and their p-values
inline constexpr int kMinOutlierParticipants = 5;  // dist_L (quartiles of the others' likelihoods)
inline constexpr int kMinScheffeParticipants = 3;  // Scheffe's F tests, p-values and yardstick

struct ScreeningThresholds {
  double min_consistence = 0.5;  // coefficient of consistence zeta (circular triads) below: review
  double min_agreement = 0.5;    // share of XY/YX pairs within one scale step below: review
  double max_dist_l = 1.5;       // pwcmp's dist_L above: review
  double min_rt_ratio = 0.33;    // median response time below this share of the panel's: review
};

struct AnalysisOptions {
  int bootstrap = 1000;          // resamples of participants for the JOD CIs
  std::uint64_t seed = 1;        // of the bootstrap
  double min_consistency = 0.5;  // flag participants below this XY/YX consistency
  double outlier_dist = 1.5;     // flag participants with dist_L above this
  ScreeningThresholds screening;
  // Called with the share of the scaling done (0..1) before each unit; may be empty.
  std::function<void(double)> progress;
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
  int participants = 0;                   // distinct participants among the subjects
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
  // Measures that separate careless voters (docs/analysis.md, "Screening").
  int triad_units = 0;              // contents where all pairs of >= 3 conditions were judged
  int circular_triads = 0;          // summed over those contents (rounded: ties give halves)
  double consistence = 0;           // zeta (Kendall & Babington Smith), mean over them (NaN: none)
  int agreeing = 0;                 // pairs in both orders whose normalised votes differ by <= 1
  double agreement = 0;             // agreeing / both_orders (NaN: none)
  double median_rt_ms = 0;          // of the participant's test votes
  double rt_ratio = 0;              // median_rt_ms / median of the participants' medians
  bool dist_l_known = false;        // enough participants for dist_L
  std::vector<std::string> review;  // the measures past their threshold
  // Review when at least kReviewMeasures measures are past their thresholds:
  // one alone is not enough (careful voters cross one now and then).
  bool recommend_review = false;
};
inline constexpr int kReviewMeasures = 2;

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

// Circular triads of one participant's judgements of t >= 3 conditions when
// every pair was judged (Kendall and Babington Smith, 1940): each pair is won
// by the condition preferred in the majority of its votes (a tie counts 1/2 to
// each), a_i are the scores, d = t(t-1)(2t-1)/12 - sum(a_i^2)/2 and
// zeta = 1 - d / d_max, d_max = (t^3 - t)/24 (t odd) or (t^3 - 4t)/24 (t even).
struct TriadCount {
  int conditions = 0;
  double triads = 0;
  double consistence =
      1;  // zeta: 1 no circular triad, 0 as many as possible (ties can exceed it: clamped)
};
std::optional<TriadCount> circular_triads(const ComparisonMatrix& participant);

// The screening table (screening.cpp): every measure and the review reasons.
std::vector<ParticipantScreening> screen_participants(const Dataset& data,
                                                      const std::vector<Unit>& units,
                                                      const OutlierResult& outliers,
                                                      const AnalysisOptions& options);

}  // namespace lf::analysis
