// Orientation probes (development aids, experiments program): where the mean 2-D orientation error of the
// single-view result comes from. HAIRDIG_SV_SCENES and HAIRDIG_SV_SEED as in SingleViewAccuracy.cpp
// (scenes 1..9, style-major: wavy, straight-long, bob-bangs x front, right, back); 768 px renders.
// - MapVariants: the photo's orientation map for the option sets of HAIRDIG_OP_VARIANTS
//   ("name:sigma=1,lambda=2.5,gamma=0.75,orientations=32,refinementIterations=3;name2:...": the
//   OrientationMap2DOptions keys of the single-view registry), its error against the
//   truth render's per-pixel orientation and against the truth smoothed over 5 x 5 pixels, and time.
// - DeformationTargets: the pipeline up to the cut once, then the Eq. 5.6 deformation towards the
//   maps of HAIRDIG_OP_DEFORM ("name:map=0|1|2|3..,alpha1=10,alpha2=10,iterations=100,all=0;..."; map 0
//   = the photo's Gabor map, 1 = the truth render's own map, 2 = the truth smoothed over 5 x 5,
//   3.. = the photo's map with the HAIRDIG_OP_VARIANTS options; all=1 deforms hidden-root strands
//   too), scored as in the harness, plus the error with both renders smoothed over 5 x 5 and the
//   distance of the result's render from the map it was deformed towards. HAIRDIG_OP_SHAPES=1 adds
//   the strand-shape stage. HAIRDIG_SV_DUMP=DIR writes each variant's render and error image.
// - DumpMaps: HAIRDIG_SV_DUMP=DIR gets the photo, the truth and Gabor maps, the Gabor map's error,
//   and a 2 x 2 sheet of crops around HAIRDIG_OP_CROP="x y".
// Measured (seed 501, 768 px, this tree): wavy right / back per-pixel map error 17.1 / 18.2; the
// truth smoothed 5 x 5 is itself 13.3 / 14.0 off its own per-pixel map (crossing waves of random
// phase); Eq. 5.6 towards the Gabor map 17.8 / 18.4, towards the smoothed truth 17.2 / 17.9,
// towards the per-pixel truth 17.8 / 18.5; with both renders smoothed 5 x 5 the Gabor-deformed
// result is 9.2 / 9.3 off.
#include "tests/algorithms/singleview/HeldOutScenes.h"
#include "algorithms/database/DefaultDatabase.h"
#include "algorithms/common/OptionRegistry.h"
#include "algorithms/common/OrientationMapOptionRegistry.h"
#include "algorithms/singleview/SingleViewEvaluation.h"
#include "algorithms/singleview/SingleViewOptionRegistry.h"
#include "algorithms/singleview/SingleViewPipeline.h"
#include "algorithms/scene/CaptureRig.h"
#include "algorithms/scene/DefaultHead.h"
#include "algorithms/synth/HairstyleSynthesizer.h"
#include "algorithms/scene/PhotoRenderer.h"
#include "io/ImageIO.h"
#include "model/Error.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <sstream>

using namespace hairdig;

namespace {

using test::heldOutViewScenes;
using test::mapError;

// The truth orientation averaged (doubled angle) over a (2r+1)^2 window of truth-mask pixels.
OrientationMap smoothedTruth(const RenderedPhoto& t, int r) {
  OrientationMap m(t.orientation.width, t.orientation.height);
  for (int y = 0; y < m.height; ++y)
    for (int x = 0; x < m.width; ++x) {
      if (!t.hairMask.row(y)[x]) continue;
      double c = 0, s = 0;
      for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx) {
          const int u = x + dx, v = y + dy;
          if (u < 0 || v < 0 || u >= m.width || v >= m.height || !t.hairMask.row(v)[u]) continue;
          const float a = t.orientation.angle[t.orientation.index(u, v)];
          c += std::cos(2 * a);
          s += std::sin(2 * a);
        }
      double a = 0.5 * std::atan2(s, c);
      if (a < 0) a += 3.14159265358979323846;
      m.angle[m.index(x, y)] = a >= 3.14159265358979 ? 0.f : float(a);
      m.confidence[m.index(x, y)] = 1.f;
    }
  return m;
}

