// Accuracy harness of the whole chapter-5 pipeline on synthetic photos of styles NOT in the
// default database (new seeds, preset default parameters), frontal / profile / back, strokes traced from the
// truth (3, 5 or 8 per style). Every stage's output is scored against the truth (silhouette IoU,
// mean 2-D orientation error, F1 at 4 mm / 40 deg): the combined hairstyle H_c, after cutting,
// after the Eq. 5.6 deformation, the final result, and the single-best-example baseline. Slow
// (loads or builds the default database, renders and scores every stage), so it lives in the
// experiments program: build/tests/experiments/hairdig_experiments_singleview --gtest_filter='SingleViewAccuracy.*'.
// Environment: HAIRDIG_SV_CACHE overrides the database cache folder; HAIRDIG_SV_SCENES="1 5 9"
// runs only those cases (1..9, style-major); HAIRDIG_SV_STROKES overrides the stroke count;
// HAIRDIG_SV_SEED adds to the styles' seeds (a second set of held-out styles); HAIRDIG_SV_SET=real|all
// adds the voluminous fringed styles on randomised photos (runs 10-18, HeldOutScenes.h);
// HAIRDIG_SV_PHOTO=studio|random overrides the photo kind; HAIRDIG_SV_AUTOMASK=1 gives the pipeline
// no mask (the automatic hair mask, as a user would run it). SyntheticPhotos prints one table per
// style (a row per view) and, for fringed styles seen from the front, the share of the fringe's
// mask area the result covers.
#include "algorithms/common/OptionRegistry.h"
#include "algorithms/database/DefaultDatabase.h"
#include "algorithms/singleview/MaskCoverage.h"
#include "algorithms/singleview/SingleViewEvaluation.h"
#include "algorithms/singleview/SingleViewOptionRegistry.h"
#include "algorithms/singleview/SingleViewPipeline.h"
#include "algorithms/scene/CaptureRig.h"
#include "algorithms/scene/DefaultHead.h"
#include "algorithms/synth/HairstyleSynthesizer.h"
#include "algorithms/scene/PhotoRenderer.h"
#include "io/ImageIO.h"
#include "model/Error.h"

#include "tests/algorithms/singleview/HeldOutScenes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <map>
#include <set>

using namespace hairdig;

namespace {

struct Scene {
  std::string preset;
  std::uint64_t seed;
  int strokes;
};

// The held-out styles at their preset defaults (what `hairdig synth hairstyle --preset P --seed S`
// makes; the default database holds seeds >= 1000, with other lengths or volumes). HAIRDIG_SV_SEED adds to the seeds.
std::vector<Scene> heldOutScenes() {
  std::uint64_t offset = 0;
  if (const char* s = std::getenv("HAIRDIG_SV_SEED")) offset = std::strtoull(s, nullptr, 10);
  return {{"wavy", 501 + offset, 5}, {"straight-long", 502 + offset, 3}, {"bob-bangs", 503 + offset, 8}};
}

std::set<int> selectedScenes() {
  std::set<int> only;
  if (const char* s = std::getenv("HAIRDIG_SV_SCENES")) {
    std::istringstream in(s);
    for (int k; in >> k;) only.insert(k);
  }
  return only;
}

// `h` on the default head through `camera`, as scoreSingleView renders it.
RenderedPhoto renderForScoring(const Hairstyle& h, const Camera& camera) {
  NullProgress np;
  PhotoRenderOptions ro;
  ro.camera = camera;
  ro.supersample = scoringSupersample;
  return renderPhoto(h, defaultHead(), ro, np);
}

// Truth-vs-result silhouettes as an image: white both, red truth only, green result only.
// The strokes are drawn in blue with their index's brightness.
void dumpOverlay(const std::string& file, const Photo& truthMask, const Hairstyle& result, const Camera& camera,
                 const std::vector<Stroke2D>& strokes = {}) {
  const RenderedPhoto r = renderForScoring(result, camera);
  Photo out = Photo::blank(camera.width, camera.height, 3, 0);
  for (int y = 0; y < camera.height; ++y)
    for (int x = 0; x < camera.width; ++x) {
      const bool a = truthMask.row(y)[x] != 0, b = r.hairMask.row(y)[x] != 0;
      std::uint8_t* px = out.row(y) + 3 * x;
      px[0] = a ? 255 : 0;
      px[1] = b ? 255 : 0;
      px[2] = a && b ? 255 : 0;
    }
  for (std::size_t k = 0; k < strokes.size(); ++k)
    for (const auto& q : resampleStroke(strokes[k], 200)) {
      const int x = int(q.x()), y = int(q.y());
      if (x < 1 || y < 1 || x + 1 >= camera.width || y + 1 >= camera.height) continue;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          std::uint8_t* px = out.row(y + dy) + 3 * (x + dx);
          px[0] = std::uint8_t(20 * k);
          px[1] = 0;
          px[2] = 255;
        }
    }
  writePhoto(file, out);
}

