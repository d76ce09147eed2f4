// Oracle bounds for capturing curly hair whose interior is unobserved (issue 3, precision at
// (3 mm, 30 deg)). Not a regression test (experiments program, not run by ctest); run by hand with
//   build/tests/experiments/hairdig_experiments_capture --gtest_filter='CurlyOracleProbe.*'
// It needs the cached visible-truth clouds of /tmp/c4 (V_curly_0.3_s<seed>.ply, from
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
#include "algorithms/capture/HelicalDetail.h"
#include "algorithms/common/KdTree.h"
#include "algorithms/common/Random.h"
#include "algorithms/common/StrandMetrics.h"
#include "algorithms/scene/DefaultHead.h"
#include "algorithms/synth/HairstyleSynthesizer.h"
#include "io/PointCloudPly.h"
#include "io/StrandIO.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <random>
#include <memory>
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

// The folder of the cached clouds (HAIRDIG_ORACLE_DIR, default /tmp/c4).
std::string oracleDir() {
  const char* env = std::getenv("HAIRDIG_ORACLE_DIR");
  return env ? env : "/tmp/c4";
}

struct OracleData {
  Hairstyle truth, axis;
  std::vector<Vec3f> truthTan, axisTan;
  std::vector<float> axisArc;  // arc length along the axis strand, per point
  std::vector<char> hidden;
};

}  // namespace

