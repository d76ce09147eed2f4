// Retrieval (Eq. 5.1-5.2): finds the example and strand a stroke was traced from, agrees with
// brute force, and rejects strokes outside the photo.
#include "SingleViewFixture.h"

#include "algorithms/singleview/StandardHead.h"
#include "algorithms/singleview/StrokeRetrieval.h"
#include "model/Error.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <limits>

using namespace hairdig;

namespace {

Stroke2D strokeFromStrand(std::span<const Vec3f> strand, const Camera& cam) {
  Stroke2D s;
  for (const auto& p : strand) {
    Eigen::Vector2d px;
    cam.project(p.cast<double>(), px);
    s.points.push_back(px.cast<float>());
  }
  return s;
}

}  // namespace

TEST(Retrieval, FindsTheExampleAStrokeWasTracedFrom) {
  const HairstyleDatabase& db = test::tinyDatabase();
  for (const std::string view : {"front", "back", "right"}) {
    const Camera cam = viewCamera(view, 1024, 1024);
    const ProjectedDatabase pd = projectDatabase(db, cam);
    for (int e : {0, 1, 2, 4}) {
      const Hairstyle& h = db.examples[std::size_t(e)].strands;
      const std::size_t s = (h.strandCount() * 7) / 13;
      const Stroke2D stroke = strokeFromStrand(h.strand(s), cam);
      const RetrievalMatch m = retrieveExample(pd, stroke, {});
      EXPECT_EQ(m.example, e) << view;
      // Eq. 5.1 (stroke on strand) is ~0; the reverse sum measures the strand's vertices against
      // the chords of the 16-sample stroke, a pixel or two.
      const auto u = resampleStroke(stroke, StrokeRetrievalOptions{}.strokeSamples);
      const std::span<const Eigen::Vector2f> sp(pd.points[std::size_t(m.example)].data() + h.strandBegin(std::size_t(m.strand)),
                                                h.strandSize(std::size_t(m.strand)));
      EXPECT_LT(strokeStrandDistance(u, sp, true) / m.samples, 0.5) << view;
      EXPECT_LT(m.cost / m.samples, 2.0) << view;
    }
  }
}

TEST(Retrieval, PruningMatchesBruteForce) {
  const HairstyleDatabase& db = test::tinyDatabase();
  const Camera cam = viewCamera("three-quarter", 800, 800);
  const ProjectedDatabase pd = projectDatabase(db, cam);
  Stroke2D stroke;
  for (int i = 0; i < 10; ++i) stroke.points.emplace_back(380.f + 4.f * i, 250.f + 25.f * i);
  StrokeRetrievalOptions o;
  const RetrievalMatch m = retrieveExample(pd, stroke, o);
  const auto u = resampleStroke(stroke, o.strokeSamples);
  double best = std::numeric_limits<double>::infinity();
  int be = -1, bs = -1;
  for (std::size_t e = 0; e < db.size(); ++e) {
    const Hairstyle& h = db.examples[e].strands;
    for (std::size_t s = 0; s < h.strandCount(); ++s) {
      const double d = strokeMatchCost(u, {pd.points[e].data() + h.strandBegin(s), h.strandSize(s)}, o,
                                       Eigen::Vector2f(float(cam.width), float(cam.height)));
      if (d < best) best = d, be = int(e), bs = int(s);
    }
  }
  EXPECT_EQ(m.example, be);
  EXPECT_EQ(m.strand, bs);
  EXPECT_NEAR(m.cost, best, 1e-3 * best + 1e-4);
}