// Per-pixel orientation error of `result` against the truth render (grey = error / 45 deg, clipped; red
// where only one covers the pixel) and the mean error by image row band (top / middle / bottom third
// of the truth mask's rows) and by distance to the truth silhouette (<= 4 px, farther).
void dumpOrientationError(const std::string& file, const RenderedPhoto& truth, const Hairstyle& result,
                          const Camera& camera) {
  const RenderedPhoto r = renderForScoring(result, camera);
  Photo out = Photo::blank(camera.width, camera.height, 3, 0);
  int y0 = camera.height, y1 = 0;
  for (int y = 0; y < camera.height; ++y)
    for (int x = 0; x < camera.width; ++x)
      if (truth.hairMask.row(y)[x]) y0 = std::min(y0, y), y1 = std::max(y1, y);
  double band[3] = {}, edge[2] = {};
  long bandN[3] = {}, edgeN[2] = {};
  for (int y = 0; y < camera.height; ++y)
    for (int x = 0; x < camera.width; ++x) {
      const bool a = truth.hairMask.row(y)[x] != 0, b = r.hairMask.row(y)[x] != 0;
      std::uint8_t* px = out.row(y) + 3 * x;
      if (a != b) px[0] = 160;
      if (!(a && b)) continue;
      const std::size_t i = truth.orientation.index(x, y);
      const double e = orientationAngleDifference(truth.orientation.angle[i], r.orientation.angle[i]) * 180.0 / 3.14159265;
      px[0] = px[1] = px[2] = std::uint8_t(std::min(255.0, e / 45.0 * 255.0));
      const int bi = std::clamp(3 * (y - y0) / std::max(1, y1 - y0 + 1), 0, 2);
      band[bi] += e, ++bandN[bi];
      bool nearEdge = false;
      for (int dy = -4; dy <= 4 && !nearEdge; ++dy)
        for (int dx = -4; dx <= 4 && !nearEdge; ++dx) {
          const int xx = x + dx, yy = y + dy;
          nearEdge = xx < 0 || yy < 0 || xx >= camera.width || yy >= camera.height || !truth.hairMask.row(yy)[xx];
        }
      edge[nearEdge] += e, ++edgeN[nearEdge];
    }
  std::printf("    orientation error by band: top %.1f (%ld px) middle %.1f (%ld) bottom %.1f (%ld); interior %.1f (%ld) "
              "edge %.1f (%ld)\n",
              band[0] / std::max(1L, bandN[0]), bandN[0], band[1] / std::max(1L, bandN[1]), bandN[1],
              band[2] / std::max(1L, bandN[2]), bandN[2], edge[0] / std::max(1L, edgeN[0]), edgeN[0],
              edge[1] / std::max(1L, edgeN[1]), edgeN[1]);
  writePhoto(file, out);
}

// Development knobs: HAIRDIG_SV_OPT="key=value ..." (space-separated) sets pipeline options through
// the single-view registry, with the keys, types and ranges of `hairdig single-view --tune-list`
// (e.g. "combination.dataWeight=2 retrieval.coverageWeight=10 frontAlignment.alpha1=20").
void applyOptionOverrides(SingleViewOptions& o) {
  const char* env = std::getenv("HAIRDIG_SV_OPT");
  if (!env) return;
  OptionRegistry r("HAIRDIG_SV_OPT");
  r.setListHint("'hairdig single-view --tune-list'");
  registerSingleViewOptions(r, o);
  std::istringstream in(env);
  try {
    for (std::string kv; in >> kv;) r.apply(kv);
  } catch (const InputError& e) {
    FAIL() << e.what();
  }
}

// A held-out scene from one view (size x size): its truth, the photo rendered of it and the truth
// render at scoringSupersample (the reference every probe scores against; HeldOutScenes.h).
using RenderedScene = test::HeldOutRender;

RenderedScene renderScene(const Scene& sc, const std::string& view, int size, Progress& np) {
  test::HeldOutScene hs;
  hs.preset = sc.preset, hs.seed = sc.seed, hs.strokes = sc.strokes, hs.view = view;
  return test::renderHeldOutScene(hs, size, np);
}

}  // namespace

