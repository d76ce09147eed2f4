#include "algorithms/capture/StrandVoting.h"

#include "algorithms/common/Random.h"
#include "support/SphereHead.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>

using namespace hairdig;

namespace {

// A strand draped from the top of a 92 mm sphere towards the back (-z), then hanging down.
std::vector<Vec3f> drapedStrand(float length, int n, float wave = 0.f) {
  std::vector<Vec3f> p;
  const float R = 92.f, arc = R * 3.14159265f / 2.f;
  for (int i = 0; i < n; ++i) {
    const float s = length * float(i) / float(n - 1);
    Vec3f q;
    if (s < arc) q = Vec3f(0.f, R * std::cos(s / R), -R * std::sin(s / R));
    else q = Vec3f(0.f, -(s - arc), -R);
    q.x() += wave * std::sin(s / 15.f);
    p.push_back(q);
  }
  return p;
}

Vec3f yaw(const Vec3f& p, float a) { return Eigen::AngleAxisf(a, Vec3f::UnitY()) * p; }

}  // namespace

TEST(StrandVoting, PiecesOfRotatedExamplesClusterByExampleAndRotation) {
  const HeadModel head = test::sphereHead(90.f);
  const ScalpSurface scalp(head, {8000, 3});
  ExampleSet set;
  set.pivot = Vec3f::Zero();
  set.databaseNames = {"test"};
  const std::vector<std::vector<Vec3f>> shapes = {drapedStrand(260.f, 100), drapedStrand(260.f, 100, 12.f)};
  for (int e = 0; e < 2; ++e) {
    set.strands.addStrand(shapes[e]);
    set.database.push_back(0);
    set.sourceStrand.push_back(e);
    set.canonical.push_back(1);
  }
  const ExampleIndex index(set);
  // Cover strands: pieces of example 0 at three azimuths, some reversed, with noise.
  Hairstyle cover;
  const float azimuths[3] = {0.f, 1.2f, 2.4f};
  const auto fine = drapedStrand(260.f, 261);
  Rng rng = itemRng(5, 0);
  std::vector<int> group;
  for (int g = 0; g < 3; ++g)
    for (int start = 20; start + 60 <= 240; start += 40) {
      std::vector<Vec3f> piece;
      for (int s = start; s <= start + 60; ++s)
        piece.push_back(yaw(fine[s], azimuths[g]) + Vec3f(gaussian(rng, 0.3f), gaussian(rng, 0.3f), gaussian(rng, 0.3f)));
      if ((start / 40) % 2) std::reverse(piece.begin(), piece.end());
      cover.addStrand(piece);
      group.push_back(g);
    }
  StrandVotingOptions o;
  o.screenKeep = 2;
  o.maxVotingCovers = 100;
  NullProgress np;
  const VotingResult r = voteAndCluster(cover, index, scalp, o, np);
  ASSERT_FALSE(r.votes.empty());
  // Every vote of example 0 fits within T_E; the best fits are tight.
  for (const auto& v : r.votes) EXPECT_LE(v.error / v.samples, o.errorThreshold * o.errorThreshold);
  for (int g = 0; g < 3; ++g) {
    int cl = -2;
    for (std::size_t c = 0; c < cover.strandCount(); ++c) {
      if (group[c] != g) continue;
      const int k = r.coverCluster[c];
      ASSERT_GE(k, 0) << "cover " << c << " unclustered";
      if (cl == -2) cl = k;
      EXPECT_EQ(k, cl) << "group " << g << " split over clusters";
    }
    const StrandCluster& sc = r.clusters[static_cast<std::size_t>(cl)];
    EXPECT_EQ(sc.example, 0);
    // The cluster's transformed example lies on the rotated strand.
    const Vec3f expected = yaw(shapes[0][60], azimuths[g]);
    float best = 1e9f;
    for (const auto& p : sc.examplePoints) best = std::min(best, (p - expected).norm());
    EXPECT_LT(best, 4.f) << "group " << g;
  }
  // Vote coordinates round-trip to the transform.
  const Vote& v = r.votes.front();
  const RigidTransform back = transformFromCoordinates(v.coords, set.pivot, o);
  EXPECT_LT((back.R - v.T.R).norm(), 1e-3f);
  EXPECT_LT((back.u - v.T.u).norm(), 1e-2f);
  EXPECT_FLOAT_EQ(v.coords[6], o.indexScale * v.example);
}

TEST(StrandVoting, DeterministicForTheSameSeed) {
  const HeadModel head = test::sphereHead(90.f);
  const ScalpSurface scalp(head, {4000, 3});
  ExampleSet set;
  set.databaseNames = {"test"};
  set.strands.addStrand(drapedStrand(200.f, 100));
  set.database.push_back(0);
  set.sourceStrand.push_back(0);
  set.canonical.push_back(1);
  const ExampleIndex index(set);
  Hairstyle cover;
  const auto fine = drapedStrand(200.f, 201);
  for (int a = 0; a < 6; ++a) {
    std::vector<Vec3f> piece;
    for (int s = 30; s < 120; ++s) piece.push_back(yaw(fine[s], 0.4f * a));
    cover.addStrand(piece);
  }
  NullProgress np;
  const VotingResult a = voteAndCluster(cover, index, scalp, {}, np);
  const VotingResult b = voteAndCluster(cover, index, scalp, {}, np);
  ASSERT_EQ(a.votes.size(), b.votes.size());
  for (std::size_t i = 0; i < a.votes.size(); ++i) EXPECT_EQ(a.votes[i].coords, b.votes[i].coords);
  EXPECT_EQ(a.coverCluster, b.coverCluster);
}
