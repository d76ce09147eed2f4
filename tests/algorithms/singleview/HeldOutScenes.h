// The held-out single-view scenes of the disabled probes: three styles not in the default database
// (seeds 501-503, or 501 + HAIRDIG_SV_SEED ... for a second set), each seen from the front, the
// right and the back, numbered 1-9 in that order; HAIRDIG_SV_SCENES="2 3" keeps only those runs.
// renderHeldOutScene synthesises a scene's truth and renders its photo at scoringSupersample (the
// default), which is also its truth render for scoring (as scoreSingleView renders).
#pragma once

#include "algorithms/singleview/SingleViewEvaluation.h"
#include "algorithms/scene/CaptureRig.h"
#include "algorithms/scene/DefaultHead.h"
#include "algorithms/synth/HairstyleSynthesizer.h"
#include "algorithms/scene/PhotoRenderer.h"
#include "model/OrientationMap.h"
#include "model/Photo.h"
#include "model/Progress.h"

#include <cstdint>
#include <cstdlib>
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
};

inline std::vector<HeldOutScene> heldOutViewScenes() {
  std::uint64_t offset = 0;
  if (const char* s = std::getenv("HAIRDIG_SV_SEED")) offset = std::strtoull(s, nullptr, 10);
  std::set<int> only;
  if (const char* s = std::getenv("HAIRDIG_SV_SCENES")) {
    std::istringstream in(s);
    for (int k; in >> k;) only.insert(k);
  }
  const std::vector<std::pair<std::string, int>> styles = {{"wavy", 5}, {"straight-long", 3}, {"bob-bangs", 8}};
  const std::vector<std::string> views = {"front", "right", "back"};
  std::vector<HeldOutScene> out;
  int run = 0;
  for (std::size_t s = 0; s < styles.size(); ++s)
    for (const auto& v : views) {
      ++run;
      if (!only.empty() && !only.count(run)) continue;
      out.push_back({styles[s].first, 501 + s + offset, styles[s].second, v});
    }
  return out;
}

struct HeldOutRender {
  Hairstyle truth;
  RenderedPhoto photo, truthRender;
};

inline HeldOutRender renderHeldOutScene(const HeldOutScene& sc, int size, Progress& progress) {
  HeldOutRender r;
  HairstyleSynthOptions so;
  so.preset = sc.preset;
  so.seed = sc.seed;
  r.truth = synthesizeHairstyle(defaultHead(), so, progress);
  PhotoRenderOptions ro;
  ro.camera = viewCamera(sc.view, size, size);
  ro.supersample = scoringSupersample;
  r.photo = renderPhoto(r.truth, defaultHead(), ro, progress);
  r.truthRender = r.photo;
  return r;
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
