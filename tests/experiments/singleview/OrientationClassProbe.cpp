// Orientation error classes (development aid, experiments program): where the per-pixel 2-D orientation error
// of the single-view result comes from. For each scene (HAIRDIG_SV_SCENES 1..9 style-major, wavy /
// straight-long / bob-bangs x front / right / back; HAIRDIG_SV_SEED adds to the seeds) the default
// pipeline is run once and the scored pixels (truth mask and result mask) are split by
//  - whether the front-most result strand (own z-buffer of the projected segments) has a visible
//    root (the strands Eq. 5.6 deforms) or not;
//  - distance to the truth silhouette (<= 6 px or interior);
//  - the photo's Gabor confidence (above or below its median over the scored pixels);
//  - the truth's local coherence (|mean doubled-angle unit vector| over 5 x 5 >= 0.8: smooth, else
//    crossing strands);
// and per class the result's error, the Gabor map's error, the smoothed truth's (the floor), and
// the result's distance from the map it was deformed towards are printed. Also: the error of truth
// subsets rendered alone against the full truth render (crossing-count sensitivity of the metric).
// ModeFilter: the truth and the photo's Gabor maps smoothed by a mode-seeking (histogram peak)
// filter instead of the doubled-angle mean.
// Measured (seed 501, 768 px), wavy right / back before the front alignment: result 17.9 / 18.5,
// Gabor map 17.3 / 18.4, floor 13.5 / 14.2; the front-most strand is a deformed (visible-root)
// strand at 86 / 90 % of the pixels, the excess over the floor is spread evenly over every class
// (3.4-6 deg: deformed or not, edge or interior, high or low confidence, smooth or crossing
// truth), the result's render is 11.7 / 12.9 deg off the map it was deformed towards; half of
// the truth's own strands are 10.1 / 11.4 deg off the whole truth per pixel. No Gabor setting
// or mode filter brings the map below 16.1 / 17.1. With the front alignment: result 16.9 / 17.6,
// 10.2 / 11.6 off the default map.
#include "tests/algorithms/singleview/HeldOutScenes.h"
#include "algorithms/database/DefaultDatabase.h"
#include "algorithms/singleview/SingleViewEvaluation.h"
#include "algorithms/singleview/SingleViewPipeline.h"
#include "algorithms/singleview/StrandDeformation2D.h"
#include "algorithms/scene/CaptureRig.h"
#include "algorithms/scene/DefaultHead.h"
#include "algorithms/synth/HairstyleSynthesizer.h"
#include "algorithms/scene/PhotoRenderer.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <limits>
#include <set>
#include <sstream>

using namespace hairdig;

namespace {

using test::heldOutViewScenes;

float smoothedAngle(const RenderedPhoto& t, int x, int y, int r, float* coherence) {
  double c = 0, s = 0;
  int n = 0;
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx) {
      const int u = x + dx, v = y + dy;
      if (u < 0 || v < 0 || u >= t.hairMask.width || v >= t.hairMask.height || !t.hairMask.row(v)[u]) continue;
      const float a = t.orientation.angle[t.orientation.index(u, v)];
      c += std::cos(2 * a);
      s += std::sin(2 * a);
      ++n;
    }
  if (coherence) *coherence = n ? float(std::hypot(c, s) / n) : 0.f;
  double a = 0.5 * std::atan2(s, c);
  if (a < 0) a += 3.14159265358979323846;
  return float(a);
}

struct Acc {
  double result = 0, gabor = 0, floor = 0, toMap = 0;
  std::size_t n = 0;
  void add(double r, double g, double f, double m) { result += r, gabor += g, floor += f, toMap += m, ++n; }
};

}  // namespace

