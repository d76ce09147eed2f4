#include "algorithms/common/StrandMetrics.h"
#include "algorithms/common/Random.h"
#include "model/Error.h"

#include "tests/support/SphereHead.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <tbb/global_control.h>

#include <cmath>
#include <numbers>

using namespace hairdig;
using hairdig::test::sphereHead;
using Eigen::Vector3f;

namespace {

// Strands hanging down (-y) from a grid of roots on the plane y = 0, `spacing` mm apart,
// `n` points 1 mm apart, slightly wavy in x so tangents vary.
Hairstyle hangingGrid(int nx, int nz, float spacing, int n, float wave = 0.3f) {
  Hairstyle h;
  for (int i = 0; i < nx; ++i)
    for (int k = 0; k < nz; ++k) {
      std::vector<Vector3f> pts;
      for (int j = 0; j < n; ++j)
        pts.emplace_back(i * spacing + wave * std::sin(0.2f * j + i), -float(j), k * spacing);
      h.addStrand(pts);
    }
  return h;
}

Hairstyle shifted(const Hairstyle& h, const Vector3f& d) {
  Hairstyle c = h;
  for (auto& p : c.points()) p += d;
  return c;
}

const ThresholdScores& at(const EvalResult& r, float d) {
  for (const auto& t : r.thresholds)
    if (t.t.distanceMm == d) return t;
  throw std::runtime_error("no threshold");
}

EvalResult eval(const Hairstyle& pred, const Hairstyle& truth, EvalOptions o = {}) {
  NullProgress progress;
  return evaluateStrands(pred, truth, o, progress);
}

}  // namespace

TEST(StrandMetrics, SelfComparisonIsPerfect) {
  const Hairstyle h = hangingGrid(12, 12, 10.f, 60);
  const EvalResult r = eval(h, h);
  ASSERT_EQ(r.thresholds.size(), 3u);
  for (const auto& t : r.thresholds) {
    EXPECT_DOUBLE_EQ(t.precision, 1.0);
    EXPECT_DOUBLE_EQ(t.recall, 1.0);
    EXPECT_DOUBLE_EQ(t.f1, 1.0);
    EXPECT_FALSE(t.recallVisible.has_value());
  }
  EXPECT_DOUBLE_EQ(r.rootedFraction, 1.0);
  EXPECT_DOUBLE_EQ(r.lengthHistogramDistance, 0.0);
  EXPECT_FALSE(r.insideHeadKnown);
  EXPECT_DOUBLE_EQ(r.insideHeadFraction, 0.0);
  EXPECT_EQ(r.strands, 144u);
  EXPECT_EQ(r.points, 144u * 60u);
}

TEST(StrandMetrics, ThreeMillimetreShiftFailsTightPassesLoose) {
  const Hairstyle truth = hangingGrid(10, 10, 10.f, 50);
  const Hairstyle pred = shifted(truth, Vector3f(3.f, 0, 0));
  const EvalResult r = eval(pred, truth);
  EXPECT_LT(at(r, 2.f).f1, 0.5);
  EXPECT_DOUBLE_EQ(at(r, 2.f).f1, 0.0);
  EXPECT_DOUBLE_EQ(at(r, 4.f).f1, 1.0);
  EXPECT_DOUBLE_EQ(at(r, 4.f).precision, 1.0);
  EXPECT_DOUBLE_EQ(at(r, 4.f).recall, 1.0);
}

