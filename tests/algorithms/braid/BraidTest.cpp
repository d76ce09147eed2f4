#include "algorithms/braid/BraidModel.h"
#include "algorithms/braid/BraidPatch.h"
#include "algorithms/braid/BraidPatchJson.h"
#include "algorithms/braid/BraidTubes.h"
#include "model/Error.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <chrono>
#include <cmath>
#include <map>
#include <numbers>

using namespace hairdig;
using Eigen::Vector3f;

namespace {

constexpr BraidType kTypes[] = {BraidType::ThreeStrand, BraidType::FourStrand, BraidType::DutchFiveStrand,
                                BraidType::Fishtail};

// Brute-force exact distance between two polylines (all segment pairs).
float bruteDistance(const Centerline& a, const Centerline& b) {
  float d = std::numeric_limits<float>::infinity();
  for (std::size_t i = 0; i + 1 < a.size(); ++i)
    for (std::size_t j = 0; j + 1 < b.size(); ++j) d = std::min(d, segmentDistance(a[i], a[i + 1], b[j], b[j + 1]));
  return d;
}

float bruteMin(const std::vector<Centerline>& lines) {
  float d = std::numeric_limits<float>::infinity();
  for (std::size_t i = 0; i < lines.size(); ++i)
    for (std::size_t j = i + 1; j < lines.size(); ++j) d = std::min(d, bruteDistance(lines[i], lines[j]));
  return d;
}

}  // namespace

TEST(BraidModel, ThreeStrandFollowsEquation41) {
  BraidModelOptions o = defaultBraidModel(BraidType::ThreeStrand);
  o.period = float(2.0 * std::numbers::pi);   // the literal natural frame of Eq. 4.1: y = t
  const auto lines = braidCenterlines(o);
  ASSERT_EQ(lines.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    ASSERT_EQ(lines[i].size(), std::size_t(o.samplesPerPeriod) + 1);
    for (const Vector3f& p : lines[i]) {
      const double t = p.y();
      const double ph = 2.0 * std::numbers::pi * i / 3.0;
      EXPECT_NEAR(p.x(), o.a * std::sin(t + ph), 1e-4);
      EXPECT_NEAR(p.z(), o.b * std::sin(2.0 * (t + ph)), 1e-4);
    }
  }
  // And with a period in mm: y = period * t / (2 pi).
  o.period = 60.f;
  const auto mm = braidCenterlines(o);
  for (const Vector3f& p : mm[1]) {
    const double t = 2.0 * std::numbers::pi * p.y() / 60.0 + 2.0 * std::numbers::pi / 3.0;
    EXPECT_NEAR(p.x(), o.a * std::sin(t), 1e-3);
    EXPECT_NEAR(p.z(), o.b * std::sin(2 * t), 1e-3);
  }
}

TEST(BraidModel, AnalyticTangentMatchesFiniteDifference) {
  for (BraidType ty : kTypes) {
    const BraidModelOptions o = defaultBraidModel(ty);
    for (int i = 0; i < o.strands; ++i)
      for (double t = 0; t < 6.3; t += 0.37) {
        const Vector3f fd = (braidModelPoint(o, i, t + 1e-3) - braidModelPoint(o, i, t - 1e-3)).normalized();
        EXPECT_GT(fd.dot(braidModelTangent(o, i, t)), 0.9999f) << braidTypeName(ty);
      }
  }
}