// HAIRDIG_OP_VARIANTS="name:key=value,key=value;name2:..." (OrientationMap2DOptions keys of the
// registry: orientations sigma lambda gamma refinementIterations refinementSigma chromaWeight) or a
// built-in list.
std::vector<std::pair<std::string, OrientationMap2DOptions>> mapVariants() {
  std::vector<std::pair<std::string, OrientationMap2DOptions>> out;
  const char* env = std::getenv("HAIRDIG_OP_VARIANTS");
  const std::string spec = env ? env : "default:";
  std::istringstream in(spec);
  for (std::string item; std::getline(in, item, ';');) {
    if (item.empty()) continue;
    const auto colon = item.find(':');
    OrientationMap2DOptions o;
    OptionRegistry r("HAIRDIG_OP_VARIANTS");
    registerOrientationMapOptions(r, o);
    std::istringstream kvs(item.substr(colon + 1));
    for (std::string kv; std::getline(kvs, kv, ',');) {
      try {
        r.apply(kv);
      } catch (const InputError& e) {
        ADD_FAILURE() << e.what();
      }
    }
    out.emplace_back(item.substr(0, colon), o);
  }
  return out;
}

}  // namespace

TEST(OrientationProbe, MapVariants) {
  NullProgress np;
  const int size = 768;
  const auto variants = mapVariants();
  for (const auto& sc : heldOutViewScenes()) {
    const test::HeldOutRender r = test::renderHeldOutScene(sc, size, np);
    const OrientationMap st = smoothedTruth(r.truthRender, 2);
    std::printf("%s %s:", sc.preset.c_str(), sc.view.c_str());
    for (const auto& [name, o] : variants) {
      const auto t0 = std::chrono::steady_clock::now();
      const OrientationMap m = computeOrientationMap(r.photo.image, &r.photo.hairMask, o, np);
      const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::printf(" | %s %.1f (vs smoothed %.1f, %.2f s)", name.c_str(),
                  mapError(m, r.truthRender.orientation, r.photo.hairMask, r.truthRender.hairMask),
                  mapError(m, st, r.photo.hairMask, r.truthRender.hairMask), secs);
    }
    std::printf("\n");
    std::fflush(stdout);
  }
}

