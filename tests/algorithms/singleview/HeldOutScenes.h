// The held-out single-view scenes of the disabled probes and the accuracy harness: styles not in
// the default database, each seen from the front, the right and the back, numbered in that order.
// Two sets (HAIRDIG_SV_SET = classic (the default), real, or all):
//   classic (runs 1-9): wavy, straight-long and bob-bangs at their preset defaults (seeds 501-503,
//     or 501 + HAIRDIG_SV_SEED ...), flat-lying hair, studio photos; the numbers of
//     docs/experiments.md before issue 26;
//   real (runs 10-18, issue 26 item 4): what failed on real portraits, with real volume (hair
//     10-40 mm off the scalp): a chin-length bob with a full fringe, a pixie, shoulder-length hair
//     with a side-swept fringe, on domain-randomised photos (PhotoStyle: hair colour, skin, lights,
//     background, size 400-1200 px, blur, noise, JPEG); strokes on the fringe and the sides.
// HAIRDIG_SV_SCENES="2 3 11" keeps only those runs; HAIRDIG_SV_PHOTO=studio|random overrides
// every scene's photo kind. renderHeldOutScene synthesises a scene's truth and renders its photo at
// scoringSupersample; the truth render for scoring is the same render before the degradation
// (the mask and the orientation map do not depend on colours or backdrop).
#pragma once

#include "algorithms/singleview/SingleViewEvaluation.h"
#include "algorithms/singleview/SingleViewPipeline.h"
#include "algorithms/singleview/StandardHead.h"
#include "algorithms/scene/CaptureRig.h"
#include "algorithms/scene/DefaultHead.h"
#include "algorithms/synth/HairstyleSynthesizer.h"
#include "algorithms/synth/PhotoDegradation.h"
#include "algorithms/synth/PhotoStyle.h"
#include "algorithms/scene/PhotoRenderer.h"
#include "model/OrientationMap.h"
#include "model/Photo.h"
#include "model/Progress.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace hairdig::test {

struct HeldOutScene {
  std::string preset;
  std::uint64_t seed;
  int strokes;
  std::string view;   // "front", "right" or "back"
  // Beyond the preset defaults (the real set):
  std::string name;                          // table label (empty = preset)
  std::optional<float> length, volume, fringeSweep, layering;
  bool randomPhoto = false;                  // a PhotoStyle drawn from photoSeed
  std::uint64_t photoSeed = 0;
  bool fringe = false;                       // the style has a fringe (fringe coverage is scored)
  int run = 0;                               // 1-based scene number

  std::string label() const { return name.empty() ? preset : name; }
};

inline std::vector<HeldOutScene> heldOutViewScenes() {
  std::uint64_t offset = 0;
  if (const char* s = std::getenv("HAIRDIG_SV_SEED")) offset = std::strtoull(s, nullptr, 10);
  std::set<int> only;
  if (const char* s = std::getenv("HAIRDIG_SV_SCENES")) {
    std::istringstream in(s);
    for (int k; in >> k;) only.insert(k);
  }
  const std::string set = std::getenv("HAIRDIG_SV_SET") ? std::getenv("HAIRDIG_SV_SET") : "classic";
  const char* photo = std::getenv("HAIRDIG_SV_PHOTO");
  std::vector<HeldOutScene> styles;
  for (const auto& [preset, strokes] : std::vector<std::pair<std::string, int>>{{"wavy", 5}, {"straight-long", 3}, {"bob-bangs", 8}}) {
    HeldOutScene s;
    s.preset = preset;
    s.seed = 501 + styles.size() + offset;
    s.strokes = strokes;
    styles.push_back(s);
  }
  {
    // Chin-length bob, full fringe, 25 mm of volume (strands 0-25 mm off the scalp on top of the margin).
    HeldOutScene s;
    s.preset = "bob-bangs", s.name = "bob-fringe-vol", s.seed = 511 + offset, s.strokes = 6;
    s.volume = 25.f, s.fringe = true;
    styles.push_back(s);
    // Pixie: 55 mm, layered, a short side-swept fringe, 15 mm of volume.
    s = {};
    s.preset = "straight-short", s.name = "pixie-vol", s.seed = 512 + offset, s.strokes = 6;
    s.length = 55.f, s.volume = 15.f, s.fringeSweep = 0.9f, s.layering = 0.3f, s.fringe = true;
    styles.push_back(s);
    // Shoulder length (250 mm) with a side-swept fringe, 20 mm of volume.
    s = {};
    s.preset = "straight-long", s.name = "shoulder-side-fringe-vol", s.seed = 513 + offset, s.strokes = 6;
    s.length = 250.f, s.volume = 20.f, s.fringeSweep = 1.2f, s.fringe = true;
    styles.push_back(s);
  }
  const std::vector<std::string> views = {"front", "right", "back"};
  std::vector<HeldOutScene> out;
  int run = 0;
  for (std::size_t s = 0; s < styles.size(); ++s) {
    const bool real = s >= 3;
    for (const auto& v : views) {
      ++run;
      if (set == "classic" && real) continue;
      if (set == "real" && !real) continue;
      if (!only.empty() && !only.count(run)) continue;
      HeldOutScene sc = styles[s];
      sc.view = v;
      sc.run = run;
      sc.randomPhoto = photo ? std::string(photo) == "random" : real;
      sc.photoSeed = 9000 + std::uint64_t(run) + offset;
      out.push_back(sc);
    }
  }
  return out;
}