TEST(BraidModel, PeriodicAlongY) {
  for (BraidType ty : kTypes) {
    BraidModelOptions o = defaultBraidModel(ty);
    o.periods = 2.f;
    const auto lines = braidCenterlines(o);
    const std::size_t half = std::size_t(o.samplesPerPeriod);
    for (const auto& c : lines) {
      ASSERT_EQ(c.size(), 2 * half + 1);
      for (std::size_t k = 0; k <= half; ++k) {
        const Vector3f shifted = c[k] + Vector3f(0, o.period, 0);
        EXPECT_LT((c[k + half] - shifted).norm(), 2e-3f) << braidTypeName(ty);
      }
    }
    // The strands are symmetric copies: strand i+1 is strand i advanced by period/n in y.
    const double dt = 2.0 * std::numbers::pi / o.strands;
    for (double t = 0; t < 6; t += 0.5) {
      const Vector3f p1 = braidModelPoint(o, 1, t);
      const Vector3f p0 = braidModelPoint(o, 0, t + dt);
      EXPECT_LT((p1 - (p0 - Vector3f(0, o.period / o.strands, 0))).norm(), 1e-3f);
    }
  }
}

TEST(BraidModel, RejectsBadParameters) {
  BraidModelOptions o;
  o.strands = 1;
  EXPECT_THROW(braidCenterlines(o), std::invalid_argument);
  o = {};
  o.a = 0;
  EXPECT_THROW(braidCenterlines(o), std::invalid_argument);
  o = {};
  o.period = std::nanf("");
  EXPECT_THROW(braidCenterlines(o), std::invalid_argument);
}

TEST(BraidTubes, SegmentDistanceGroundTruth) {
  EXPECT_NEAR(segmentDistance({0, 0, 0}, {1, 0, 0}, {0.5f, 1, -1}, {0.5f, 1, 1}), 1.f, 1e-6);
  EXPECT_NEAR(segmentDistance({0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}), 1.f, 1e-6);
  EXPECT_NEAR(segmentDistance({0, 0, 0}, {1, 0, 0}, {0, 2, 0}, {1, 2, 0}), 2.f, 1e-6);   // parallel
  EXPECT_NEAR(segmentDistance({0, 0, 0}, {0, 0, 0}, {3, 4, 0}, {3, 4, 0}), 5.f, 1e-6);   // points
}

TEST(BraidTubes, MinDistanceIsExactAndStrandsNeverIntersect) {
  for (BraidType ty : kTypes) {
    const BraidModelOptions o = defaultBraidModel(ty);
    const auto lines = braidCenterlines(o);
    const float d = minCenterlineDistance(lines);
    EXPECT_GT(d, 0.5f) << braidTypeName(ty);
    EXPECT_NEAR(d, bruteMin(lines), 1e-4f) << braidTypeName(ty);
    // Dense analytic check over one period: no pair of strands comes closer than d (minus the
    // polyline chord error).
    constexpr int kDense = 720;
    std::vector<std::vector<Vector3f>> pts(std::size_t(o.strands));
    for (int i = 0; i < o.strands; ++i)
      for (int u = 0; u < kDense; ++u) pts[i].push_back(braidModelPoint(o, i, 2 * std::numbers::pi * u / kDense));
    float dense = std::numeric_limits<float>::infinity();
    for (int i = 0; i < o.strands; ++i)
      for (int j = i + 1; j < o.strands; ++j)
        for (const Vector3f& pa : pts[i])
          for (Vector3f pb : pts[j]) {
            // Compare with the periodic image closest in y.
            pb.y() -= o.period * std::round((pb.y() - pa.y()) / o.period);
            if (std::abs(pb.y() - pa.y()) >= dense) continue;
            dense = std::min(dense, (pa - pb).norm());
          }
    EXPECT_GT(dense, 0.5f) << braidTypeName(ty);
    EXPECT_NEAR(dense, d, 0.05f * d) << braidTypeName(ty);
  }
}

TEST(BraidPatch, TubeRadiusIsHalfTheMinimumDistance) {
  for (BraidType ty : kTypes) {
    const BraidPatch p = buildBraidPatch(defaultBraidModel(ty), false);
    const float d = bruteMin(p.centerlines);
    EXPECT_NEAR(p.tubeRadius, 0.5f * d, 1e-4f) << braidTypeName(ty);
    // Every ring vertex sits at the tube radius from its own centerline.
    for (std::size_t v = 0; v < p.surface.vertices.size(); v += 7) {
      const Centerline& c = p.centerlines[std::size_t(p.tubeOfVertex[v])];
      float best = std::numeric_limits<float>::infinity();
      for (std::size_t k = 0; k + 1 < c.size(); ++k)
        best = std::min(best, segmentDistance(p.surface.vertices[v], p.surface.vertices[v], c[k], c[k + 1]));
      EXPECT_LE(best, p.tubeRadius + 1e-3f);
    }
  }
}