TEST(OrientationProbe, DeformationTargets) {
  NullProgress np;
  const char* env = std::getenv("HAIRDIG_SV_CACHE");
  const HairstyleDatabase db = loadOrBuildDefaultDatabase(env ? env : defaultDatabaseCacheDir(), np);
  const int size = 768;
  for (const auto& sc : heldOutViewScenes()) {
    const test::HeldOutRender pr = test::renderHeldOutScene(sc, size, np);
    SingleViewInputs in;
    in.photo = pr.photo.image;
    in.camera = pr.photo.camera;
    in.mask = pr.photo.hairMask;
    in.database = &db;
    in.strokes = traceStrokesFromTruth(pr.truth, pr.photo.camera, sc.strokes, sc.seed, &defaultHead());
    SingleViewOptions opt;
    opt.deform = false;
    opt.refineShapes = false;
    const SingleViewResult r = runSingleView(in, opt, np);
    const HeadDepthMap hd = renderHeadDepth(defaultHead(), pr.photo.camera);
    const auto visible = visibleRoots(r.cut, pr.photo.camera, &hd);
    const std::vector<std::uint8_t> all(r.cut.strandCount(), 1);
    std::size_t nVisible = 0;
    for (auto v : visible) nVisible += v;
    std::printf("%s %s: %zu strands, %zu with visible roots\n", sc.preset.c_str(), sc.view.c_str(), r.cut.strandCount(),
                nVisible);
    PhotoRenderOptions ro;
    ro.camera = pr.photo.camera;
    ro.supersample = 1;
    auto report = [&](const char* name, const Hairstyle& h, const OrientationMap* target) {
      const auto s = scoreSingleView(h, pr.truthRender, pr.truth, pr.photo.camera, defaultHead(), np);
      std::printf("  %-34s IoU %.3f ori %4.1f F1 %.3f", name, s.silhouetteIoU, s.orientationErrorDeg, s.f1);
      const RenderedPhoto rr = renderPhoto(h, defaultHead(), ro, np);
      std::printf("  both renders smoothed r2 %4.1f",
                  mapError(smoothedTruth(rr, 2), smoothedTruth(pr.truthRender, 2), rr.hairMask, pr.truthRender.hairMask));
      if (target) {
        std::printf("  render vs its target map %4.1f", mapError(rr.orientation, *target, rr.hairMask, pr.photo.hairMask));
        if (const char* dump = std::getenv("HAIRDIG_SV_DUMP")) {
          Photo err = Photo::blank(size, size, 1);
          for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x)
              if (rr.hairMask.row(y)[x] && pr.photo.hairMask.row(y)[x]) {
                const std::size_t i = rr.orientation.index(x, y);
                err.row(y)[x] = std::uint8_t(std::min(
                    255.f, orientationAngleDifference(rr.orientation.angle[i], target->angle[i]) * 57.3f / 45.f * 255.f));
              }
          const std::string stem = std::string(dump) + "/" + sc.preset + "-" + sc.view + "-" + name;
          writePhoto(stem + "-render.png", orientationMapToColor(rr.orientation));
          writePhoto(stem + "-error.png", err);
        }
      }
      std::printf("\n");
      std::fflush(stdout);
    };
    report("cut", r.cut, nullptr);
    const OrientationMap st = smoothedTruth(pr.truthRender, 2);
    std::printf("  map errors vs truth: Gabor %.1f, smoothed truth %.1f\n",
                mapError(r.orientation, pr.truthRender.orientation, pr.photo.hairMask, pr.truthRender.hairMask),
                mapError(st, pr.truthRender.orientation, pr.truthRender.hairMask, pr.truthRender.hairMask));
    std::vector<std::pair<const char*, const OrientationMap*>> maps = {
        {"Gabor", &r.orientation}, {"truth render", &pr.truthRender.orientation}, {"smoothed truth r2", &st}};
    // map=3, 4, ...: the photo's map with the options of HAIRDIG_OP_VARIANTS.
    std::vector<OrientationMap> variantMaps;
    const auto variants = mapVariants();
    for (const auto& v : variants) variantMaps.push_back(computeOrientationMap(pr.photo.image, &r.hairMask, v.second, np));
    for (std::size_t i = 0; i < variants.size(); ++i) {
      maps.emplace_back(variants[i].first.c_str(), &variantMaps[i]);
      std::printf("  map %zu (%s) vs truth %.1f\n", maps.size() - 1, variants[i].first.c_str(),
                  mapError(variantMaps[i], pr.truthRender.orientation, pr.photo.hairMask, pr.truthRender.hairMask));
    }
    // HAIRDIG_OP_DEFORM="name:key=value,...;..." deformation variants: map=0|1|2|3.., all=0|1 and the
    // StrandDeformationOptions keys of the single-view registry (alpha1 alpha2 iterations anchorToInitial ...).
    const char* denv = std::getenv("HAIRDIG_OP_DEFORM");
    std::istringstream din(denv ? denv : "gabor:map=0;gaborAll:map=0,all=1;truth:map=1;smooth:map=2;smoothAll:map=2,all=1");
    for (std::string item; std::getline(din, item, ';');) {
      if (item.empty()) continue;
      const auto colon = item.find(':');
      StrandDeformationOptions o;
      int mapIndex = 0;
      bool useAll = false;
      std::istringstream kvs(item.substr(colon + 1));
      OptionRegistry reg("HAIRDIG_OP_DEFORM");
      registerStrandDeformationOptions(reg, o);
      for (std::string kv; std::getline(kvs, kv, ',');) {
        if (kv.rfind("map=", 0) == 0) mapIndex = std::atoi(kv.c_str() + 4);
        else if (kv.rfind("all=", 0) == 0) useAll = std::atoi(kv.c_str() + 4) != 0;
        else
          try {
            reg.apply(kv);
          } catch (const InputError& e) {
            ADD_FAILURE() << e.what();
          }
      }
      Hairstyle d = r.cut;
      const auto t0 = std::chrono::steady_clock::now();
      deformStrandsToOrientationMap(d, pr.photo.camera, *maps[std::size_t(mapIndex)].second, useAll ? all : visible, o, np);
      const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const std::string name = item.substr(0, colon) + " (" + std::to_string(secs).substr(0, 4) + " s)";
      report(name.c_str(), d, maps[std::size_t(mapIndex)].second);
      if (std::getenv("HAIRDIG_OP_SHAPES")) {
        const Hairstyle f = refineStrandShapes(d, pr.photo.camera, StrandShapeOptions{}, np, nullptr, &visible);
        report("  + shapes", f, maps[std::size_t(mapIndex)].second);
      }
    }
  }
}

