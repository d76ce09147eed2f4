// Oracle bounds for capturing curly hair whose interior is unobserved (issue 3, precision at
// (3 mm, 30 deg)). Not a regression test: DISABLED_, run by hand with
//   test_capture --gtest_also_run_disabled_tests --gtest_filter='*CurlyOracle*'
// It needs the cached visible-truth clouds of /tmp/c3 (V_curly_0.3_s<seed>.ply, from
// `hairdig synth scan --visible-out`; override the folder with HAIRDIG_ORACLE_DIR) and skips
// without them. The truth is re-synthesised in-process (curly preset, 3000 strands, seeds 7 and
// 11, the same bytes as T_curly_s<seed>.hair) together with its wisp axes: the same strands
// synthesised with curlRadius = 0, i.e. the centre lines the helices turn about.
// A truth point is HIDDEN when it lies farther than 3 mm from every visible-truth point (the rule
// of the /tmp/hc/an probe). Each run of hidden points of a truth strand is replaced by:
//   phase d     the true helix rotated about the local axis tangent by +-d degrees (random sign),
//   phase rnd   the same with a uniform random phase offset,
//   drift P     the phase drifting as for a period of P mm instead of 26 mm, from the run's start,
//   axis a      the truth (correct phase) rigidly rotated by a degrees about the run's start point,
//               in the hair sheet (rotation axis = head-radial direction) or out of it,
//   straight    the wisp axis itself (no curl),
// and precision is measured over all points and over the output points that are hidden (the
// same position rule as /tmp/hc/an).
#include "algorithms/common/KdTree.h"
#include "algorithms/common/Random.h"
#include "algorithms/common/StrandMetrics.h"
#include "algorithms/synth/DefaultHead.h"
#include "algorithms/synth/HairstyleSynthesizer.h"
#include "io/PointCloudPly.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <random>
#include <string>

using namespace hairdig;

namespace {

constexpr float kPi = 3.14159265358979f;
constexpr float kHiddenMm = 3.f;

std::vector<Vec3f> tangentsOf(const Hairstyle& h) {
  std::vector<Vec3f> t(h.pointCount(), Vec3f::UnitY());
  for (std::size_t s = 0; s < h.strandCount(); ++s) {
    const std::size_t b = h.strandBegin(s), n = h.strandSize(s);
    if (n < 2) continue;
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3f d = h.points()[b + std::min(i + 1, n - 1)] - h.points()[b + (i > 0 ? i - 1 : 0)];
      if (d.norm() > 0) t[b + i] = d.normalized();
    }
  }
  return t;
}

struct Split {
  double all = 0, hidden = 0, hiddenShare = 0, hiddenNear = 0;
};

// Precision at (3 mm, 30 deg) of pred against truth, overall and over pred points farther than
// kHiddenMm from the visible cloud; hiddenNear = hidden points within 3 mm of truth, any angle.
Split precisionSplit(const Hairstyle& pred, const KdTree3& truthTree, const std::vector<Vec3f>& truthTan,
                     const KdTree3& visTree) {
  const std::vector<Vec3f> pt = tangentsOf(pred);
  const float c30 = std::cos(30.f * kPi / 180.f);
  long n = 0, ok = 0, nh = 0, okh = 0, nearh = 0;
  for (std::size_t i = 0; i < pred.pointCount(); ++i) {
    const Vec3f& p = pred.points()[i];
    bool good = false, near = false;
    truthTree.visitRadius(p, 3.f, [&](int j, float d2) {
      if (d2 <= 9.f) {
        near = true;
        if (std::abs(truthTan[std::size_t(j)].dot(pt[i])) > c30) good = true;
      }
      return good ? -1.f : 9.f;
    });
    float dv = 0;
    visTree.nearest(p, &dv);
    ++n;
    ok += good;
    if (dv > kHiddenMm) {
      ++nh;
      okh += good;
      nearh += near;
    }
  }
  Split s;
  s.all = double(ok) / double(std::max(1L, n));
  s.hidden = double(okh) / double(std::max(1L, nh));
  s.hiddenShare = double(nh) / double(std::max(1L, n));
  s.hiddenNear = double(nearh) / double(std::max(1L, nh));
  return s;
}

