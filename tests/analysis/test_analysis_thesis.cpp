// The thesis's statistics (chapter 6, eq. 34-46, as corrected by the spec),
// on small cases computed by hand, and their symmetry properties.
#include <doctest/doctest.h>

#include <cmath>
#include <sstream>

#include "lfview/analysis/analysis.hpp"
#include "lfview/analysis/design.hpp"
#include "lfview/analysis/test_tables.hpp"
#include "lfview/analysis/thesis_stats.hpp"
#include "lfview/analysis/votes.hpp"
#include "lfview/util/error.hpp"

using namespace lf::analysis;

namespace {

// Votes CSV text: each row "participant,pair,order,left,right,score".
std::string votes_csv(const std::vector<std::string>& rows, const std::string& session = "s") {
  std::ostringstream o;
  o << kVotesHeaderLine << "\n";
  int trial = 1;
  for (const auto& r : rows) {
    std::stringstream ss(r);
    std::string p, pair, order, left, right, score;
    std::getline(ss, p, ','), std::getline(ss, pair, ','), std::getline(ss, order, ',');
    std::getline(ss, left, ','), std::getline(ss, right, ','), std::getline(ss, score, ',');
    o << p << "," << session << ",1," << trial++ << "," << pair << "," << order << "," << left
      << "," << right << "," << score << ",1000,2026-01-01T00:00:00.000Z\n";
  }
  return o.str();
}

Dataset dataset(const std::string& text, const SessionMap* session = nullptr) {
  VoteTable t;
  parse_votes_text(text, "votes.csv", t);
  check_consistency(t);
  REQUIRE(t.bad.empty());
  return build_dataset(t.votes, session);
}

// "p0", "p1", ... (appending avoids a GCC 12 -Wrestrict false positive on "p" + string).
std::string participant(size_t i) {
  std::string id = "p";
  id += std::to_string(i);
  return id;
}

// One pair (a.png = A, b.png = B) voted by N participants in both orders,
// normalised scores given per order.
std::string one_pair(const std::vector<int>& xy, const std::vector<int>& yx) {
  std::vector<std::string> rows;
  for (size_t i = 0; i < xy.size(); ++i)
    rows.push_back(participant(i) + ",ab,XY,a.png,b.png," + std::to_string(xy[i]));
  for (size_t i = 0; i < yx.size(); ++i)  // YX: B is left; voted = -normalised
    rows.push_back(participant(i) + ",ab,YX,b.png,a.png," + std::to_string(-yx[i]));
  return votes_csv(rows);
}

}  // namespace

TEST_CASE("thesis: presentation statistics and outlier removal by hand") {
  // Nine +3 and one -3: u = 2.4, s = 1.8, window [-1.2, 6]: the -3 is an
  // outlier, IS = 3 over the 9 kept (eq. 36 divided by the votes kept).
  const PresentationStats s = presentation_stats({3, 3, 3, 3, 3, 3, 3, 3, 3, -3});
  CHECK(s.n == 10);
  CHECK(s.mean == doctest::Approx(2.4));
  CHECK(s.sd == doctest::Approx(1.8));
  CHECK(s.kept == 9);
  CHECK(s.score == doctest::Approx(3.0));
  CHECK(s.negative_confidence == doctest::Approx(10));  // share of participants, not sum of |x|
  CHECK(s.positive_confidence == doctest::Approx(90));
  CHECK(s.confidence == doctest::Approx(90));
  CHECK(s.winner == Winner::B);
  // All equal: s = 0 and nothing is removed.
  const PresentationStats e = presentation_stats({-2, -2, -2});
  CHECK(e.sd == 0);
  CHECK(e.score == doctest::Approx(-2));
  CHECK(e.winner == Winner::A);
  CHECK(e.confidence == doctest::Approx(100));
  CHECK_THROWS_AS(presentation_stats({}), lf::InputError);
  CHECK_THROWS_AS(presentation_stats({4}), lf::InputError);
}

TEST_CASE("thesis: a draw counts half a winning pair to each image") {
  const PresentationStats s = presentation_stats({1, -1, 0, 0});
  CHECK(s.winner == Winner::Draw);
  CHECK(s.confidence == doctest::Approx(25));
  CHECK(winning_pairs(s.winner).a == 0.5);
  CHECK(winning_pairs(s.winner).b == 0.5);
  // Table 25's 4.5 pairs: 4 wins and a draw.
  const Dataset d = dataset(one_pair({1, -1, 0, 0}, {2, 2, 2, -1}));
  const TestTables t = test_tables(d, 0);
  REQUIRE(t.contents.size() == 1);
  const auto& img = t.contents[0].images;
  REQUIRE(img.size() == 2);
  CHECK(img[0].winning_pairs + img[1].winning_pairs == doctest::Approx(2));
  CHECK(img[1].winning_pairs == doctest::Approx(1.5));  // b: the YX win and half the XY draw
  CHECK(img[1].share == doctest::Approx(75));
  CHECK(t.draws.winning_pairs == 1);
  CHECK(t.draws.confidence == doctest::Approx(25));
}