TEST(StrandMetrics, PerpendicularOrientationFailsTheAngleTest) {
  // The same 1 mm point lattice, connected along y (truth) or along x (prediction).
  Hairstyle truth, pred;
  const int n = 30;
  for (int i = 0; i < n; ++i) {
    std::vector<Vector3f> col, row;
    for (int j = 0; j < n; ++j) {
      col.emplace_back(float(i), -float(j), 0.f);
      row.emplace_back(float(j), -float(i), 0.f);
    }
    truth.addStrand(col);
    pred.addStrand(row);
  }
  const EvalResult r = eval(pred, truth);
  for (const auto& t : r.thresholds) {
    EXPECT_DOUBLE_EQ(t.precision, 0.0) << t.t.distanceMm;
    EXPECT_DOUBLE_EQ(t.recall, 0.0);
    EXPECT_DOUBLE_EQ(t.f1, 0.0);
  }
  // A 90-degree angle threshold accepts them (sign-agnostic angles never exceed 90).
  EvalOptions o;
  o.thresholds = {{1.f, 91.f}};
  EXPECT_DOUBLE_EQ(eval(pred, truth, o).thresholds[0].f1, 1.0);
}

TEST(StrandMetrics, ReversedStrandsStillMatch) {
  const Hairstyle truth = hangingGrid(6, 6, 10.f, 40);
  Hairstyle pred;
  for (std::size_t s = 0; s < truth.strandCount(); ++s) {
    std::vector<Vector3f> pts(truth.strand(s).begin(), truth.strand(s).end());
    std::reverse(pts.begin(), pts.end());
    pred.addStrand(pts);
  }
  const EvalResult r = eval(pred, truth);
  for (const auto& t : r.thresholds) EXPECT_DOUBLE_EQ(t.f1, 1.0);
}

TEST(StrandMetrics, SubsetHasFullPrecisionPartialRecall) {
  Hairstyle truth;
  // Strands of different lengths so the point fraction differs from the strand fraction.
  for (int i = 0; i < 20; ++i) {
    std::vector<Vector3f> pts;
    for (int j = 0; j < 20 + 3 * i; ++j) pts.emplace_back(10.f * i, -float(j), 0.f);
    truth.addStrand(pts);
  }
  std::vector<std::size_t> keep{0, 3, 4, 9, 15};
  const Hairstyle pred = truth.subset(keep);
  const double fraction = double(pred.pointCount()) / double(truth.pointCount());
  const EvalResult r = eval(pred, truth);
  for (const auto& t : r.thresholds) {
    EXPECT_DOUBLE_EQ(t.precision, 1.0);
    EXPECT_DOUBLE_EQ(t.recall, fraction);
    EXPECT_NEAR(t.f1, 2 * fraction / (1 + fraction), 1e-12);
  }
  // Swapping roles swaps precision and recall.
  const EvalResult s = eval(truth, pred);
  EXPECT_DOUBLE_EQ(s.thresholds[0].precision, fraction);
  EXPECT_DOUBLE_EQ(s.thresholds[0].recall, 1.0);
}

TEST(StrandMetrics, VisibleRecallCountsOnlyVisiblePoints) {
  const Hairstyle truth = hangingGrid(8, 8, 10.f, 30);
  std::vector<std::size_t> half;
  for (std::size_t s = 0; s < truth.strandCount() / 2; ++s) half.push_back(s);
  const Hairstyle pred = truth.subset(half);
  PointCloud visible;   // exactly the truth points the prediction covers, without orientations
  for (const auto& p : pred.points()) visible.positions.push_back(p);
  EvalOptions o;
  o.visible = &visible;
  const EvalResult r = eval(pred, truth, o);
  for (const auto& t : r.thresholds) {
    ASSERT_TRUE(t.recallVisible.has_value());
    EXPECT_DOUBLE_EQ(*t.recallVisible, 1.0);
    EXPECT_DOUBLE_EQ(t.recall, 0.5);
  }
  // Orientations given in the cloud are used: perpendicular ones fail.
  visible.orientations.assign(visible.size(), Vector3f(0, 0, 1));
  const EvalResult q = eval(pred, truth, o);
  for (const auto& t : q.thresholds) EXPECT_DOUBLE_EQ(*t.recallVisible, 0.0);
}