Vec3f rotateAbout(const Vec3f& v, const Vec3f& axis, float angle) {
  return Eigen::AngleAxisf(angle, axis.normalized()) * v;
}

// Calls edit(strand, begin, end) for every maximal run [begin, end) of hidden points.
void forHiddenRuns(const Hairstyle& h, const std::vector<char>& hidden,
                   const std::function<void(std::size_t, std::size_t, std::size_t)>& edit) {
  for (std::size_t s = 0; s < h.strandCount(); ++s) {
    const std::size_t b = h.strandBegin(s), e = h.strandEnd(s);
    for (std::size_t i = b; i < e;) {
      if (!hidden[i]) {
        ++i;
        continue;
      }
      std::size_t j = i;
      while (j < e && hidden[j]) ++j;
      edit(s, i, j);
      i = j;
    }
  }
}

struct OracleData {
  Hairstyle truth, axis;
  std::vector<Vec3f> truthTan, axisTan;
  std::vector<float> axisArc;  // arc length along the axis strand, per point
  std::vector<char> hidden;
};

}  // namespace

TEST(CurlyOracleProbe, DISABLED_HiddenInteriorBounds) {
  const char* env = std::getenv("HAIRDIG_ORACLE_DIR");
  const std::string dir = env ? env : "/tmp/c3";
  for (const std::uint64_t seed : {7u, 11u}) {
    const std::string visPath = dir + "/V_curly_0.3_s" + std::to_string(seed) + ".ply";
    if (!std::filesystem::exists(visPath)) GTEST_SKIP() << "no " << visPath;
    const PointCloud vis = readPointCloudPly(visPath);
    const KdTree3 visTree(vis.positions, 16);
    NullProgress np;
    HairstyleSynthOptions o;
    o.preset = "curly";
    o.strands = 3000;
    o.seed = seed;
    OracleData d;
    d.truth = synthesizeHairstyle(defaultHead(), o, np);
    o.curlRadius = 0.f;
    d.axis = synthesizeHairstyle(defaultHead(), o, np);
    ASSERT_EQ(d.truth.pointCount(), d.axis.pointCount());
    d.truthTan = tangentsOf(d.truth);
    d.axisTan = tangentsOf(d.axis);
    d.axisArc.assign(d.axis.pointCount(), 0.f);
    for (std::size_t s = 0; s < d.axis.strandCount(); ++s)
      for (std::size_t i = d.axis.strandBegin(s) + 1; i < d.axis.strandEnd(s); ++i)
        d.axisArc[i] = d.axisArc[i - 1] + (d.axis.points()[i] - d.axis.points()[i - 1]).norm();
    const KdTree3 truthTree(d.truth.points(), 16);
    d.hidden.assign(d.truth.pointCount(), 0);
    double offAxis = 0;
    long nh = 0;
    for (std::size_t i = 0; i < d.truth.pointCount(); ++i) {
      float dv = 0;
      visTree.nearest(d.truth.points()[i], &dv);
      d.hidden[i] = dv > kHiddenMm;
      if (d.hidden[i]) {
        ++nh;
        offAxis += (d.truth.points()[i] - d.axis.points()[i]).norm();
      }
    }
    std::printf("seed %llu: truth points %zu, hidden %.3f, mean |truth - axis| on hidden %.2f mm\n",
                (unsigned long long)seed, d.truth.pointCount(), double(nh) / double(d.truth.pointCount()),
                offAxis / double(std::max(1L, nh)));

    const auto report = [&](const std::string& name, const Hairstyle& out) {
      const Split s = precisionSplit(out, truthTree, d.truthTan, visTree);
      std::printf("  %-26s P %.3f | hidden share %.3f P %.3f (within 3 mm any angle %.3f)\n", name.c_str(), s.all,
                  s.hiddenShare, s.hidden, s.hiddenNear);
    };
    report("truth", d.truth);

    // Phase offsets about the local axis tangent.
    const auto phased = [&](const std::function<float(std::size_t, std::size_t, std::size_t, Rng&)>& angleOf) {
      Hairstyle out = d.truth;
      forHiddenRuns(d.truth, d.hidden, [&](std::size_t s, std::size_t b, std::size_t e) {
        Rng rng = itemRng(seed * 7919u + 13u, s * 1000u + (b - d.truth.strandBegin(s)));
        for (std::size_t i = b; i < e; ++i) {
          const float a = angleOf(s, b, i, rng);
          out.points()[i] = d.axis.points()[i] + rotateAbout(d.truth.points()[i] - d.axis.points()[i], d.axisTan[i], a);
        }
      });
      return out;
    };
    for (const float deg : {15.f, 30.f, 45.f, 60.f, 90.f, 180.f}) {
      Hairstyle out = phased([&, sign = 0.f, last = std::size_t(-1)](std::size_t, std::size_t b, std::size_t,
                                                                     Rng& rng) mutable {
        if (b != last) {
          sign = std::uniform_int_distribution<int>(0, 1)(rng) ? 1.f : -1.f;
          last = b;
        }
        return sign * deg * kPi / 180.f;
      });
      report("phase " + std::to_string(int(deg)) + " deg", out);
    }
    {
      Hairstyle out = phased([&, a = 0.f, last = std::size_t(-1)](std::size_t, std::size_t b, std::size_t,
                                                                  Rng& rng) mutable {
        if (b != last) {
          a = std::uniform_real_distribution<float>(0.f, 2 * kPi)(rng);
          last = b;
        }
        return a;
      });
      report("phase random", out);
    }
    for (const float period : {22.f, 30.f, 35.f}) {
      Hairstyle out = phased([&](std::size_t s, std::size_t b, std::size_t i, Rng&) {
        const std::size_t j = b > d.truth.strandBegin(s) ? b - 1 : b;
        return 2 * kPi * (d.axisArc[i] - d.axisArc[j]) * (1.f / period - 1.f / 26.f);
      });
      report("phase drift, period " + std::to_string(int(period)), out);
    }

    // Axis errors: the hidden run rigidly rotated about its start (correct phase about the
    // rotated axis).
    for (const bool inSheet : {true, false}) {
      for (const float deg : {10.f, 20.f, 30.f}) {
        Hairstyle out = d.truth;
        forHiddenRuns(d.truth, d.hidden, [&](std::size_t s, std::size_t b, std::size_t e) {
          Rng rng = itemRng(seed * 104729u + 7u, s * 1000u + (b - d.truth.strandBegin(s)));
          const std::size_t j = b > d.truth.strandBegin(s) ? b - 1 : b;
          const Vec3f c = d.axis.points()[j], t = d.axisTan[j];
          Vec3f w;
          if (inSheet) {
            w = c - (c.dot(t)) * t;  // head-radial direction (head near the origin) across the axis
          } else {
            w = t.cross(c);  // across the axis, in the plane of axis and radial direction
          }
          if (w.norm() < 1e-3f) w = t.unitOrthogonal();
          const float sign = std::uniform_int_distribution<int>(0, 1)(rng) ? 1.f : -1.f;
          const Eigen::AngleAxisf R(sign * deg * kPi / 180.f, w.normalized());
          for (std::size_t i = b; i < e; ++i) out.points()[i] = c + R * (d.truth.points()[i] - c);
        });
        report(std::string("axis ") + std::to_string(int(deg)) + " deg " + (inSheet ? "in sheet" : "out of sheet"),
               out);
      }
    }
    {
      Hairstyle out = d.truth;
      forHiddenRuns(d.truth, d.hidden, [&](std::size_t, std::size_t b, std::size_t e) {
        for (std::size_t i = b; i < e; ++i) out.points()[i] = d.axis.points()[i];
      });
      report("straight axis", out);
    }
  }
}