// Environment: HAIRDIG_SV_DUMP=DIR writes per scene the photo, the truth/result silhouette overlays
// of the combined, cut and final hairstyles and the final per-pixel orientation error image (with its
// means by band), and prints the retrieved examples. Wavy seed 601 (session 12): the error is spread
// evenly as a fine crosshatch (right: top / middle / bottom third 17.1 / 15.0 / 15.1 deg; back 16.9 /
// 18.2 / 16.1; within 4 px of the silhouette 11.7 / 12.7), no region to fix (at one sample per pixel).
// Session 14 (scores at scoringSupersample, 1024 px; seeds 501-503 / 601-603): final IoU >= 0.890 /
// 0.916 (wavy front), orientation <= 14.5 / 14.0 deg (wavy back), F1 above the baseline in all 18
// runs (closest: straight-long right 0.9789 vs 0.9781); at 768 px IoU >= 0.910, orientation <= 13.9.
TEST(SingleViewAccuracy, SyntheticPhotos) {
  const char* env = std::getenv("HAIRDIG_SV_CACHE");
  NullProgress np;
  const HairstyleDatabase db = loadOrBuildDefaultDatabase(env ? env : defaultDatabaseCacheDir(), np);
  const char* strokeEnv = std::getenv("HAIRDIG_SV_STROKES");
  const char* dump = std::getenv("HAIRDIG_SV_DUMP");
  const bool autoMask = std::getenv("HAIRDIG_SV_AUTOMASK") && std::string(std::getenv("HAIRDIG_SV_AUTOMASK")) == "1";
  const int size = std::getenv("HAIRDIG_SV_SIZE") ? std::atoi(std::getenv("HAIRDIG_SV_SIZE")) : 768;
  std::string lastStyle;
  for (const test::HeldOutScene& hs : test::heldOutViewScenes()) {
      const Scene sc{hs.preset, hs.seed, hs.strokes};
      const std::string& view = hs.view;
      if (hs.label() != lastStyle) {
        // One table per style, a row per view.
        lastStyle = hs.label();
        std::printf("\n== %s (preset %s, seed %llu%s%s)\n", lastStyle.c_str(), hs.preset.c_str(), (unsigned long long)hs.seed,
                    hs.volume ? (", volume " + std::to_string(int(*hs.volume)) + " mm").c_str() : "",
                    hs.randomPhoto ? ", randomised photo" : ", studio photo");
        std::printf("%3s %-5s %2s | %-17s | %-17s | %-17s | %-17s | %-17s | %5s |\n", "run", "view", "k",
                    "combined IoU/ori/F1", "cut", "deformed", "final", "baseline", "run s");
      }
      const RenderedScene scene = test::renderHeldOutScene(hs, size, np);
      const Hairstyle& truth = scene.truth;
      const RenderedPhoto& photo = scene.photo;
      const RenderedPhoto& truthRender = scene.truthRender;
      SingleViewInputs in;
      in.photo = photo.image;
      in.camera = photo.camera;
      if (!autoMask) in.mask = photo.hairMask;
      in.database = &db;
      const int strokes = strokeEnv ? std::atoi(strokeEnv) : sc.strokes;
      const std::uint64_t traceSeed =
          std::getenv("HAIRDIG_SV_TRACE_SEED") ? std::strtoull(std::getenv("HAIRDIG_SV_TRACE_SEED"), nullptr, 10) : sc.seed;
      if (hs.fringe && view == "front")
        in.strokes = test::fringeAndSideStrokes(truth, photo.camera, strokes - 2, 2, traceSeed);
      else
        in.strokes = traceStrokesFromTruth(truth, photo.camera, strokes, traceSeed, &defaultHead());
      SingleViewOptions opt;
      applyOptionOverrides(opt);
      const auto t0 = std::chrono::steady_clock::now();
      const SingleViewResult r = runSingleView(in, opt, np);
      const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      auto score = [&](const Hairstyle& h) {
        return scoreSingleView(h, truthRender, truth, photo.camera, defaultHead(), np);
      };
      const Hairstyle base = baselineHairstyle(r, db, defaultHead(), opt.strands, np);
      const SingleViewScores s[5] = {score(r.combined), score(r.cut), score(r.deformed), score(r.strands), score(base)};
      std::printf("%3d %-5s %2zu |", hs.run, view.c_str(), in.strokes.size());
      for (const auto& x : s) std::printf(" %.3f %4.1f %.3f |", x.silhouetteIoU, x.orientationErrorDeg, x.f1);
      std::printf(" %5.1f | F1 final %.4f base %.4f | ori-filtered cut %.1f deformed %.1f final %.1f base %.1f | P/R comb %.3f/%.3f cut %.3f/%.3f deformed %.3f/%.3f final %.3f/%.3f base %.3f/%.3f |", secs, s[3].f1, s[4].f1,
                  s[1].orientationErrorFilteredDeg, s[2].orientationErrorFilteredDeg, s[3].orientationErrorFilteredDeg,
                  s[4].orientationErrorFilteredDeg,
                  s[0].precision, s[0].recall, s[1].precision, s[1].recall, s[2].precision, s[2].recall,
                  s[3].precision, s[3].recall, s[4].precision, s[4].recall);
      for (const auto& st : r.stages) std::printf(" %s %.2f", st.name.c_str(), st.seconds);
      std::printf("\n");
      if (scene.style)
        std::printf("    photo %dpx: %s hair, %s background, key %.0f/%.0f deg x%.2f, blur %.2f px, noise %.1f, jpeg %d\n",
                    photo.image.width, hairColorPresetName(scene.style->hair).c_str(),
                    backdropKindName(scene.style->background).c_str(), scene.style->keyAzimuthDeg,
                    scene.style->keyElevationDeg, scene.style->keyIntensity, scene.style->degrade.blurSigmaPx,
                    scene.style->degrade.noiseSigma, scene.style->degrade.jpegQuality);
      std::printf("    hair mask (%s) IoU vs truth %.3f; final visible silhouette vs that mask %.3f\n", r.maskSource.c_str(),
                  maskIoU(r.hairMask, truthRender.hairMask), r.maskIoU);
      if (hs.fringe && view == "front") {
        // Fringe present: the share of the truth fringe's mask area (hair in front of the forehead)
        // that the result's (and the baseline's) hair covers.
        const Photo fringe = test::fringeRegion(truthRender.hairMask, photo.camera);
        std::size_t area = 0;
        for (auto v : fringe.pixels) area += v != 0;
        std::printf("    fringe (%zu px): final covers %.3f, baseline %.3f\n", area,
                    test::regionCoverage(fringe, renderForScoring(r.strands, photo.camera).hairMask),
                    test::regionCoverage(fringe, renderForScoring(base, photo.camera).hairMask));
      }
      if (dump) {
        const std::string stem = std::string(dump) + "/" + hs.label() + "-" + view + "-";
        dumpOverlay(stem + "combined.png", truthRender.hairMask, r.combined, photo.camera);
        dumpOverlay(stem + "cut.png", truthRender.hairMask, r.cut, photo.camera);
        dumpOverlay(stem + "final.png", truthRender.hairMask, r.strands, photo.camera, in.strokes);
        dumpOverlay(stem + "baseline.png", truthRender.hairMask, base, photo.camera);
        dumpOrientationError(stem + "final-orientation-error.png", truthRender, r.strands, photo.camera);
        writePhoto(stem + "photo.png", photo.image);
        for (std::size_t k = 0; k < r.matches.size(); ++k)
          std::printf("    stroke %zu: %-28s mean %.2f px, %zu cells\n", k,
                      (db.examples[std::size_t(r.matches[k].example)].name +
                       (db.examples[std::size_t(r.matches[k].example)].mirrored ? " (m)" : ""))
                          .c_str(),
                      r.matches[k].cost / std::max(1, r.matches[k].samples), r.combination.cellsPerLabel[k]);
        if (std::getenv("HAIRDIG_SV_EXAMPLE_SCORES")) {
          const ProjectedDatabase pd = projectDatabase(db, photo.camera);
          std::vector<int> ids;
          for (const auto& m : r.matches) ids.push_back(m.example);
          const HeadDepthMap depth = renderHeadDepth(defaultHead(), photo.camera);
          const std::vector<MaskCoverage> cov =
              examplesMaskCoverage(pd, ids, maskCells(photo.hairMask, opt.retrieval.coverageCellPx), &depth);
          for (std::size_t k = 0; k < r.matches.size(); ++k) {
            const SingleViewScores es = score(db.examples[std::size_t(r.matches[k].example)].strands);
            std::printf("    stroke %zu example: IoU %.3f orientation %.1f (filtered %.1f) F1 %.3f mask coverage %.3f spill %.3f\n", k,
                        es.silhouetteIoU, es.orientationErrorDeg, es.orientationErrorFilteredDeg, es.f1, cov[k].coverage,
                        cov[k].spill);
          }
        }
        if (std::getenv("HAIRDIG_SV_FAMILIES")) {
          const ProjectedDatabase pd = projectDatabase(db, photo.camera);
          for (std::size_t k = 0; k < in.strokes.size(); ++k) {
            std::map<std::string, std::pair<double, std::string>> fam;
            for (std::size_t e = 0; e < db.size(); ++e) {
              const std::string& n = db.examples[e].name;
              const std::string f = n.substr(0, n.rfind('-'));
              const double c = exampleStrokeCost(db.examples[e].strands, photo.camera, in.strokes[k], opt.retrieval) /
                               opt.retrieval.strokeSamples;
              auto it = fam.find(f);
              if (it == fam.end() || c < it->second.first) fam[f] = {c, n + (db.examples[e].mirrored ? "m" : "")};
            }
            std::printf("    stroke %zu best per family:", k);
            for (const auto& [f, v] : fam) std::printf(" %s %.2f", v.second.c_str(), v.first);
            std::printf("\n");
          }
          // HAIRDIG_SV_FAMILIES="e1 e2 ..." (example indices) with HAIRDIG_SV_DUMP: the photo with the
          // strokes (white) and each listed example's best strand per stroke (colours in order);
          // HAIRDIG_SV_ROOTS=1 adds the strands rooted near each stroke's root. Session 15, the
          // straight-long back view (seed 502, 1024 px): the truth's strands from near the crown
          // fall in narrow bands, the regrown straight-long examples' strands from there spread
          // wider, so strokes 0 and 2 cost 39-54 px against them and 22-27 px against curly-37.
          std::istringstream lst(std::getenv("HAIRDIG_SV_FAMILIES"));
          std::vector<int> show;
          for (int e; lst >> e;) show.push_back(e);
          if (dump && !show.empty()) {
            Photo img = photo.image;
            const std::uint8_t colours[4][3] = {{0, 255, 0}, {255, 0, 0}, {0, 128, 255}, {255, 255, 0}};
            auto dot = [&](const Eigen::Vector2f& q, const std::uint8_t* c) {
              for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                  const int x = int(q.x()) + dx, y = int(q.y()) + dy;
                  if (x < 0 || y < 0 || x >= img.width || y >= img.height) continue;
                  for (int ch = 0; ch < 3; ++ch) img.row(y)[x * img.channels + ch] = c[ch];
                }
            };
            const Eigen::Vector2f size(float(img.width), float(img.height));
            for (std::size_t k = 0; k < in.strokes.size(); ++k) {
              const auto samples = resampleStroke(in.strokes[k], opt.retrieval.strokeSamples);
              for (std::size_t si = 0; si < show.size() && si < 4; ++si) {
                const auto& ex = db.examples[std::size_t(show[si])];
                const auto& pts = pd.points[std::size_t(show[si])];
                double best = 1e300;
                std::size_t bs = 0;
                for (std::size_t st = 0; st < ex.strands.strandCount(); ++st) {
                  const std::span<const Eigen::Vector2f> sp(pts.data() + ex.strands.strandBegin(st),
                                                           ex.strands.strandEnd(st) - ex.strands.strandBegin(st));
                  const double c = strokeMatchCost(samples, sp, opt.retrieval, size);
                  if (c < best) best = c, bs = st;
                }
                std::printf("    stroke %zu: %s strand %zu cost %.2f px\n", k, ex.name.c_str(), bs, best / double(samples.size()));
                for (std::size_t i = ex.strands.strandBegin(bs); i < ex.strands.strandEnd(bs); ++i) dot(pts[i], colours[si]);
              }
              if (std::getenv("HAIRDIG_SV_ROOTS")) {
                // Every strand of the first listed example and of the truth rooted within 25 px of
                // the stroke's root (first colour / magenta).
                const auto& ex = db.examples[std::size_t(show[0])];
                const auto& pts = pd.points[std::size_t(show[0])];
                const std::uint8_t magenta[3] = {255, 0, 255};
                for (std::size_t st = 0; st < ex.strands.strandCount(); ++st)
                  if ((pts[ex.strands.strandBegin(st)] - samples[0]).norm() < 25.f)
                    for (std::size_t i = ex.strands.strandBegin(st); i < ex.strands.strandEnd(st); ++i) dot(pts[i], colours[0]);
                for (std::size_t st = 0; st < truth.strandCount(); st += 4) {
                  Eigen::Vector2d r0;
                  if (!photo.camera.project(truth.root(st).cast<double>(), r0) || (r0.cast<float>() - samples[0]).norm() > 25.f) continue;
                  for (const Vec3f& q : truth.strand(st)) {
                    Eigen::Vector2d pq;
                    if (photo.camera.project(q.cast<double>(), pq)) dot(pq.cast<float>(), magenta);
                  }
                }
              }
              const std::uint8_t white[3] = {255, 255, 255};
              for (const auto& q : resampleStroke(in.strokes[k], 200)) dot(q, white);
            }
            writePhoto(std::string(dump) + "/families.png", img);
          }
        }
      }
      std::fflush(stdout);
    }
}

