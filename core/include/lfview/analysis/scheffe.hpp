#pragma once
// Scheffe's analysis of variance for graded paired comparisons (-3..+3), in
// the variations of Ura (every subject judges every ordered pair: both
// orders, with an order effect) and Nakaya (every unordered pair once), after
// Satoh (1985) as worked by A. Marui; formulas in
// ../shared/notes/analysis-methods.md.
#include <string>
#include <vector>

namespace lf::analysis {

// One judgement: subject `subject` saw `first` and then (or left of)
// `second`; score > 0 means the FIRST was better (the opposite of lfview's
// votes, where positive favours the right image: x = -score there).
struct GradedComparison {
  int subject = 0, first = 0, second = 0;
  double score = 0;
};

enum class ScheffeVariation { Ura, Nakaya };

struct ScheffeTerm {
  std::string name;  // "main effect", "main x subject", "combination", ...
  double ss = 0;     // sum of squares
  int df = 0;
  double ms = 0;  // ss / df
  double f = 0;   // ms / error ms (NaN for error and total, or df 0)
  double p = 0;   // P(F > f)
};

struct ScheffeResult {
  ScheffeVariation variation = ScheffeVariation::Ura;
  int stimuli = 0, subjects = 0;
  std::vector<double> main_effects;   // alpha_i: average preference, -3..3 scale
  double order_effect = 0;            // delta (Ura): > 0 favours the first shown
  std::vector<double> subject_order;  // delta_l (Ura)
  std::vector<ScheffeTerm> terms;     // in the published order, error and total last
  double error_ms = 0;
  int error_df = 0;
  double yardstick_05 = 0, yardstick_01 = 0;  // Tukey HSD on main effects (NaN when untestable)
  // "error" (Marui's tables: every term against the error), or "subject
  // interactions" when no error df is left (two stimuli): main and order
  // effects against their interaction with subjects; "nothing" when neither.
  std::string tested_against;
  const ScheffeTerm& term(const std::string& name) const;
  // |alpha_i - alpha_j| > the yardstick at level 0.05 or 0.01.
  bool differs(int i, int j, double level = 0.05) const;
};

// Subjects 0..n-1 and stimuli 0..t-1. Ura needs every subject to judge every
// ordered pair (i, j), i != j, exactly once; Nakaya every unordered pair
// once, in either order. Throws lf::InputError naming what is missing or
// repeated otherwise.
ScheffeResult scheffe_ura(int stimuli, int subjects, const std::vector<GradedComparison>& data);
ScheffeResult scheffe_nakaya(int stimuli, int subjects, const std::vector<GradedComparison>& data);

}  // namespace lf::analysis