// How far the scan's hair-point orientations lie off the truth's wisp axes, before and after
// turning them about the point normal by beta (the outer half of a left-handed curl leans one way
// off its axis, see StrandSynthesis / HelicalDetail). Prints mean / median angles per beta.
TEST(CurlyOracleProbe, DISABLED_VisibleAxisCorrection) {
  const char* env = std::getenv("HAIRDIG_ORACLE_DIR");
  const std::string dir = env ? env : "/tmp/c3";
  for (const std::uint64_t seed : {7u, 11u}) {
    const std::string scanPath = dir + "/S_curly_0.3_s" + std::to_string(seed) + ".ply";
    if (!std::filesystem::exists(scanPath)) GTEST_SKIP() << "no " << scanPath;
    const PointCloud scan = readPointCloudPly(scanPath);
    ASSERT_TRUE(scan.hasNormals() && scan.hasOrientations());
    NullProgress np;
    HairstyleSynthOptions o;
    o.preset = "curly";
    o.strands = 3000;
    o.seed = seed;
    o.curlRadius = 0.f;
    const Hairstyle axis = synthesizeHairstyle(defaultHead(), o, np);
    const std::vector<Vec3f> at = tangentsOf(axis);
    const KdTree3 atree(axis.points(), 16);
    std::vector<std::size_t> hair;
    for (std::size_t i = 0; i < scan.size(); ++i)
      if (scan.labels[i] == 0 && scan.orientations[i].norm() > 0.5f) hair.push_back(i);
    std::printf("seed %llu: %zu hair points\n", (unsigned long long)seed, hair.size());
    std::vector<Vec3f> hp;
    for (std::size_t i : hair) hp.push_back(scan.positions[i]);
    const KdTree3 hairTree(hp, 16);
    const bool projectToSheet = false;
    for (const float radius : {5.f, 10.f, 15.f})
      for (const float beta : {-55.f, -47.f, -40.f, 0.f}) {
      std::vector<float> ang;
      for (std::size_t k = 0; k < hair.size(); k += 7) {
        const std::size_t i = hair[k];
        const Vec3f t = rotateAbout(scan.orientations[i].normalized(), scan.normals[i], beta * kPi / 180.f);
        const int j = atree.nearest(scan.positions[i]);
        ang.push_back(std::acos(std::min(1.f, std::abs(at[std::size_t(j)].dot(t)))) * 180.f / kPi);
      }
      // The same after averaging over the hair points within 5 mm (principal direction of their
      // in-plane, turned orientations), as a flow field cell would.
      std::vector<float> avg;
      for (std::size_t k = 0; k < hair.size(); k += 37) {
        const std::size_t i = hair[k];
        std::vector<int> nb;
        hairTree.radius(scan.positions[i], radius, nb);
        Eigen::Matrix3f C = Eigen::Matrix3f::Zero();
        for (int q : nb) {
          const std::size_t h = hair[std::size_t(q)];
          const Vec3f n = scan.normals[h].normalized();
          Vec3f t = scan.orientations[h].normalized();
          if (projectToSheet) t -= t.dot(n) * n;
          if (t.norm() < 1e-3f) continue;
          t = rotateAbout(t.normalized(), n, beta * kPi / 180.f);
          C += t * t.transpose();
        }
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3f> es(C);
        const Vec3f t = es.eigenvectors().col(2);
        const int j = atree.nearest(scan.positions[i]);
        avg.push_back(std::acos(std::min(1.f, std::abs(at[std::size_t(j)].dot(t)))) * 180.f / kPi);
      }
      double am = 0;
      for (float a : avg) am += a;
      std::nth_element(avg.begin(), avg.begin() + std::ptrdiff_t(avg.size() / 2), avg.end());
      double mean = 0;
      for (float a : ang) mean += a;
      std::nth_element(ang.begin(), ang.begin() + std::ptrdiff_t(ang.size() / 2), ang.end());
      std::printf("  beta %5.0f: mean %.1f median %.1f deg | %.0f mm average: mean %.1f median %.1f\n", beta, mean / double(ang.size()), ang[ang.size() / 2], radius,
                  am / double(avg.size()), avg[avg.size() / 2]);
    }
  }
}