// The chunk-box bounds and the image-order visit of the strands (projectDatabase) only skip work:
// the same strokes retrieved through the plain per-segment path (taken whenever the orientation
// penalty is on; a penalty of 1e-30 px adds nothing to a float sum) give the same examples, strands
// and costs, bit for bit, for single strokes, the joint choice and the consensus costs, in three
// views and with strokes on and off the hair.
TEST(Retrieval, ChunkBoundsChangeNoResult) {
  const HairstyleDatabase& db = test::tinyDatabase();
  StrokeRetrievalOptions fast;
  StrokeRetrievalOptions plain = fast;
  plain.orientationWeightPx = 1e-30f;
  for (const std::string view : {"front", "right", "three-quarter"}) {
    const Camera cam = viewCamera(view, 800, 800);
    const ProjectedDatabase pd = projectDatabase(db, cam);
    std::vector<Stroke2D> strokes;
    for (int e : {0, 3}) {
      const Hairstyle& h = db.examples[std::size_t(e)].strands;
      for (std::size_t s : {h.strandCount() / 5, (h.strandCount() * 7) / 11})
        strokes.push_back(strokeFromStrand(h.strand(s), cam));
    }
    Stroke2D off;   // across the face, no strand follows it
    for (int i = 0; i < 8; ++i) off.points.emplace_back(300.f + 25.f * i, 520.f + 3.f * i);
    strokes.push_back(off);
    for (const auto& st : strokes) {
      const RetrievalMatch a = retrieveExample(pd, st, fast), b = retrieveExample(pd, st, plain);
      EXPECT_EQ(a.example, b.example) << view;
      EXPECT_EQ(a.strand, b.strand) << view;
      EXPECT_EQ(a.cost, b.cost) << view;
    }
    const auto ja = retrieveExamples(pd, strokes, fast), jb = retrieveExamples(pd, strokes, plain);
    ASSERT_EQ(ja.size(), jb.size());
    for (std::size_t k = 0; k < ja.size(); ++k) {
      EXPECT_EQ(ja[k].example, jb[k].example) << view << " stroke " << k;
      EXPECT_EQ(ja[k].strand, jb[k].strand) << view << " stroke " << k;
      EXPECT_EQ(ja[k].cost, jb[k].cost) << view << " stroke " << k;
    }
    std::vector<int> all(db.size());
    for (std::size_t e = 0; e < db.size(); ++e) all[e] = int(e);
    EXPECT_EQ(exampleConsensusCosts(pd, strokes, all, fast), exampleConsensusCosts(pd, strokes, all, plain)) << view;
  }
}

// The reverse sum leaves out strand vertices outside the photo: a strand that follows the stroke
// and continues past the image border costs what the part inside costs; a strand that leaves the
// stroke inside the photo is still penalised.
TEST(Retrieval, ReverseSumIgnoresVerticesOutsideThePhoto) {
  std::vector<Eigen::Vector2f> u, leaving, astray;
  for (int i = 0; i < 16; ++i) u.emplace_back(50.f, 40.f + 10.f * i);   // y 40..190 in a 100 x 195 photo
  for (int i = 0; i < 24; ++i) leaving.emplace_back(50.f, 40.f + 10.f * i);   // to y = 270, past the border
  for (int i = 0; i < 24; ++i) astray.emplace_back(50.f + (i > 15 ? 5.f * (i - 15) : 0.f), 40.f + 7.f * i);
  const Eigen::Vector2f size(100.f, 195.f);
  StrokeRetrievalOptions in, all;
  all.reverseInsideImage = false;
  EXPECT_LT(strokeMatchCost(u, leaving, in, size), 1e-3);
  EXPECT_GT(strokeMatchCost(u, leaving, all, size), 16 * 10.0);
  EXPECT_GT(strokeMatchCost(u, astray, in, size), 16 * 2.0);
}

TEST(Retrieval, StrokeStrandDistanceIsEquation51) {
  const std::vector<Eigen::Vector2f> u = {{0, 0}, {10, 0}};
  const std::vector<Eigen::Vector2f> s = {{0, 3}, {10, 3}};
  EXPECT_NEAR(strokeStrandDistance(u, s, false), 6.0, 1e-6);
  const std::vector<Eigen::Vector2f> u2 = {{5, 0}};
  EXPECT_NEAR(strokeStrandDistance(u2, s, true), 3.0, 1e-6);
  EXPECT_NEAR(strokeStrandDistance(u2, s, false), std::sqrt(25.0 + 9.0), 1e-5);
}

// The reverse sum: a stroke along the upper half of a long strand prefers a strand that ends where
// the stroke does, although Eq. 5.1 alone cannot tell them apart.
TEST(Retrieval, ReverseSumPrefersStrandsEndingAtTheStrokeTip) {
  std::vector<Eigen::Vector2f> longStrand, shortStrand, u;
  for (int i = 0; i <= 20; ++i) longStrand.emplace_back(100.f, 100.f + 20.f * i);
  for (int i = 0; i <= 10; ++i) shortStrand.emplace_back(101.f, 100.f + 20.f * i);
  for (int i = 0; i <= 15; ++i) u.emplace_back(100.f, 100.f + 200.f * i / 15.f);
  StrokeRetrievalOptions one;
  one.reverseWeight = 0;
  EXPECT_LT(strokeMatchCost(u, longStrand, one), strokeMatchCost(u, shortStrand, one));
  const StrokeRetrievalOptions both;
  EXPECT_NEAR(strokeMatchCost(u, shortStrand, both), 16 + 16.0, 1e-3);   // 1 px each way
  EXPECT_GT(strokeMatchCost(u, longStrand, both), 10 * strokeMatchCost(u, shortStrand, both));
}

