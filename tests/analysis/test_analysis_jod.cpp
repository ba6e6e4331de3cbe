// JOD scaling from 7-level votes through the whole analysis: votes
// simulated from known qualities (seeded) are recovered within their
// bootstrap CIs, the CIs shrink with more participants, and unanimous pairs
// stay finite.
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <sstream>

#include "lfview/analysis/analysis.hpp"
#include "lfview/analysis/distributions.hpp"

using namespace lf::analysis;

namespace {

// Every participant votes every pair of the images in both orders: the
// right image is better when a latent difference plus N(0, sigma^2) noise
// is positive, so P(B over A) = Phi((qB - qA) / 1.4826): the JOD model. The
// size of the vote (1..3) follows the latent difference; there are no 0s.
Dataset simulate_votes(const std::vector<double>& quality, int participants, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0, kJodSigma);
  std::ostringstream csv;
  csv << kVotesHeaderLine << "\n";
  const int n = static_cast<int>(quality.size());
  for (int p = 0; p < participants; ++p)
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j)
        for (int order = 0; order < 2; ++order) {
          const int left = order == 0 ? i : j, right = order == 0 ? j : i;
          const double z = quality[right] - quality[left] + noise(rng);
          const int size = std::min(3, 1 + static_cast<int>(std::abs(z)));
          csv << "p" << p << ",sim,1,1,pair" << i << j << "," << (order == 0 ? "XY" : "YX")
              << ",img" << left << ".png,img" << right << ".png," << (z > 0 ? size : -size)
              << ",900,2026-01-01T00:00:00.000Z\n";
        }
  VoteTable t;
  parse_votes_text(csv.str(), "sim.csv", t);
  REQUIRE(t.bad.empty());
  return build_dataset(t.votes, nullptr);
}

// The JOD scale of the one content, in image order img0, img1, ...
std::vector<double> in_image_order(const Dataset& d, const Unit& u, const std::vector<double>& v) {
  std::vector<double> out(v.size());
  for (size_t c = 0; c < u.stimuli.size(); ++c)
    out[std::stoi(d.stimuli[u.stimuli[c]].label.substr(3))] = v[c];
  return out;
}

}  // namespace

TEST_CASE(
    "jod: votes simulated from known qualities are recovered within the CIs, which shrink with N") {
  std::vector<double> truth = {0.0, 0.4, 1.1, 1.6, 2.4};
  double mean = 0;
  for (double q : truth) mean += q / truth.size();
  for (double& q : truth) q -= mean;
  AnalysisOptions o;
  o.bootstrap = 300;
  int inside = 0, total = 0;
  for (unsigned seed : {3u, 4u}) {
    const Dataset small = simulate_votes(truth, 16, seed),
                  big = simulate_votes(truth, 64, seed + 10);
    const Analysis a = analyze(small, o), b = analyze(big, o);
    REQUIRE(a.jod.size() == 1);
    const Unit& ua = a.units[a.jod[0].unit];
    const auto jod = in_image_order(small, ua, a.jod[0].result.jod);
    const auto lo = in_image_order(small, ua, a.jod[0].result.low),
               hi = in_image_order(small, ua, a.jod[0].result.high);
    const Unit& ub = b.units[b.jod[0].unit];
    const auto lo2 = in_image_order(big, ub, b.jod[0].result.low),
               hi2 = in_image_order(big, ub, b.jod[0].result.high);
    for (size_t c = 0; c < truth.size(); ++c) {
      CAPTURE(c);
      inside += truth[c] >= lo[c] && truth[c] <= hi[c];
      ++total;
      CHECK(hi2[c] - lo2[c] < hi[c] - lo[c]);
    }
    // The order of the qualities is recovered.
    for (size_t c = 1; c < truth.size(); ++c) CHECK(jod[c] > jod[c - 1]);
  }
  CHECK(inside >= total - 1);
}

TEST_CASE("jod: a pair that every participant decides the same way stays finite") {
  // Image 2 is far better than image 0: with 12 participants every vote of
  // that pair favours it, but the other pairs are split.
  const Dataset d = simulate_votes({0.0, 1.0, 8.0}, 12, 9);
  AnalysisOptions o;
  o.bootstrap = 100;
  const Analysis a = analyze(d, o);
  REQUIRE(a.jod.size() == 1);
  const BootstrapResult& r = a.jod[0].result;
  for (size_t c = 0; c < r.jod.size(); ++c) {
    CHECK(std::isfinite(r.jod[c]));
    CHECK(std::isfinite(r.low[c]));
    CHECK(std::isfinite(r.high[c]));
  }
  double spread = 0;
  for (double v : r.jod) spread = std::max(spread, std::abs(v));
  CHECK(spread < 20);
}
