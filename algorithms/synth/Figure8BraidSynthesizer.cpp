#include "algorithms/synth/Figure8BraidSynthesizer.h"

#include "algorithms/common/Random.h"
#include "algorithms/scene/DefaultHead.h"
#include "model/Error.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <unordered_map>

namespace hairdig {

namespace {

constexpr float kAxisStep = 0.5f;     // mm
constexpr float kFibreStep = 0.25f;   // scan samples along a fibre (mm)
constexpr double kTwoPi = 2.0 * std::numbers::pi;

void checkOptions(const Figure8BraidOptions& o) {
  const auto bad = [](const std::string& what) { throw InputError("synth braid --model figure8: " + what); };
  if (!(o.lengthMm > 20.f && o.lengthMm < 2000.f)) bad("--length must be in (20, 2000) mm");
  if (!(o.periodMm >= 10.f && o.periodMm <= 300.f) || !(o.periodEndMm >= 10.f && o.periodEndMm <= 300.f))
    bad("the periods must be in [10, 300] mm");
  if (!(o.halfWidthMm > 1.f && o.halfWidthMm < 100.f) || !(o.depthMm > 0.5f && o.depthMm < 100.f))
    bad("the half width and depth amplitudes must be in (1, 100) and (0.5, 100) mm");
  if (!(o.tubeRadiusMm > 0.2f && o.tubeRadiusMm < 50.f)) bad("the tube radius must be in (0.2, 50) mm");
  if (!(o.fibreAspect > 0.05f && o.fibreAspect <= 1.f)) bad("the fibre aspect must be in (0.05, 1]");
  if (!(std::abs(o.bend) <= 3.f) || !(std::abs(o.skew) <= 2.f)) bad("--bend must be in [-3, 3] rad, the skew in [-2, 2]");
  if (!(o.taper >= 0.f && o.taper <= 0.8f)) bad("the taper must be in [0, 0.8]");
  if (o.fibresPerStrand < 3 || o.fibresPerStrand > 20000 || o.looseFibres < 0 || o.looseFibres > 20000)
    bad("fibres per strand must be in [3, 20000], loose fibres in [0, 20000]");
  if (!(o.occlusionMm >= 0.f && o.occlusionMm < o.lengthMm) || !(o.occlusionAt >= 0.f && o.occlusionAt <= 1.f))
    bad("the occlusion must be shorter than the braid and start within it");
  if (!(o.pixelMm >= 0.2f && o.pixelMm <= 10.f)) bad("the pixel size must be in [0.2, 10] mm");
  if (!(o.noiseMm >= 0.f && o.noiseMm <= 20.f) || !(o.orientationNoiseDeg >= 0.f && o.orientationNoiseDeg <= 90.f))
    bad("the noise must be in [0, 20] mm and [0, 90] deg");
  if (!(o.outlierFraction >= 0.f && o.outlierFraction <= 0.5f)) bad("the outlier fraction must be in [0, 0.5]");
}

// The braid axis sampled every kAxisStep mm of arc length: position, frame and pattern phase.
struct Axis {
  std::vector<Eigen::Vector3f> p, t, n;
  std::vector<double> phi;
  Eigen::Vector3f b = Eigen::Vector3f::UnitX();
  float L = 0, taper = 0;