TEST(Retrieval, StrokesOutsideThePhotoAreRejected) {
  Stroke2D s;
  s.points = {{10, 10}, {2000, 10}};
  std::vector<Stroke2D> v{s};
  try {
    validateStrokes(v, 1024, 1024, "s.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("outside"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("s.json"), std::string::npos);
  }
  EXPECT_THROW(validateStrokes({}, 1024, 1024, "s.json"), InputError);
  s.points = {{10, 10}, {11, 10}};
  v = {s};
  EXPECT_THROW(validateStrokes(v, 1024, 1024, "s.json"), InputError);
}

namespace {

// An example of vertical strands (front view: x world = -x image) at the given world x offsets.
DatabaseExample verticalStrands(const std::string& name, std::initializer_list<float> xs) {
  DatabaseExample e;
  e.name = name;
  for (float x : xs) {
    std::vector<Vec3f> s;
    for (int i = 0; i < 12; ++i) s.emplace_back(x, 80.f - 10.f * i, 100.f);
    e.strands.addStrand(s);
  }
  return e;
}

}  // namespace

// Consistent retrieval: stroke 0 lies on a strand of example A and 0.3 mm off a strand of B,
// stroke 1 lies on B only. Eq. 5.2 alone gives A and B; the joint choice gives B twice (B explains
// both strokes and is within the slack for stroke 0), and every match is its example's best strand.
TEST(Retrieval, ConsistentRetrievalPrefersTheExampleExplainingAllStrokes) {
  HairstyleDatabase db;
  db.examples.push_back(verticalStrands("A", {0.f}));
  db.examples.push_back(verticalStrands("B", {0.3f, 60.f}));
  db.examples.push_back(verticalStrands("C", {-60.f}));
  const Camera cam = viewCamera("front", 800, 800);
  const ProjectedDatabase pd = projectDatabase(db, cam);
  std::vector<Stroke2D> strokes(2);
  for (int k = 0; k < 2; ++k) {
    strokes[std::size_t(k)].kind = StrokeKind::Guide;
    for (int i = 0; i < 8; ++i) {
      Eigen::Vector2d px;
      cam.project(Eigen::Vector3d(k == 0 ? 0.0 : 60.0, 75.0 - 14.0 * i, 100.0), px);
      strokes[std::size_t(k)].points.push_back(px.cast<float>());
    }
  }
  StrokeRetrievalOptions alone;
  alone.consistencyWeight = 0;
  const auto independent = retrieveExamples(pd, strokes, alone);
  ASSERT_EQ(independent.size(), 2u);
  EXPECT_EQ(independent[0].example, 0);
  EXPECT_EQ(independent[1].example, 1);
  EXPECT_EQ(independent[0].example, retrieveExample(pd, strokes[0], alone).example);
  const StrokeRetrievalOptions joint;
  const auto m = retrieveExamples(pd, strokes, joint);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0].example, 1);
  EXPECT_EQ(m[1].example, 1);
  EXPECT_EQ(m[0].strand, 0);
  EXPECT_EQ(m[1].strand, 1);
  // The chosen match is within the slack of the stroke's best cost.
  const double f = joint.consistencyFloorPx * m[0].samples;
  EXPECT_LE(m[0].cost + f, (1 + joint.candidateSlack) * (independent[0].cost + f) + 1e-3);
  EXPECT_NEAR(m[0].cost, exampleStrokeCost(db.examples[1].strands, cam, strokes[0], joint), 1e-3);
  // A far-off alternative (more than the slack) is not taken for consistency's sake.
  StrokeRetrievalOptions tight = joint;
  tight.candidateSlack = 0.01f;
  EXPECT_EQ(retrieveExamples(pd, strokes, tight)[0].example, 0);
}

// exampleConsensusCosts: uncapped, the differences between examples are the mean differences of
// their per-stroke costs D(U_k, E) / |U_k| (exampleStrokeCost); capped, each stroke adds at most
// the cap, and a stroke's best example adds nothing. One stroke per style (short, long, ponytail)
// plus one off the hair, which no example explains.
TEST(Retrieval, ConsensusCostsAreMeanExcessesCappedPerStroke) {
  const HairstyleDatabase& db = test::tinyDatabase();
  const Camera cam = viewCamera("front", 512, 512);
  const ProjectedDatabase pd = projectDatabase(db, cam);
  std::vector<Stroke2D> strokes;
  for (int e : {0, 1, 2}) {
    const Hairstyle& h = db.examples[std::size_t(e)].strands;
    strokes.push_back(strokeFromStrand(h.strand((h.strandCount() * 5) / 11), cam));
  }
  Stroke2D off;
  off.points = {{20.f, 500.f}, {120.f, 505.f}};
  strokes.push_back(off);
  const std::vector<int> examples = {0, 1, 2};
  const StrokeRetrievalOptions o;
  const std::vector<double> plain = exampleConsensusCosts(pd, strokes, examples, o);
  std::vector<std::vector<double>> c(strokes.size(), std::vector<double>(3));
  for (std::size_t k = 0; k < strokes.size(); ++k)
    for (int e = 0; e < 3; ++e) c[k][std::size_t(e)] = exampleStrokeCost(db.examples[std::size_t(e)].strands, cam, strokes[k], o) / o.strokeSamples;
  for (int e = 1; e < 3; ++e) {
    double d = 0;
    for (std::size_t k = 0; k < strokes.size(); ++k) d += (c[k][std::size_t(e)] - c[k][0]) / double(strokes.size());
    EXPECT_NEAR(plain[std::size_t(e)] - plain[0], d, 1e-3);
  }
  const float cap = 2.f;
  const std::vector<double> capped = exampleConsensusCosts(pd, strokes, examples, o, cap);
  for (int e = 0; e < 3; ++e) {
    double expected = 0;
    for (std::size_t k = 0; k < strokes.size(); ++k) {
      const double best = std::min({c[k][0], c[k][1], c[k][2]});
      expected += std::min(c[k][std::size_t(e)] - best, double(cap)) / double(strokes.size());
    }
    EXPECT_NEAR(capped[std::size_t(e)], expected, 1e-3);
    EXPECT_GE(capped[std::size_t(e)], 0.0);
    EXPECT_LE(capped[std::size_t(e)], cap + 1e-9);
  }
}