TEST_CASE("thesis: YX votes are negated before anything else") {
  // In YX, B is on the left; a vote of +2 (right better) favours A.
  const Dataset d = dataset(votes_csv({"p1,ab,YX,b.png,a.png,2", "p2,ab,YX,b.png,a.png,3"}));
  REQUIRE(d.judgements.size() == 2);
  CHECK(d.judgements[0].normalized == -2);
  CHECK(d.stimuli[d.pairs[0].a].path == "a.png");
  const TestTables t = test_tables(d, 0);
  REQUIRE(t.presentations.size() == 1);
  CHECK(t.presentations[0].stats.winner == Winner::A);
  CHECK(t.presentations[0].stats.mean == doctest::Approx(-2.5));
  CHECK(t.overall_score == doctest::Approx(-2.5));
}

TEST_CASE("thesis: an inconclusive group still has its mean confidence and score") {
  // XY: 3 of 4 prefer B; YX: 3 of 4 prefer A (normalised).
  const Dataset d = dataset(one_pair({1, 2, 1, -1}, {-1, -2, -1, 1}));
  const TestTables t = test_tables(d, 0);
  REQUIRE(t.groups.size() == 1);
  const GroupStats& g = t.groups[0].stats;
  CHECK(g.winner == GroupWinner::Inconclusive);
  CHECK(g.complete);
  CHECK(g.confidence == doctest::Approx(75));
  CHECK(g.score == doctest::Approx(0));
  CHECK(g.wins_a == 1);
  CHECK(g.wins_b == 1);
  CHECK(t.inconclusive_groups == 1);
  // Same winner in both orders: that winner.
  const Dataset d2 = dataset(one_pair({1, 2, 1, -1}, {1, 3, 1, 1}));
  // Copies: test_tables() returns a temporary that dies at the end of the line.
  const GroupStats g2 = test_tables(d2, 0).groups[0].stats;
  CHECK(g2.winner == GroupWinner::B);
  CHECK(g2.confidence == doctest::Approx((75 + 100) / 2.0));
  // Only one order voted so far: inconclusive, from that presentation.
  const GroupStats g3 = group_stats(nullptr, &test_tables(d2, 0).groups[0].yx.value());
  CHECK(g3.winner == GroupWinner::Inconclusive);
  CHECK_FALSE(g3.complete);
}

TEST_CASE("thesis: algorithm confidence averages over the presentations won only") {
  // Session: images x1, x2 of algorithm X, y1, y2 of Y; two pairs (X vs Y).
  SessionMap s;
  s.name = "s";
  s.images = {{"x1.png", "x1", "c1", "X", {}},
              {"y1.png", "y1", "c1", "Y", {}},
              {"x2.png", "x2", "c2", "X", {}},
              {"y2.png", "y2", "c2", "Y", {}}};
  s.tests = {{"xy", "X vs Y", {"p1", "p2"}}};
  s.pairs = {{"p1", {"x1.png", "y1.png"}}, {"p2", {"x2.png", "y2.png"}}};
  // p1 XY: 4 of 5 prefer X (A) -> X wins with IC 80; p1 YX: 3 of 5 prefer X -> IC 60;
  // p2 XY: all prefer Y -> Y wins with IC 100; p2 YX: a draw (IC 40).
  std::vector<std::string> rows;
  const int p1xy[] = {-1, -2, -1, -3, 1}, p1yx[] = {-1, -1, -2, 1, 1}, p2xy[] = {1, 2, 3, 1, 1},
            p2yx[] = {1, -1, 1, -1, 0};
  for (int i = 0; i < 5; ++i) {
    const std::string p = "p" + std::to_string(i);
    rows.push_back(p + ",p1,XY,x1.png,y1.png," + std::to_string(p1xy[i]));
    rows.push_back(p + ",p1,YX,y1.png,x1.png," + std::to_string(-p1yx[i]));
    rows.push_back(p + ",p2,XY,x2.png,y2.png," + std::to_string(p2xy[i]));
    rows.push_back(p + ",p2,YX,y2.png,x2.png," + std::to_string(-p2yx[i]));
  }
  const Dataset d = dataset(votes_csv(rows), &s);
  const TestTables t = test_tables(d, 0);
  REQUIRE(t.compares_classes);
  REQUIRE(t.classes.size() == 2);
  CHECK(t.classes[0].name == "X");
  CHECK(t.classes[0].side == "-");
  CHECK(t.classes[1].side == "+");
  CHECK(t.classes[0].winning_pairs == 2);
  CHECK(t.classes[0].confidence == doctest::Approx(70));  // (80 + 60) / 2, not / 4
  CHECK(t.classes[1].winning_pairs == 1);
  CHECK(t.classes[1].confidence == doctest::Approx(100));
  CHECK(t.draws.winning_pairs == 1);
  CHECK(t.draws.confidence == doctest::Approx(40));
  CHECK(t.classes[0].share == doctest::Approx(50));
  CHECK(t.classes[0].winning_groups == 1);  // p1: X in both orders
  CHECK(t.inconclusive_groups == 1);        // p2: Y, then a draw
  CHECK(t.contents.empty());                // algorithm tests have no per-content tables
}

