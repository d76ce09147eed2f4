// Combination (Eq. 5.3-5.5): labels follow the best strands, the energy drops, the combined field
// is the assigned label's field, and strands grow from it.
#include "SingleViewFixture.h"

#include "algorithms/singleview/HairstyleCombination.h"
#include "algorithms/singleview/StandardHead.h"
#include "model/Error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

using namespace hairdig;

TEST(Combination, LabelsFollowTheBestStrandsAndTheEnergyDrops) {
  const HairstyleDatabase& db = test::tinyDatabase();
  // A short style's strand on the right (x < 0) and the long style's strand on the left (x > 0).
  const Hairstyle& a = db.examples[0].strands;
  const Hairstyle& b = db.examples[1].strands;
  int sa = -1, sb = -1;
  for (std::size_t s = 0; s < a.strandCount() && sa < 0; ++s)
    if (a.root(s).x() < -40 && a.root(s).y() > 40) sa = int(s);
  for (std::size_t s = 0; s < b.strandCount() && sb < 0; ++s)
    if (b.root(s).x() > 40 && b.root(s).y() > 40) sb = int(s);
  ASSERT_GE(sa, 0);
  ASSERT_GE(sb, 0);
  std::vector<CombinationLabel> labels{{&a, sa}, {&b, sb}};
  NullProgress np;
  HairstyleCombinationOptions o;
  o.voxelMm = 10.f;
  o.dataCapMm = std::numeric_limits<float>::infinity();   // Eq. 5.4 alone (no consensus term)
  const CombinationResult r = combineExamples(labels, defaultHead(), o, np);
  EXPECT_LE(r.energy, r.initialEnergy);
  EXPECT_GT(r.cellsPerLabel[0], 0u);
  EXPECT_GT(r.cellsPerLabel[1], 0u);
  // Cells on each best strand carry its label.
  int ok = 0, total = 0;
  for (int l = 0; l < 2; ++l) {
    const auto s = labels[std::size_t(l)].example->strand(std::size_t(labels[std::size_t(l)].bestStrand));
    for (const auto& p : s) {
      int x, y, z;
      if (!r.labels.cellOf(p, x, y, z)) continue;
      ++total;
      ok += r.labels.at(x, y, z) == l;
    }
  }
  EXPECT_GT(ok, 0.9 * total);
  for (std::size_t i = 0; i < r.labels.size(); i += 97) {
    const int l = r.labels.data()[i];
    EXPECT_EQ(r.combined.direction.data()[i], r.fields[std::size_t(l)].direction.data()[i]);
  }
  CombinedGrowthOptions go;
  go.strands = 500;
  const Hairstyle h = growCombinedHairstyle(r, defaultHead(), go, np);
  EXPECT_GT(h.strandCount(), 300u);
  // Strands on the long side are longer than on the short side.
  double left = 0, right = 0;
  int nl = 0, nr = 0;
  for (std::size_t s = 0; s < h.strandCount(); ++s) {
    if (h.root(s).x() > 30) left += h.strandLength(s), ++nl;
    if (h.root(s).x() < -30) right += h.strandLength(s), ++nr;
  }
  ASSERT_GT(nl, 0);
  ASSERT_GT(nr, 0);
  EXPECT_GT(left / nl, 1.5 * right / nr);
}

TEST(Combination, ASingleLabelTakesEveryCell) {
  const HairstyleDatabase& db = test::tinyDatabase();
  std::vector<CombinationLabel> labels{{&db.examples[2].strands, 3}};
  NullProgress np;
  HairstyleCombinationOptions o;
  o.voxelMm = 12.f;
  const CombinationResult r = combineExamples(labels, defaultHead(), o, np);
  for (int v : r.labels.data()) ASSERT_EQ(v, 0);
  EXPECT_DOUBLE_EQ(r.energy, r.initialEnergy);
}

TEST(Combination, InvalidLabelsAreInputErrors) {
  NullProgress np;
  EXPECT_THROW(combineExamples({}, defaultHead(), {}, np), InputError);
  const HairstyleDatabase& db = test::tinyDatabase();
  std::vector<CombinationLabel> labels{{&db.examples[0].strands, 1 << 20}};
  EXPECT_THROW(combineExamples(labels, defaultHead(), {}, np), InputError);
}