TEST(StrandMetrics, RootedAgainstSparseTruthRoots) {
  // Truth roots 10 mm apart on y = 0; a root halfway between four of them is 7.1 mm from the
  // nearest, but on the sampled surface.
  const Hairstyle truth = hangingGrid(6, 6, 10.f, 5, 0.f);
  Hairstyle pred;
  auto add = [&](Vector3f root) { pred.addStrand(std::vector<Vector3f>{root, root + Vector3f(0, -1, 0)}); };
  add(Vector3f(25, 0.5f, 25));    // on the surface between roots: rooted
  add(Vector3f(20, -3.f, 30));    // 3 mm below a root: rooted
  add(Vector3f(25, 8.f, 25));     // 8 mm off the surface: not rooted
  add(Vector3f(200, 0.f, 25));    // on the plane but far outside the sampled region: not rooted
  pred.addStrand(std::vector<Vector3f>{Vector3f(0, 100, 0)});   // 1-point strands do not count
  const EvalResult r = eval(pred, truth);
  EXPECT_DOUBLE_EQ(r.rootedFraction, 0.5);
  EXPECT_EQ(r.strands, 5u);
}

TEST(StrandMetrics, HeadScalpAndInsideFraction) {
  const HeadModel head = sphereHead(100.f);
  Hairstyle truth, pred;
  // Truth: one strand from the crown. Prediction: 2 strands rooted on the scalp (upper half), one
  // rooted on the chin (lower half, not scalp), one floating 20 mm above the crown.
  truth.addStrand(std::vector<Vector3f>{Vector3f(0, 101, 0), Vector3f(0, 130, 0)});
  auto strandAlong = [](Vector3f dir, float r0, float r1, int n) {
    std::vector<Vector3f> pts;
    for (int i = 0; i < n; ++i) pts.push_back(dir.normalized() * (r0 + (r1 - r0) * i / float(n - 1)));
    return pts;
  };
  pred.addStrand(strandAlong(Vector3f(0.3f, 1, 0.2f), 101, 140, 10));    // outside, rooted
  pred.addStrand(strandAlong(Vector3f(-0.5f, 1, 0.1f), 60, 130, 10));    // root 40 mm deep: not rooted
  pred.addStrand(strandAlong(Vector3f(0.1f, -1, 0.4f), 102, 130, 10));   // chin: not rooted
  pred.addStrand(strandAlong(Vector3f(0, 1, 0), 120, 140, 10));          // floating: not rooted
  EvalOptions o;
  o.head = &head;
  const EvalResult r = eval(pred, truth, o);
  EXPECT_TRUE(r.insideHeadKnown);
  EXPECT_DOUBLE_EQ(r.rootedFraction, 0.25);
  // Points of strand 2 with radius < 100: 60 + 70 i / 9 < 100 for i = 0..5 -> 6 of 40 points.
  EXPECT_DOUBLE_EQ(r.insideHeadFraction, 6.0 / 40.0);
  // Rooted against the truth roots instead (the head only serves the inside test): the single
  // truth root at the crown is > 5 mm from every predicted root, so nothing is rooted.
  o.rootedAgainstHeadScalp = false;
  const EvalResult byRoots = eval(pred, truth, o);
  EXPECT_DOUBLE_EQ(byRoots.insideHeadFraction, 6.0 / 40.0);
  EXPECT_DOUBLE_EQ(byRoots.rootedFraction, 0.0);
  Hairstyle crown;   // a predicted strand 2 mm from the truth root is rooted
  crown.addStrand(std::vector<Vector3f>{Vector3f(0, 103, 0), Vector3f(0, 120, 0)});
  EXPECT_DOUBLE_EQ(eval(crown, truth, o).rootedFraction, 1.0);
  o.rootedAgainstHeadScalp = true;
  // The head transform is applied: moving the head 500 mm away leaves nothing inside or rooted.
  HeadModel moved = head;
  moved.transform.translation = Vector3f(500, 0, 0);
  o.head = &moved;
  const EvalResult m = eval(pred, truth, o);
  EXPECT_DOUBLE_EQ(m.insideHeadFraction, 0.0);
  EXPECT_DOUBLE_EQ(m.rootedFraction, 0.0);
}