// Stage study (development aid): the pipeline up to cutting once, then variants of the
// strand-shape stages scored side by side. HAIRDIG_SV_SCENES as above.
// A held-out scene rendered from one view (size x size) with strokes traced from its truth, as
// the inputs of the pipeline up to the cut (no deformation, no strand shapes): what the stage
// probes score.
struct StageScene : RenderedScene {
  SingleViewInputs inputs;
  SingleViewOptions options;
  std::string label;   // "preset view"
};

StageScene stageScene(const Scene& sc, const std::string& view, int size, const HairstyleDatabase& db, Progress& np) {
  StageScene scene;
  static_cast<RenderedScene&>(scene) = renderScene(sc, view, size, np);
  scene.inputs.photo = scene.photo.image;
  scene.inputs.camera = scene.photo.camera;
  scene.inputs.mask = scene.photo.hairMask;
  scene.inputs.database = &db;
  scene.inputs.strokes = traceStrokesFromTruth(scene.truth, scene.photo.camera, sc.strokes, sc.seed, &defaultHead());
  scene.options.deform = false;
  scene.options.refineShapes = false;
  scene.label = sc.preset + " " + view;
  return scene;
}

// The one scene a probe studies: the first entry of HAIRDIG_SV_SCENES (1..9, style-major), else
// `fallback`, at HAIRDIG_SV_SIZE px (768 unless set).
StageScene probeScene(int fallback, const HairstyleDatabase& db, Progress& np) {
  const std::set<int> only = selectedScenes();
  const int which = only.empty() ? fallback : *only.begin();
  const std::vector<Scene> scenes = heldOutScenes();
  const std::vector<std::string> views = {"front", "right", "back"};
  const int size = std::getenv("HAIRDIG_SV_SIZE") ? std::atoi(std::getenv("HAIRDIG_SV_SIZE")) : 768;
  return stageScene(scenes[std::size_t((which - 1) / 3)], views[std::size_t((which - 1) % 3)], size, db, np);
}

