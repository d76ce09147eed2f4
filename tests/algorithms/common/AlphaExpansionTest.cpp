// Alpha-expansion (common/AlphaExpansion.h, used by Eq. 4.3 and Eq. 5.3): exact on binary problems, monotone, within the Potts bound of brute force.
#include "algorithms/common/AlphaExpansion.h"

#include "algorithms/common/Random.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace hairdig;

namespace {

MrfProblem randomProblem(int nodes, int labels, std::uint64_t seed, bool potts) {
  Rng rng = itemRng(seed, 0);
  MrfProblem p;
  p.nodes = nodes;
  p.labels = labels;
  for (int i = 0; i < nodes * labels; ++i) p.unary.push_back(uniform(rng, 0.f, 10.f));
  for (int i = 0; i < nodes; ++i)
    for (int j = i + 1; j < nodes; ++j)
      if (uniform01(rng) < 0.5f) p.edges.emplace_back(i, j);
  std::vector<double> w;
  for (std::size_t k = 0; k < p.edges.size(); ++k) w.push_back(uniform(rng, 0.f, 6.f));
  // Non-Potts: 0 / 5 / 100-style costs depending on a per-edge, per-label-pair compatibility.
  std::vector<std::uint8_t> compat(p.edges.size() * labels * labels);
  for (auto& c : compat) c = uniform01(rng) < 0.5f;
  p.pairwise = [w, compat, labels, potts](int e, int a, int b) -> double {
    if (a == b) return 0.0;
    if (potts) return w[std::size_t(e)];
    const int lo = std::min(a, b), hi = std::max(a, b);
    return compat[(std::size_t(e) * labels + lo) * labels + hi] ? 5.0 : 100.0;
  };
  return p;
}

double bruteForce(const MrfProblem& p) {
  std::vector<int> l(p.nodes, 0);
  double best = std::numeric_limits<double>::infinity();
  while (true) {
    best = std::min(best, mrfEnergy(p, l));
    int k = 0;
    while (k < p.nodes && ++l[k] == p.labels) l[k++] = 0;
    if (k == p.nodes) break;
  }
  return best;
}

}  // namespace

TEST(AlphaExpansion, BinaryProblemsAreSolvedExactly) {
  NullProgress np;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const MrfProblem p = randomProblem(9, 2, seed, true);
    const auto r = alphaExpansion(p, {}, {}, np);
    EXPECT_NEAR(r.energy, bruteForce(p), 1e-6) << "seed " << seed;
    EXPECT_NEAR(r.energy, mrfEnergy(p, r.labels), 1e-9);
  }
}

TEST(AlphaExpansion, PottsWithinFactorTwoAndMatchesBruteForceMostly) {
  NullProgress np;
  int exact = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const MrfProblem p = randomProblem(7, 3, seed, true);
    const auto r = alphaExpansion(p, {}, {}, np);
    const double opt = bruteForce(p);
    EXPECT_LE(r.energy, 2 * opt + 1e-9);
    EXPECT_LE(r.energy, r.initialEnergy + 1e-12);
    exact += std::abs(r.energy - opt) < 1e-6;
  }
  EXPECT_GE(exact, 15);
}

TEST(AlphaExpansion, NonSubmodularCostsNeverIncreaseTheEnergy) {
  NullProgress np;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const MrfProblem p = randomProblem(7, 3, seed, false);
    std::vector<int> start(7, 0);
    const auto r = alphaExpansion(p, start, {}, np);
    EXPECT_LE(r.energy, mrfEnergy(p, start) + 1e-12);
    EXPECT_NEAR(r.energy, mrfEnergy(p, r.labels), 1e-9);
    EXPECT_GE(r.energy, bruteForce(p) - 1e-9);
    for (std::size_t c = 1; c < r.energyAfterCycle.size(); ++c) EXPECT_LE(r.energyAfterCycle[c], r.energyAfterCycle[c - 1]);
  }
}

TEST(AlphaExpansion, LowersTheEnergyOfANoisyGrid) {
  // 20x20 grid, 3 labels, unary from a noisy 3-band image: smoothing must lower the energy.
  MrfProblem p;
  const int W = 20;
  p.nodes = W * W;
  p.labels = 3;
  Rng rng = itemRng(3, 0);
  for (int y = 0; y < W; ++y)
    for (int x = 0; x < W; ++x) {
      const int truth = x * 3 / W;
      for (int l = 0; l < 3; ++l) p.unary.push_back((l == truth ? 0.0 : 2.0) + uniform(rng, 0.f, 3.f));
      if (x + 1 < W) p.edges.emplace_back(y * W + x, y * W + x + 1);
      if (y + 1 < W) p.edges.emplace_back(y * W + x, (y + 1) * W + x);
    }
  p.pairwise = [](int, int a, int b) { return a == b ? 0.0 : 1.5; };
  NullProgress np;
  const auto r = alphaExpansion(p, {}, {}, np);
  EXPECT_LT(r.energy, r.initialEnergy);
  int wrong = 0;
  for (int y = 0; y < W; ++y)
    for (int x = 0; x < W; ++x) wrong += r.labels[y * W + x] != x * 3 / W;
  EXPECT_LT(wrong, 20);
}

TEST(AlphaExpansion, RejectsInconsistentProblems) {
  MrfProblem p;
  p.nodes = 2;
  p.labels = 2;
  p.unary = {0, 1, 2};
  NullProgress np;
  EXPECT_THROW(alphaExpansion(p, {}, {}, np), std::invalid_argument);
}

TEST(AlphaExpansion, SmoothsANoisyChainWithPottsCosts) {
  // 100 nodes in a chain, true labels 0 | 1 | 2 in thirds, 20% of the data terms flipped; the
  // Potts term of Eq. 4.5 must restore the thirds.
  MrfProblem p;
  p.nodes = 100;
  p.labels = 3;
  Rng rng = itemRng(2, 2);
  for (int i = 0; i < p.nodes; ++i) {
    int truth = i * 3 / p.nodes;
    if (uniform01(rng) < 0.2f) truth = (truth + 1) % 3;
    for (int l = 0; l < 3; ++l) p.unary.push_back(l == truth ? 0.0 : 10.0);
    if (i + 1 < p.nodes) p.edges.emplace_back(i, i + 1);
  }
  p.pairwise = [](int, int a, int b) { return a == b ? 0.0 : 25.0; };
  NullProgress np;
  const auto r = alphaExpansion(p, {}, {}, np);
  int wrong = 0;
  for (int i = 0; i < p.nodes; ++i) wrong += r.labels[i] != i * 3 / p.nodes;
  EXPECT_LE(wrong, 4);
}