TEST(CurlyOracleProbe, HiddenInteriorBounds) {
  const std::string dir = oracleDir();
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
TEST(CurlyOracleProbe, VisibleAxisCorrection) {
  const std::string dir = oracleDir();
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

// Where a capture's curly output loses precision, by depth below the visible hair: the output
// points are binned by their distance to the visible-truth cloud (<= 3 mm = visible, then 3-6,
// 6-10, 10-20, > 20 mm); per bin the share of points, precision at (3 mm, 30 deg), and the error
// of the output's wisp AXIS there: the output strand's moving average over +-25 mm of its arc
// (about one turn of the curl) against the truth's axis tangent (curlRadius = 0, the same
// strands) at the nearest axis point, and that point's distance. Reads
// $HAIRDIG_ORACLE_DIR/V_curly_0.3_s<seed>.ply and the prediction $HAIRDIG_ORACLE_DIR/R_s<seed>.data
// (HAIRDIG_PROBE_PRED overrides the prediction of the first seed; HAIRDIG_PROBE_SEEDS="7,11").
// For the first seed also: the visible band by the output's local turn per sample; with
// HAIRDIG_PROBE_COVERS (cover_strands.data of capture --inspect) the output split into observed /
// unobserved (HelicalDetail CoverObservation, default options) x visible band / hidden, the
// unobserved visible samples into cover holes (> 2.5 mm from a cover) and crossings, and the covers
// by distance to the scan (HAIRDIG_PROBE_SCAN, default the visible truth); HAIRDIG_PROBE_GROUPS
// ("a,b": strand index boundaries, e.g. from capture -v "synthesis: N strands: ...") per group.
// Curly s7, 30 % outliers (session 12): visible observed .570 of all at P .884, visible unobserved
// .149 at .502 (crossings .099 at .490, holes .051 at .526), hidden observed .044 at .333, hidden
// unobserved .236 at .560; cover-anchored rooted / scalp-grown / joined strands P .715 / .762 /
// .683 (observed shares .65 / .63 / .57); covers within 1 / 1-2 / 2-3 / 3-5 mm of the scan: share
// .34 / .51 / .13 / .02 at P .93 / .89 / .72 / .51.
TEST(CurlyOracleProbe, PredictionAxisErrorByDepth) {
  const std::string dir = oracleDir();
  const char* seedsEnv = std::getenv("HAIRDIG_PROBE_SEEDS");
  std::vector<std::uint64_t> seeds;
  {
    std::string s = seedsEnv ? seedsEnv : "7";
    for (std::size_t p = 0; p < s.size();) {
      const std::size_t q = s.find(',', p);
      seeds.push_back(std::stoull(s.substr(p, q == std::string::npos ? std::string::npos : q - p)));
      p = q == std::string::npos ? s.size() : q + 1;
    }
  }
  for (std::size_t si = 0; si < seeds.size(); ++si) {
    const std::uint64_t seed = seeds[si];
    const std::string visPath = dir + "/V_curly_0.3_s" + std::to_string(seed) + ".ply";
    const char* predEnv = std::getenv("HAIRDIG_PROBE_PRED");
    const std::string predPath =
        si == 0 && predEnv ? std::string(predEnv) : dir + "/R_s" + std::to_string(seed) + ".data";
    if (!std::filesystem::exists(visPath) || !std::filesystem::exists(predPath))
      GTEST_SKIP() << "no " << visPath << " or " << predPath;
    const PointCloud vis = readPointCloudPly(visPath);
    const KdTree3 visTree(vis.positions, 16);
    const Hairstyle pred = loadHairstyle(predPath);
    NullProgress np;
    HairstyleSynthOptions o;
    o.preset = "curly";
    o.strands = 3000;
    o.seed = seed;
    const Hairstyle truth = synthesizeHairstyle(defaultHead(), o, np);
    o.curlRadius = 0.f;
    const Hairstyle axis = synthesizeHairstyle(defaultHead(), o, np);
    const std::vector<Vec3f> truthTan = tangentsOf(truth), axisTan = tangentsOf(axis), predTan = tangentsOf(pred);
    const KdTree3 truthTree(truth.points(), 16), axisTree(axis.points(), 16);
    const float c30 = std::cos(30.f * kPi / 180.f);
    constexpr int kBins = 5;
    const float edges[kBins] = {0.f, 3.f, 6.f, 10.f, 20.f};
    long n[kBins] = {}, ok[kBins] = {};
    double axErr[kBins] = {}, axDist[kBins] = {};
    long axN[kBins] = {}, axGood[kBins] = {};
    Vec3f headCentre = Vec3f::Zero();
    {
      const TriangleMesh m = defaultHead().worldMesh();
      for (const auto& v : m.vertices) headCentre += v;
      headCentre /= float(std::max<std::size_t>(1, m.vertices.size()));
    }
    long outside[kBins] = {};
    constexpr int kArcBins = 5;
    const float arcEdges[kArcBins] = {0.f, 15.f, 30.f, 60.f, 120.f};
    long arcN[kArcBins] = {}, arcOk[kArcBins] = {};
    long errN[3] = {}, errOk[3] = {};
    long turnN[4] = {}, turnOk[4] = {}, badAng[4] = {};
    // HAIRDIG_PROBE_COVERS (cover_strands.data of --inspect): near points split by observation.
    std::unique_ptr<CoverObservation> observation;
    if (const char* cv = std::getenv("HAIRDIG_PROBE_COVERS"); cv && si == 0)
      observation = std::make_unique<CoverObservation>(loadHairstyle(cv));
    std::unique_ptr<KdTree3> coverTree;
    if (const char* cv = std::getenv("HAIRDIG_PROBE_COVERS"); cv && si == 0)
      coverTree = std::make_unique<KdTree3>(loadHairstyle(cv).points(), 16);
    long nuFar = 0, nuFarOk = 0, nuNear = 0, nuNearOk = 0;  // near-unobserved: cover > 2.5 mm / within
    long obsN[2][2] = {}, obsOk[2][2] = {};  // [near][observed]
    // HAIRDIG_PROBE_GROUPS="a,b,..": strand index boundaries; per group share, P, observed share.
    std::vector<std::size_t> groupEdges{0};
    if (const char* ge = std::getenv("HAIRDIG_PROBE_GROUPS"); ge && si == 0)
      for (std::string g = ge; !g.empty();) {
        const std::size_t q = g.find(',');
        groupEdges.push_back(std::stoull(g.substr(0, q)));
        g = q == std::string::npos ? "" : g.substr(q + 1);
      }
    groupEdges.push_back(pred.strandCount());
    std::vector<long> grN(groupEdges.size(), 0), grOk(groupEdges.size(), 0), grObs(groupEdges.size(), 0),
        grObsOk(groupEdges.size(), 0), grNear(groupEdges.size(), 0);
    if (const char* cv = std::getenv("HAIRDIG_PROBE_COVERS"); cv && si == 0) {
      // Cover samples by distance to the scan (HAIRDIG_PROBE_SCAN): share beyond 3 mm of the visible truth, precision.
      const Hairstyle covers = loadHairstyle(cv);
      const std::vector<Vec3f> coverTan = tangentsOf(covers);
      const char* sc = std::getenv("HAIRDIG_PROBE_SCAN");
      const PointCloud scan = sc ? readPointCloudPly(sc) : vis;
      const KdTree3 scanTree(scan.positions, 16);
      long cn[5] = {}, cfar[5] = {}, cok[5] = {};
      const float sEdges[5] = {0.f, 1.f, 2.f, 3.f, 5.f};
      for (std::size_t i = 0; i < covers.pointCount(); ++i) {
        const Vec3f& p = covers.points()[i];
        float ds = 0, dv = 0;
        scanTree.nearest(p, &ds);
        visTree.nearest(p, &dv);
        int sb = 0;
        while (sb + 1 < 5 && ds > sEdges[sb + 1]) ++sb;
        bool good = false;
        truthTree.visitRadius(p, 3.f, [&](int j, float d2) {
          if (d2 <= 9.f && std::abs(truthTan[std::size_t(j)].dot(coverTan[i])) > c30) good = true;
          return good ? -1.f : 9.f;
        });
        ++cn[sb];
        cfar[sb] += dv > 3.f;
        cok[sb] += good;
      }
      for (int k = 0; k < 5; ++k)
        std::printf("  covers, scan distance %.0f-%s mm: share %.3f, beyond 3 mm of visible truth %.3f, P %.3f\n",
                    double(sEdges[k]), k + 1 < 5 ? std::to_string(int(sEdges[k + 1])).c_str() : "inf",
                    double(cn[k]) / double(std::max<std::size_t>(1, covers.pointCount())),
                    double(cfar[k]) / double(std::max(1L, cn[k])), double(cok[k]) / double(std::max(1L, cn[k])));
    }
    // Hidden runs (points > 3 mm from the visible truth) by kind: prefix (root side, before the
    // first non-hidden point), suffix (after the last), bridges by arc length (< 15, 15-40, > 40 mm).
    constexpr int kRunKinds = 5;
    const char* runName[kRunKinds] = {"prefix", "bridge < 15 mm", "bridge 15-40 mm", "bridge > 40 mm", "suffix"};
    long runN[kRunKinds] = {}, runOk[kRunKinds] = {}, runCount[kRunKinds] = {};
    for (std::size_t s = 0; s < pred.strandCount(); ++s) {
      const std::size_t b = pred.strandBegin(s), e = pred.strandEnd(s), m = e - b;
      std::vector<std::uint8_t> observedFlags;
      if (observation) {
        const std::vector<Vec3f> pts(pred.points().begin() + std::ptrdiff_t(b), pred.points().begin() + std::ptrdiff_t(e));
        observedFlags = observation->observed(pts, HelicalDetailOptions{});
      }
      {
        std::vector<char> hid(m), okp(m);
        for (std::size_t k = 0; k < m; ++k) {
          const Vec3f& p = pred.points()[b + k];
          float dv = 0;
          visTree.nearest(p, &dv);
          hid[k] = dv > kHiddenMm;
          bool good = false;
          truthTree.visitRadius(p, 3.f, [&](int j, float d2) {
            if (d2 <= 9.f && std::abs(truthTan[std::size_t(j)].dot(predTan[b + k])) > c30) good = true;
            return good ? -1.f : 9.f;
          });
          okp[k] = good;
        }
        for (std::size_t k = 0; k < m;) {
          if (!hid[k]) {
            ++k;
            continue;
          }
          std::size_t j = k;
          float len = 0;
          while (j < m && hid[j]) {
            if (j > k) len += (pred.points()[b + j] - pred.points()[b + j - 1]).norm();
            ++j;
          }
          const int kind = k == 0 ? 0 : j == m ? 4 : len < 15.f ? 1 : len < 40.f ? 2 : 3;
          ++runCount[kind];
          for (std::size_t q = k; q < j; ++q) ++runN[kind], runOk[kind] += okp[q];
          k = j;
        }
      }
      std::vector<float> arc(m, 0.f);
      for (std::size_t i = b + 1; i < e; ++i) arc[i - b] = arc[i - b - 1] + (pred.points()[i] - pred.points()[i - 1]).norm();
      // Moving-average centre over +-25 mm of arc (about one turn of the output curl).
      std::vector<Vec3f> centre(m, Vec3f::Zero());
      std::vector<std::uint8_t> full(m, 0);
      {
        std::size_t lo = 0, hi = 0;
        Vec3f sum = Vec3f::Zero();
        for (std::size_t k = 0; k < m; ++k) {
          while (hi < m && arc[hi] <= arc[k] + 25.f) sum += pred.points()[b + hi++];
          while (arc[lo] < arc[k] - 25.f) sum -= pred.points()[b + lo++];
          centre[k] = sum / float(hi - lo);
          full[k] = arc[k] >= 25.f && arc[m - 1] - arc[k] >= 25.f;
        }
      }
      for (std::size_t k = 0; k < m; ++k) {
        const std::size_t i = b + k;
        const Vec3f& p = pred.points()[i];
        float dv = 0;
        const int vj = visTree.nearest(p, &dv);
        int bin = 0;
        while (bin + 1 < kBins && dv > edges[bin + 1]) ++bin;
        bool good = false;
        truthTree.visitRadius(p, 3.f, [&](int j, float d2) {
          if (d2 <= 9.f && std::abs(truthTan[std::size_t(j)].dot(predTan[i])) > c30) good = true;
          return good ? -1.f : 9.f;
        });
        ++n[bin];
        ok[bin] += good;
        {
          std::size_t gi = 0;
          while (gi + 2 < groupEdges.size() && s >= groupEdges[gi + 1]) ++gi;
          ++grN[gi];
          grOk[gi] += good;
          grNear[gi] += bin == 0;
          if (!observedFlags.empty() && observedFlags[k]) ++grObs[gi], grObsOk[gi] += good;
        }
        if (!observedFlags.empty()) {
          if (bin == 0 && !observedFlags[k] && coverTree) {
            float dc = 0;
            coverTree->nearest(p, &dc);
            if (dc > 2.5f) ++nuFar, nuFarOk += good;
            else ++nuNear, nuNearOk += good;
          }
          ++obsN[bin == 0][observedFlags[k] != 0];
          obsOk[bin == 0][observedFlags[k] != 0] += good;
        }
        if (bin == 0) {
          // Band 0 (near the visible truth): the output's local turn and the best truth angle within 3 mm.
          float turn = 0;
          if (k > 0 && k + 1 < m) {
            const Vec3f a = (p - pred.points()[i - 1]).normalized(), c = (pred.points()[i + 1] - p).normalized();
            turn = std::acos(std::clamp(a.dot(c), -1.f, 1.f)) * 180.f / kPi;
          }
          const int tb = turn < 10.f ? 0 : turn < 20.f ? 1 : turn < 40.f ? 2 : 3;
          ++turnN[tb];
          turnOk[tb] += good;
          float bestCos = 0;
          truthTree.visitRadius(p, 3.f, [&](int j, float d2) {
            if (d2 <= 9.f) bestCos = std::max(bestCos, std::abs(truthTan[std::size_t(j)].dot(predTan[i])));
            return 9.f;
          });
          const float best = std::acos(std::min(1.f, bestCos)) * 180.f / kPi;
          if (!good) ++badAng[best < 40.f ? 0 : best < 50.f ? 1 : best < 70.f ? 2 : 3];
        }
        if (bin > 0) {
          int ab = 0;
          while (ab + 1 < kArcBins && arc[k] > arcEdges[ab + 1]) ++ab;
          ++arcN[ab];
          arcOk[ab] += good;
        }
        if (vj >= 0) {
          const Vec3f& v = vis.positions[std::size_t(vj)];
          outside[bin] += (p - v).dot((v - headCentre).normalized()) > 0.f;
        }
        // Axis tangent: the centres 10 mm of arc before and after (both full windows).
        std::size_t k0 = k, k1 = k;
        while (k0 > 0 && arc[k] - arc[k0] < 10.f) --k0;
        while (k1 + 1 < m && arc[k1] - arc[k] < 10.f) ++k1;
        if (!full[k] || !full[k0] || !full[k1] || k0 == k1) continue;
        const Vec3f t = centre[k1] - centre[k0];
        if (t.norm() < 1e-3f) continue;
        float d = 0;
        const int j = axisTree.nearest(centre[k], &d);
        const float ang = std::acos(std::min(1.f, std::abs(axisTan[std::size_t(j)].dot(t.normalized())))) * 180.f / kPi;
        axErr[bin] += ang;
        axDist[bin] += d;
        ++axN[bin];
        axGood[bin] += ang < 15.f;
        if (bin > 0) {
          const int eb = ang < 15.f ? 0 : ang < 30.f ? 1 : 2;
          ++errN[eb];
          errOk[eb] += good;
        }
      }
    }
    long total = 0, totalOk = 0;
    for (int k = 0; k < kBins; ++k) total += n[k], totalOk += ok[k];
    std::printf("seed %llu: %s, %zu strands, P %.3f\n", (unsigned long long)seed, predPath.c_str(), pred.strandCount(),
                double(totalOk) / double(std::max(1L, total)));
    for (int k = 0; k < kBins; ++k)
      std::printf("  depth %4.0f-%-4s mm: share %.3f P %.3f | axis error mean %.1f deg, < 15 deg %.3f, axis distance %.2f mm, outside %.3f\n",
                  double(edges[k]), k + 1 < kBins ? std::to_string(int(edges[k + 1])).c_str() : "inf",
                  double(n[k]) / double(std::max(1L, total)), double(ok[k]) / double(std::max(1L, n[k])),
                  axErr[k] / double(std::max(1L, axN[k])), double(axGood[k]) / double(std::max(1L, axN[k])),
                  axDist[k] / double(std::max(1L, axN[k])), double(outside[k]) / double(std::max(1L, n[k])));
    const char* errName[3] = {"< 15", "15-30", "> 30"};
    if (observation)
      for (int a = 1; a >= 0; --a)
        for (int o2 = 1; o2 >= 0; --o2)
          std::printf("  %s, %s: share of all %.3f P %.3f\n", a ? "near" : "hidden", o2 ? "observed" : "unobserved",
                      double(obsN[a][o2]) / double(std::max(1L, total)), double(obsOk[a][o2]) / double(std::max(1L, obsN[a][o2])));
    if (groupEdges.size() > 2)
      for (std::size_t gi = 0; gi + 1 < groupEdges.size(); ++gi)
        std::printf("  strands %zu-%zu: share of all %.3f P %.3f near %.3f observed %.3f (P %.3f), unobserved P %.3f\n",
                    groupEdges[gi], groupEdges[gi + 1], double(grN[gi]) / double(std::max(1L, total)),
                    double(grOk[gi]) / double(std::max(1L, grN[gi])), double(grNear[gi]) / double(std::max(1L, grN[gi])),
                    double(grObs[gi]) / double(std::max(1L, grN[gi])), double(grObsOk[gi]) / double(std::max(1L, grObs[gi])),
                    double(grOk[gi] - grObsOk[gi]) / double(std::max(1L, grN[gi] - grObs[gi])));
    if (coverTree)
      std::printf("  near, unobserved: cover farther than 2.5 mm share of all %.3f P %.3f, within (crossing) %.3f P %.3f\n",
                  double(nuFar) / double(std::max(1L, total)), double(nuFarOk) / double(std::max(1L, nuFar)),
                  double(nuNear) / double(std::max(1L, total)), double(nuNearOk) / double(std::max(1L, nuNear)));
    const char* turnName[4] = {"< 10", "10-20", "20-40", "> 40"};
    for (int k = 0; k < 4; ++k)
      std::printf("  near, local turn %s deg: share of near %.3f P %.3f\n", turnName[k],
                  double(turnN[k]) / double(std::max(1L, n[0])), double(turnOk[k]) / double(std::max(1L, turnN[k])));
    std::printf("  near, imprecise: best truth angle within 3 mm 30-40 %.3f, 40-50 %.3f, 50-70 %.3f, > 70 %.3f\n",
                double(badAng[0]) / double(std::max(1L, n[0] - ok[0])), double(badAng[1]) / double(std::max(1L, n[0] - ok[0])),
                double(badAng[2]) / double(std::max(1L, n[0] - ok[0])), double(badAng[3]) / double(std::max(1L, n[0] - ok[0])));
    for (int k = 0; k < 3; ++k)
      std::printf("  hidden, axis error %s deg: share of all %.3f P %.3f\n", errName[k],
                  double(errN[k]) / double(std::max(1L, total)), double(errOk[k]) / double(std::max(1L, errN[k])));
    for (int k = 0; k < kRunKinds; ++k)
      std::printf("  hidden run %-16s: %ld runs, share of all %.3f P %.3f\n", runName[k], runCount[k],
                  double(runN[k]) / double(std::max(1L, total)), double(runOk[k]) / double(std::max(1L, runN[k])));
    for (int k = 0; k < kArcBins; ++k)
      std::printf("  hidden, arc from root %4.0f-%-4s mm: share of all %.3f P %.3f\n", double(arcEdges[k]),
                  k + 1 < kArcBins ? std::to_string(int(arcEdges[k + 1])).c_str() : "inf",
                  double(arcN[k]) / double(std::max(1L, total)), double(arcOk[k]) / double(std::max(1L, arcN[k])));
  }
}
