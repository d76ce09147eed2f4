#include "algorithms/braid/BraidEvaluation.h"

#include "algorithms/braid/BraidTubes.h"
#include "algorithms/common/KdTree.h"

#include <tbb/parallel_for.h>

#include <limits>

namespace hairdig {

namespace {

struct Flat {
  std::vector<Eigen::Vector3f> v;
  std::vector<int> line, index;
  std::vector<const Centerline*> lines;
  std::vector<const std::vector<float>*> radius;
};

Flat flatten(const BraidCurveSet& s) {
  Flat f;
  for (const auto& b : s.braids)
    for (std::size_t i = 0; i < b.centerlines.size(); ++i) {
      f.lines.push_back(&b.centerlines[i]);
      f.radius.push_back(&b.radius[i]);
      for (std::size_t k = 0; k < b.centerlines[i].size(); ++k) {
        f.v.push_back(b.centerlines[i][k]);
        f.line.push_back(int(f.lines.size()) - 1);
        f.index.push_back(int(k));
      }
    }
  return f;
}

// Distance from p to the polylines, refined on the segments around the nearest vertices.
float distanceTo(const Flat& f, const KdTree3& t, const Eigen::Vector3f& p, int* lineOut = nullptr) {
  std::vector<int> idx;
  std::vector<float> dist;
  t.knn(p, 8, idx, dist);
  float best = std::numeric_limits<float>::infinity();
  int bl = -1;
  for (int id : idx) {
    const Centerline& c = *f.lines[std::size_t(f.line[std::size_t(id)])];
    const int k = f.index[std::size_t(id)];
    for (int q = std::max(0, k - 1); q < std::min(int(c.size()) - 1, k + 1); ++q) {
      const float d = segmentDistance(p, p, c[q], c[q + 1]);
      if (d < best) {
        best = d;
        bl = f.line[std::size_t(id)];
      }
    }
  }
  if (lineOut) *lineOut = bl;
  return best;
}

}  // namespace

CenterlineError centerlineError(const BraidCurveSet& truth, const BraidCurveSet& pred) {
  CenterlineError e;
  const Flat ft = flatten(truth), fp = flatten(pred);
  if (ft.v.empty() || fp.v.empty()) {
    e.truthToPred = e.predToTruth = e.mean = std::numeric_limits<float>::infinity();
    return e;
  }
  const KdTree3 tt(ft.v), tp(fp.v);
  std::vector<float> a(ft.v.size()), b(fp.v.size());
  tbb::parallel_for(std::size_t(0), ft.v.size(), [&](std::size_t i) { a[i] = distanceTo(fp, tp, ft.v[i]); });
  tbb::parallel_for(std::size_t(0), fp.v.size(), [&](std::size_t i) { b[i] = distanceTo(ft, tt, fp.v[i]); });
  double sa = 0, sb = 0;
  std::size_t cov = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sa += a[i];
    if (a[i] <= 2.f * (*ft.radius[std::size_t(ft.line[i])])[std::size_t(ft.index[i])]) ++cov;
  }
  for (float x : b) sb += x;
  e.truthToPred = float(sa / double(a.size()));
  e.predToTruth = float(sb / double(b.size()));
  e.mean = 0.5f * (e.truthToPred + e.predToTruth);
  e.coverage = float(double(cov) / double(a.size()));
  return e;
}

StrandRetention braidStrandRetention(const Hairstyle& strands, const BraidCurveSet& truth, float endTol) {
  StrandRetention r;
  const Flat ft = flatten(truth);
  if (ft.v.empty()) return r;
  const KdTree3 tt(ft.v);
  std::vector<KdTree3> lineTrees;
  for (const auto* c : ft.lines) lineTrees.emplace_back(*c);
  std::vector<char> entered(strands.strandCount(), 0), stayed(strands.strandCount(), 0);
  tbb::parallel_for(std::size_t(0), strands.strandCount(), [&](std::size_t s) {
    const auto p = strands.strand(s);
    int line = -1;
    std::size_t k0 = 0;
    for (std::size_t k = 0; k < p.size(); ++k) {
      int l = -1;
      const float d = distanceTo(ft, tt, p[k], &l);
      if (l < 0) continue;
      // Radius at the nearest vertex of that line.
      const Centerline& c = *ft.lines[std::size_t(l)];
      std::size_t nv = 0;
      float bd = std::numeric_limits<float>::infinity();
      for (std::size_t q = 0; q < c.size(); ++q)
        if ((c[q] - p[k]).squaredNorm() < bd) {
          bd = (c[q] - p[k]).squaredNorm();
          nv = q;
        }
      if (d <= (*ft.radius[std::size_t(l)])[nv]) {
        line = l;
        k0 = k;
        break;
      }
    }
    if (line < 0) return;
    entered[s] = 1;
    const Centerline& cl = *ft.lines[std::size_t(line)];
    const std::vector<float>& rl = *ft.radius[std::size_t(line)];
    for (std::size_t k = k0; k < p.size(); ++k) {
      int l = -1;
      distanceTo(ft, tt, p[k], &l);
      if (l == line) continue;
      // Not the nearest centerline: still inside when within the radius of its own tube (points
      // past the tube's end are judged by the end test below).
      float dj = 0;
      const int v = lineTrees[std::size_t(line)].nearest(p[k], &dj);
      if (v == int(cl.size()) - 1) continue;
      float d = dj;
      for (int q = std::max(0, v - 1); q < std::min(int(cl.size()) - 1, v + 1); ++q)
        d = std::min(d, segmentDistance(p[k], p[k], cl[q], cl[q + 1]));
      if (d > rl[std::size_t(v)]) return;
    }
    // End: arc length of the truth line beyond the projection of the last point.
    const Centerline& c = *ft.lines[std::size_t(line)];
    std::size_t nv = 0;
    float bd = std::numeric_limits<float>::infinity();
    for (std::size_t q = 0; q < c.size(); ++q)
      if ((c[q] - p.back()).squaredNorm() < bd) {
        bd = (c[q] - p.back()).squaredNorm();
        nv = q;
      }
    float rest = 0;
    for (std::size_t q = nv + 1; q < c.size(); ++q) rest += (c[q] - c[q - 1]).norm();
    stayed[s] = rest <= endTol;
  });
  for (std::size_t s = 0; s < entered.size(); ++s) {
    r.entered += entered[s];
    r.stayed += stayed[s];
  }
  r.fraction = r.entered ? float(double(r.stayed) / double(r.entered)) : 0.f;
  return r;
}

}  // namespace hairdig
