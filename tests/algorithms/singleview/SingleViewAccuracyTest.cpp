// Accuracy harness of the whole chapter-5 pipeline on synthetic photos of styles NOT in the
// default database (new seeds and parameters), frontal / profile / back, strokes traced from the
// truth. Slow (builds or loads the default database, renders and scores every run), so it is
// disabled by default: run with --gtest_also_run_disabled_tests --gtest_filter=*Accuracy*.
// HAIRDIG_SV_CACHE overrides the database cache folder.
#include "algorithms/singleview/SingleViewEvaluation.h"
#include "algorithms/singleview/SingleViewPipeline.h"
#include "algorithms/synth/CaptureRig.h"
#include "algorithms/synth/DefaultHead.h"
#include "algorithms/synth/HairstyleSynthesizer.h"
#include "algorithms/synth/PhotoRenderer.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>

using namespace hairdig;

TEST(SingleViewAccuracy, DISABLED_SyntheticPhotos) {
  const char* env = std::getenv("HAIRDIG_SV_CACHE");
  NullProgress np;
  const HairstyleDatabase db = loadOrBuildDefaultDatabase(env ? env : defaultDatabaseCacheDir(), np);
  struct Scene {
    std::string preset;
    std::uint64_t seed;
    float length;
  };
  const char* only = std::getenv("HAIRDIG_SV_SCENES");
  const std::vector<Scene> scenes = {{"wavy", 501, 340.f}, {"straight-long", 502, 330.f}, {"bob-bangs", 503, 360.f}};
  const std::vector<std::string> views = {"front", "right", "back"};
  const int size = 768;
  int run = 0;
  for (const auto& sc : scenes)
    for (const auto& view : views) {
      ++run;
      if (only && std::string(only).find(std::to_string(run)) == std::string::npos) continue;
      HairstyleSynthOptions so;
      so.preset = sc.preset;
      so.seed = sc.seed;
      so.length = sc.length;
      const Hairstyle truth = synthesizeHairstyle(defaultHead(), so, np);
      PhotoRenderOptions ro;
      ro.camera = viewCamera(view, size, size);
      const RenderedPhoto photo = renderPhoto(truth, defaultHead(), ro, np);
      SingleViewInputs in;
      in.photo = photo.image;
      in.camera = photo.camera;
      in.mask = photo.hairMask;
      in.database = &db;
      in.strokes = traceStrokesFromTruth(truth, photo.camera, 5, sc.seed, &defaultHead());
      SingleViewOptions opt;
      const auto t0 = std::chrono::steady_clock::now();
      const SingleViewResult r = runSingleView(in, opt, np);
      const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const SingleViewScores f = scoreSingleView(r.strands, truth, photo.camera, defaultHead(), np);
      const SingleViewScores c = scoreSingleView(r.combined, truth, photo.camera, defaultHead(), np);
      const Hairstyle base = baselineHairstyle(r, defaultHead(), opt.strands, np);
      const SingleViewScores b = scoreSingleView(base, truth, photo.camera, defaultHead(), np);
      std::printf("%-14s %-6s strokes %zu | final IoU %.3f ori %.1f F1 %.3f | combined IoU %.3f ori %.1f F1 %.3f | "
                  "baseline IoU %.3f ori %.1f F1 %.3f | %.1f s:",
                  sc.preset.c_str(), view.c_str(), in.strokes.size(), f.silhouetteIoU, f.orientationErrorDeg, f.f1,
                  c.silhouetteIoU, c.orientationErrorDeg, c.f1, b.silhouetteIoU, b.orientationErrorDeg, b.f1, secs);
      for (const auto& st : r.stages) std::printf(" %s %.2f", st.name.c_str(), st.seconds);
      std::printf("\n");
      std::fflush(stdout);
    }
}