// visibleStrandsOnly: a stroke traced along a strand that crosses the top of the head to the far
// side matches it (cost ~0) when every point counts, but not once the hidden part is left out; a
// stroke along a strand in front of the head costs the same either way, and the projected
// database agrees with exampleStrokeCost.
TEST(Retrieval, VisibleStrandsOnlyIgnoresHairBehindTheHead) {
  const HairstyleDatabase& db = test::tinyDatabase();
  const Camera cam = viewCamera("front", 768, 768);
  const HeadDepthMap depth = renderHeadDepth(defaultHead(), cam);
  StrokeRetrievalOptions o;
  o.visibleStrandsOnly = true;
  const float margin = o.occlusionMarginMm;
  const Hairstyle& h = db.examples[0].strands;
  // The strand with the most points hidden by more than the margin (rooted in view), and one
  // wholly in front of the head and inside the image.
  std::size_t crossing = h.strandCount(), inFront = h.strandCount();
  std::size_t mostHidden = 0;
  for (std::size_t s = 0; s < h.strandCount(); ++s) {
    std::size_t hidden = 0;
    bool inside = true;
    for (const Vec3f& p : h.strand(s)) {
      hidden += depth.occluded(cam, p, margin);
      Eigen::Vector2d px;
      inside = inside && cam.project(p.cast<double>(), px) && px.x() > 0 && px.y() > 0 && px.x() < 767 && px.y() < 767;
    }
    if (!inside) continue;
    if (!depth.occluded(cam, h.root(s), margin) && hidden > mostHidden) mostHidden = hidden, crossing = s;
    if (hidden == 0 && inFront == h.strandCount() && h.strandLength(s) > 60.f) inFront = s;
  }
  ASSERT_LT(crossing, h.strandCount());
  ASSERT_LT(inFront, h.strandCount());
  ASSERT_GT(mostHidden, h.strandSize(crossing) / 3);
  const Stroke2D over = strokeFromStrand(h.strand(crossing), cam), along = strokeFromStrand(h.strand(inFront), cam);
  const ProjectedDatabase all = projectDatabase(db, cam), visible = projectDatabase(db, cam, &depth, margin);
  auto strandCost = [&](const ProjectedDatabase& pd, const Stroke2D& st, std::size_t s) {
    const auto u = resampleStroke(st, o.strokeSamples);
    const std::span<const Eigen::Vector2f> sp(pd.points[0].data() + h.strandBegin(s), h.strandSize(s));
    return strokeMatchCost(u, sp, o, Eigen::Vector2f(768, 768)) / double(u.size());
  };
  const double overAll = strandCost(all, over, crossing), overVisible = strandCost(visible, over, crossing);
  const double alongAll = strandCost(all, along, inFront), alongVisible = strandCost(visible, along, inFront);
  std::printf("stroke over a strand crossing the head: %.2f px per sample (every point) vs %.2f (visible only); "
              "along a strand in front: %.2f vs %.2f\n", overAll, overVisible, alongAll, alongVisible);
  EXPECT_LT(overAll, 2.0);
  EXPECT_GT(overVisible, overAll + 10.0);
  EXPECT_NEAR(alongVisible, alongAll, 1e-3);
  // exampleStrokeCost with the depth map is the best strand's cost of the visible projection.
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t s = 0; s < h.strandCount(); ++s) best = std::min(best, strandCost(visible, over, s));
  EXPECT_NEAR(exampleStrokeCost(h, cam, over, o, &depth) / o.strokeSamples, best, 1e-3);
}