TEST(OrientationClassProbe, ErrorClasses) {
  NullProgress np;
  const char* env = std::getenv("HAIRDIG_SV_CACHE");
  const HairstyleDatabase db = loadOrBuildDefaultDatabase(env ? env : defaultDatabaseCacheDir(), np);
  const int size = 768;
  for (const auto& sc : heldOutViewScenes()) {
    const test::HeldOutRender hr = test::renderHeldOutScene(sc, size, np);
    const Hairstyle& truth = hr.truth;
    const RenderedPhoto& photo = hr.photo;
    const RenderedPhoto& tr = hr.truthRender;
    SingleViewInputs in;
    in.photo = photo.image;
    in.camera = photo.camera;
    in.mask = photo.hairMask;
    in.database = &db;
    in.strokes = traceStrokesFromTruth(truth, photo.camera, sc.strokes, sc.seed, &defaultHead());
    const SingleViewResult r = runSingleView(in, SingleViewOptions{}, np);
    PhotoRenderOptions to;
    to.camera = photo.camera;
    to.supersample = 1;
    const RenderedPhoto rr = renderPhoto(r.strands, defaultHead(), to, np);
    const HeadDepthMap hd = renderHeadDepth(defaultHead(), photo.camera);
    const auto visible = visibleRoots(r.strands, photo.camera, &hd);
    const std::vector<int> front = frontMostStrandPerPixel(r.strands, photo.camera);
    // Distance (chessboard, capped) to the outside of the truth mask.
    std::vector<int> dist(std::size_t(size) * size, 0);
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x) dist[std::size_t(y) * size + x] = tr.hairMask.row(y)[x] ? 99 : 0;
    for (int pass = 0; pass < 8; ++pass)
      for (int y = 1; y + 1 < size; ++y)
        for (int x = 1; x + 1 < size; ++x) {
          int& d = dist[std::size_t(y) * size + x];
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) d = std::min(d, dist[std::size_t(y + dy) * size + x + dx] + 1);
        }
    std::vector<float> confs;
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x)
        if (tr.hairMask.row(y)[x] && rr.hairMask.row(y)[x]) confs.push_back(r.orientation.confidence[r.orientation.index(x, y)]);
    std::nth_element(confs.begin(), confs.begin() + confs.size() / 2, confs.end());
    const float medianConf = confs.empty() ? 0.f : confs[confs.size() / 2];
    Acc all, deformedFront, undeformedFront, noFront, edge, interior, hiConf, loConf, smooth, crossing;
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x) {
        if (!tr.hairMask.row(y)[x] || !rr.hairMask.row(y)[x]) continue;
        const std::size_t i = tr.orientation.index(x, y);
        const float ta = tr.orientation.angle[i];
        float coh;
        const float sa = smoothedAngle(tr, x, y, 2, &coh);
        const double k = 57.29578;
        const double er = orientationAngleDifference(rr.orientation.angle[i], ta) * k;
        const double eg = orientationAngleDifference(r.orientation.angle[i], ta) * k;
        const double ef = orientationAngleDifference(sa, ta) * k;
        const double em = orientationAngleDifference(rr.orientation.angle[i], r.orientation.angle[i]) * k;
        all.add(er, eg, ef, em);
        const int f = front[i];
        if (f < 0) noFront.add(er, eg, ef, em);
        else if (visible[std::size_t(f)]) deformedFront.add(er, eg, ef, em);
        else undeformedFront.add(er, eg, ef, em);
        (dist[i] <= 6 ? edge : interior).add(er, eg, ef, em);
        (r.orientation.confidence[i] >= medianConf ? hiConf : loConf).add(er, eg, ef, em);
        (coh >= 0.8f ? smooth : crossing).add(er, eg, ef, em);
      }
    std::printf("%s %s seed %llu: truth %zu strands, result %zu strands (%zu with visible roots)\n", sc.preset.c_str(),
                sc.view.c_str(), (unsigned long long)sc.seed, truth.strandCount(), r.strands.strandCount(),
                std::size_t(std::count(visible.begin(), visible.end(), 1)));
    auto line = [&](const char* name, const Acc& a) {
      if (!a.n) return;
      std::printf("  %-22s %5.1f%% px | result %5.1f  Gabor %5.1f  floor %5.1f  result-vs-map %5.1f | excess %4.1f (share "
                  "%4.1f deg)\n",
                  name, 100.0 * a.n / all.n, a.result / a.n, a.gabor / a.n, a.floor / a.n, a.toMap / a.n,
                  (a.result - a.floor) / a.n, (a.result - a.floor) / all.n);
    };
    line("all", all);
    line("front deformed", deformedFront);
    line("front undeformed", undeformedFront);
    line("front none (own zbuf)", noFront);
    line("edge <= 6 px", edge);
    line("interior", interior);
    line("Gabor conf high", hiConf);
    line("Gabor conf low", loConf);
    line("truth smooth", smooth);
    line("truth crossing", crossing);
    // Crossing-count sensitivity: truth subsets rendered alone against the full truth render.
    for (std::size_t keepEvery : {2, 4}) {
      Hairstyle sub;
      for (std::size_t s = 0; s < truth.strandCount(); s += keepEvery) sub.addStrand(truth.strand(s));
      const RenderedPhoto sr = renderPhoto(sub, defaultHead(), to, np);
      double e = 0;
      std::size_t n = 0;
      for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
          if (tr.hairMask.row(y)[x] && sr.hairMask.row(y)[x]) {
            const std::size_t i = tr.orientation.index(x, y);
            e += orientationAngleDifference(sr.orientation.angle[i], tr.orientation.angle[i]);
            ++n;
          }
      std::printf("  truth 1/%zu (%zu strands) vs truth: %.1f deg\n", keepEvery, sub.strandCount(), n ? e / n * 57.29578 : 0.0);
    }
    std::fflush(stdout);
  }
}