TEST(StrandMetrics, LengthHistogramDistance) {
  const Hairstyle shortHair = hangingGrid(5, 5, 10.f, 51, 0.f);   // 50 mm
  const Hairstyle longHair = hangingGrid(5, 5, 10.f, 151, 0.f);   // 150 mm
  EXPECT_DOUBLE_EQ(lengthHistogramDistance(shortHair, shortHair, 10.f), 0.0);
  EXPECT_DOUBLE_EQ(lengthHistogramDistance(shortHair, longHair, 10.f), 1.0);
  Hairstyle mixed = hangingGrid(5, 5, 10.f, 51, 0.f);
  for (std::size_t s = 0; s < longHair.strandCount(); ++s) mixed.addStrand(longHair.strand(s));
  EXPECT_NEAR(lengthHistogramDistance(mixed, shortHair, 10.f), 0.5, 1e-12);
  EXPECT_NEAR(eval(mixed, shortHair).lengthHistogramDistance, 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(lengthHistogramDistance(Hairstyle{}, Hairstyle{}, 10.f), 0.0);
  EXPECT_DOUBLE_EQ(lengthHistogramDistance(shortHair, Hairstyle{}, 10.f), 1.0);
}

TEST(StrandMetrics, TangentsAreCentralDifferences) {
  Hairstyle h;
  h.addStrand(std::vector<Vector3f>{Vector3f(0, 0, 0), Vector3f(1, 0, 0), Vector3f(1, 1, 0)});
  h.addStrand(std::vector<Vector3f>{Vector3f(5, 5, 5)});
  const auto t = strandTangents(h);
  ASSERT_EQ(t.size(), 4u);
  EXPECT_TRUE(t[0].isApprox(Vector3f(1, 0, 0)));
  EXPECT_TRUE(t[1].isApprox(Vector3f(1, 1, 0).normalized()));
  EXPECT_TRUE(t[2].isApprox(Vector3f(0, 1, 0)));
  EXPECT_EQ(t[3], Vector3f::Zero());
}

TEST(StrandMetrics, JsonHasExactKeysInOrder) {
  const Hairstyle h = hangingGrid(3, 3, 10.f, 10);
  const std::string s = evalResultToJson(eval(h, h)).dump();
  EXPECT_EQ(s.rfind(
                "{\"thresholds\":[{\"distance_mm\":2,\"angle_deg\":20,\"precision\":1.0,\"recall\":1.0,"
                "\"recall_visible\":null,\"f1\":1.0},{\"distance_mm\":3,\"angle_deg\":30,",
                0),
            0u)
      << s;
  EXPECT_NE(s.find("{\"distance_mm\":4,\"angle_deg\":40,"), std::string::npos);
  EXPECT_NE(s.find("],\"rooted_fraction\":1.0,\"inside_head_fraction\":0.0,\"length_histogram_distance\":0.0,"
                   "\"strands\":9,\"points\":90}"),
            std::string::npos)
      << s;
  EvalResult r;
  r.thresholds.push_back({{2.5f, 0.1f}, 0.5, 0.25, 1.0 / 3.0, 0.75});
  const auto j = evalResultToJson(r);
  EXPECT_EQ(j["thresholds"][0]["distance_mm"].get<double>(), 2.5);
  EXPECT_EQ(j["thresholds"][0]["angle_deg"].get<double>(), 0.1);
  EXPECT_EQ(j["thresholds"][0]["recall_visible"].get<double>(), 0.75);
}

TEST(StrandMetrics, DeterministicAcrossThreadCounts) {
  Hairstyle truth, pred;
  for (int s = 0; s < 400; ++s) {
    Rng rng = itemRng(7, s);
    std::vector<Vector3f> a, b;
    Vector3f p(uniform(rng, -50, 50), uniform(rng, 0, 50), uniform(rng, -50, 50));
    for (int i = 0; i < 40; ++i) {
      p += Vector3f(uniform(rng, -1, 1), -1.f, uniform(rng, -1, 1));
      a.push_back(p);
      b.push_back(p + Vector3f(gaussian(rng, 1.5f), gaussian(rng, 1.5f), gaussian(rng, 1.5f)));
    }
    truth.addStrand(a);
    pred.addStrand(b);
  }
  const EvalResult many = eval(pred, truth);
  EvalResult one;
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
    one = eval(pred, truth);
  }
  EXPECT_EQ(evalResultToJson(many).dump(), evalResultToJson(one).dump());
  // Noise makes it imperfect but monotone in the thresholds.
  EXPECT_LT(many.thresholds[0].f1, many.thresholds[1].f1);
  EXPECT_LT(many.thresholds[1].f1, many.thresholds[2].f1);
  EXPECT_GT(many.thresholds[0].f1, 0.05);
}