TEST_CASE("thesis: per-parameter tables and their average by value or by level") {
  SessionMap s;
  s.name = "s";
  // Content c1: ps 7, 9, 11; content c2: ps 9, 11, 13 (other values, same levels).
  for (const char* c : {"c1", "c2"})
    for (int k = 0; k < 3; ++k) {
      const int ps = (std::string(c) == "c1" ? 7 : 9) + 2 * k;
      const std::string id = std::string(c) + "-" + std::to_string(ps);
      s.images.push_back(
          {id + ".png", id, c, "sspb", {{"ps", std::to_string(ps)}, {"sigma", "8"}}});
    }
  s.tests = {{"ps", "PS", {"a", "b", "c", "d", "e", "f"}}};
  s.pairs = {{"a", {"c1-7.png", "c1-9.png"}},   {"b", {"c1-9.png", "c1-11.png"}},
             {"c", {"c1-7.png", "c1-11.png"}},  {"d", {"c2-9.png", "c2-11.png"}},
             {"e", {"c2-11.png", "c2-13.png"}}, {"f", {"c2-9.png", "c2-13.png"}}};
  std::vector<std::string> rows;
  for (const auto& [id, ab] : s.pairs) {  // the larger PS always wins, except a draw on e XY
    const int v = id == "e" ? 0 : 2;
    rows.push_back("p1," + id + ",XY," + ab.first + "," + ab.second + "," + std::to_string(v));
    rows.push_back("p1," + id + ",YX," + ab.second + "," + ab.first + ",-2");
  }
  const Dataset d = dataset(votes_csv(rows), &s);
  const TestTables t = test_tables(d, 0);
  CHECK_FALSE(t.compares_classes);
  REQUIRE(t.contents.size() == 2);
  const ContentTables& c1 = t.contents[0];
  CHECK(c1.varied == std::vector<std::string>{"ps"});
  REQUIRE(c1.images.size() == 3);
  CHECK(c1.images[0].label == "ps=7");
  CHECK(c1.images[2].label == "ps=11");
  CHECK(c1.images[2].winning_pairs == 4);
  CHECK(c1.images[1].winning_pairs == 2);
  CHECK(c1.images[0].winning_pairs == 0);
  const ContentTables& c2 = t.contents[1];
  CHECK(c2.images[1].winning_pairs == doctest::Approx(2.5));  // ps 11: half of e XY's draw
  CHECK(c2.images[2].winning_pairs == doctest::Approx(3.5));
  // Different values in the two contents: averaged by level.
  REQUIRE(t.averages.size() == 1);
  CHECK(t.averages[0].title == "contents with 3 levels");
  CHECK(t.averages[0].rows[2].label == "level 3 (ps=11 | ps=13)");
  CHECK(t.averages[0].rows[2].share == doctest::Approx((4 / 6.0 + 3.5 / 6.0) / 2 * 100));
}