namespace {

// Mode-seeking smoothing of an orientation map: per pixel the peak of a confidence- and
// Gaussian-weighted histogram (bins over [0, pi), linear bin splatting, parabolic peak) of the
// orientations within radius r (sigma = r / 2) inside the mask.
OrientationMap modeFiltered(const OrientationMap& m, const Photo& mask, int r, int bins) {
  OrientationMap out(m.width, m.height);
  const double kPi = 3.14159265358979323846;
  std::vector<double> h(static_cast<std::size_t>(bins), 0.0);
  const double s2 = 2.0 * (0.5 * r) * (0.5 * r);
  for (int y = 0; y < m.height; ++y)
    for (int x = 0; x < m.width; ++x) {
      if (!mask.row(y)[x]) continue;
      std::fill(h.begin(), h.end(), 0.0);
      for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx) {
          const int u = x + dx, v = y + dy;
          if (u < 0 || v < 0 || u >= m.width || v >= m.height || !mask.row(v)[u]) continue;
          const std::size_t j = m.index(u, v);
          const double w = std::exp(-(dx * dx + dy * dy) / s2) * std::max(0.f, m.confidence[j]);
          const double b = m.angle[j] / kPi * bins - 0.5;
          const int b0 = int(std::floor(b));
          const double f = b - b0;
          h[std::size_t((b0 % bins + bins) % bins)] += w * (1 - f);
          h[std::size_t(((b0 + 1) % bins + bins) % bins)] += w * f;
        }
      int best = 0;
      for (int b = 1; b < bins; ++b)
        if (h[std::size_t(b)] > h[std::size_t(best)]) best = b;
      const double l = h[std::size_t((best + bins - 1) % bins)], c = h[std::size_t(best)], rr = h[std::size_t((best + 1) % bins)];
      const double den = l - 2 * c + rr;
      const double off = den < 0 ? 0.5 * (l - rr) / den : 0.0;
      double a = (best + 0.5 + off) / bins * kPi;
      while (a < 0) a += kPi;
      while (a >= kPi) a -= kPi;
      out.angle[out.index(x, y)] = float(a);
      out.confidence[out.index(x, y)] = 1.f;
    }
  return out;
}

}  // namespace

TEST(OrientationClassProbe, ModeFilter) {
  NullProgress np;
  const int size = 768;
  for (const auto& sc : heldOutViewScenes()) {
    const test::HeldOutRender hr = test::renderHeldOutScene(sc, size, np);
    const RenderedPhoto& photo = hr.photo;
    const RenderedPhoto& tr = hr.truthRender;
    auto err = [&](const OrientationMap& m) {
      double e = 0;
      std::size_t n = 0;
      for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
          if (tr.hairMask.row(y)[x] && photo.hairMask.row(y)[x]) {
            const std::size_t i = m.index(x, y);
            e += orientationAngleDifference(m.angle[i], tr.orientation.angle[i]);
            ++n;
          }
      return n ? e / n * 57.29578 : 90.0;
    };
    std::printf("%s %s:", sc.preset.c_str(), sc.view.c_str());
    for (int r : {2, 4, 6}) std::printf(" truth mode r%d %.1f", r, err(modeFiltered(tr.orientation, tr.hairMask, r, 36)));
    OrientationMap2DOptions o0;
    o0.refinementIterations = 0;
    const OrientationMap raw = computeOrientationMap(photo.image, &photo.hairMask, o0, np);
    const OrientationMap def = computeOrientationMap(photo.image, &photo.hairMask, OrientationMap2DOptions{}, np);
    std::printf(" | raw %.1f default %.1f", err(raw), err(def));
    for (int r : {2, 3, 4, 6}) std::printf(" raw mode r%d %.1f", r, err(modeFiltered(raw, photo.hairMask, r, 36)));
    OrientationMap2DOptions o1;
    o1.sigma = 1.f;
    o1.lambda = 2.5f;
    o1.refinementIterations = 0;
    const OrientationMap fine = computeOrientationMap(photo.image, &photo.hairMask, o1, np);
    std::printf(" | fine %.1f", err(fine));
    for (int r : {2, 3, 4, 6}) std::printf(" fine mode r%d %.1f", r, err(modeFiltered(fine, photo.hairMask, r, 36)));
    std::printf("\n");
    std::fflush(stdout);
  }
}