TEST(SingleViewAccuracy, StageVariants) {
  const char* env = std::getenv("HAIRDIG_SV_CACHE");
  NullProgress np;
  const HairstyleDatabase db = loadOrBuildDefaultDatabase(env ? env : defaultDatabaseCacheDir(), np);
  const std::set<int> only = selectedScenes();
  const std::vector<Scene> scenes = heldOutScenes();
  const std::vector<std::string> views = {"front", "right", "back"};
  const int size = std::getenv("HAIRDIG_SV_SIZE") ? std::atoi(std::getenv("HAIRDIG_SV_SIZE")) : 768;
  int run = 0;
  for (const auto& sc : scenes)
    for (const auto& view : views) {
      ++run;
      if (!only.empty() && !only.count(run)) continue;
      const StageScene scene = stageScene(sc, view, size, db, np);
      const Hairstyle& truth = scene.truth;
      const RenderedPhoto& photo = scene.photo;
      const RenderedPhoto& truthRender = scene.truthRender;
      const SingleViewResult r = runSingleView(scene.inputs, scene.options, np);
      double mapErr = 0;
      std::size_t mapN = 0;
      for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
          if (photo.hairMask.row(y)[x]) {
            const std::size_t i = r.orientation.index(x, y);
            mapErr += orientationAngleDifference(r.orientation.angle[i], truthRender.orientation.angle[i]);
            ++mapN;
          }
      std::printf("%s %s: map error %.1f deg\n", sc.preset.c_str(), view.c_str(), mapN ? mapErr / mapN * 57.29578 : 0.0);
      auto score = [&](const char* name, const Hairstyle& h) {
        const auto s = scoreSingleView(h, truthRender, truth, photo.camera, defaultHead(), np);
        std::printf("  %-28s IoU %.3f ori %4.1f F1 %.3f P %.3f R %.3f\n", name, s.silhouetteIoU, s.orientationErrorDeg,
                    s.f1, s.precision, s.recall);
        std::fflush(stdout);
      };
      score("combined", r.combined);
      score("cut (default)", r.cut);
      const HeadDepthMap hd = renderHeadDepth(defaultHead(), photo.camera);
      for (int v = 0; v < 3; ++v) {
        StrandCutterOptions co;
        if (v == 0) co.keepOutsideImage = false;
        if (v == 1) co.removeOutsideRoots = false;
        if (v == 2) co.lengthVariation = 0;
        CutStats st;
        const Hairstyle c = cutStrands(r.combined, r.hairMask, photo.camera, &hd, co, &st);
        std::printf("  cut stats: in %zu cut %zu removed %zu\n", st.strandsIn, st.strandsCut, st.strandsRemoved);
        score(v == 0 ? "cut image border" : v == 1 ? "cut keep roots" : "cut no variation", c);
      }
      const auto visible = visibleRoots(r.cut, photo.camera, &hd);
      Hairstyle d = r.cut;
      deformStrandsToOrientationMap(d, photo.camera, r.orientation, visible, StrandDeformationOptions{}, np);
      score("deformed (anchored)", d);
      score("  + shapes keep 2-D dw 0.5", refineStrandShapes(d, photo.camera, StrandShapeOptions{}, np, nullptr, &visible));
    }
}

