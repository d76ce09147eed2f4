// Shared small fixtures of the single-view tests: a tiny hairstyle database on the default head
// (a few synthetic styles, few strands), built once per test process; the hair mask a style
// renders to.
#pragma once

#include "algorithms/singleview/HairstyleDatabase.h"
#include "algorithms/scene/CaptureRig.h"
#include "algorithms/scene/DefaultHead.h"
#include "algorithms/synth/HairstyleSynthesizer.h"
#include "algorithms/scene/PhotoRenderer.h"

#include <mutex>

namespace hairdig::test {

// The hair mask of `h` on the default head seen by `cam` (no supersampling).
inline Photo silhouette(const Hairstyle& h, const Camera& cam) {
  PhotoRenderOptions ro;
  ro.camera = cam;
  ro.supersample = 1;
  NullProgress np;
  return renderPhoto(h, defaultHead(), ro, np).hairMask;
}

inline HairstyleDatabaseOptions tinyDatabaseOptions() {
  HairstyleDatabaseOptions o;
  o.regrowStrands = 400;
  o.storedStrands = 400;
  o.storedPoints = 16;
  o.fieldVoxelMm = 8.f;
  return o;
}

inline Hairstyle tinyStyle(const std::string& preset, std::uint64_t seed, std::size_t strands = 600) {
  HairstyleSynthOptions s;
  s.preset = preset;
  s.strands = strands;
  s.samplesPerStrand = 32;
  s.seed = seed;
  NullProgress np;
  return synthesizeHairstyle(defaultHead(), s, np);
}

// Three styles (short, long, ponytail) and their mirrors.
inline const HairstyleDatabase& tinyDatabase() {
  static std::once_flag once;
  static HairstyleDatabase db;
  std::call_once(once, [] {
    NullProgress np;
    const HairstyleDatabaseOptions o = tinyDatabaseOptions();
    const char* presets[] = {"straight-short", "straight-long", "ponytail"};
    for (int i = 0; i < 3; ++i)
      db.examples.push_back(buildDatabaseExample(tinyStyle(presets[i], 10 + i), presets[i], defaultHead(), o, 100 + i, np));
    for (int i = 0; i < 3; ++i) db.examples.push_back(mirrorExample(db.examples[std::size_t(i)]));
    db.headFingerprint = headFingerprint(defaultHead());
    db.hash = 42;
  });
  return db;
}

}  // namespace hairdig::test
