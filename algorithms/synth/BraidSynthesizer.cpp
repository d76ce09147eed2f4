#include "algorithms/synth/BraidSynthesizer.h"

#include "algorithms/braid/BraidPatch.h"
#include "algorithms/braid/BraidTubes.h"
#include "algorithms/common/Random.h"
#include "algorithms/common/ScalpSampler.h"
#include "algorithms/scene/DefaultHead.h"
#include "model/Error.h"

#include <Eigen/Geometry>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <numeric>

namespace hairdig {

VirtualScanOptions BraidSynthOptions::defaultBraidScanOptions() {
  VirtualScanOptions o;
  o.positionNoiseMm = 1.5f;
  o.orientationNoiseDeg = 8.f;
  o.outlierFraction = 0.f;
  o.holeFraction = 0.03f;
  o.holeRadiusMm = 6.f;
  o.pointSpacingMm = 1.5f;
  return o;
}

namespace {

constexpr float kSpineStep = 0.5f;   // mm

struct BodySdf {
  const HeadModel& head;
  float operator()(const Eigen::Vector3f& w) const {
    return defaultHeadSdf(head.transform.applyInverse(w)) * head.transform.scale;
  }
  Eigen::Vector3f normal(const Eigen::Vector3f& w) const {
    return head.transform.applyToDirection(defaultHeadSdfNormal(head.transform.applyInverse(w))).normalized();
  }
};

// Pushes p out of the body until its signed distance is >= clearance.
Eigen::Vector3f pushOut(const BodySdf& sdf, Eigen::Vector3f p, float clearance) {
  for (int it = 0; it < 4; ++it) {
    const float s = sdf(p);
    if (s >= clearance) break;
    p += (clearance - s) * sdf.normal(p);
  }
  return p;
}

struct Spine {
  std::vector<Eigen::Vector3f> p, t, n, b;   // every kSpineStep mm of arc length
};

// Braid spine: see the header comment. halfThickness(u) is the clearance the braid needs.
Spine buildSpine(const BodySdf& sdf, const Eigen::Vector3f& anchor, const Eigen::Vector3f& dir0, float length,
                 float bend, float twist, const std::function<float(float)>& halfThickness) {
  const int m = int(std::ceil(length / kSpineStep)) + 1;
  Spine s;
  s.p.resize(std::size_t(m));
  const Eigen::Vector3f bendAxis(0.f, 0.f, -1.f);
  s.p[0] = pushOut(sdf, anchor, halfThickness(0.f));
  for (int k = 1; k < m; ++k) {
    const float u = float(k) * length / float(m - 1);
    const Eigen::Vector3f d = Eigen::AngleAxisf(bend * u / length, bendAxis) * dir0;
    s.p[k] = pushOut(sdf, s.p[k - 1] + d * (length / float(m - 1)), halfThickness(u));
  }
  // Light smoothing of the pushed polyline (keeps the ends).
  for (int pass = 0; pass < 20; ++pass) {
    std::vector<Eigen::Vector3f> q = s.p;
    for (int k = 1; k + 1 < m; ++k) q[k] = 0.25f * s.p[k - 1] + 0.5f * s.p[k] + 0.25f * s.p[k + 1];
    for (int k = 1; k + 1 < m; ++k) {
      const float u = float(k) * length / float(m - 1);
      q[k] = pushOut(sdf, q[k], halfThickness(u));
    }
    s.p = std::move(q);
  }
  s.t = polylineTangents(s.p);
  s.n.resize(s.p.size());
  s.b.resize(s.p.size());
  for (int k = 0; k < m; ++k) {
    const float u = float(k) * length / float(m - 1);
    const Eigen::Vector3f& t = s.t[k];
    Eigen::Vector3f away = sdf.normal(s.p[k]);
    Eigen::Vector3f n = (away - t * t.dot(away));
    if (n.squaredNorm() < 1e-6f) n = Eigen::Vector3f(0, 0, -1) - t * t.z() * -1.f;
    n.normalize();
    const Eigen::AngleAxisf tw(twist * u / length, t);
    n = tw * n;
    s.n[k] = n;
    s.b[k] = t.cross(n).normalized();
  }
  return s;
}

void checkBraidSynthOptions(const BraidSynthOptions& o) {
  if (o.type == BraidType::Custom) throw InputError("synth braid: --type must be a built-in braid type");
  if (!(o.lengthMm > 10.f && o.lengthMm < 2000.f)) throw InputError("synth braid: --length must be in (10, 2000) mm");
  if (!(o.widthTaper >= 0.f && o.widthTaper <= 0.9f)) throw InputError("synth braid: --width-taper must be in [0, 0.9]");
  if (o.braids != 1 && o.braids != 2) throw InputError("synth braid: --braids must be 1 or 2");
  if (!(o.sizeScale > 0.1f && o.sizeScale < 10.f)) throw InputError("synth braid: --size must be in (0.1, 10)");
  if (o.hairStrands < 10) throw InputError("synth braid: needs at least 10 hair strands");
  if (!std::isfinite(o.bend) || !std::isfinite(o.twist) || std::abs(o.bend) > 3.f || std::abs(o.twist) > 12.f)
    throw InputError("synth braid: --bend must be in [-3, 3] rad, --twist in [-12, 12] rad");
  if (!(o.hairStepMm > 0.2f)) throw InputError("synth braid: hair step must be > 0.2 mm");
}

// The braid model scaled by sizeScale, its unit patch and the width taper along the braid.
struct BraidShape {
  BraidModelOptions model;
  BraidPatch unit;
  float r0 = 0, halfThick0 = 0, L = 0, widthTaper = 0;
  float taper(float u) const { return 1.f - widthTaper * std::clamp(u / L, 0.f, 1.f); }
};

BraidShape braidShape(const BraidSynthOptions& o) {
  BraidShape b;
  b.model = defaultBraidModel(o.type);
  b.model.a *= o.sizeScale;
  b.model.b *= o.sizeScale;
  b.model.period *= o.sizeScale;
  b.unit = buildBraidPatch(b.model, false);
  b.r0 = b.unit.tubeRadius;
  b.halfThick0 = 0.5f * b.unit.scale.z();
  b.L = o.lengthMm;
  b.widthTaper = o.widthTaper;
  return b;
}

// The spine of braid bi: anchored behind the head (centre back, or left and right of it for two
// braids), out of the back of the head, hanging down and slightly back.
Spine braidSpine(const HeadModel& head, const BodySdf& sdf, int bi, const BraidShape& b, const BraidSynthOptions& o) {
  const float side = o.braids == 1 ? 0.f : (bi == 0 ? -1.f : 1.f);
  Eigen::Vector3f anchorLocal(35.f * side, -30.f, -60.f);
  // Move the anchor out along -z until it clears the back of the head.
  while (defaultHeadSdf(anchorLocal) < b.halfThick0 + 1.f && anchorLocal.z() > -300.f) anchorLocal.z() -= 0.5f;
  const Eigen::Vector3f anchor = head.transform.apply(anchorLocal);
  const Eigen::Vector3f dir0 = head.transform.applyToDirection(Eigen::Vector3f(0.12f * side, -1.f, 0.12f).normalized());
  const float bendSigned = o.braids == 2 ? o.bend * side : o.bend;
  return buildSpine(sdf, anchor, dir0, b.L, bendSigned, o.twist,
                    [&](float u) { return b.halfThick0 * b.taper(u) + 0.5f; });
}

// The true centerlines and radii of one braid: the model's strands (1 mm steps) in the spine's
// frame, tapered.
BraidCurves braidCenterlines(const Spine& sp, const BraidShape& b) {
  const int n = b.model.strands;
  const int samples = int(std::ceil(b.L)) + 1;   // 1 mm steps
  BraidCurves curves;
  for (int i = 0; i < n; ++i) {
    Centerline c;
    std::vector<float> r;
    for (int k = 0; k < samples; ++k) {
      const float u = std::min(b.L, float(k));
      const double t = 2.0 * std::numbers::pi * double(u) / double(b.model.period);
      const Eigen::Vector3f m = braidModelPoint(b.model, i, t);
      const float fu = b.taper(u);
      const float fk = u / kSpineStep;
      const int k0 = std::min(int(fk), int(sp.p.size()) - 2);
      const float w = std::clamp(fk - float(k0), 0.f, 1.f);
      const Eigen::Vector3f P = (1 - w) * sp.p[k0] + w * sp.p[k0 + 1];
      const Eigen::Vector3f B = ((1 - w) * sp.b[k0] + w * sp.b[k0 + 1]).normalized();
      const Eigen::Vector3f N = ((1 - w) * sp.n[k0] + w * sp.n[k0 + 1]).normalized();
      c.push_back(P + fu * (m.x() * B + m.z() * N));
      r.push_back(b.r0 * fu);
    }
    curves.centerlines.push_back(std::move(c));
    curves.radius.push_back(std::move(r));
  }
  return curves;
}

// Scale lines at one third of braid 0: width across (B), one period along (T), thickness (N).
BraidScaleLines scaleLinesAtThird(const Spine& sp, const BraidShape& b) {
  BraidScaleLines lines;
  const float L = b.L, period = b.model.period;
  const float u0 = std::min(L / 3.f, L - 0.5f * period);
  const float u1 = std::max(0.f, u0 - 0.5f * period), u2 = std::min(L, u0 + 0.5f * period);
  const auto at = [&](float u) { return std::min(int(sp.p.size()) - 1, int(std::lround(u / kSpineStep))); };
  const int k0 = at(u0);
  const float f = b.taper(u0);
  const float halfW = 0.5f * b.unit.scale.x() * f, halfT = 0.5f * b.unit.scale.z() * f;
  lines.x = {sp.p[k0] - halfW * sp.b[k0], sp.p[k0] + halfW * sp.b[k0]};
  lines.z = {sp.p[k0] + halfT * sp.n[k0], sp.p[k0] - halfT * sp.n[k0]};
  const Eigen::Vector3f ya = sp.p[at(u1)] + 0.6f * halfT * sp.n[at(u1)], yb = sp.p[at(u2)] + 0.6f * halfT * sp.n[at(u2)];
  // The chord of a bent spine is shorter than the period; stretch it to the arc length.
  const float arc = u2 - u1, chord = (yb - ya).norm();
  const Eigen::Vector3f mid = 0.5f * (ya + yb), dir = (yb - ya) / std::max(chord, 1e-3f);
  lines.y = {mid - 0.5f * arc * dir, mid + 0.5f * arc * dir};
  return lines;
}

// Every root's braid (by the side of the head) and tube (roots and tubes both ordered across the
// braid, so neighbouring roots go to neighbouring tubes): res.strandBraid, res.strandTube.
void assignRootsToTubes(const HeadModel& head, const std::vector<ScalpSample>& roots, const std::vector<Spine>& spines,
                        int n, const BraidSynthOptions& o, BraidSynthResult& res) {
  std::vector<std::vector<std::size_t>> perBraid(std::size_t(o.braids));
  for (std::size_t s = 0; s < roots.size(); ++s) {
    const float x = head.transform.applyInverse(roots[s].position).x();
    perBraid[o.braids == 1 || x < 0.f ? 0 : 1].push_back(s);
  }
  res.strandBraid.assign(roots.size(), 0);
  res.strandTube.assign(roots.size(), 0);
  for (int bi = 0; bi < o.braids; ++bi) {
    auto& ids = perBraid[std::size_t(bi)];
    std::sort(ids.begin(), ids.end(), [&](std::size_t a, std::size_t b) {
      const float xa = roots[a].position.dot(spines[bi].b[0]), xb = roots[b].position.dot(spines[bi].b[0]);
      return xa != xb ? xa < xb : a < b;
    });
    std::vector<int> tubes(static_cast<std::size_t>(n));
    std::iota(tubes.begin(), tubes.end(), 0);
    const auto& lines = res.truth.braids[std::size_t(bi)].centerlines;
    std::sort(tubes.begin(), tubes.end(), [&](int a, int b) {
      return lines[a][0].dot(spines[bi].b[0]) < lines[b][0].dot(spines[bi].b[0]);
    });
    for (std::size_t q = 0; q < ids.size(); ++q) {
      res.strandBraid[ids[q]] = bi;
      res.strandTube[ids[q]] = tubes[std::min<std::size_t>(std::size_t(n) - 1, q * std::size_t(n) / ids.size())];
    }
  }
}

// One hair strand: from its root over the scalp (lifted by scalpLiftMm) to a point 20 mm before
// its tube's entry, into the tube at a random offset, then along the tube; repeated points dropped.
std::vector<Eigen::Vector3f> hairStrand(std::size_t s, const ScalpSample& root, const BraidSynthResult& res,
                                        const std::vector<std::vector<TubeFrames>>& frames, const BodySdf& sdf,
                                        const BraidSynthOptions& o) {
  Rng rng = itemRng(o.seed ^ 0xB4A1D5ull, s);
  const int bi = res.strandBraid[s], ti = res.strandTube[s];
  const Centerline& c = res.truth.braids[std::size_t(bi)].centerlines[std::size_t(ti)];
  const std::vector<float>& rad = res.truth.braids[std::size_t(bi)].radius[std::size_t(ti)];
  const TubeFrames& fr = frames[std::size_t(bi)][std::size_t(ti)];
  const float rho = uniform01(rng) < 0.45f ? uniform(rng, 0.8f, 0.93f) : 0.9f * std::sqrt(uniform01(rng));
  const float theta = uniform(rng, 0.f, float(2.0 * std::numbers::pi));
  const auto inTube = [&](std::size_t k) {
    return Eigen::Vector3f(c[k] + rad[k] * rho * (std::cos(theta) * fr.normal[k] + std::sin(theta) * fr.binormal[k]));
  };
  const float lift = o.scalpLiftMm + uniform(rng, 0.f, 3.f);
  std::vector<Eigen::Vector3f> pts;
  Eigen::Vector3f p = pushOut(sdf, root.position, 0.2f);
  pts.push_back(p);
  Eigen::Vector3f dir = root.normal.normalized();
  const Eigen::Vector3f entry = inTube(0);
  const Eigen::Vector3f pre = pushOut(sdf, entry - 20.f * fr.tangent[0], o.scalpLiftMm + 1.f);
  const float step = o.hairStepMm;
  bool reached = false, nearEntry = false;
  for (int it = 0; it < 600; ++it) {
    if (!nearEntry && ((p - pre).norm() < 8.f || (p - entry).norm() < 25.f)) nearEntry = true;
    const Eigen::Vector3f goal = nearEntry ? entry : pre;
    const Eigen::Vector3f toGoal = goal - p;
    const float dist = toGoal.norm();
    if (nearEntry && dist <= step) {
      reached = true;
      break;
    }
    dir = (0.6f * dir + 0.4f * toGoal / std::max(dist, 1e-6f)).normalized();
    const float ramp = std::min(1.f, float(pts.size()) * step / 10.f);
    Eigen::Vector3f q = pushOut(sdf, p + step * dir, 0.2f + ramp * lift);
    if (nearEntry && (q - entry).norm() > dist) q = p + step * toGoal / dist;
    dir = (q - p).normalized();
    p = q;
    pts.push_back(p);
  }
  if (!reached) {
    // Guarantee continuity into the braid: a straight bridge to the entry.
    const float d = (entry - p).norm();
    const int steps = int(std::ceil(d / step));
    for (int k = 1; k < steps; ++k) pts.push_back(p + (entry - p) * (float(k) / float(steps)));
  }
  for (std::size_t k = 0; k < c.size(); k += std::max<std::size_t>(1, std::size_t(std::lround(step)))) pts.push_back(inTube(k));
  if ((pts.back() - inTube(c.size() - 1)).norm() > 1e-4f) pts.push_back(inTube(c.size() - 1));
  std::vector<Eigen::Vector3f> clean;
  for (const auto& q : pts)
    if (clean.empty() || (q - clean.back()).norm() > 1e-3f) clean.push_back(q);
  return clean;
}

}  // namespace

BraidSynthResult synthesizeBraid(const HeadModel& head, const BraidSynthOptions& o, Progress& progress) {
  checkBraidSynthOptions(o);
  progress.report(0.0, "braid centerlines");
  const BraidShape shape = braidShape(o);
  const BodySdf sdf{head};
  BraidSynthResult res;
  res.period = shape.model.period;
  res.truth.type = braidTypeName(o.type);
  std::vector<Spine> spines;
  for (int bi = 0; bi < o.braids; ++bi) {
    spines.push_back(braidSpine(head, sdf, bi, shape, o));
    res.truth.braids.push_back(braidCenterlines(spines.back(), shape));
  }
  progress.checkCancelled();
  res.scaleLines = scaleLinesAtThird(spines[0], shape);

  progress.report(0.1, "hair strands");
  const std::vector<ScalpSample> roots = sampleScalp(head, o.hairStrands, o.seed);
  assignRootsToTubes(head, roots, spines, shape.model.strands, o, res);
  // Frames of every tube (braid-major).
  std::vector<std::vector<TubeFrames>> frames(std::size_t(o.braids));
  for (int bi = 0; bi < o.braids; ++bi)
    for (const auto& c : res.truth.braids[std::size_t(bi)].centerlines) frames[std::size_t(bi)].push_back(parallelTransportFrames(c));
  std::vector<std::vector<Eigen::Vector3f>> strands(roots.size());
  tbb::parallel_for(std::size_t(0), roots.size(),
                    [&](std::size_t s) { strands[s] = hairStrand(s, roots[s], res, frames, sdf, o); });
  for (const auto& s : strands) res.hair.addStrand(s);
  progress.checkCancelled();

  if (!o.runScan) {
    progress.report(1.0, "done");
    return res;
  }
  progress.report(0.3, "virtual scan");
  SubProgress sub(progress, 0.3, 1.0, "virtual scan");
  VirtualScanOptions so = o.scan;
  so.seed = o.seed;
  res.scan = synthesizeScan(res.hair, head, so, sub);
  std::vector<std::size_t> hairIdx;
  for (std::size_t i = 0; i < res.scan.cloud.size(); ++i)
    if (res.scan.cloud.labels.empty() || res.scan.cloud.labels[i] == 0) hairIdx.push_back(i);
  res.hairCloud = res.scan.cloud.subset(hairIdx);
  progress.report(1.0, "done");
  return res;
}

}  // namespace hairdig