TEST_CASE("thesis: swapping A and B negates every score and swaps every winner") {
  const Dataset d = dataset(one_pair({1, 2, 3, -1, 0}, {1, -2, -3, -1, 0}));
  const Dataset s = d.swapped();
  const TestTables a = test_tables(d, 0), b = test_tables(s, 0);
  REQUIRE(a.presentations.size() == b.presentations.size());
  for (size_t i = 0; i < a.presentations.size(); ++i) {
    // The same physical presentation: its order label flips with A and B.
    const PresentationRow& x_row = a.presentations[i];
    const PresentationRow* y_row = nullptr;
    for (const auto& r : b.presentations)
      if (r.pair == x_row.pair && r.order != x_row.order) y_row = &r;
    REQUIRE(y_row);
    const auto &x = x_row.stats, &y = y_row->stats;
    CHECK(y.mean == doctest::Approx(-x.mean));
    CHECK(y.score == doctest::Approx(-x.score));
    CHECK(y.sd == doctest::Approx(x.sd));
    CHECK(y.negative_confidence == doctest::Approx(x.positive_confidence));
    CHECK(y.confidence == doctest::Approx(x.confidence));
    const Winner flipped = x.winner == Winner::A   ? Winner::B
                           : x.winner == Winner::B ? Winner::A
                                                   : Winner::Draw;
    CHECK(y.winner == flipped);
  }
  CHECK(b.overall_score == doctest::Approx(-a.overall_score));
  CHECK(b.groups[0].stats.score == doctest::Approx(-a.groups[0].stats.score));
  CHECK(b.groups[0].stats.wins_a == a.groups[0].stats.wins_b);
}

TEST_CASE("thesis: duplicating every participant changes no statistic except N") {
  std::vector<std::string> rows, twice;
  const int xy[] = {1, 2, 3, -1, 0, 2}, yx[] = {1, -2, 3, 2, 1, 1};
  const std::vector<std::string> imgs = {"a.png", "b.png", "c.png"};
  for (int p = 0; p < 6; ++p)
    for (int i = 0; i < 3; ++i)
      for (int j = i + 1; j < 3; ++j) {
        const std::string id = imgs[i].substr(0, 1) + imgs[j].substr(0, 1);
        const int v = (xy[p] + i - j) % 4, w = (yx[p] - i + 2 * j) % 4;
        rows.push_back(participant(size_t(p)) + "," + id + ",XY," + imgs[i] + "," + imgs[j] + "," +
                       std::to_string(v));
        rows.push_back(participant(size_t(p)) + "," + id + ",YX," + imgs[j] + "," + imgs[i] + "," +
                       std::to_string(w));
      }
  twice = rows;
  for (const auto& r : rows) twice.push_back("copy-" + r);
  const Dataset d1 = dataset(votes_csv(rows)), d2 = dataset(votes_csv(twice));
  CHECK(d2.participants.size() == 2 * d1.participants.size());
  const TestTables a = test_tables(d1, 0), b = test_tables(d2, 0);
  for (size_t i = 0; i < a.presentations.size(); ++i) {
    const auto &x = a.presentations[i].stats, &y = b.presentations[i].stats;
    CHECK(y.n == 2 * x.n);
    CHECK(y.mean == doctest::Approx(x.mean));
    CHECK(y.sd == doctest::Approx(x.sd));
    CHECK(y.score == doctest::Approx(x.score));
    CHECK(y.confidence == doctest::Approx(x.confidence));
    CHECK(y.winner == x.winner);
  }
  CHECK(b.overall_score == doctest::Approx(a.overall_score));
  for (size_t k = 0; k < a.classes.size(); ++k) {
    CHECK(b.classes[k].winning_pairs == a.classes[k].winning_pairs);
    CHECK((std::isnan(a.classes[k].confidence) ||
           b.classes[k].confidence == doctest::Approx(a.classes[k].confidence)));
  }
  for (size_t k = 0; k < a.contents[0].images.size(); ++k)
    CHECK(b.contents[0].images[k].share == doctest::Approx(a.contents[0].images[k].share));
  AnalysisOptions o;
  o.bootstrap = 20;
  const Analysis x = analyze(d1, o), y = analyze(d2, o);
  REQUIRE(x.scheffe.size() == 1);
  REQUIRE(x.scheffe[0].result);
  REQUIRE(y.scheffe[0].result);
  CHECK(y.scheffe[0].result->subjects == 2 * x.scheffe[0].result->subjects);
  for (int i = 0; i < 3; ++i)
    CHECK(y.scheffe[0].result->main_effects[i] ==
          doctest::Approx(x.scheffe[0].result->main_effects[i]));
  CHECK(y.scheffe[0].result->order_effect == doctest::Approx(x.scheffe[0].result->order_effect));
  for (size_t p = 0; p < x.screening.size(); ++p)
    CHECK(y.screening[p].consistency == doctest::Approx(x.screening[p].consistency));
  // The classical Thurstone scale (no prior) only sees proportions.
  ComparisonMatrix m1(3), m2(3);
  for (const auto& m : unit_matrices(d1, x.units[0])) m1 += m;
  for (const auto& m : unit_matrices(d2, y.units[0])) m2 += m;
  const auto t1 = thurstone_mle(m1, 0), t2 = thurstone_mle(m2, 0);
  for (int i = 0; i < 3; ++i) CHECK(t2[i] == doctest::Approx(t1[i]).epsilon(1e-6));
}
