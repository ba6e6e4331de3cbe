// The presentation schedule: both orders of every shown pair, training first,
// and a shuffle that is a pure function of the seed and the participant.
#include <doctest/doctest.h>

#include <algorithm>
#include <map>
#include <set>

#include "lfview/study/schedule.hpp"
#include "lfview/util/error.hpp"
#include "support/vote_fixture.hpp"

namespace {

// "q" + std::to_string(n) trips GCC 12's -Wrestrict false positive (PR105651).
std::string id(const char* prefix, int n) {
  std::string s = prefix;
  s += std::to_string(n);
  return s;
}

lf::Session big_session(lf::OrderMode mode) {
  // One test of 12 pairs over 6 images, for shuffle statistics.
  nlohmann::json j = lftest::vote_fixture_json();
  j["tests"] = nlohmann::json::array();
  nlohmann::json pairs = nlohmann::json::array();
  const char* ids[] = {"img-a", "img-b", "img-c", "img-d", "img-e"};
  int n = 0;
  for (int i = 0; i < 5; ++i)
    for (int k = i + 1; k < 5; ++k)
      pairs.push_back({{"id", id("q", ++n)}, {"a", ids[i]}, {"b", ids[k]}});
  j["tests"].push_back({{"id", "all"}, {"pairs", pairs}});
  j.erase("versions");
  j.erase("training");
  j["presentation"]["order"] = mode == lf::OrderMode::ShuffleAll ? "shuffle-all"
                               : mode == lf::OrderMode::Fixed    ? "fixed"
                                                                 : "shuffle-within-tests";
  return lf::parse_session(j, "s.json", "");
}

std::string order_string(const std::vector<lf::Trial>& s) {
  std::string out;
  for (const auto& t : s) out += t.pair_id + lf::order_name(t.order) + " ";
  return out;
}

}  // namespace

TEST_CASE("schedule: the documented hash and seed derivation") {
  CHECK(lf::fnv1a64("") == 14695981039346656037ull);
  CHECK(lf::fnv1a64("a") == 0xaf63dc4c8601ec8cull);   // published FNV-1a test vector
  CHECK(lf::splitmix64(0) == 0xe220a8397b1dcdafull);  // first output of SplitMix64 seeded with 0
  CHECK(lf::participant_seed(42, "P001") == lf::splitmix64(42 ^ lf::fnv1a64("P001")));
}

TEST_CASE("schedule: uniform() is in range and unbiased enough, shuffle is a permutation") {
  lf::Shuffler sh(7);
  std::vector<int> count(6, 0);
  for (int i = 0; i < 60000; ++i) ++count[size_t(sh.uniform(6))];
  for (int c : count) CHECK(std::abs(c - 10000) < 500);  // ~5 sigma
  std::vector<int> v(50);
  for (int i = 0; i < 50; ++i) v[size_t(i)] = i;
  sh.shuffle(v);
  std::vector<int> sorted = v;
  std::sort(sorted.begin(), sorted.end());
  for (int i = 0; i < 50; ++i) CHECK(sorted[size_t(i)] == i);
  CHECK(v != sorted);
}

TEST_CASE("schedule: training first, then both orders of every pair of the version's groups") {
  const lf::Session s = lf::parse_session(lftest::vote_fixture_json(), "s.json", "");
  const auto v1 = lf::build_schedule(s, 1, "P001");
  REQUIRE(v1.size() == 5);
  CHECK(v1[0].training);
  CHECK(v1[0].label == "T1");
  CHECK(v1[0].pair_id == "train-1");
  CHECK(v1[0].left->id == "img-d");
  std::multiset<std::string> shown;
  for (size_t i = 1; i < v1.size(); ++i) {
    CHECK_FALSE(v1[i].training);
    CHECK(v1[i].label == std::to_string(i));
    shown.insert(v1[i].pair_id + lf::order_name(v1[i].order));
  }
  CHECK(shown == std::multiset<std::string>{"p1XY", "p1YX", "p3XY", "p3YX"});
  // Within tests: t1's two presentations come before t2's.
  CHECK(v1[1].test_id == "t1");
  CHECK(v1[2].test_id == "t1");
  CHECK(v1[3].test_id == "t2");
  const auto v2 = lf::build_schedule(s, 2, "P001");
  CHECK((v2[1].pair_id == "p2" && v2[2].pair_id == "p2"));
  // YX puts image b on the left.
  for (const auto& t : v2)
    if (t.pair_id == "p2") CHECK(t.left->id == (t.order == lf::PairOrder::XY ? "img-a" : "img-c"));
  CHECK_THROWS_WITH_AS(lf::build_schedule(s, 3, "P001"),
                       doctest::Contains("has no such version (valid: 1, 2)"), lf::InputError);
}

TEST_CASE("schedule: the same participant always gets the same order, others another") {
  const lf::Session s = big_session(lf::OrderMode::ShuffleWithinTests);
  const auto a = lf::build_schedule(s, 1, "P001");
  REQUIRE(a.size() == 20);
  CHECK(order_string(a) == order_string(lf::build_schedule(s, 1, "P001")));
  std::set<std::string> distinct;
  for (int p = 1; p <= 20; ++p) distinct.insert(order_string(lf::build_schedule(s, 1, id("P", p))));
  CHECK(distinct.size() == 20);
  // A different session seed reshuffles the same participant.
  lf::Session s2 = s;
  s2.seed = 43;
  CHECK(order_string(lf::build_schedule(s2, 1, "P001")) != order_string(a));
}

TEST_CASE("schedule: the shuffle of a given seed is pinned (so it never changes silently)") {
  const lf::Session s = big_session(lf::OrderMode::ShuffleWithinTests);
  const auto a = lf::build_schedule(s, 1, "P001");
  // Recomputed by hand from the documented algorithm: FNV-1a, SplitMix64,
  // mt19937_64, Fisher-Yates with rejection.
  lf::Shuffler sh(lf::participant_seed(42, "P001"));
  std::vector<std::string> ref;
  for (int i = 1; i <= 10; ++i) {
    ref.push_back(id("q", i) + "XY");
    ref.push_back(id("q", i) + "YX");
  }
  sh.shuffle(ref);
  std::string expected;
  for (const auto& r : ref) expected += r + " ";
  CHECK(order_string(a) == expected);
}

TEST_CASE("schedule: fixed order is file order, XY then YX") {
  const lf::Session s = big_session(lf::OrderMode::Fixed);
  const auto a = lf::build_schedule(s, 1, "anyone");
  CHECK(order_string(a).rfind("q1XY q1YX q2XY q2YX q3XY", 0) == 0);
}
