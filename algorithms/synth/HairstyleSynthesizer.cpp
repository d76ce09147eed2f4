#include "algorithms/synth/HairstyleSynthesizer.h"

#include "algorithms/common/MeshDistance.h"
#include "algorithms/scene/DefaultHead.h"
#include "algorithms/scene/HeadNarrowBandGrid.h"
#include "algorithms/synth/CurlModel.h"
#include "algorithms/synth/SynthPresets.h"
#include "algorithms/common/Random.h"
#include "algorithms/common/ScalpSampler.h"
#include "model/Error.h"

#include <Eigen/Geometry>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <deque>
#include <limits>
#include <memory>
#include <mutex>

namespace hairdig {

namespace {

using V3 = Eigen::Vector3f;
constexpr float kPi = 3.14159265358979f;

float clamp01(float x) { return x < 0.f ? 0.f : (x > 1.f ? 1.f : x); }
float smoothstep(float a, float b, float x) {
  const float t = clamp01((x - a) / (b - a));
  return t * t * (3.f - 2.f * t);
}
V3 safeNormalized(const V3& v, const V3& fallback) {
  const float n = v.norm();
  return n > 1e-8f ? V3(v / n) : fallback;
}

// ---- presets ------------------------------------------------------------------------------------
// The presets are data (resources/synth/presets.json, see SynthPresets.h).
using Kind = HairShape;
using Preset = HairstylePreset;

Preset resolvePreset(const HairstyleSynthOptions& o) {
  const auto& table = builtInHairstylePresets();
  auto it = std::find_if(table.begin(), table.end(), [&](const Preset& e) { return o.preset == e.name; });
  if (it == table.end()) {
    std::string names;
    for (const auto& e : table) names += (names.empty() ? "" : ", ") + e.name;
    throwInputError("--preset", "unknown hairstyle preset '" + o.preset + "' (valid: " + names + ")");
  }
  Preset p = *it;
  p.length = o.length.value_or(p.length);
  p.lengthVariation = o.lengthVariation.value_or(p.lengthVariation);
  p.waveAmplitude = o.waveAmplitude.value_or(p.waveAmplitude);
  p.wavePeriod = o.wavePeriod.value_or(p.wavePeriod);
  p.curlRadius = o.curlRadius.value_or(p.curlRadius);
  p.curlPeriod = o.curlPeriod.value_or(p.curlPeriod);
  p.clumpStrength = clamp01(o.clumpStrength.value_or(p.clumpStrength));
  p.volume = o.volume.value_or(p.volume);
  p.bendLength = o.bendLength.value_or(p.bendLength);
  p.gravity = o.gravity.value_or(p.gravity);
  if (!(p.length > 0.f) || !std::isfinite(p.length)) throwInputError("--length", "strand length must be > 0 mm");
  if (!(p.wavePeriod > 0.f) || !(p.curlPeriod > 0.f)) throwInputError("--period", "wave and curl periods must be > 0 mm");
  if (!(p.bendLength > 0.f)) throwInputError("--bend-length", "bend length must be > 0 mm");
  if (p.volume < 0.f || p.lengthVariation < 0.f || p.waveAmplitude < 0.f || p.curlRadius < 0.f)
    throwInputError("--preset", "volume, length variation, wave amplitude and curl radius must be >= 0");
  if (!(o.curlWander >= 0.f) || !(o.curlWanderPeriod > 0.f) || !(o.curlVariation >= 0.f && o.curlVariation <= 0.9f))
    throwInputError("--style", "curl_wander_mm must be >= 0, curl_wander_period_mm > 0 and curl_variation in [0, 0.9]");
  return p;
}

// ---- growth -------------------------------------------------------------------------------------
struct Wisp {
  V3 root, normal;        // local frame
  float lengthFactor = 1;  // per-wisp length factor
  float phase = 0;         // wave / curl phase (rad)
  float amplitude = 1;     // wave / curl amplitude factor
  bool bangs = false;      // bob-bangs: this wisp belongs to the bangs
  WanderingCurlWisp curl;  // the wandering-axis curl's draws (curlWander > 0 only)
};

struct Context {
  const HeadNarrowBandGrid* grid;
  Preset preset;
  HairstyleSynthOptions options;
  float unit;  // local mm per world mm (1 / scale)
  V3 gravity;  // local
  V3 band;     // ponytail band (local)
  V3 tailAxis;
  std::vector<V3> tail;        // ponytail tail centre line, 1 mm steps
  std::vector<V3> tailN, tailB;
};

V3 tangential(const V3& v, const V3& n) { return v - v.dot(n) * n; }

// Combed direction for a wisp rooted at r (local frame).
V3 combDirection(const Context& ctx, const Wisp& w) {
  const V3& r = w.root;
  const HairstyleSynthOptions& o = ctx.options;
  const float side = r.x() / (std::abs(r.x()) + 6.f);
  // Bangs (bob-bangs) and fringes (fringeSweep / fringeSplay, any preset): forward and down, sideways
  // by the sweep plus the splay away from the face's centre line.
  if (w.bangs) {
    float sweep = o.fringeSweep ? *o.fringeSweep : (o.fringeSplay ? 0.f : 0.25f * side);
    if (o.fringeSplay) sweep += *o.fringeSplay * side;
    return V3(sweep, -0.5f, 1.f).normalized();
  }
  // Combed away from the parting line x = partingX, partingStrength strongly.
  float lateral = side;
  if (o.partingX || o.partingStrength) {
    const float dx = r.x() - o.partingX.value_or(0.f);
    lateral = o.partingStrength.value_or(1.f) * dx / (std::abs(dx) + 6.f);
  }
  const float front = smoothstep(-40.f, 40.f, r.z());
  switch (ctx.preset.shape) {
    case Kind::StraightShort:
      return V3(0.35f * lateral, -0.3f, -0.9f).normalized();
    case Kind::Bob:
    case Kind::BobBangs:
      return V3(0.6f * lateral, -0.8f, -0.35f * front).normalized();
    default:
      return V3(lateral * (0.1f + 0.9f * front), -0.6f, -0.7f * front).normalized();
  }
}

constexpr float kFringeCombMm = 150.f;

// Grows the raw polyline (about 1 mm steps) of one strand with total length `length` (local mm).
std::vector<V3> growStrand(const Context& ctx, const Wisp& w, const V3& root, const V3& normal, float length,
                           float offset, Rng& rng) {
  const Preset& pr = ctx.preset;
  const HeadNarrowBandGrid& g = *ctx.grid;
  const float step = std::clamp(length / 300.f, 0.4f, 1.5f);
  const V3 comb = combDirection(ctx, w);
  std::vector<V3> pts;
  pts.reserve(std::size_t(length / step) + 64);
  pts.push_back(root);
  V3 p = root;
  V3 n0 = normal;
  V3 d = safeNormalized(pr.rootLift * n0 + tangential(comb, n0), n0);
  float s = 0.f;
  const bool pony = pr.shape == Kind::Ponytail;
  const float bandR = ctx.options.bandRadius * ctx.unit;
  const float cutJitter = gaussian(rng, 2.f) * ctx.unit;
  const float maxSteps = (pony ? length + 800.f : length) / step + 16.f;
  for (int it = 0; it < int(maxSteps); ++it) {
    V3 gn;
    const float sd = g.sample(p, &gn);
    V3 desired;
    if (pony) {
      desired = safeNormalized(ctx.band - p, ctx.gravity);
    } else {
      // A side-swept fringe gives way to gravity past the forehead (kFringeCombMm), so it falls at
      // the side instead of standing out sideways.
      const bool fringe = w.bangs && pr.shape != Kind::BobBangs;
      const float fade = std::exp(-s / (fringe ? std::min(pr.combLength, kFringeCombMm) : pr.combLength));
      const V3 c = sd < 25.f ? safeNormalized(tangential(comb, gn), comb) : comb;
      desired = safeNormalized(c * fade + ctx.gravity * (fringe ? std::max(pr.gravity, 0.45f) : pr.gravity), ctx.gravity);
    }
    const float beta = std::min(1.f, step / pr.bendLength);
    d = safeNormalized(d + beta * (desired - d), d);
    V3 q = p + step * d;
    const float target = std::min(offset, 0.7f * (s + step) + 0.05f);
    V3 gq;
    const float sq = g.sample(q, &gq);
    if (sq < target) q += (target - sq) * gq;
    const float seg = (q - p).norm();
    if (seg <= 1e-6f) break;
    d = (q - p) / seg;
    p = q;
    s += seg;
    pts.push_back(p);
    if (pony) {
      if ((p - ctx.band).norm() < bandR || s > length + 700.f) break;
      continue;
    }
    if (s >= length) break;
    // Bangs and fringes are cut above the eyes where they fall in front of the forehead; the bob
    // at the jaw line.
    if (w.bangs && p.y() < ctx.options.bangsCutHeight * ctx.unit + cutJitter && p.z() > 40.f) break;
    // The bob's cut: bob-bangs spares its bangs, a bob cuts a fringe too where it reaches the side.
    if (((pr.shape == Kind::BobBangs && !w.bangs) || pr.shape == Kind::Bob) &&
        p.y() < ctx.options.bobCutHeight * ctx.unit - 0.2f * std::max(0.f, p.z()) + cutJitter)
      break;
  }
  if (pony) {
    // Gather into the band: keep the offset across the tail axis, bounded by the band radius.
    V3 o = p - ctx.band;
    o -= o.dot(ctx.tailAxis) * ctx.tailAxis;
    const float r = o.norm();
    const float rmax = 0.9f * bandR;
    if (r > rmax) o *= rmax / r;
    const float o1 = o.dot(ctx.tailN.front()), o2 = o.dot(ctx.tailB.front());
    const float tailLen = std::min(length, float(ctx.tail.size() - 1));
    for (int t = 0; t <= int(tailLen); ++t) {
      const float fan = 1.f + 1.5f * float(t) / std::max(1.f, tailLen);
      pts.push_back(ctx.tail[t] + fan * (o1 * ctx.tailN[t] + o2 * ctx.tailB[t]));
    }
  }
  if (pts.size() < 2) pts.push_back(root + 0.5f * normal);
  return pts;
}

std::vector<float> arcLengths(const std::vector<V3>& p) {
  std::vector<float> s(p.size(), 0.f);
  for (std::size_t k = 1; k < p.size(); ++k) s[k] = s[k - 1] + (p[k] - p[k - 1]).norm();
  return s;
}

// A guide strand resampled to n points, with its wisp frame (N sideways in the hair sheet,
// B away from the head) at every point.
struct Guide {
  std::vector<V3> pts, N, B;
  float length = 0;
};

void computeFrames(Guide& g, const V3& centre) {
  const std::size_t n = g.pts.size();
  g.N.resize(n);
  g.B.resize(n);
  V3 prevB = V3::UnitY();
  for (std::size_t k = 0; k < n; ++k) {
    const V3 t = safeNormalized(g.pts[std::min(k + 1, n - 1)] - g.pts[k > 0 ? k - 1 : 0], V3::UnitY());
    const V3 r = safeNormalized(g.pts[k] - centre, V3::UnitZ());
    V3 b = r - r.dot(t) * t;
    b = b.norm() > 0.15f ? V3(b.normalized()) : V3((prevB - prevB.dot(t) * t).normalized());
    g.B[k] = b;
    g.N[k] = t.cross(b).normalized();
    prevB = b;
  }
}

void sampleGuide(const Guide& g, float u, V3& p, V3& N, V3& B) {
  const float x = std::clamp(u, 0.f, 1.f) * float(g.pts.size() - 1);
  const std::size_t k = std::min(std::size_t(x), g.pts.size() - 2);
  const float t = x - float(k);
  p = (1 - t) * g.pts[k] + t * g.pts[k + 1];
  N = safeNormalized((1 - t) * g.N[k] + t * g.N[k + 1], g.N[k]);
  B = safeNormalized((1 - t) * g.B[k] + t * g.B[k + 1], g.B[k]);
}

void projectOut(const Context& ctx, std::vector<V3>& pts, float offset) {
  const std::vector<float> s = arcLengths(pts);
  for (std::size_t k = 1; k < pts.size(); ++k) {
    const float target = std::min(offset, 0.7f * s[k] + 0.05f);
    V3 gq;
    const float sd = ctx.grid->sample(pts[k], &gq);
    if (sd < target) pts[k] += (target - sd) * gq;
  }
}

void smooth(std::vector<V3>& pts, float weight) {
  if (pts.size() < 3) return;
  std::vector<V3> src = pts;
  for (std::size_t k = 1; k + 1 < pts.size(); ++k)
    pts[k] = (1 - weight) * src[k] + 0.5f * weight * (src[k - 1] + src[k + 1]);
}

// Full shape of one strand: growth, clumping toward its wisp's guide, wave / curl, jitter, then
// smoothing with collision projection and arc-length resampling to n points.
std::vector<V3> shapeStrand(const Context& ctx, const Wisp& w, const Guide* guide, const V3& root,
                            const V3& normal, std::uint64_t itemSeed, std::uint64_t item, std::size_t n) {
  const Preset& pr = ctx.preset;
  Rng rng = itemRng(itemSeed, item);
  const float length = pr.length * ctx.unit * w.lengthFactor * std::max(0.5f, 1.f + gaussian(rng, 0.03f));
  const float lift = pr.volume * ctx.unit * uniform01(rng);
  const float margin = ctx.options.margin * ctx.unit;
  const std::vector<V3> raw = growStrand(ctx, w, root, normal, length, margin + lift, rng);
  std::vector<V3> pts = resamplePolyline(raw, n);
  std::vector<float> s = arcLengths(pts);
  const float total = std::max(s.back(), 1e-3f);
  const float jitterAmp = ctx.options.jitter * ctx.unit;
  const float l1 = uniform(rng, 60.f, 140.f), l2 = uniform(rng, 60.f, 140.f);
  const float p1 = uniform(rng, 0.f, 2 * kPi), p2 = uniform(rng, 0.f, 2 * kPi);
  const float phase = w.phase + gaussian(rng, 0.25f);
  const float ampJ = std::max(0.3f, 1.f + gaussian(rng, 0.1f));
  if (guide) {
    // Clumping pull per point; where pulling toward the wisp would go through the head or body
    // (a wisp may pass a shoulder on the other side) it is halved until the point stays outside,
    // then slope-limited along the strand so the reduced pull does not make kinks.
    std::vector<float> pull(n, 0.f);
    std::vector<V3> gps(n), Ns(n), Bs(n);
    for (std::size_t k = 1; k < n; ++k) {
      sampleGuide(*guide, s[k] / total, gps[k], Ns[k], Bs[k]);
      float c = pr.clumpStrength * std::pow(s[k] / total, 0.8f);
      for (int t = 0; t < 6 && ctx.grid->sample(pts[k] + c * (gps[k] - pts[k])) < margin; ++t) c *= 0.5f;
      pull[k] = c;
    }
    const float slope = 0.03f;
    std::vector<Eigen::Vector2f> wander;
    if (pr.curlRadius > 0.f && ctx.options.curlWander > 0.f) {
      const HairstyleSynthOptions& o = ctx.options;
      wander = wanderingCurlOffsets(s, {pr.curlRadius, pr.curlPeriod, o.curlWander, o.curlWanderPeriod, o.curlVariation},
                                    w.curl, phase, w.amplitude * ampJ, ctx.unit);
    }
    for (std::size_t k = 1; k < n; ++k) pull[k] = std::min(pull[k], pull[k - 1] + slope);
    for (std::size_t k = n - 1; k-- > 1;) pull[k] = std::min(pull[k], pull[k + 1] + slope);
    for (std::size_t k = 1; k < n; ++k) {
      const V3 pulled = pts[k] + pull[k] * (gps[k] - pts[k]);
      if (ctx.grid->sample(pulled) >= margin) pts[k] = pulled;
      const V3& N = Ns[k];
      const V3& B = Bs[k];
      const float ramp = smoothstep(0.f, 25.f * ctx.unit, s[k]);
      pts[k] += jitterAmp * ramp * (std::sin(2 * kPi * s[k] / l1 + p1) * N + std::sin(2 * kPi * s[k] / l2 + p2) * B);
      if (pr.waveAmplitude > 0.f) {
        const float a = pr.waveAmplitude * ctx.unit * w.amplitude * ampJ * smoothstep(0.f, 40.f * ctx.unit, s[k]);
        pts[k] += a * std::sin(2 * kPi * s[k] / (pr.wavePeriod * ctx.unit) + phase) * N;
      }
      if (pr.curlRadius > 0.f && !wander.empty()) {
        pts[k] += wander[k].x() * N + wander[k].y() * B;
      } else if (pr.curlRadius > 0.f) {
        const float a = pr.curlRadius * ctx.unit * w.amplitude * ampJ * smoothstep(0.f, 30.f * ctx.unit, s[k]);
        const float th = 2 * kPi * s[k] / (pr.curlPeriod * ctx.unit) + phase;
        pts[k] += a * (std::cos(th) * N + std::sin(th) * B);
      }
    }
  }
  const bool curled = pr.curlRadius > 0.f || pr.waveAmplitude > 0.f;
  const float offset = margin + 0.5f * lift;
  for (int it = 0; it < 3; ++it) {
    smooth(pts, curled ? 0.15f : 0.5f);
    projectOut(ctx, pts, offset);
  }
  pts = resamplePolyline(pts, n);
  projectOut(ctx, pts, margin);
  smooth(pts, curled ? 0.1f : 0.3f);
  projectOut(ctx, pts, margin);
  // A strand that still ends up inside (deep in a crease such as an armpit, where the field has
  // no gradient) is cut before that point and resampled, so no strand ever enters the body.
  for (int attempt = 0; attempt < 3; ++attempt) {
    std::size_t bad = 0;
    for (std::size_t k = 1; k < pts.size() && bad == 0; ++k)
      if (ctx.grid->sample(pts[k]) < 0.f) bad = k;
    if (bad == 0) break;
    if (bad < 2) {
      pts.assign(n, root);
      for (std::size_t k = 1; k < n; ++k) pts[k] = root + normal * (0.01f * float(k));
      break;
    }
    std::vector<V3> prefix(pts.begin(), pts.begin() + std::ptrdiff_t(bad));
    pts = resamplePolyline(prefix, n);
    projectOut(ctx, pts, margin);
  }
  pts[0] = root;
  return pts;
}

}  // namespace

std::vector<std::string> hairstylePresetNames() {
  std::vector<std::string> names;
  for (const auto& e : builtInHairstylePresets()) names.push_back(e.name);
  return names;
}

Eigen::Vector3f defaultPonytailBand(const HeadModel& head) {
  const MeshDistance md(head.mesh);
  float t = 0.f;
  const V3 origin(0.f, 30.f, -1000.f);
  if (md.intersectRay(origin, V3::UnitZ(), t)) return origin + V3(0.f, 0.f, t - 12.f);
  return V3(0.f, 30.f, -110.f);
}

Hairstyle synthesizeHairstyle(const HeadModel& head, const HairstyleSynthOptions& options, Progress& progress) {
  const Preset preset = resolvePreset(options);
  if (options.samplesPerStrand < 2) throwInputError("--samples", "samples per strand must be >= 2");
  if (!(options.margin >= 0.f) || !(options.bandRadius > 0.f))
    throwInputError("--margin", "margin must be >= 0 mm and the band radius > 0 mm");
  head.checkInvariants();
  if (!head.hasScalp()) throwInputError(head.name, "the head has no scalp region");
  const std::size_t n = options.samplesPerStrand;
  Hairstyle out;
  progress.report(0.0, "sampling the scalp");
  const std::vector<ScalpSample> roots = sampleScalp(head, options.strands, options.seed);
  if (options.strands == 0) return out;
  const std::size_t clumps =
      std::clamp<std::size_t>(options.clumps.value_or(std::max<std::size_t>(1, options.strands / 25)), 1, options.strands);
  const std::vector<ScalpSample> guideRoots = sampleScalp(head, clumps, splitmix64(options.seed ^ 0x6A1DEull));
  progress.checkCancelled();

  Context ctx;
  ctx.preset = preset;
  ctx.options = options;
  const float scale = head.transform.scale > 0.f ? head.transform.scale : 1.f;
  ctx.unit = 1.f / scale;
  ctx.gravity = (head.transform.rotation.conjugate() * V3(0.f, -1.f, 0.f)).normalized();
  progress.report(0.02, "building the collision field");
  // The band must cover the largest offset a strand keeps from the surface.
  const float maxOffset = (options.margin + preset.volume) * ctx.unit;
  const std::shared_ptr<const HeadNarrowBandGrid> gridPtr =
      cachedHeadNarrowBandGrid(head.mesh, 3.5f, std::max(10.f, maxOffset + 2.5f));
  const HeadNarrowBandGrid& grid = *gridPtr;
  ctx.grid = &grid;
  progress.checkCancelled();

  auto toLocal = [&](const ScalpSample& smp, V3& p, V3& nrm) {
    p = head.transform.applyInverse(smp.position);
    nrm = (head.transform.rotation.conjugate() * smp.normal).normalized();
  };

  if (preset.shape == Kind::Ponytail) {
    ctx.band = options.ponytailBand.value_or(defaultPonytailBand(head));
    ctx.tailAxis = V3(0.f, -0.5f, -1.f).normalized();
    // The tail centre line: leaves the band backwards, then falls under gravity, kept clear of
    // the neck and back (each strand is kept out of the body on its own afterwards).
    const float clear = grid.band - 1.f;
    const float maxLen = preset.length * ctx.unit * (1.f + 4.f * preset.lengthVariation) + 20.f;
    V3 p = ctx.band, d = ctx.tailAxis;
    ctx.tail.push_back(p);
    for (int t = 1; t <= int(maxLen); ++t) {
      d = safeNormalized(d + (1.f / 60.f) * (ctx.gravity - d), d);
      V3 q = p + d;
      V3 gq;
      const float sd = grid.sample(q, &gq);
      if (sd < clear) q += (clear - sd) * gq;
      q = p + safeNormalized(q - p, d);
      d = (q - p).normalized();
      p = q;
      ctx.tail.push_back(p);
    }
    // Parallel-transport frame along the tail.
    V3 N = safeNormalized(ctx.tailAxis.cross(V3::UnitX()), V3::UnitY());
    for (std::size_t k = 0; k < ctx.tail.size(); ++k) {
      const V3 t = safeNormalized(ctx.tail[std::min(k + 1, ctx.tail.size() - 1)] - ctx.tail[k > 0 ? k - 1 : 0], d);
      N = safeNormalized(N - N.dot(t) * t, t.unitOrthogonal());
      ctx.tailN.push_back(N);
      ctx.tailB.push_back(t.cross(N).normalized());
    }
  }

  // Wisps.
  std::vector<Wisp> wisps(clumps);
  for (std::size_t w = 0; w < clumps; ++w) {
    Rng rng = itemRng(splitmix64(options.seed ^ 0x5157ull), w);
    Wisp& wp = wisps[w];
    toLocal(guideRoots[w], wp.root, wp.normal);
    wp.lengthFactor = std::clamp(1.f + gaussian(rng, preset.lengthVariation), 0.5f, 1.6f);
    wp.phase = uniform(rng, 0.f, 2 * kPi);
    wp.amplitude = std::clamp(1.f + gaussian(rng, 0.2f), 0.5f, 1.5f);
    const bool fringe = (options.fringeSweep || options.fringeSplay) && preset.shape != Kind::Ponytail;
    wp.bangs = (preset.shape == Kind::BobBangs || fringe) && wp.root.z() > 30.f && wp.root.y() > 45.f &&
               std::abs(wp.root.x()) < 50.f;
    if (options.curlWander > 0.f) wp.curl = drawWanderingCurlWisp(itemRng(splitmix64(options.seed ^ 0xC0A1ull), w)());
    if (options.layering) wp.lengthFactor *= 1.f - std::clamp(*options.layering, 0.f, 0.9f) * smoothstep(-20.f, 100.f, wp.root.y());
  }
  const V3 centre(0.f, 0.f, -10.f);
  std::vector<Guide> guides(clumps);
  progress.report(0.05, "growing guide strands");
  tbb::parallel_for(std::size_t(0), clumps, [&](std::size_t w) {
    Guide& g = guides[w];
    g.pts = shapeStrand(ctx, wisps[w], nullptr, wisps[w].root, wisps[w].normal, splitmix64(options.seed ^ 0x9D1Eull), w, n);
    g.length = arcLengths(g.pts).back();
    computeFrames(g, centre);
  });
  progress.checkCancelled();

  // Nearest guide root for every strand.
  std::vector<V3> rootLocal(options.strands), normalLocal(options.strands);
  std::vector<std::size_t> owner(options.strands);
  tbb::parallel_for(std::size_t(0), options.strands, [&](std::size_t i) {
    toLocal(roots[i], rootLocal[i], normalLocal[i]);
    float best = std::numeric_limits<float>::infinity();
    for (std::size_t w = 0; w < clumps; ++w) {
      const float d2 = (wisps[w].root - rootLocal[i]).squaredNorm();
      if (d2 < best) {
        best = d2;
        owner[i] = w;
      }
    }
  });

  std::vector<V3> points(options.strands * n);
  const std::size_t chunk = 512;
  for (std::size_t begin = 0; begin < options.strands; begin += chunk) {
    const std::size_t end = std::min(options.strands, begin + chunk);
    tbb::parallel_for(begin, end, [&](std::size_t i) {
      const std::size_t w = owner[i];
      const std::vector<V3> pts =
          shapeStrand(ctx, wisps[w], &guides[w], rootLocal[i], normalLocal[i], options.seed, i, n);
      for (std::size_t k = 0; k < n; ++k) points[i * n + k] = head.transform.apply(pts[k]);
      points[i * n] = roots[i].position;
    });
    progress.checkCancelled();
    progress.report(0.1 + 0.9 * double(end) / double(options.strands), "growing strands");
  }
  std::vector<std::uint32_t> offsets(options.strands + 1);
  for (std::size_t i = 0; i <= options.strands; ++i) offsets[i] = std::uint32_t(i * n);
  out.assign(std::move(points), std::move(offsets));
  return out;
}

Hairstyle synthesizePreset(const std::string& preset, std::size_t strands, std::uint64_t seed) {
  HairstyleSynthOptions o;
  o.preset = preset;
  o.strands = strands;
  o.seed = seed;
  NullProgress np;
  return synthesizeHairstyle(defaultHead(), o, np);
}

}  // namespace hairdig