// Label-consistent growth: example A's field runs backward (-z), B's forward (+z); the cells of a
// middle slab |z| <= 30 mm carry A, all others B (a bob's bangs in front of the forehead labelled
// with the bob while the hairline roots carry another example combed back). Through F_c a strand
// from a middle-slab root follows A backward and stalls where B's field turns it round; the
// label-consistent growth keeps B's strand (most of its points lie in B's cells) and reaches the
// front.
TEST(Combination, LabelConsistentGrowthReachesRegionsOfTheRootsOtherExample) {
  const Eigen::AlignedBox3f box = hairBox(defaultHead());
  const float voxel = 8.f;
  const Eigen::Vector3f ext = box.sizes();
  const int nx = int(std::ceil(ext.x() / voxel)) + 1, ny = int(std::ceil(ext.y() / voxel)) + 1,
            nz = int(std::ceil(ext.z() / voxel)) + 1;
  CombinationResult c;
  c.labels = LabelGrid(nx, ny, nz, box.min(), voxel, 0);
  c.fields.resize(2);
  c.volumes.assign(2, ScalarGrid(nx, ny, nz, box.min(), voxel, 1.f));
  c.vote = ScalarGrid(nx, ny, nz, box.min(), voxel, 1.f);
  c.occupancy = ScalarGrid(nx, ny, nz, box.min(), voxel, 1.f);
  c.exampleGroup = {0, 1};
  for (int l = 0; l < 2; ++l) {
    c.fields[std::size_t(l)].direction =
        VectorGrid(nx, ny, nz, box.min(), voxel, Vec3f(0.f, 0.f, l == 0 ? -1.f : 1.f));
    c.fields[std::size_t(l)].density = ScalarGrid(nx, ny, nz, box.min(), voxel, 1.f);
  }
  c.combined.direction = VectorGrid(nx, ny, nz, box.min(), voxel, Vec3f::Zero());
  c.combined.density = ScalarGrid(nx, ny, nz, box.min(), voxel, 1.f);
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) {
        const int l = std::abs(c.labels.cellCenter(x, y, z).z()) <= 30.f ? 0 : 1;
        c.labels.at(x, y, z) = l;
        c.combined.direction.at(x, y, z) = c.fields[std::size_t(l)].direction.at(x, y, z);
      }
  NullProgress np;
  auto frontReach = [&](bool consistent) {
    CombinedGrowthOptions go;
    go.strands = 600;
    go.labelConsistent = consistent;
    const Hairstyle h = growCombinedHairstyle(c, defaultHead(), go, np);
    std::size_t middle = 0, reach = 0;
    for (std::size_t s = 0; s < h.strandCount(); ++s) {
      if (std::abs(h.root(s).z()) > 20.f) continue;
      ++middle;
      reach += h.strand(s).back().z() > 60.f;
    }
    EXPECT_GT(middle, 20u);
    return double(reach) / double(std::max<std::size_t>(1, middle));
  };
  EXPECT_TRUE(CombinedGrowthOptions{}.labelConsistent);   // the pipeline's default
  EXPECT_LT(frontReach(false), 0.1);
  EXPECT_GT(frontReach(true), 0.8);
}

// The consensus data term: the short style's best strand on the right (x < 0) with a poor
// consensus cost (it explains the strokes badly), the long style's on the left, the consensus
// label. Cells far (> dataCapMm) from both best strands go to the consensus label (plain Eq. 5.4
// hands the right half of the head to the short style, whose best strand is nearer there).
TEST(Combination, CellsNoStrokeInformsGoToTheConsensusLabel) {
  const HairstyleDatabase& db = test::tinyDatabase();
  const Hairstyle& a = db.examples[0].strands;
  const Hairstyle& b = db.examples[1].strands;
  int sa = -1, sb = -1;
  for (std::size_t s = 0; s < a.strandCount() && sa < 0; ++s)
    if (a.root(s).x() < -40 && a.root(s).y() > 40) sa = int(s);
  for (std::size_t s = 0; s < b.strandCount() && sb < 0; ++s)
    if (b.root(s).x() > 40 && b.root(s).y() > 40) sb = int(s);
  ASSERT_GE(sa, 0);
  ASSERT_GE(sb, 0);
  std::vector<CombinationLabel> labels{{&a, sa, 10.0}, {&b, sb, 5.0}};
  NullProgress np;
  auto run = [&](double consensusWeight, float cap) {
    HairstyleCombinationOptions o;
    o.voxelMm = 8.f;
    o.consensusWeight = consensusWeight;
    o.dataCapMm = cap;
    return combineExamples(labels, defaultHead(), o, np);
  };
  auto distance = [&](int l, const Vec3f& c) {
    float best = std::numeric_limits<float>::infinity();
    for (const auto& p : labels[std::size_t(l)].example->strand(std::size_t(labels[std::size_t(l)].bestStrand)))
      best = std::min(best, (p - c).norm());
    return best;
  };
  // Fraction of the active cells (inside some volume) far from both strands that carry label 1, and
  // of the cells on strand 0 that carry label 0.
  auto fractions = [&](const CombinationResult& r, float cap) {
    std::size_t far = 0, farConsensus = 0, on = 0, onOwn = 0;
    for (int z = 0; z < r.labels.nz(); ++z)
      for (int y = 0; y < r.labels.ny(); ++y)
        for (int x = 0; x < r.labels.nx(); ++x) {
          const std::size_t i = r.labels.index(x, y, z);
          if (!(r.volumes[0].data()[i] > 0 || r.volumes[1].data()[i] > 0)) continue;
          const Vec3f c = r.labels.cellCenter(x, y, z);
          const float d0 = distance(0, c), d1 = distance(1, c);
          if (d0 > cap + 10 && d1 > cap + 10) ++far, farConsensus += r.labels.data()[i] == 1;
          if (d0 < 5) ++on, onOwn += r.labels.data()[i] == 0;
        }
    EXPECT_GT(far, 100u);
    EXPECT_GT(on, 3u);
    return std::pair<double, double>(double(farConsensus) / double(std::max<std::size_t>(far, 1)),
                                     double(onOwn) / double(std::max<std::size_t>(on, 1)));
  };
  const CombinationResult with = run(1.0, 40.f);
  const double farWith = fractions(with, 40.f).first;
  EXPECT_GT(farWith, 0.97);
  EXPECT_GT(with.cellsPerLabel[0], 0u);
  const auto [farPlain, onPlain] = fractions(run(0.0, std::numeric_limits<float>::infinity()), 40.f);
  EXPECT_LT(farPlain, 0.8);   // Eq. 5.4 alone: the nearer best strand wins
  EXPECT_GT(onPlain, 0.9);
}