TEST(BraidPatch, TubesAreClosedOutwardManifolds) {
  for (BraidType ty : kTypes)
    for (bool tail : {false, true}) {
      const BraidPatch p = buildBraidPatch(defaultBraidModel(ty), tail);
      p.surface.checkInvariants();
      std::map<std::pair<int, int>, int> directed;
      for (const auto& f : p.surface.faces)
        for (int e = 0; e < 3; ++e) ++directed[{f[e], f[(e + 1) % 3]}];
      for (const auto& [edge, count] : directed) {
        ASSERT_EQ(count, 1) << "directed edge used twice";
        ASSERT_EQ(directed.count({edge.second, edge.first}), 1u) << "boundary edge";
      }
      // Per tube: positive volume close to pi r^2 L (polygon factor for 12 sides).
      EXPECT_GT(p.surface.volume(), 0.f);
      double lengthSum = 0;
      for (const auto& c : p.centerlines)
        for (std::size_t k = 0; k + 1 < c.size(); ++k) lengthSum += (c[k + 1] - c[k]).norm();
      if (!tail) {
        const double polygon = 0.5 * 12 * std::sin(2 * std::numbers::pi / 12) / std::numbers::pi;
        const double expected = polygon * std::numbers::pi * p.tubeRadius * p.tubeRadius * lengthSum;
        EXPECT_NEAR(p.surface.volume() / expected, 1.0, 0.05) << braidTypeName(ty);
      }
    }
}

TEST(BraidPatch, OrientationsAreUnitCenterlineTangents) {
  for (BraidType ty : kTypes) {
    const BraidModelOptions o = defaultBraidModel(ty);
    const BraidPatch p = buildBraidPatch(o, false);
    ASSERT_EQ(p.orientations.size(), p.surface.vertices.size());
    const int rings = int(p.centerlines[0].size());
    for (std::size_t v = 0; v < p.orientations.size(); ++v) {
      EXPECT_NEAR(p.orientations[v].norm(), 1.f, 1e-5f);
      // Ring vertices: compare with the analytic tangent of the ring's parameter.
      const int tube = p.tubeOfVertex[v];
      int local = int(v) - tube * (rings * 12 + 2);
      if (local < rings * 12) {
        const int k = local / 12;
        const double t = 2 * std::numbers::pi * o.periods * k / (rings - 1);
        EXPECT_GT(p.orientations[v].dot(braidModelTangent(o, tube, t)), 0.999f);
        // Orientation is perpendicular to the ring offset (vertex - centre).
        const Vector3f off = (p.surface.vertices[v] - p.centerlines[tube][k]).normalized();
        EXPECT_LT(std::abs(off.dot(p.orientations[v])), 1e-3f);
      }
    }
  }
}

TEST(BraidTubes, ParallelTransportDoesNotTwist) {
  // A straight centerline: every ring must be the first ring translated.
  Centerline c;
  for (int k = 0; k <= 20; ++k) c.emplace_back(0.f, float(k), 0.f);
  const Tube t = buildTube(c, std::vector<float>(c.size(), 1.f), 8);
  for (int k = 1; k <= 20; ++k)
    for (int j = 0; j < 8; ++j)
      EXPECT_LT((t.mesh.vertices[k * 8 + j] - t.mesh.vertices[j] - Vector3f(0, float(k), 0)).norm(), 1e-5f);
  // A planar arc: the frame's normal stays in or perpendicular to the plane (no torsion).
  Centerline arc;
  for (int k = 0; k <= 60; ++k) {
    const double a = 1.5 * k / 60.0;
    arc.emplace_back(float(20 * std::cos(a)), float(20 * std::sin(a)), 0.f);
  }
  const Tube ta = buildTube(arc, std::vector<float>(arc.size(), 1.f), 4);
  for (int k = 0; k <= 60; ++k) {
    const Vector3f off = ta.mesh.vertices[k * 4] - arc[k];
    EXPECT_LT(std::min(std::abs(off.z()), std::hypot(off.x(), off.y())), 1e-4f);
  }
}