// Automatic head alignment on real photographs (development aid): HAIRDIG_SV_PHOTOS is a
// space-separated list of image files; prints the detected face and eyes, or the error message.
TEST(SingleViewAccuracy, RealPhotoAlignment) {
  const char* env = std::getenv("HAIRDIG_SV_PHOTOS");
  if (!env) GTEST_SKIP() << "HAIRDIG_SV_PHOTOS not set";
  std::istringstream in(env);
  for (std::string file; in >> file;) {
    Photo p = readPhoto(file);
    p.path = file;
    try {
      const HeadAlignment a = alignHeadAutomatic(p, {});
      std::printf("%s (%dx%d): face %d,%d %dx%d, eyes %s (%.0f,%.0f) (%.0f,%.0f), roll %.1f deg, depth %.0f mm\n",
                  file.c_str(), p.width, p.height, a.face[0], a.face[1], a.face[2], a.face[3],
                  a.eyesDetected ? "detected" : "estimated from the face box", a.leftEye.x(), a.leftEye.y(),
                  a.rightEye.x(), a.rightEye.y(), a.rollDeg, a.depthMm);
    } catch (const InputError& e) {
      std::printf("%s: InputError: %s\n", file.c_str(), e.what());
    }
  }
}

// Combination probe (development aid): for the truth strands of one scene
// (HAIRDIG_SV_SCENES, first entry) whose points project into the truth mask but not into the
// combined hairstyle's render, counts per label how often such a point's cell carries that label,
// lies inside that label's volume and inside the combined volume, and the mean agreement of the
// combined field with the truth tangent there.
TEST(SingleViewAccuracy, CombinationProbe) {
  const char* env = std::getenv("HAIRDIG_SV_CACHE");
  NullProgress np;
  const HairstyleDatabase db = loadOrBuildDefaultDatabase(env ? env : defaultDatabaseCacheDir(), np);
  StageScene scene = probeScene(7, db, np);
  const Hairstyle& truth = scene.truth;
  const RenderedPhoto& photo = scene.photo;
  applyOptionOverrides(scene.options);
  const SingleViewResult r = runSingleView(scene.inputs, scene.options, np);
  PhotoRenderOptions to;
  to.camera = photo.camera;
  to.supersample = 1;
  const RenderedPhoto comb = renderPhoto(r.combined, defaultHead(), to, np);
  const std::size_t L = r.matches.size();
  std::vector<std::size_t> label(L, 0), inLabelVolume(L, 0), inCombined(L, 0);
  std::vector<double> agree(L, 0);
  std::size_t missed = 0;
  const HeadDepthMap hd = renderHeadDepth(defaultHead(), photo.camera);
  for (std::size_t s = 0; s < truth.strandCount(); ++s) {
    const auto pts = truth.strand(s);
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      Eigen::Vector2d px;
      if (!photo.camera.project(pts[i].cast<double>(), px)) continue;
      const int x = int(px.x()), y = int(px.y());
      if (x < 0 || y < 0 || x >= 768 || y >= 768) continue;
      if (!photo.hairMask.row(y)[x] || comb.hairMask.row(y)[x]) continue;
      if (hd.occluded(photo.camera, pts[i], 2.f)) continue;
      int cx, cy, cz;
      if (!r.combination.labels.cellOf(pts[i], cx, cy, cz)) continue;
      ++missed;
      const std::size_t l = std::size_t(r.combination.labels.at(cx, cy, cz));
      ++label[l];
      inLabelVolume[l] += r.combination.volumes[l].at(cx, cy, cz) > 0;
      inCombined[l] += r.combination.occupancy.at(cx, cy, cz) > 0;
      const Vec3f t = (pts[i + 1] - pts[i]).normalized();
      agree[l] += r.combination.combined.direction.at(cx, cy, cz).dot(t);
    }
  }
  std::printf("%s: %zu visible truth points missed by H_c\n", scene.label.c_str(), missed);
  for (std::size_t l = 0; l < L; ++l)
    std::printf("  label %zu %-26s cells %6zu: missed points %6zu, in its volume %6zu, in combined volume %6zu, "
                "field . tangent %.2f\n",
                l, db.examples[std::size_t(r.matches[l].example)].name.c_str(), r.combination.cellsPerLabel[l], label[l],
                inLabelVolume[l], inCombined[l], label[l] ? agree[l] / double(label[l]) : 0.0);
}