// HAIRDIG_SV_DUMP=DIR: per scene the photo, the truth orientation, the Gabor map (colour: hue =
// 2 angle) and the per-pixel error of the Gabor map (grey, 255 = 45 deg or more).
TEST(OrientationProbe, DumpMaps) {
  const char* dump = std::getenv("HAIRDIG_SV_DUMP");
  if (!dump) GTEST_SKIP() << "HAIRDIG_SV_DUMP not set";
  NullProgress np;
  for (const auto& sc : heldOutViewScenes()) {
    const test::HeldOutRender r = test::renderHeldOutScene(sc, 768, np);
    const OrientationMap m = computeOrientationMap(r.photo.image, &r.photo.hairMask, OrientationMap2DOptions{}, np);
    const std::string stem = std::string(dump) + "/" + sc.preset + "-" + sc.view + "-";
    writePhoto(stem + "photo.png", r.photo.image);
    writePhoto(stem + "truth.png", orientationMapToColor(r.truthRender.orientation));
    OrientationMap mc = m;
    for (auto& c : mc.confidence) c = c > 0 ? 1.f : 0.f;
    writePhoto(stem + "gabor.png", orientationMapToColor(mc));
    Photo err = Photo::blank(768, 768, 1);
    for (int y = 0; y < 768; ++y)
      for (int x = 0; x < 768; ++x)
        if (r.truthRender.hairMask.row(y)[x] && r.photo.hairMask.row(y)[x])
          err.row(y)[x] = std::uint8_t(std::min(
              255.f, orientationAngleDifference(m.angle[m.index(x, y)], r.truthRender.orientation.angle[m.index(x, y)]) *
                         57.3f / 45.f * 255.f));
    writePhoto(stem + "error.png", err);
    // A 2 x 2 sheet of 192 px crops (photo, truth, Gabor, error) around HAIRDIG_OP_CROP="x y", scaled 2x.
    int cx = 300, cy = 330;
    if (const char* c = std::getenv("HAIRDIG_OP_CROP")) std::sscanf(c, "%d %d", &cx, &cy);
    Photo sheet = Photo::blank(768, 768, 3, 0);
    const Photo truthC = orientationMapToColor(r.truthRender.orientation), gaborC = orientationMapToColor(mc);
    const Photo* tiles[4] = {&r.photo.image, &truthC, &gaborC, &err};
    for (int t = 0; t < 4; ++t)
      for (int y = 0; y < 384; ++y)
        for (int x = 0; x < 384; ++x) {
          const Photo& src = *tiles[t];
          const std::uint8_t* q = src.row(std::clamp(cy + y / 2, 0, 767)) + src.channels * std::clamp(cx + x / 2, 0, 767);
          std::uint8_t* o = sheet.row((t / 2) * 384 + y) + 3 * ((t % 2) * 384 + x);
          for (int ch = 0; ch < 3; ++ch) o[ch] = q[src.channels == 1 ? 0 : ch];
        }
    writePhoto(stem + "sheet.png", sheet);
  }
}