// Strokes are obeyed: a fringe drawn with four strokes (four labels of one bob-with-bangs example,
// best strands hanging over the forehead) against one stroke on the side whose short example
// explains the strokes better (the consensus label). The cells along the fringe strokes and the
// fringe region between them go to the fringe example; with the consensus applied everywhere and
// no ownership (the earlier defaults) the consensus example takes much of the fringe.
TEST(Combination, AFringeDrawnWithSeveralStrokesKeepsItsExample) {
  const HairstyleDatabase& db = test::tinyDatabase();
  const Hairstyle& side = db.examples[0].strands;   // straight-short
  static const Hairstyle fringe = test::tinyStyle("bob-bangs", 21, 900);
  int sc = -1;
  for (std::size_t s = 0; s < side.strandCount() && sc < 0; ++s)
    if (side.root(s).x() < -50 && side.root(s).y() > 30) sc = int(s);
  ASSERT_GE(sc, 0);
  // Fringe strands: rooted at the front, tip in front of the forehead, spread across x.
  std::vector<int> fs;
  for (float x0 : {-36.f, -12.f, 12.f, 36.f}) {
    int best = -1;
    float bd = 1e9f;
    for (std::size_t s = 0; s < fringe.strandCount(); ++s) {
      const auto p = fringe.strand(s);
      if (p.size() < 2 || p.back().z() < 60 || p.back().y() > p.front().y()) continue;
      const float d = std::abs(p.back().x() - x0);
      if (d < bd) bd = d, best = int(s);
    }
    ASSERT_GE(best, 0);
    fs.push_back(best);
  }
  std::vector<CombinationLabel> labels{{&side, sc, 5.0}};
  for (int s : fs) labels.push_back({&fringe, s, 15.0});
  auto distanceToFringe = [&](const Vec3f& c) {
    float best = std::numeric_limits<float>::infinity();
    for (int s : fs)
      for (const auto& p : fringe.strand(std::size_t(s))) best = std::min(best, (p - c).norm());
    return best;
  };
  auto fringeShare = [&](const CombinationResult& r, float within) {
    std::size_t n = 0, own = 0;
    for (int z = 0; z < r.labels.nz(); ++z)
      for (int y = 0; y < r.labels.ny(); ++y)
        for (int x = 0; x < r.labels.nx(); ++x) {
          const std::size_t i = r.labels.index(x, y, z);
          if (!(r.volumes[1].data()[i] > 0) || distanceToFringe(r.labels.cellCenter(x, y, z)) > within) continue;
          ++n;
          own += r.labels.data()[i] >= 1;
        }
    EXPECT_GT(n, 10u);
    return double(own) / double(std::max<std::size_t>(n, 1));
  };
  NullProgress np;
  const CombinationResult obeyed = combineExamples(labels, defaultHead(), HairstyleCombinationOptions{}, np);
  EXPECT_GT(fringeShare(obeyed, 12.f), 0.97);
  EXPECT_GT(fringeShare(obeyed, 30.f), 0.8);
  HairstyleCombinationOptions before;
  before.ownershipCost = 0;
  before.consensusNearMm = 0;
  const CombinationResult consensusEverywhere = combineExamples(labels, defaultHead(), before, np);
  EXPECT_LT(fringeShare(consensusEverywhere, 30.f), 0.5);
  std::printf("fringe cells of the fringe example within 12 / 30 mm of its strokes: %.3f / %.3f (consensus everywhere %.3f / %.3f)\n",
              fringeShare(obeyed, 12.f), fringeShare(obeyed, 30.f), fringeShare(consensusEverywhere, 12.f),
              fringeShare(consensusEverywhere, 30.f));
}
