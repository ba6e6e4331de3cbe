// Scheffe's paired-comparison ANOVA: outside checks on Marui's worked
// examples (Ura and Nakaya variations) and the guards of the design.
#include <doctest/doctest.h>

#include <cmath>

#include "analysis/pc_datasets.hpp"
#include "lfview/analysis/analysis.hpp"
#include "lfview/analysis/scheffe.hpp"
#include "lfview/analysis/votes.hpp"
#include "lfview/util/error.hpp"
#include "support/skip.hpp"

using namespace lf::analysis;

namespace {

// scheffe_graded_examples.csv: example, subject, first, second, score
// (positive: the first stimulus was better; stimuli and subjects 1-based).
std::vector<GradedComparison> example(const std::string& name, int* subjects) {
  std::vector<GradedComparison> out;
  *subjects = 0;
  for (const auto& r : pctest::records("scheffe_graded_examples.csv")) {
    if (r.fields.at(0) != name) continue;
    GradedComparison g;
    g.subject = std::stoi(r.fields.at(1)) - 1;
    g.first = std::stoi(r.fields.at(2)) - 1;
    g.second = std::stoi(r.fields.at(3)) - 1;
    g.score = std::stod(r.fields.at(4));
    *subjects = std::max(*subjects, g.subject + 1);
    out.push_back(g);
  }
  return out;
}

void check_term(const ScheffeResult& r, const std::string& name, double ss, int df) {
  CAPTURE(name);
  CHECK(r.term(name).ss == doctest::Approx(ss).epsilon(1e-4));
  CHECK(r.term(name).df == df);
}

}  // namespace

TEST_CASE("scheffe: outside check, Ura's variation on Marui's example") {
  if (!pctest::present("scheffe_graded_examples.csv")) {
    LFTEST_SKIP("../shared/data/pc/scheffe_graded_examples.csv is missing");
  }
  int n = 0;
  const auto data = example("ura", &n);
  REQUIRE(n == 3);
  const ScheffeResult r = scheffe_ura(3, n, data);
  CHECK(r.main_effects[0] == doctest::Approx(-0.9444).epsilon(1e-4));
  CHECK(r.main_effects[1] == doctest::Approx(1.3333).epsilon(1e-4));
  CHECK(r.main_effects[2] == doctest::Approx(-0.3889).epsilon(1e-4));
  check_term(r, "main effect", 50.7778, 2);
  check_term(r, "main x subject", 1.2222, 4);
  check_term(r, "combination", 0.0556, 1);
  check_term(r, "order effect", 0.0556, 1);
  check_term(r, "order x subject", 5.4444, 2);
  check_term(r, "error", 7.4444, 8);
  check_term(r, "total", 65.0, 18);
  CHECK(r.term("main effect").f == doctest::Approx(27.2836).epsilon(1e-4));
  CHECK(r.term("main effect").p == doctest::Approx(0.0003).epsilon(0.2));
  CHECK(r.term("main effect").p < 0.0005);
  CHECK(r.yardstick_05 == doctest::Approx(0.9188).epsilon(1e-4));
  CHECK(r.yardstick_01 == doctest::Approx(1.2813).epsilon(1e-4));
  // 2 differs from 1 and 3 at 5%; 1 and 3 do not differ (|-0.94 + 0.39| < 0.92).
  CHECK(r.differs(0, 1));
  CHECK(r.differs(1, 2));
  CHECK_FALSE(r.differs(0, 2));
  CHECK(std::isnan(r.term("error").f));
}

TEST_CASE("scheffe: outside check, Nakaya's variation on Marui's example") {
  if (!pctest::present("scheffe_graded_examples.csv")) {
    LFTEST_SKIP("../shared/data/pc/scheffe_graded_examples.csv is missing");
  }
  int n = 0;
  const auto data = example("nakaya", &n);
  REQUIRE(n == 6);
  const ScheffeResult r = scheffe_nakaya(3, n, data);
  CHECK(r.main_effects[0] == doctest::Approx(-0.9444).epsilon(1e-4));
  CHECK(r.main_effects[1] == doctest::Approx(1.3333).epsilon(1e-4));
  CHECK(r.main_effects[2] == doctest::Approx(-0.3889).epsilon(1e-4));
  check_term(r, "main effect", 50.7778, 2);
  check_term(r, "main x subject", 11.2222, 10);
  check_term(r, "combination", 0.0556, 1);
  check_term(r, "error", 2.9444, 5);
  check_term(r, "total", 65.0, 18);
  CHECK(r.term("main effect").f == doctest::Approx(43.1132).epsilon(1e-4));
  CHECK(r.yardstick_05 == doctest::Approx(0.8323).epsilon(1e-4));
  CHECK(r.yardstick_01 == doctest::Approx(1.2617).epsilon(1e-4));
}