// Orientation floor probe (development aid): per scene (HAIRDIG_SV_SCENES), the mean
// 2-D orientation error against the truth render (scoringSupersample, the harness's reference) of the
// photo's own orientation (supersample 2), of the photo's Gabor map, and of the truth orientation
// smoothed in a (2r+1)^2 window (doubled-angle mean): how far from the per-pixel truth even a
// perfect smooth estimate of the hair flow stays.
TEST(SingleViewAccuracy, OrientationFloor) {
  NullProgress np;
  const std::set<int> only = selectedScenes();
  const std::vector<Scene> scenes = heldOutScenes();
  const std::vector<std::string> views = {"front", "right", "back"};
  const int size = std::getenv("HAIRDIG_SV_SIZE") ? std::atoi(std::getenv("HAIRDIG_SV_SIZE")) : 768;
  int run = 0;
  for (const auto& sc : scenes)
    for (const auto& view : views) {
      ++run;
      if (!only.empty() && !only.count(run)) continue;
      const RenderedScene scene = renderScene(sc, view, size, np);
      const RenderedPhoto& photo = scene.photo;
      const RenderedPhoto& t = scene.truthRender;
      const OrientationMap map = computeOrientationMap(photo.image, &photo.hairMask, OrientationMap2DOptions{}, np);
      auto error = [&](auto angleAt) {
        double e = 0;
        std::size_t n = 0;
        for (int y = 0; y < size; ++y)
          for (int x = 0; x < size; ++x)
            if (t.hairMask.row(y)[x] && photo.hairMask.row(y)[x]) {
              e += orientationAngleDifference(angleAt(x, y), t.orientation.angle[t.orientation.index(x, y)]);
              ++n;
            }
        return n ? e / double(n) * 57.29578 : 90.0;
      };
      std::printf("%s %s: photo ss2 %.1f, Gabor map %.1f", sc.preset.c_str(), view.c_str(),
                  error([&](int x, int y) { return photo.orientation.angle[photo.orientation.index(x, y)]; }),
                  error([&](int x, int y) { return map.angle[map.index(x, y)]; }));
      for (int r : {1, 2, 4, 8}) {
        auto smoothed = [&](int x, int y) {
          double c = 0, s = 0;
          for (int dy = -r; dy <= r; ++dy)
            for (int dx = -r; dx <= r; ++dx) {
              const int u = x + dx, v = y + dy;
              if (u < 0 || v < 0 || u >= size || v >= size || !t.hairMask.row(v)[u]) continue;
              const float a = t.orientation.angle[t.orientation.index(u, v)];
              c += std::cos(2 * a);
              s += std::sin(2 * a);
            }
          double a = 0.5 * std::atan2(s, c);
          if (a < 0) a += 3.14159265358979323846;
          return float(a);
        };
        std::printf(", truth smoothed r=%d %.1f", r, error(smoothed));
      }
      std::printf("\n");
      std::fflush(stdout);
    }
}

// Database example probe (development aid): for the default-database styles given by
// index in HAIRDIG_SV_EXAMPLES, the overlay of the synthesised source (red) and the stored,
// regrown example (green) from HAIRDIG_SV_VIEW (front), written to HAIRDIG_SV_DUMP, and the IoU.
TEST(SingleViewAccuracy, DatabaseExampleProbe) {
  const char* env = std::getenv("HAIRDIG_SV_CACHE");
  const char* dump = std::getenv("HAIRDIG_SV_DUMP");
  const char* list = std::getenv("HAIRDIG_SV_EXAMPLES");
  if (!dump || !list) GTEST_SKIP() << "HAIRDIG_SV_DUMP and HAIRDIG_SV_EXAMPLES not set";
  const std::string view = std::getenv("HAIRDIG_SV_VIEW") ? std::getenv("HAIRDIG_SV_VIEW") : "front";
  NullProgress np;
  const HairstyleDatabase db = loadOrBuildDefaultDatabase(env ? env : defaultDatabaseCacheDir(), np);
  const auto styles = defaultDatabaseStyles();
  std::istringstream in(list);
  for (std::size_t i; in >> i;) {
    ASSERT_LT(i, styles.size());
    const Hairstyle source = synthesizeHairstyle(defaultHead(), styles[i], np);
    PhotoRenderOptions to;
    to.camera = viewCamera(view, 768, 768);
    to.supersample = scoringSupersample;
    const RenderedPhoto t = renderPhoto(source, defaultHead(), to, np);
    const SingleViewScores s = scoreSingleView(db.examples[i].strands, t, source, to.camera, defaultHead(), np);
    std::printf("%s: IoU %.3f ori %.1f F1 %.3f P %.3f R %.3f\n", db.examples[i].name.c_str(), s.silhouetteIoU,
                s.orientationErrorDeg, s.f1, s.precision, s.recall);
    dumpOverlay(std::string(dump) + "/example-" + db.examples[i].name + "-" + view + ".png", t.hairMask,
                db.examples[i].strands, to.camera);
  }
}