TEST(BraidPatch, TailTapersToHalf) {
  for (BraidType ty : kTypes) {
    const BraidModelOptions o = defaultBraidModel(ty);
    const BraidPatch reg = buildBraidPatch(o, false);
    const BraidPatch tail = buildBraidPatch(o, true);
    EXPECT_TRUE(tail.tail);
    ASSERT_EQ(tail.centerlines.size(), reg.centerlines.size());
    const float y1 = o.period * o.periods;
    for (std::size_t i = 0; i < reg.centerlines.size(); ++i)
      for (std::size_t k = 0; k < reg.centerlines[i].size(); ++k) {
        const Vector3f& a = reg.centerlines[i][k];
        const Vector3f& b = tail.centerlines[i][k];
        const float f = 1.f - 0.5f * a.y() / y1;
        EXPECT_NEAR(b.y(), a.y(), 1e-5f);
        EXPECT_NEAR(b.x(), f * a.x(), 1e-3f);
        EXPECT_NEAR(b.z(), f * a.z(), 1e-3f);
      }
    // Width (x) and thickness (z) of the braid at the last sample vs the first (the pattern
    // repeats, so without tapering both ends have the same shape).
    auto span = [](const std::vector<Centerline>& lines, std::size_t k) {
      Eigen::Vector2f lo(1e9f, 1e9f), hi(-1e9f, -1e9f);
      for (const auto& c : lines) {
        lo = lo.cwiseMin(Eigen::Vector2f(c[k].x(), c[k].z()));
        hi = hi.cwiseMax(Eigen::Vector2f(c[k].x(), c[k].z()));
      }
      return Eigen::Vector2f(hi - lo);
    };
    const std::size_t last = tail.centerlines[0].size() - 1;
    const Eigen::Vector2f s0 = span(tail.centerlines, 0), s1 = span(tail.centerlines, last);
    EXPECT_NEAR(s0.x(), span(reg.centerlines, 0).x(), 1e-4f);
    EXPECT_NEAR(s1.x() / s0.x(), 0.5f, 1e-3f) << braidTypeName(ty);
    EXPECT_NEAR(s1.y() / s0.y(), 0.5f, 1e-3f) << braidTypeName(ty);
    // Tube thickness: ring radius halves from the first to the last ring.
    const int sides = 12;
    const float rFirst = (tail.surface.vertices[0] - tail.centerlines[0][0]).norm();
    const float rLast = (tail.surface.vertices[last * sides] - tail.centerlines[0][last]).norm();
    EXPECT_NEAR(rFirst, tail.tubeRadius, 1e-4f);
    EXPECT_NEAR(rLast, 0.5f * tail.tubeRadius, 1e-4f);
    // Tail orientations: unit tangents of the tapered centerlines.
    for (std::size_t v = 0; v < tail.orientations.size(); v += 5) EXPECT_NEAR(tail.orientations[v].norm(), 1.f, 1e-5f);
  }
}

