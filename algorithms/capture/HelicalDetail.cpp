#include "algorithms/capture/HelicalDetail.h"
#include "algorithms/common/Smoothstep.h"

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

namespace hairdig {

namespace {

constexpr float kPi = 3.14159265358979f;

struct HelixFit {
  bool ok = false;
  float radius = 0, period = 0, span = 0, rms = 0;
  int hand = 0;
};

// Helix through a polyline: axis = least-variance direction of the unit tangents (they lie on a
// cone about it), Kasa circle fit in the plane across it, axial position linear in the unwrapped
// angle (z = z0 + k theta; k > 0 in the right-handed frame (u, a x u, a) = right-handed helix).
HelixFit fitHelix(std::span<const Vec3f> p) {
  HelixFit h;
  const int n = static_cast<int>(p.size());
  if (n < 8) return h;
  std::vector<Vec3f> t(static_cast<std::size_t>(n));
  Vec3f mean = Vec3f::Zero();
  for (int i = 0; i < n; ++i) {
    const Vec3f d = p[static_cast<std::size_t>(std::min(i + 1, n - 1))] - p[static_cast<std::size_t>(std::max(i - 1, 0))];
    t[static_cast<std::size_t>(i)] = d.norm() > 1e-6f ? Vec3f(d.normalized()) : Vec3f::Zero();
    mean += t[static_cast<std::size_t>(i)];
  }
  mean /= float(n);
  Eigen::Matrix3f C = Eigen::Matrix3f::Zero();
  for (const auto& x : t) C += (x - mean) * (x - mean).transpose();
  C /= float(n);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3f> es(C);
  if (es.eigenvalues()(2) < 0.02f) return h;  // nearly straight
  const Vec3f a = es.eigenvectors().col(0);
  const Vec3f u = a.unitOrthogonal(), v = a.cross(u);
  Eigen::MatrixXf A(n, 3);
  Eigen::VectorXf b(n);
  for (int i = 0; i < n; ++i) {
    const float x = p[static_cast<std::size_t>(i)].dot(u), y = p[static_cast<std::size_t>(i)].dot(v);
    A(i, 0) = x;
    A(i, 1) = y;
    A(i, 2) = 1.f;
    b(i) = -(x * x + y * y);
  }
  const Eigen::Vector3f s = A.colPivHouseholderQr().solve(b);
  const float cx = -0.5f * s(0), cy = -0.5f * s(1), r2 = cx * cx + cy * cy - s(2);
  if (!(r2 > 0.f)) return h;
  const float r = std::sqrt(r2);
  std::vector<double> th(static_cast<std::size_t>(n)), z(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    th[k] = std::atan2(double(p[k].dot(v) - cy), double(p[k].dot(u) - cx));
    z[k] = p[k].dot(a);
    if (i > 0) {
      while (th[k] - th[k - 1] > kPi) th[k] -= 2 * kPi;
      while (th[k] - th[k - 1] < -kPi) th[k] += 2 * kPi;
    }
  }
  double st = 0, sz = 0, stt = 0, stz = 0;
  for (std::size_t k = 0; k < th.size(); ++k) st += th[k], sz += z[k], stt += th[k] * th[k], stz += th[k] * z[k];
  const double den = n * stt - st * st;
  if (std::abs(den) < 1e-9) return h;
  const double slope = (n * stz - st * sz) / den, z0 = (sz - slope * st) / n;
  double e = 0;
  for (std::size_t k = 0; k < th.size(); ++k) {
    const double dx = p[k].dot(u) - cx - r * std::cos(th[k]), dy = p[k].dot(v) - cy - r * std::sin(th[k]),
                 dz = z[k] - z0 - slope * th[k];
    e += dx * dx + dy * dy + dz * dz;
  }
  h.ok = true;
  h.radius = r;
  h.period = float(2 * kPi * std::abs(slope));
  h.span = float(std::abs(th.back() - th.front()));
  h.rms = float(std::sqrt(e / n));
  h.hand = slope > 0 ? 1 : -1;
  return h;
}

float median(std::vector<float> v) {
  if (v.empty()) return 0.f;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

}  // namespace

HelixShape estimateHelixShape(const Hairstyle& covers, const HelicalDetailOptions& o) {
  HelixShape shape;
  const std::size_t nc = covers.strandCount();
  std::vector<HelixFit> fits(nc);
  std::vector<std::uint8_t> tried(nc, 0);
  tbb::parallel_for(std::size_t(0), nc, [&](std::size_t c) {
    if (covers.strandSize(c) < 8 || covers.strandLength(c) < o.minCoverLengthMm) return;
    tried[c] = 1;
    const HelixFit f = fitHelix(covers.strand(c));
    if (f.ok && f.rms <= o.maxFitRmsMm && f.radius >= o.minRadiusMm && f.radius <= o.maxRadiusMm &&
        f.span >= o.minSpanRad && f.period > 0.f)
      fits[c] = f;
  });
  std::vector<float> radius, period;
  int right = 0;
  for (std::size_t c = 0; c < nc; ++c) {
    shape.tried += tried[c];
    if (!fits[c].ok) continue;
    ++shape.fitted;
    right += fits[c].hand > 0;
  }
  if (shape.fitted == 0) return shape;
  const int hand = 2 * right >= int(shape.fitted) ? 1 : -1;
  const float agree = float(hand > 0 ? right : int(shape.fitted) - right) / float(shape.fitted);
  for (std::size_t c = 0; c < nc; ++c)
    if (fits[c].ok && fits[c].hand == hand) {
      radius.push_back(fits[c].radius);
      period.push_back(fits[c].period);
    }
  shape.handedness = hand;
  shape.handednessShare = agree;
  shape.radiusMm = median(radius);
  shape.periodMm = median(period);
  shape.curly = o.enabled && float(shape.fitted) >= o.minFittedShare * float(std::max<std::size_t>(shape.tried, 1)) &&
                agree >= o.minHandedness && shape.radiusMm >= o.minCurlRadiusMm && shape.periodMm > 0.f;
  return shape;
}

float wispAxisTurnDeg(const HelixShape& shape, float turnDeg) {
  if (turnDeg > 0.f) return turnDeg;
  if (!(shape.periodMm > 0.f)) return 0.f;
  return std::atan(4.f * shape.radiusMm / shape.periodMm) * 180.f / kPi;
}

std::vector<Vec3f> turnToWispAxes(std::span<const Vec3f> dirs, std::span<const Vec3f> normals, const HelixShape& shape,
                                  float turnDeg) {
  std::vector<Vec3f> out(dirs.begin(), dirs.end());
  if (!shape.curly || normals.size() != dirs.size()) return out;
  const float angle = float(shape.handedness) * wispAxisTurnDeg(shape, turnDeg) * kPi / 180.f;
  tbb::parallel_for(std::size_t(0), out.size(), [&](std::size_t i) {
    const float len = normals[i].norm();
    if (len > 1e-6f) out[i] = Eigen::AngleAxisf(angle, normals[i] / len) * dirs[i];
  });
  return out;
}

CoverObservation::CoverObservation(const Hairstyle& covers) {
  std::vector<Vec3f> pts;
  pts.reserve(covers.pointCount());
  tangents_.reserve(covers.pointCount());
  for (std::size_t c = 0; c < covers.strandCount(); ++c) {
    const auto st = covers.strand(c);
    for (std::size_t i = 0; i < st.size(); ++i) {
      const Vec3f t = st[std::min(i + 1, st.size() - 1)] - st[i == 0 ? 0 : i - 1];
      pts.push_back(st[i]);
      tangents_.push_back(t.norm() > 1e-6f ? Vec3f(t.normalized()) : Vec3f::Zero());
    }
  }
  if (!pts.empty()) tree_ = std::make_unique<KdTree3>(pts, 16);
}

std::vector<std::uint8_t> CoverObservation::observed(std::span<const Vec3f> pts, const HelicalDetailOptions& o) const {
  std::vector<std::uint8_t> obs(pts.size(), 0);
  if (!tree_) return obs;
  const float cosMax = std::cos(std::clamp(o.observedMaxDeg, 0.f, 90.f) * kPi / 180.f) - 1e-6f;
  const std::size_t n = pts.size();
  for (std::size_t i = 0; i < n; ++i) {
    float d = 0;
    const int j = tree_->nearest(pts[i], &d);
    if (j < 0 || d > o.observedMm) continue;
    const Vec3f t = pts[std::min(i + 1, n - 1)] - pts[i == 0 ? 0 : i - 1];
    const Vec3f& ct = tangents_[static_cast<std::size_t>(j)];
    obs[i] = t.norm() > 1e-6f && ct.squaredNorm() > 0.f ? std::abs(t.normalized().dot(ct)) >= cosMax : cosMax <= 0.f;
  }
  return obs;
}

void CoverObservation::pullTowardsCovers(std::vector<Vec3f>& pts, std::span<const std::uint8_t> observed,
                                         float weight) const {
  if (!tree_ || weight <= 0.f || observed.size() != pts.size()) return;
  for (std::size_t i = 1; i < pts.size(); ++i) {  // each sample moves by its own nearest cover sample only
    if (!observed[i]) continue;
    const int j = tree_->nearest(pts[i]);
    if (j >= 0) pts[i] += weight * (tree_->point(j) - pts[i]);
  }
}

std::size_t observedEnd(std::span<const std::uint8_t> observed) {
  for (std::size_t i = observed.size(); i-- > 0;)
    if (observed[i]) return i + 1;
  return 0;
}

void recurlStrand(std::vector<Vec3f>& pts, std::span<const std::uint8_t> observed, const HelixShape& shape,
                  const HelicalDetailOptions& o, float randomPhase) {
  const std::size_t n = pts.size();
  if (!shape.curly || n < 4 || observed.size() != n) return;
  if (std::all_of(observed.begin(), observed.end(), [](std::uint8_t x) { return x != 0; })) return;
  const float r = shape.radiusMm * o.radiusScale, P = shape.periodMm * o.periodScale;
  const float turn = std::sqrt((2.f * kPi * r) * (2.f * kPi * r) + P * P);
  // Arc length and the axis: the length-weighted moving average over one turn.
  std::vector<float> s(n, 0.f), w(n, 0.f);
  for (std::size_t i = 1; i < n; ++i) s[i] = s[i - 1] + (pts[i] - pts[i - 1]).norm();
  for (std::size_t i = 0; i < n; ++i) w[i] = 0.5f * (s[std::min(i + 1, n - 1)] - s[i == 0 ? 0 : i - 1]) + 1e-6f;
  // Observed and unobserved runs are averaged separately (a window across a junction would mix a
  // curl with the grown path), with the window shrunk symmetrically at a run's ends (a one-sided
  // window would drag the axis back along the path).
  std::vector<Vec3f> acc(n + 1, Vec3f::Zero());
  std::vector<float> wacc(n + 1, 0.f);
  for (std::size_t i = 0; i < n; ++i) {
    acc[i + 1] = acc[i] + w[i] * pts[i];
    wacc[i + 1] = wacc[i] + w[i];
  }
  std::vector<Vec3f> A(n);
  for (std::size_t ra = 0; ra < n;) {
    std::size_t rb = ra;
    while (rb + 1 < n && observed[rb + 1] == observed[ra]) ++rb;
    for (std::size_t i = ra; i <= rb; ++i) {
      const float half = std::min({0.5f * turn, s[i] - s[ra], s[rb] - s[i]});
      const std::size_t lo = static_cast<std::size_t>(std::lower_bound(s.begin() + std::ptrdiff_t(ra), s.begin() + std::ptrdiff_t(i) + 1, s[i] - half) - s.begin());
      const std::size_t hi = static_cast<std::size_t>(std::upper_bound(s.begin() + std::ptrdiff_t(i), s.begin() + std::ptrdiff_t(rb) + 1, s[i] + half) - s.begin());
      A[i] = (acc[hi] - acc[lo]) / (wacc[hi] - wacc[lo]);
    }
    ra = rb + 1;
  }
  A[0] = pts[0];
  // Frame and axial arc length from the smooth all-sample moving average G (continuous across
  // junctions): parallel transport along it.
  std::vector<Vec3f> G(n);
  for (std::size_t i = 0, lo = 0, hi = 0; i < n; ++i) {
    while (s[lo] < s[i] - 0.5f * turn) ++lo;
    while (hi < n && s[hi] <= s[i] + 0.5f * turn) ++hi;
    G[i] = (acc[hi] - acc[lo]) / (wacc[hi] - wacc[lo]);
  }
  std::vector<Vec3f> T(n), N(n), B(n);
  std::vector<float> sigma(n, 0.f);
  for (std::size_t i = 0; i < n; ++i) {
    Vec3f t = G[std::min(i + 1, n - 1)] - G[i == 0 ? 0 : i - 1];
    if (t.norm() < 1e-6f) t = pts[std::min(i + 1, n - 1)] - pts[i == 0 ? 0 : i - 1];
    T[i] = t.norm() > 1e-6f ? Vec3f(t.normalized()) : (i > 0 ? T[i - 1] : Vec3f::UnitY());
    Vec3f nn = i == 0 ? T[0].unitOrthogonal() : Vec3f(N[i - 1] - N[i - 1].dot(T[i]) * T[i]);
    N[i] = nn.norm() > 1e-6f ? Vec3f(nn.normalized()) : T[i].unitOrthogonal();
    B[i] = T[i].cross(N[i]);
    if (i > 0) sigma[i] = sigma[i - 1] + (G[i] - G[i - 1]).norm();
  }
  const float omega = float(shape.handedness) * 2.f * kPi / P;
  // Phase offset theta0 = phi - omega sigma of each observed sample with a clear offset.
  std::vector<float> c0(n, 0.f), s0(n, 0.f);
  std::vector<std::uint8_t> hasPhase(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (!observed[i]) continue;
    const Vec3f d = pts[i] - A[i];
    const float x = d.dot(N[i]), y = d.dot(B[i]);
    if (x * x + y * y < 0.0625f * r * r) continue;
    const float th = std::atan2(y, x) - omega * sigma[i];
    c0[i] = std::cos(th);
    s0[i] = std::sin(th);
    hasPhase[i] = 1;
  }
  const int k = std::max(1, o.phaseSamples);
  std::size_t i = 0;
  while (i < n) {
    if (observed[i]) {
      ++i;
      continue;
    }
    std::size_t b = i;
    while (b + 1 < n && !observed[b + 1]) ++b;
    const std::size_t a = i;
    i = b + 1;
    // Short gaps inside observed hair stay as they are.
    if (a > 0 && b + 1 < n && s[b + 1] - s[a - 1] < 0.25f * P) continue;
    // Phase from the adjacent observed run, the tip side first: its samples
    // between half a turn and a turn from the junction (their window lies within the run), else
    // the nearest phaseSamples of them.
    auto anchor = [&](bool tipSide, double& cx, double& cy) {
      cx = cy = 0;
      std::vector<std::size_t> run;
      if (tipSide)
        for (std::size_t j = b + 1; j < n && observed[j]; ++j) run.push_back(j);
      else
        for (std::size_t j = a; j-- > 0 && observed[j];) run.push_back(j);
      if (run.empty()) return false;
      const float sj = s[run.front()];
      std::vector<std::size_t> use;
      for (std::size_t j : run)
        if (hasPhase[j] && std::abs(s[j] - sj) >= 0.5f * turn && std::abs(s[j] - sj) <= turn) use.push_back(j);
      if (use.empty())
        for (std::size_t m = 0; m < run.size() && m < std::size_t(k); ++m)
          if (hasPhase[run[m]]) use.push_back(run[m]);
      if (use.empty()) return false;
      for (std::size_t j : use) cx += c0[j], cy += s0[j];
      return cx != 0 || cy != 0;
    };
    double cx = 0, cy = 0;
    const bool found = anchor(true, cx, cy) || anchor(false, cx, cy);
    const float theta0 = found ? float(std::atan2(cy, cx)) : randomPhase;
    auto helix = [&](std::size_t j, const Vec3f& axis) {
      const float th = theta0 + omega * sigma[j];
      const float ramp = smoothstep01(s[j] / o.rampMm);
      return Vec3f(axis + ramp * r * (std::cos(th) * N[j] + std::sin(th) * B[j]));
    };
    // Junction blend: the run's axis ends on the grown path (its window shrinks to nothing there),
    // so the helix would start a radius away from the observed sample next to it; the offset
    // between that sample and the helix continued to it fades out over junctionFadeTurns turns
    // (at most the run's length, so each end keeps its own offset).
    const bool blendRoot = o.junctionFadeTurns > 0 && a > 0, blendTip = o.junctionFadeTurns > 0 && b + 1 < n;
    const float runLength = (blendTip ? s[b + 1] : s[b]) - (blendRoot ? s[a - 1] : s[a]);
    const float fade = std::max(1e-3f, std::min(o.junctionFadeTurns * turn, runLength));
    const Vec3f d0 = blendRoot ? Vec3f(pts[a - 1] - helix(a - 1, A[a])) : Vec3f::Zero();
    const Vec3f d1 = blendTip ? Vec3f(pts[b + 1] - helix(b + 1, A[b])) : Vec3f::Zero();
    for (std::size_t j = a; j <= b; ++j) {
      if (j == 0) continue;
      Vec3f q = helix(j, A[j]);
      if (blendRoot) q += (1.f - smoothstep01((s[j] - s[a - 1]) / fade)) * d0;
      if (blendTip) q += (1.f - smoothstep01((s[b + 1] - s[j]) / fade)) * d1;
      pts[j] = q;
    }
  }
}

}  // namespace hairdig