TEST(StrandMetrics, RejectsBadOptionsAndHonoursCancel) {
  const Hairstyle h = hangingGrid(2, 2, 10.f, 5);
  EvalOptions o;
  o.thresholds = {{0.f, 20.f}};
  EXPECT_THROW(eval(h, h, o), InputError);
  o.thresholds = {{2.f, NAN}};
  EXPECT_THROW(eval(h, h, o), InputError);
  o = {};
  o.lengthBinMm = 0;
  EXPECT_THROW(eval(h, h, o), InputError);
  CallbackProgress cancelled;
  cancelled.requestCancel();
  EXPECT_THROW(evaluateStrands(h, h, EvalOptions{}, cancelled), CancelledError);
}

TEST(StrandMetrics, EmptyInputs) {
  const Hairstyle h = hangingGrid(2, 2, 10.f, 5);
  const EvalResult a = eval(Hairstyle{}, h);
  EXPECT_DOUBLE_EQ(a.thresholds[0].precision, 0.0);
  EXPECT_DOUBLE_EQ(a.thresholds[0].recall, 0.0);
  EXPECT_DOUBLE_EQ(a.thresholds[0].f1, 0.0);
  EXPECT_DOUBLE_EQ(a.rootedFraction, 0.0);
  const EvalResult b = eval(h, Hairstyle{});
  EXPECT_DOUBLE_EQ(b.thresholds[0].precision, 0.0);
  EXPECT_DOUBLE_EQ(b.rootedFraction, 0.0);
}

TEST(StrandMetrics, PointsOnTheHeadSurfaceAreNotInside) {
  const HeadModel head = sphereHead(100.f);
  const TriangleMesh world = head.worldMesh();
  // A root exactly on a face centre, 0.2 mm below it and 2 mm below it, along the outward direction.
  const auto& f = world.faces.front();
  const Vector3f c = (world.vertices[f[0]] + world.vertices[f[1]] + world.vertices[f[2]]) / 3.f;
  const Vector3f n = c.normalized();   // outward: the sphere is centred at the origin
  Hairstyle pred, truth;
  pred.addStrand(std::vector<Vector3f>{c, c + 10.f * n});
  pred.addStrand(std::vector<Vector3f>{c - 0.2f * n, c + 10.f * n});
  pred.addStrand(std::vector<Vector3f>{c - 2.f * n, c + 10.f * n});
  truth.addStrand(std::vector<Vector3f>{c, c + 10.f * n});
  EvalOptions o;
  o.head = &head;
  EXPECT_DOUBLE_EQ(eval(pred, truth, o).insideHeadFraction, 1.0 / 6.0);   // only the 2 mm deep root
  o.insideToleranceMm = 0.1f;   // now the 0.2 mm deep root counts too
  EXPECT_DOUBLE_EQ(eval(pred, truth, o).insideHeadFraction, 2.0 / 6.0);
}