  float w(float u) const { return 1.f - taper * std::clamp(u / L, 0.f, 1.f); }
  // Linear interpolation of the sampled quantities at arc length u.
  void at(float u, Eigen::Vector3f& P, Eigen::Vector3f& N, double& ph) const {
    const float f = std::clamp(u, 0.f, L) / kAxisStep;
    const int k = std::min(int(f), int(p.size()) - 2);
    const float s = std::clamp(f - float(k), 0.f, 1.f);
    P = (1 - s) * p[k] + s * p[k + 1];
    N = ((1 - s) * n[k] + s * n[k + 1]).normalized();
    ph = (1 - s) * phi[k] + s * phi[k + 1];
  }
};

Axis buildAxis(const HeadModel& head, const Figure8BraidOptions& o) {
  Axis a;
  a.L = o.lengthMm;
  a.taper = o.taper;
  const float clearance = o.depthMm + o.tubeRadiusMm + 2.f;
  Eigen::Vector3f anchorLocal(0.f, -30.f, -60.f);
  while (defaultHeadSdf(anchorLocal) < clearance && anchorLocal.z() > -300.f) anchorLocal.z() -= 0.5f;
  const int m = int(std::ceil(a.L / kAxisStep)) + 1;
  a.b = head.transform.applyToDirection(Eigen::Vector3f::UnitX()).normalized();
  Eigen::Vector3f pos = head.transform.apply(anchorLocal);
  double phase = 0;
  for (int k = 0; k < m; ++k) {
    const float u = std::min(a.L, float(k) * kAxisStep);
    const float th = o.bend * u / a.L;
    const Eigen::Vector3f t =
        head.transform.applyToDirection(Eigen::Vector3f(0.f, -std::cos(th), -std::sin(th))).normalized();
    if (k > 0) {
      const float du = u - std::min(a.L, float(k - 1) * kAxisStep);
      pos += du * 0.5f * (t + a.t.back());
      const double period = o.periodMm + (o.periodEndMm - o.periodMm) * double(u - 0.5f * du) / a.L;
      phase += kTwoPi * du / period;
    }
    a.p.push_back(pos);
    a.t.push_back(t);
    a.n.push_back(a.b.cross(t).normalized());
    a.phi.push_back(phase);
  }
  return a;
}

Eigen::Vector3f strandPoint(const Axis& ax, const Figure8BraidOptions& o, int i, float u) {
  Eigen::Vector3f P, N;
  double ph;
  ax.at(u, P, N, ph);
  const double s = ph + kTwoPi * i / 3.0;
  const float w = ax.w(u);
  return P + w * (o.halfWidthMm * float(std::sin(s)) * ax.b +
                  o.depthMm * float(std::sin(2 * s) + o.skew * std::cos(s)) * N);
}

// One fibre: arc lengths, points and unit tangents every `step` mm.
struct Fibre {
  std::vector<float> u;
  std::vector<Eigen::Vector3f> p, t;
};

Fibre strandFibre(const Axis& ax, const Figure8BraidOptions& o, int i, float rho, float theta, float step) {
  Fibre f;
  const int m = int(std::ceil(ax.L / step)) + 1;
  for (int k = 0; k < m; ++k) {
    const float u = std::min(ax.L, float(k) * step);
    const Eigen::Vector3f c = strandPoint(ax, o, i, u);
    const Eigen::Vector3f tc = (strandPoint(ax, o, i, std::min(ax.L, u + 0.1f)) -
                                strandPoint(ax, o, i, std::max(0.f, u - 0.1f))).normalized();
    Eigen::Vector3f e1 = ax.b - tc * tc.dot(ax.b);
    e1.normalize();
    const Eigen::Vector3f e2 = tc.cross(e1);
    const float r = o.tubeRadiusMm * ax.w(u) * rho;
    f.u.push_back(u);
    f.p.push_back(c + r * (std::cos(theta) * e1 + o.fibreAspect * std::sin(theta) * e2));
  }
  return f;
}

// A loose fibre: a chord draped over the braid's outside, 0.5-2 mm above an elliptical dome over it.
Fibre looseFibre(const Axis& ax, const Figure8BraidOptions& o, Rng& rng, float step) {
  Fibre f;
  const float len = uniform(rng, 20.f, 60.f);
  const float u0 = uniform(rng, 0.f, std::max(1.f, ax.L - len));
  const float ang = uniform(rng, -0.61f, 0.61f);
  const float x0 = uniform(rng, -o.halfWidthMm, o.halfWidthMm);
  const float lift = uniform(rng, 0.5f, 2.f);
  for (float s = 0.f; s <= len; s += step) {
    const float u = std::min(ax.L, u0 + s * std::cos(ang));
    Eigen::Vector3f P, N;
    double ph;
    ax.at(u, P, N, ph);
    const float w = ax.w(u);
    const float halfW = (o.halfWidthMm + o.tubeRadiusMm) * w + lift;
    const float x = std::clamp(x0 + s * std::sin(ang), -halfW, halfW);
    // Draped over the braid: an elliptical dome over its cross-section, lift above it.
    const float h = (o.depthMm + o.tubeRadiusMm) * w * std::sqrt(std::max(0.f, 1.f - (x / halfW) * (x / halfW))) + lift;
    f.u.push_back(u);
    f.p.push_back(P + x * ax.b + h * N);
  }
  return f;
}

void addTangents(Fibre& f) {
  f.t.resize(f.p.size());
  for (std::size_t k = 0; k < f.p.size(); ++k) {
    const std::size_t a = k == 0 ? 0 : k - 1, b = std::min(f.p.size() - 1, k + 1);
    const Eigen::Vector3f d = f.p[b] - f.p[a];
    f.t[k] = d.squaredNorm() > 1e-12f ? Eigen::Vector3f(d.normalized()) : Eigen::Vector3f::UnitY();
  }
}

// A unit vector at angular distance |N(0, sigma)| from v, about a uniformly random axis.
Eigen::Vector3f perturb(const Eigen::Vector3f& v, float sigmaDeg, Rng& rng) {
  const float ang = std::abs(gaussian(rng, sigmaDeg)) * float(std::numbers::pi / 180.0);
  Eigen::Vector3f perp = v.unitOrthogonal();
  const float rot = uniform(rng, 0.f, float(kTwoPi));
  perp = std::cos(rot) * perp + std::sin(rot) * v.cross(perp);
  return (std::cos(ang) * v + std::sin(ang) * perp).normalized();
}

// The one-sided orthographic depth scan from behind (see the header).
void depthScan(const std::vector<Fibre>& fibres, const Axis& ax, const Figure8BraidOptions& o,
               const Eigen::Vector3f& view, const Eigen::Vector3f& up, BraidSynthResult& res) {
  const Eigen::Vector3f side = up.cross(view).normalized();
  struct Hit {
    float depth;
    std::uint32_t fibre, k;
  };
  std::unordered_map<std::uint64_t, Hit> zbuf;
  const float occ0 = o.occlusionAt * ax.L, occ1 = occ0 + o.occlusionMm;
  for (std::uint32_t f = 0; f < fibres.size(); ++f)
    for (std::uint32_t k = 0; k < fibres[f].p.size(); ++k) {
      const Eigen::Vector3f& q = fibres[f].p[k];
      const auto px = std::int64_t(std::floor(q.dot(side) / o.pixelMm)), py = std::int64_t(std::floor(q.dot(up) / o.pixelMm));
      const std::uint64_t key = (std::uint64_t(px + (1 << 30)) << 32) | std::uint64_t(py + (1 << 30));
      const float depth = q.dot(view);
      auto it = zbuf.find(key);
      if (it == zbuf.end()) zbuf.emplace(key, Hit{depth, f, k});
      else if (depth < it->second.depth) it->second = Hit{depth, f, k};
    }
  std::vector<std::pair<std::uint64_t, Hit>> hits(zbuf.begin(), zbuf.end());
  std::sort(hits.begin(), hits.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  PointCloud& c = res.scan.cloud;
  for (std::size_t h = 0; h < hits.size(); ++h) {
    const Hit& hit = hits[h].second;
    const Fibre& f = fibres[hit.fibre];
    if (o.occlusionMm > 0.f && f.u[hit.k] >= occ0 && f.u[hit.k] <= occ1) continue;
    Rng rng = itemRng(o.seed ^ 0xF18Eull, hits[h].first);
    const Eigen::Vector3f& p = f.p[hit.k];
    const Eigen::Vector3f& t = f.t[hit.k];
    res.scan.visibleTruth.positions.push_back(p);
    res.scan.visibleTruth.orientations.push_back(t);
    res.scan.truthIndex.push_back(std::int32_t(res.scan.visibleTruth.positions.size() - 1));
    c.positions.push_back(p + Eigen::Vector3f(gaussian(rng, o.noiseMm), gaussian(rng, o.noiseMm), gaussian(rng, o.noiseMm)));
    Eigen::Vector3f ot = perturb(t, o.orientationNoiseDeg, rng);
    if (uniform01(rng) < 0.5f) ot = -ot;
    c.orientations.push_back(ot);
    Eigen::Vector3f nrm = -view - t * t.dot(-view);
    c.normals.push_back(nrm.squaredNorm() > 1e-8f ? Eigen::Vector3f(nrm.normalized()) : Eigen::Vector3f(-view));
    c.confidence.push_back(1.f);
    c.labels.push_back(0);
  }
  if (c.positions.empty() || o.outlierFraction <= 0.f) return;
  Eigen::Vector3f lo = c.positions[0], hi = lo;
  for (const auto& p : c.positions) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  lo.array() -= 10.f;
  hi.array() += 10.f;
  const auto count = std::size_t(std::lround(double(c.size()) * o.outlierFraction / (1.0 - o.outlierFraction)));
  for (std::size_t k = 0; k < count; ++k) {
    Rng rng = itemRng(o.seed ^ 0x0071E5ull, k);
    Eigen::Vector3f p;
    for (int d = 0; d < 3; ++d) p[d] = uniform(rng, lo[d], hi[d]);
    const Eigen::Vector3f r(gaussian(rng), gaussian(rng), gaussian(rng));
    const Eigen::Vector3f dir = r.squaredNorm() > 1e-12f ? Eigen::Vector3f(r.normalized()) : Eigen::Vector3f::UnitY();
    c.positions.push_back(p);
    c.orientations.push_back(dir);
    c.normals.push_back(dir.unitOrthogonal());
    c.confidence.push_back(0.5f);
    c.labels.push_back(2);
    res.scan.truthIndex.push_back(-1);
  }
}

// Scale lines at L/3 on the visible side (see the header).
BraidScaleLines figure8ScaleLines(const Axis& ax, const Figure8BraidOptions& o, const Eigen::Vector3f& view) {
  const float u0 = ax.L / 3.f, w = ax.w(u0);
  const float period = o.periodMm + (o.periodEndMm - o.periodMm) * u0 / ax.L;
  Eigen::Vector3f P, N;
  double ph;
  ax.at(u0, P, N, ph);
  const float halfW = (o.halfWidthMm + o.tubeRadiusMm) * w, halfT = (o.depthMm + o.tubeRadiusMm) * w;
  BraidScaleLines l;
  l.x = {P - halfW * ax.b, P + halfW * ax.b};
  const Eigen::Vector3f rim = P + 0.9f * halfW * ax.b - 1.5f * view;
  l.z = {rim + halfT * N, o.visibleThicknessLine ? rim : Eigen::Vector3f(rim - halfT * N)};
  const float u1 = std::max(0.f, u0 - 0.5f * period), u2 = std::min(ax.L, u0 + 0.5f * period);
  Eigen::Vector3f P1, P2, N1, N2;
  ax.at(u1, P1, N1, ph);
  ax.at(u2, P2, N2, ph);
  const Eigen::Vector3f ya = P1 + o.depthMm * w * N1, yb = P2 + o.depthMm * w * N2;
  const float arc = u2 - u1, chord = (yb - ya).norm();
  const Eigen::Vector3f mid = 0.5f * (ya + yb), dir = (yb - ya) / std::max(chord, 1e-3f);
  l.y = {mid - 0.5f * arc * dir, mid + 0.5f * arc * dir};
  return l;
}

}  // namespace

BraidSynthResult synthesizeFigure8Braid(const HeadModel& head, const Figure8BraidOptions& o, Progress& progress) {
  checkOptions(o);
  progress.report(0.0, "figure-eight braid");
  const Axis ax = buildAxis(head, o);
  BraidSynthResult res;
  res.truth.type = braidTypeName(BraidType::ThreeStrand);
  res.period = o.periodMm;
  BraidCurves curves;
  const int samples = int(std::ceil(ax.L)) + 1;
  for (int i = 0; i < 3; ++i) {
    Centerline c;
    std::vector<float> r;
    for (int k = 0; k < samples; ++k) {
      const float u = std::min(ax.L, float(k));
      c.push_back(strandPoint(ax, o, i, u));
      r.push_back(o.tubeRadiusMm * ax.w(u));
    }
    curves.centerlines.push_back(std::move(c));
    curves.radius.push_back(std::move(r));
  }
  res.truth.braids.push_back(std::move(curves));

  progress.report(0.1, "fibres");
  const std::size_t nStrandFibres = std::size_t(3 * o.fibresPerStrand);
  const std::size_t nFibres = nStrandFibres + std::size_t(o.looseFibres);
  std::vector<Fibre> scanFibres(nFibres), outFibres(nFibres);
  tbb::parallel_for(std::size_t(0), nFibres, [&](std::size_t f) {
    Rng rng = itemRng(o.seed ^ 0xF1B4Eull, f);
    if (f < nStrandFibres) {
      const float rho = std::sqrt(uniform01(rng)), theta = uniform(rng, 0.f, float(kTwoPi));
      const int i = int(f) / o.fibresPerStrand;
      scanFibres[f] = strandFibre(ax, o, i, rho, theta, kFibreStep);
      outFibres[f] = strandFibre(ax, o, i, rho, theta, 1.f);
    } else {
      Rng r2 = rng;
      scanFibres[f] = looseFibre(ax, o, rng, kFibreStep);
      outFibres[f] = looseFibre(ax, o, r2, 1.f);
    }
    addTangents(scanFibres[f]);
  });
  for (std::size_t f = 0; f < nFibres; ++f) {
    if (outFibres[f].p.size() < 2) continue;
    res.hair.addStrand(outFibres[f].p);
    res.strandBraid.push_back(0);
    res.strandTube.push_back(f < nStrandFibres ? int(f) / o.fibresPerStrand : -1);
  }
  progress.checkCancelled();

  progress.report(0.5, "one-sided depth scan");
  const Eigen::Vector3f view = head.transform.applyToDirection(Eigen::Vector3f::UnitZ()).normalized();
  const Eigen::Vector3f up = head.transform.applyToDirection(Eigen::Vector3f::UnitY()).normalized();
  depthScan(scanFibres, ax, o, view, up, res);
  res.hairCloud = res.scan.cloud;
  res.scaleLines = figure8ScaleLines(ax, o, view);
  progress.report(1.0, "done");
  return res;
}

}  // namespace hairdig
