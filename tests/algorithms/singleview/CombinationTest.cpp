// Combination (Eq. 5.3-5.5): labels follow the best strands, the energy drops, the combined field
// is the assigned label's field, and strands grow from it.
#include "SingleViewFixture.h"

#include "algorithms/singleview/HairstyleCombination.h"
#include "model/Error.h"

#include <gtest/gtest.h>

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
