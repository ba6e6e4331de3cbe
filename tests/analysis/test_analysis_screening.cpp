// Observer screening on simulated panels: careful Thurstone voters of a known
// scale and careless ones (random or constant votes).
#include <doctest/doctest.h>

#include <cmath>

#include "lfview/analysis/analysis.hpp"
#include "lfview/analysis/simulate.hpp"

namespace la = lf::analysis;

TEST_CASE("screening: circular triads and the coefficient of consistence") {
  la::ComparisonMatrix m(3);
  m(0, 1) = 1, m(1, 2) = 1, m(0, 2) = 1;  // 0 > 1 > 2, transitive
  auto c = la::circular_triads(m);
  REQUIRE(c);
  CHECK(c->triads == doctest::Approx(0));
  CHECK(c->consistence == doctest::Approx(1));
  m(0, 2) = 0, m(2, 0) = 1;  // 0 > 1 > 2 > 0: one circular triad, the most three can have
  c = la::circular_triads(m);
  CHECK(c->triads == doctest::Approx(1));
  CHECK(c->consistence == doctest::Approx(0));
  la::ComparisonMatrix partial(3);
  partial(0, 1) = 1;
  CHECK_FALSE(la::circular_triads(partial));  // not every pair judged
}

TEST_CASE(
    "screening: careless voters are recommended for review, at most one careful voter in 20") {
  int careful_flagged = 0, careful_total = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    la::SimulatedPanel panel;
    panel.truth = {0.0, 0.6, 1.2, 2.0, 2.8, 3.6};
    panel.careful = 18, panel.random = 1, panel.constant = 1;
    panel.seed = seed;
    std::vector<la::VoterKind> kinds;
    const auto votes = la::simulate_votes(panel, &kinds);
    const la::Dataset d = la::build_dataset(votes, nullptr);
    la::AnalysisOptions o;
    o.bootstrap = 50;
    const la::Analysis a = la::analyze(d, o);
    REQUIRE(a.screening.size() == kinds.size());
    for (const auto& s : a.screening) {
      const int index = std::stoi(s.participant.substr(1)) - 1;
      const bool careless = kinds[index] != la::VoterKind::Careful;
      INFO("seed " << seed << " " << s.participant << " " << la::voter_kind_name(kinds[index])
                   << " zeta " << s.consistence << " agreement " << s.agreement << " dist_L "
                   << s.dist_l << " rt " << s.rt_ratio);
      if (careless)
        CHECK(s.recommend_review);
      else
        careful_flagged += s.recommend_review, ++careful_total;
    }
  }
  MESSAGE("careful voters recommended for review: " << careful_flagged << " of " << careful_total);
  CHECK(careful_flagged * 20 <= careful_total);
}

TEST_CASE("screening: XY/YX agreement allows one scale step, the sign test does not") {
  // Normalised (XY, YX) votes of one participant on four pairs: (2, 1) agree and share a sign;
  // (1, 0) agree within one step but not in sign; (1, -1) and (3, 1) differ by two steps.
  const int votes[4][2] = {{2, 1}, {1, 0}, {1, -1}, {3, 1}};
  std::vector<la::VoteRecord> records;
  for (int k = 0; k < 4; ++k) {
    const std::string a = "a" + std::to_string(k) + ".png", b = "b" + std::to_string(k) + ".png";
    for (int o = 0; o < 2; ++o) {
      la::VoteRecord v;
      v.participant = "P1", v.session = "s", v.version = "1";
      v.trial = std::to_string(2 * k + o + 1), v.pair_id = "p" + std::to_string(k);
      v.order = o == 0 ? la::Order::XY : la::Order::YX;
      v.left = o == 0 ? a : b, v.right = o == 0 ? b : a;
      v.score = o == 0 ? votes[k][0] : -votes[k][1];  // YX as voted: the normalised vote negated
      v.rt_ms = 1000;
      records.push_back(v);
    }
  }
  la::AnalysisOptions o;
  o.bootstrap = 20;
  const la::Analysis a = la::analyze(la::build_dataset(records, nullptr), o);
  REQUIRE(a.screening.size() == 1);
  const la::ParticipantScreening& s = a.screening[0];
  CHECK(s.both_orders == 4);
  CHECK(s.agreeing == 2);
  CHECK(s.agreement == doctest::Approx(0.5));
  CHECK(s.consistent == 2);  // same sign: (2, 1) and (3, 1)
}

TEST_CASE("screening: with too few participants dist_L is not computed") {
  la::SimulatedPanel panel;
  panel.truth = {0.0, 1.0, 2.0};
  panel.careful = 3, panel.random = 0, panel.constant = 0;
  const la::Dataset d = la::build_dataset(la::simulate_votes(panel), nullptr);
  la::AnalysisOptions o;
  o.bootstrap = 20;
  const la::Analysis a = la::analyze(d, o);
  for (const auto& s : a.screening) {
    CHECK_FALSE(s.dist_l_known);
    CHECK(std::isnan(s.dist_l));
  }
}

TEST_CASE(
    "thesis tables: without a session no 'contents with N levels' average mixes unknown levels") {
  la::SimulatedPanel panel;
  panel.truth = {0.0, 1.0, 2.0};
  panel.careful = 4, panel.random = 0, panel.constant = 0;
  auto votes = la::simulate_votes(panel);
  auto other = la::simulate_votes(panel);
  for (auto& v : other) {  // a second content with other images
    v.left = "x" + v.left, v.right = "x" + v.right, v.pair_id = "x" + v.pair_id;
  }
  votes.insert(votes.end(), other.begin(), other.end());
  const la::Dataset d = la::build_dataset(votes, nullptr);
  REQUIRE(d.contents.size() == 2);
  const la::TestTables t = la::test_tables(d, 0);
  CHECK(t.contents.size() == 2);
  CHECK(t.averages.empty());
}