TEST(BraidPatch, DatabaseHasAllTypesAndIsDeterministic) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto db = buildPatchDatabase();
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(db.size(), 8u);
  std::size_t verts = 0;
  for (std::size_t k = 0; k < db.size(); ++k) {
    EXPECT_EQ(db[k].type, kTypes[k / 2]);
    EXPECT_EQ(db[k].tail, k % 2 == 1);
    EXPECT_EQ(db[k].orientations.size(), db[k].surface.vertices.size());
    EXPECT_GT(db[k].scale.minCoeff(), 0.f);
    verts += db[k].surface.vertices.size();
    std::printf("[ info ] %-24s strands %zu  r %.3f mm  scale %.1f x %.1f x %.1f mm  %zu verts\n",
                db[k].name.c_str(), db[k].centerlines.size(), db[k].tubeRadius, db[k].scale.x(), db[k].scale.y(),
                db[k].scale.z(), db[k].surface.vertices.size());
  }
  std::printf("[ info ] database: %zu patches, %zu vertices, %.1f ms\n", db.size(), verts, ms);
  EXPECT_LT(ms, 1000.0);
  std::vector<BraidPatch> single;
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    single = buildPatchDatabase();
  }
  for (std::size_t k = 0; k < db.size(); ++k) {
    EXPECT_EQ(db[k].surface.vertices, single[k].surface.vertices);
    EXPECT_EQ(db[k].surface.faces, single[k].surface.faces);
    EXPECT_EQ(db[k].orientations, single[k].orientations);
    EXPECT_EQ(db[k].tubeRadius, single[k].tubeRadius);
  }
}

TEST(BraidPatch, UserParametricForm) {
  // A user's two-strand twist (double helix): radius = half the helix separation.
  const auto lines = sampleParametricCenterlines(
      [](int i, double t) {
        const double s = t + std::numbers::pi * i;
        return Vector3f(float(4 * std::cos(s)), float(10 * t), float(4 * std::sin(s)));
      },
      2, 0.0, 2 * std::numbers::pi, 200);
  const BraidPatch p = buildBraidPatch(lines, BraidType::Custom, "twist", false);
  EXPECT_NEAR(p.tubeRadius, 4.f, 0.01f);   // closest points are diametrically opposite: 8 mm apart
  EXPECT_GT(p.surface.volume(), 0.f);
}

TEST(BraidPatchJson, RoundTripAndDatabase) {
  SketchedBraid s;
  s.name = "sketch";
  s.centerlines = {{{0, 0, 0}, {0, 5, 1}, {0, 10, 0}}, {{4, 0, 0}, {4, 5, -1}, {4, 10, 0}}};
  const std::string path = testing::TempDir() + "braid_sketch.json";
  writeSketchedBraidJson(path, s);
  const SketchedBraid r = readSketchedBraidJson(path);
  EXPECT_EQ(r.name, "sketch");
  ASSERT_EQ(r.centerlines.size(), 2u);
  // Subdivided to segments <= 1 mm, endpoints preserved.
  EXPECT_GE(r.centerlines[0].size(), 11u);
  EXPECT_EQ(r.centerlines[0].front(), s.centerlines[0].front());
  EXPECT_EQ(r.centerlines[1].back(), s.centerlines[1].back());
  for (std::size_t k = 0; k + 1 < r.centerlines[0].size(); ++k)
    EXPECT_LE((r.centerlines[0][k + 1] - r.centerlines[0][k]).norm(), 1.f + 1e-5f);
  PatchDatabaseOptions opt;
  opt.models.clear();
  opt.user.push_back({r.name, r.centerlines});
  const auto db = buildPatchDatabase(opt);
  ASSERT_EQ(db.size(), 2u);
  EXPECT_EQ(db[0].type, BraidType::Custom);
  EXPECT_EQ(db[1].name, "sketch-tail");
  EXPECT_GT(db[0].tubeRadius, 1.9f);
  EXPECT_LT(db[0].tubeRadius, 2.01f);
}