// Demo probe (development aid): the single-view case of `hairdig demo` (wavy seed 1,
// 10 000 strands, front 1024 x 1024, 5 strokes traced with seed 1, automatic hair mask) with
// HAIRDIG_SV_OPT overrides; prints the retrieved examples and the stage and baseline scores.
TEST(SingleViewAccuracy, DemoCase) {
  const char* env = std::getenv("HAIRDIG_SV_CACHE");
  NullProgress np;
  const HairstyleDatabase db = loadOrBuildDefaultDatabase(env ? env : defaultDatabaseCacheDir(), np);
  const Scene sc{"wavy", 1, 5};
  const RenderedScene scene = renderScene(sc, "front", 1024, np);
  SingleViewInputs in;
  in.photo = scene.photo.image;
  in.camera = scene.photo.camera;
  in.database = &db;
  in.strokes = traceStrokesFromTruth(scene.truth, scene.photo.camera, sc.strokes, sc.seed, &defaultHead());
  SingleViewOptions opt;
  opt.seed = 1;
  applyOptionOverrides(opt);
  if (std::getenv("HAIRDIG_SV_TRUTHMASK")) in.mask = scene.photo.hairMask;
  const SingleViewResult r = runSingleView(in, opt, np);
  for (std::size_t k = 0; k < r.matches.size(); ++k)
    std::printf("  stroke %zu: %-28s mean %.2f px, %zu cells\n", k,
                (db.examples[std::size_t(r.matches[k].example)].name +
                 (db.examples[std::size_t(r.matches[k].example)].mirrored ? " (m)" : ""))
                    .c_str(),
                r.matches[k].cost / std::max(1, r.matches[k].samples), r.combination.cellsPerLabel[k]);
  for (std::size_t k = 0; k < r.consensusCosts.size(); ++k) std::printf("  consensus of match %zu: %.2f px\n", k, r.consensusCosts[k]);
  if (std::getenv("HAIRDIG_SV_FAMILIES"))
    for (std::size_t k = 0; k < in.strokes.size(); ++k) {
      std::printf("  stroke %zu:", k);
      for (const auto& m : r.matches)
        std::printf(" %s%s %.2f", db.examples[std::size_t(m.example)].name.c_str(),
                    db.examples[std::size_t(m.example)].mirrored ? "m" : "",
                    exampleStrokeCost(db.examples[std::size_t(m.example)].strands, r.camera, in.strokes[k], opt.retrieval) /
                        opt.retrieval.strokeSamples);
      std::printf("\n");
    }
  std::size_t maskInter = 0, maskUnion = 0;
  for (int y = 0; y < 1024; ++y)
    for (int x = 0; x < 1024; ++x) {
      const bool a = scene.truthRender.hairMask.row(y)[x] != 0, b = r.hairMask.row(y)[x] != 0;
      maskInter += a && b;
      maskUnion += a || b;
    }
  std::printf("  mask (%s) IoU with the truth %.3f\n", r.maskSource.c_str(), maskUnion ? double(maskInter) / maskUnion : 0.0);
  auto score = [&](const char* name, const Hairstyle& h) {
    const auto s = scoreSingleView(h, scene.truthRender, scene.truth, scene.photo.camera, defaultHead(), np);
    std::printf("  %-10s IoU %.3f ori %4.1f (filtered %4.1f) F1 %.4f P %.3f R %.3f\n", name, s.silhouetteIoU,
                s.orientationErrorDeg, s.orientationErrorFilteredDeg, s.f1, s.precision, s.recall);
    std::fflush(stdout);
  };
  score("combined", r.combined);
  score("fitted", r.fitted);
  score("cut", r.cut);
  score("deformed", r.deformed);
  score("final", r.strands);
  score("baseline", baselineHairstyle(r, db, defaultHead(), opt.strands, np, opt.retrieval));
}

// Silhouette probe (development aid): for the first scene of HAIRDIG_SV_SCENES, the
// truth-mask pixels the cut hairstyle's render misses, and how many of them have a cut strand
// point projecting onto them that the head hides (hair behind the shoulders where the photo shows
// it in front) or no point at all; with the image rows split in thirds.
TEST(SingleViewAccuracy, SilhouetteProbe) {
  const char* env = std::getenv("HAIRDIG_SV_CACHE");
  NullProgress np;
  const HairstyleDatabase db = loadOrBuildDefaultDatabase(env ? env : defaultDatabaseCacheDir(), np);
  StageScene scene = probeScene(1, db, np);
  applyOptionOverrides(scene.options);
  const SingleViewResult r = runSingleView(scene.inputs, scene.options, np);
  PhotoRenderOptions to;
  to.camera = scene.photo.camera;
  to.supersample = 1;
  const RenderedPhoto cut = renderPhoto(r.cut, defaultHead(), to, np);
  const HeadDepthMap hd = renderHeadDepth(defaultHead(), to.camera);
  const int W = to.camera.width, H = to.camera.height;
  std::vector<std::uint8_t> hidden(std::size_t(W) * std::size_t(H), 0);
  for (const auto& p : r.cut.points()) {
    Eigen::Vector2d px;
    if (!to.camera.project(p.cast<double>(), px)) continue;
    const int x = int(px.x()), y = int(px.y());
    if (x < 0 || y < 0 || x >= W || y >= H) continue;
    if (hd.occluded(to.camera, p, 2.f)) hidden[std::size_t(y) * W + x] = 1;
  }
  std::size_t missed[3] = {0, 0, 0}, behind[3] = {0, 0, 0}, extra[3] = {0, 0, 0};
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const bool t = scene.truthRender.hairMask.row(y)[x] != 0, c = cut.hairMask.row(y)[x] != 0;
      if (c && !t) ++extra[(3 * y) / H];
      if (!t || c) continue;
      ++missed[(3 * y) / H];
      bool h = false;
      for (int dy = -1; dy <= 1 && !h; ++dy)
        for (int dx = -1; dx <= 1 && !h; ++dx)
          if (x + dx >= 0 && y + dy >= 0 && x + dx < W && y + dy < H) h = hidden[std::size_t(y + dy) * W + x + dx];
      behind[(3 * y) / H] += h;
    }
  std::printf("%s: missed pixels top/middle/bottom %zu/%zu/%zu, of them behind the head %zu/%zu/%zu; extra %zu/%zu/%zu\n",
              scene.label.c_str(), missed[0], missed[1], missed[2], behind[0], behind[1], behind[2],
              extra[0], extra[1], extra[2]);
  std::printf("  depth fit: uncovered %zu, covered %zu, candidates %zu, strands moved %zu, mean move %.1f mm\n",
              r.depthFit.uncoveredPixels, r.depthFit.coveredPixels, r.depthFit.candidates, r.depthFit.strandsMoved,
              double(r.depthFit.meanMoveMm));
  if (const char* dump = std::getenv("HAIRDIG_SV_DUMP"))
    dumpOverlay(std::string(dump) + "/probe-cut.png", scene.truthRender.hairMask, r.cut, scene.photo.camera);
}