TEST_CASE("scheffe: Ura by hand, two stimuli, one subject with an order bias") {
  // Subject sees (1 first, 2 second) and scores +1, (2 first, 1 second) and
  // scores +3: favours the first shown (delta = (1 + 3) / 2 = 2) and prefers
  // 2 by (3 - 1) / 2 / 2 = 0.5 on the alpha scale.
  const ScheffeResult r = scheffe_ura(2, 1, {{0, 0, 1, 1}, {0, 1, 0, 3}});
  CHECK(r.main_effects[0] == doctest::Approx(-0.5));
  CHECK(r.main_effects[1] == doctest::Approx(0.5));
  CHECK(r.order_effect == doctest::Approx(2));
  CHECK(r.term("main effect").ss == doctest::Approx(2.0));   // 2 stimuli x (1 - 3)^2 / (2 t n)
  CHECK(r.term("order effect").ss == doctest::Approx(8.0));  // 16 / 2
  CHECK(r.term("total").ss == doctest::Approx(10.0));
  CHECK(r.term("error").df == 0);
  // One subject: no interaction df either, nothing can be tested.
  CHECK(r.tested_against == "nothing");
  CHECK(std::isnan(r.yardstick_05));
}

TEST_CASE("scheffe: two stimuli test the main effect against main x subject (a paired t-test)") {
  // Preferences of 2 over 1 per subject: d_l = (x_21 - x_12) / 2 with
  // x_12 = -1, 0, -2, 1 and x_21 = 2, 1, 1, 0: d = 1.5, 0.5, 1.5, -0.5.
  const double x12[] = {-1, 0, -2, 1}, x21[] = {2, 1, 1, 0};
  std::vector<GradedComparison> data;
  for (int l = 0; l < 4; ++l) data.push_back({l, 0, 1, x12[l]}), data.push_back({l, 1, 0, x21[l]});
  const ScheffeResult r = scheffe_ura(2, 4, data);
  CHECK(r.tested_against == "subject interactions");
  // Paired t of d: mean 0.75, sd (n-1) = 0.9574, t = 0.75 / (0.9574 / 2) = 1.5667, F = t^2.
  const double mean = 0.75, sd = std::sqrt((0.5625 + 0.0625 + 0.5625 + 1.5625) / 3);
  const double t = mean / (sd / 2);
  CHECK(r.term("main effect").f == doctest::Approx(t * t).epsilon(1e-10));
  CHECK(r.term("main effect").p > 0.05);
  CHECK(r.main_effects[1] == doctest::Approx(mean / 2));
  CHECK(std::isfinite(r.yardstick_05));
}

TEST_CASE("scheffe: incomplete or repeated designs are refused with a reason") {
  CHECK_THROWS_WITH_AS(scheffe_ura(2, 1, {{0, 0, 1, 1}}),
                       doctest::Contains("did not judge pair 1-0"), lf::InputError);
  CHECK_THROWS_WITH_AS(scheffe_ura(2, 1, {{0, 0, 1, 1}, {0, 0, 1, 2}, {0, 1, 0, 1}}),
                       doctest::Contains("more than once"), lf::InputError);
  CHECK_THROWS_AS(scheffe_nakaya(1, 1, {}), lf::InputError);
  CHECK_THROWS_AS(scheffe_ura(2, 1, {{0, 0, 0, 1}}), lf::InputError);
}

TEST_CASE(
    "scheffe: Marui's examples as votes files give the published analysis through lfview's "
    "pipeline") {
  if (!pctest::present("scheffe_graded_examples.csv")) {
    LFTEST_SKIP("../shared/data/pc/scheffe_graded_examples.csv is missing");
  }
  for (const std::string name : {"ura", "nakaya"}) {
    CAPTURE(name);
    int n = 0;
    // first/second shown left/right; the vote rates the right image, so it is -score.
    std::string csv = std::string(kVotesHeaderLine) + "\n";
    for (const auto& g : example(name, &n)) {
      const int lo = std::min(g.first, g.second), hi = std::max(g.first, g.second);
      csv += "subject" + std::to_string(g.subject) + ",marui,1,1,p" + std::to_string(lo) +
             std::to_string(hi) + "," + (g.first == lo ? "XY" : "YX") + ",s" +
             std::to_string(g.first) + ".png,s" + std::to_string(g.second) + ".png," +
             std::to_string(static_cast<int>(-g.score)) + ",1000,2026-01-01T00:00:00.000Z\n";
    }
    VoteTable t;
    parse_votes_text(csv, name + ".csv", t);
    check_consistency(t);
    REQUIRE(t.bad.empty());
    AnalysisOptions o;
    o.bootstrap = 10;
    const Analysis a = analyze(build_dataset(t.votes, nullptr), o);
    REQUIRE(a.scheffe.size() == 1);
    REQUIRE(a.scheffe[0].result);
    const ScheffeResult& r = *a.scheffe[0].result;
    CHECK(r.variation == (name == "ura" ? ScheffeVariation::Ura : ScheffeVariation::Nakaya));
    CHECK(r.term("main effect").ss == doctest::Approx(50.7778).epsilon(1e-4));
    CHECK(r.term("error").ss == doctest::Approx(name == "ura" ? 7.4444 : 2.9444).epsilon(1e-4));
    CHECK(r.yardstick_05 == doctest::Approx(name == "ura" ? 0.9188 : 0.8323).epsilon(1e-4));
    // Conditions are in the order of the images (s0, s1, s2 by first appearance).
    const Unit& u = a.units[0];
    for (size_t c = 0; c < u.conditions.size(); ++c) {
      const int stimulus = std::stoi(u.conditions[c].substr(1));
      const double published[] = {-0.9444, 1.3333, -0.3889};
      CHECK(r.main_effects[c] == doctest::Approx(published[stimulus]).epsilon(1e-4));
    }
  }
}