TEST(BraidPatchJson, RejectsBadInputWithPath) {
  const auto expectError = [](const std::string& text, const std::string& needle) {
    try {
      parseSketchedBraidJson(text, "b.json");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what() << " (wanted " << needle << ")";
      EXPECT_EQ(std::string(e.what()).rfind("b.json", 0), 0u) << e.what();
    }
  };
  const std::string head = R"({"format": "hairdig-braid-patch", "version": 1, "name": "x", )";
  expectError(R"({"format": "hairdig-strokes", "version": 1, "name": "x", "centerlines": []})", "format");
  expectError(head + R"("centerlines": [[[0,0,0],[0,1,0]],[[1,0,0],[1,1,0]]], "extra": 1})", "/extra");
  expectError(head + R"("centerlines": [[[0,0,0],[0,1,0]]]})", "/centerlines");
  expectError(head + R"("centerlines": [[[0,0,0],[0,1,0]],[[1,0,0]]]})", "/centerlines/1");
  expectError(head + R"("centerlines": [[[0,0,0],[0,1,0]],[[1,0,0],[1,"a",0]]]})", "/centerlines/1/1/1");
  expectError(head + R"("centerlines": [[[0,0,0],[0,1,0]],[[1,0,0],[1,1]]]})", "/centerlines/1/1");
  expectError(head + R"("centerlines": [[[0,0,0],[0,0,0]],[[1,0,0],[1,1,0]]]})", "/centerlines/0/1");
  expectError(head + R"("centerlines": [[[0,0,0],[0,1,0]],[[0,0.5,0],[1,0.5,0]]]})", "touch");
  expectError(head + R"("centerlines": [[[0,0,0],[0,1,0]],[[1,0,0],[1,1e300,0]]]})", "/centerlines/1/1/1");
  expectError(R"({"format": "hairdig-braid-patch", "version": 1, "name": "", "centerlines": []})", "/name");
  expectError(R"({"format": "hairdig-braid-patch", "version": 2, "name": "x", "centerlines": []})", "version");
  expectError(R"({"format": "hairdig-braid-patch", "version": 1, "name": "x", "centerlines": [)", "b.json");
  EXPECT_THROW(readSketchedBraidJson(testing::TempDir() + "no_such_braid.json"), InputError);
}

TEST(BraidPatch, TubesDoNotSelfFoldAndTailTubesStayApart) {
  for (BraidType ty : kTypes) {
    const BraidModelOptions o = defaultBraidModel(ty);
    const BraidPatch reg = buildBraidPatch(o, false);
    // Smallest radius of curvature (circumradius of consecutive samples) exceeds the tube radius,
    // so no ring overlaps its neighbours on the inside of a bend.
    float minCurv = std::numeric_limits<float>::infinity();
    for (const auto& c : reg.centerlines)
      for (std::size_t k = 1; k + 1 < c.size(); ++k) {
        const Vector3f a = c[k - 1] - c[k], b = c[k + 1] - c[k];
        const float cr = a.norm() * b.norm() * (a - b).norm() / (2.f * a.cross(b).norm());
        minCurv = std::min(minCurv, cr);
      }
    std::printf("[ info ] %-20s tube r %.3f mm, min curvature radius %.2f mm\n", braidTypeName(ty), reg.tubeRadius,
                minCurv);
    EXPECT_GT(minCurv, reg.tubeRadius) << braidTypeName(ty);
    // Tail: tapered tubes (radius r * f(y)) of different strands do not interpenetrate.
    const BraidPatch tail = buildBraidPatch(o, true);
    const float y1 = o.period * o.periods;
    const auto rad = [&](float y) { return tail.tubeRadius * (1.f - 0.5f * y / y1); };
    float worst = std::numeric_limits<float>::infinity();
    for (std::size_t i = 0; i < tail.centerlines.size(); ++i)
      for (std::size_t j = i + 1; j < tail.centerlines.size(); ++j)
        for (const auto& p : tail.centerlines[i])
          for (const auto& q : tail.centerlines[j]) worst = std::min(worst, (p - q).norm() - rad(p.y()) - rad(q.y()));
    EXPECT_GT(worst, -0.02f * tail.tubeRadius) << braidTypeName(ty);
  }
}