struct HeldOutRender {
  Hairstyle truth;
  RenderedPhoto photo, truthRender;
  std::optional<PhotoStyle> style;   // the drawn style of a randomised photo
};

// size: the image size of a studio photo; a randomised photo takes its drawn size unless
// HAIRDIG_SV_SIZE is set (then `size`).
inline HeldOutRender renderHeldOutScene(const HeldOutScene& sc, int size, Progress& progress) {
  HeldOutRender r;
  HairstyleSynthOptions so;
  so.preset = sc.preset;
  so.seed = sc.seed;
  so.length = sc.length;
  so.volume = sc.volume;
  so.fringeSweep = sc.fringeSweep;
  so.layering = sc.layering;
  r.truth = synthesizeHairstyle(defaultHead(), so, progress);
  PhotoRenderOptions ro;
  ro.camera = viewCamera(sc.view, size, size);
  ro.supersample = scoringSupersample;
  PhotoDegradeOptions degrade;
  if (sc.randomPhoto) {
    r.style = randomPhotoStyle(sc.photoSeed);
    if (std::getenv("HAIRDIG_SV_SIZE")) r.style->size = size;
    ro.seed = sc.photoSeed;
    applyPhotoStyle(*r.style, ro, degrade, sc.view);
  }
  r.photo = renderPhoto(r.truth, defaultHead(), ro, progress);
  r.truthRender = r.photo;
  if (degrade.any()) r.photo.image = degradePhoto(r.photo.image, degrade);
  return r;
}

// Strokes as a user draws them on a fringed style: `fringe` on strands that end in front of the
// forehead (local z > 40 mm, tip above the eyes) and `sides` on strands whose tips hang beside
// the face (|x| > 45 mm, tip below the eyes), each set spread by traceStrokesFromTruth.
inline std::vector<Stroke2D> fringeAndSideStrokes(const Hairstyle& truth, const Camera& camera, int fringe, int sides,
                                                  std::uint64_t seed) {
  Hairstyle front, side;
  for (std::size_t s = 0; s < truth.strandCount(); ++s) {
    const auto pts = truth.strand(s);
    if (pts.size() < 2) continue;
    const Vec3f& tip = pts.back();
    const std::vector<Vec3f> copy(pts.begin(), pts.end());
    if (tip.z() > 40.f && tip.y() > 0.f && std::abs(tip.x()) < 55.f) front.addStrand(copy);
    else if (std::abs(tip.x()) > 45.f && tip.y() < -5.f) side.addStrand(copy);
  }
  std::vector<Stroke2D> out = traceStrokesFromTruth(front, camera, fringe, seed, &defaultHead());
  for (auto& s : traceStrokesFromTruth(side, camera, sides, seed + 1, &defaultHead())) out.push_back(std::move(s));
  return out;
}

// The fringe's mask area: truth-mask pixels in front of the forehead (the default head is seen
// behind the hair there, at a point with local y > 8 mm (above the brow's lower edge), z > 40 mm,
// |x| < 55 mm and a scalp weight < 0.5: skin, not scalp). One channel, 255 = fringe.
inline Photo fringeRegion(const Photo& truthMask, const Camera& camera) {
  const HeadDepthMap depth = renderHeadDepth(defaultHead(), camera);
  Photo out = Photo::blank(truthMask.width, truthMask.height, 1, 0);
  const Eigen::Matrix3d Rt = camera.R.transpose();
  for (int y = 0; y < truthMask.height; ++y)
    for (int x = 0; x < truthMask.width; ++x) {
      const float z = depth.at(x, y);
      if (!truthMask.row(y)[x] || !std::isfinite(z)) continue;
      const Eigen::Vector3d c((x + 0.5 - camera.cx) / camera.fx * z, (y + 0.5 - camera.cy) / camera.fy * z, z);
      const Eigen::Vector3f p = (Rt * (c - camera.t)).cast<float>();
      if (p.y() > 8.f && p.z() > 40.f && std::abs(p.x()) < 55.f && defaultHeadScalpWeight(p) < 0.5f) out.row(y)[x] = 255;
    }
  return out;
}

// Fraction of `region`'s pixels that `mask` covers (1 when the region is empty).
inline double regionCoverage(const Photo& region, const Photo& mask) {
  std::size_t n = 0, hit = 0;
  for (std::size_t i = 0; i < region.pixels.size(); ++i)
    if (region.pixels[i]) ++n, hit += mask.pixels[i] != 0;
  return n ? double(hit) / double(n) : 1.0;
}

// Mean angle (deg) between two orientation maps over the pixels where both masks are set (90 when
// none is).
inline double mapError(const OrientationMap& a, const OrientationMap& b, const Photo& maskA, const Photo& maskB) {
  double e = 0;
  std::size_t n = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      if (maskA.row(y)[x] && maskB.row(y)[x]) {
        e += orientationAngleDifference(a.angle[a.index(x, y)], b.angle[b.index(x, y)]);
        ++n;
      }
  return n ? e / double(n) * 180.0 / 3.14159265358979323846 : 90.0;
}

}  // namespace hairdig::test
