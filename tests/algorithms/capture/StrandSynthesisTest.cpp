#include "algorithms/capture/StrandSynthesis.h"

#include "support/SphereHead.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace hairdig;

namespace {
// Straight line from the top of a 90 mm sphere... starting 3 mm above it and going back/down.
std::vector<Vec3f> arcStrand(float r, int n, float len) {
  std::vector<Vec3f> p;
  for (int i = 0; i < n; ++i) {
    const float s = len * float(i) / float(n - 1);
    p.emplace_back(0.f, r * std::cos(s / r), -r * std::sin(s / r));
  }
  return p;
}
}  // namespace

TEST(StrandSynthesis, TwoRibbonPiecesBecomeOneRootedWispAndStrandsOutsideTheHead) {
  const HeadModel head = test::sphereHead(90.f);
  const ScalpSurface scalp(head, {6000, 2});
  const HeadDistance prox(head);
  // Cluster: the example runs 4 mm above the sphere; cover strands are two separate pieces of the
  // same curve at 95 mm radius (one reversed), plus a parallel neighbour of the first piece.
  VotingResult v;
  StrandCluster cl;
  cl.example = 0;
  cl.examplePoints = arcStrand(94.f, 100, 200.f);
  Hairstyle cover;
  const auto fine = arcStrand(95.f, 201, 200.f);
  cover.addStrand(std::vector<Vec3f>(fine.begin() + 20, fine.begin() + 70));
  std::vector<Vec3f> second(fine.begin() + 110, fine.begin() + 170);
  std::reverse(second.begin(), second.end());
  cover.addStrand(second);
  std::vector<Vec3f> neighbour(fine.begin() + 25, fine.begin() + 65);
  for (auto& p : neighbour) p.x() += 2.f;
  cover.addStrand(neighbour);
  cl.covers = {0, 1, 2};
  v.clusters.push_back(cl);
  v.coverCluster = {0, 0, 0};
  StrandSynthesisOptions o;
  o.strandCount = 200;
  o.finalStrands = FinalStrands::AcrossWisps;  // strands spread across the wisp (FromScalp: CapturePipelineTest)
  NullProgress np;
  const SynthesisResult r = synthesizeFromClusters(cover, v, scalp, prox, o, np);
  ASSERT_EQ(r.ribbons.size(), 2u);  // the neighbour joined the first ribbon
  EXPECT_EQ(r.ribbons[0].covers.size() + r.ribbons[1].covers.size(), 3u);
  // The two ribbons do not overlap on the example, so one subset = one wisp takes both.
  ASSERT_EQ(r.wisps.size(), 1u);
  const Wisp& w = r.wisps[0];
  EXPECT_GT(w.matchedSamples, 40);
  // The wisp passes through both cover pieces and is continuous over the gap.
  for (std::size_t i = 1; i < w.centreline.size(); ++i) EXPECT_LT((w.centreline[i] - w.centreline[i - 1]).norm(), 6.f);
  EXPECT_EQ(r.strands.strandCount(), 200u);
  for (std::size_t s = 0; s < r.strands.strandCount(); ++s) {
    ASSERT_EQ(r.strands.strandSize(s), o.samplesPerStrand);
    float d = 0;
    scalp.nearest(r.strands.root(s), &d);
    EXPECT_LT(d, 1.f) << "strand " << s << " is not rooted on the scalp";
    for (const auto& p : r.strands.strand(s)) EXPECT_GT(p.norm(), 90.f - 0.5f);  // not inside the head
  }
}
