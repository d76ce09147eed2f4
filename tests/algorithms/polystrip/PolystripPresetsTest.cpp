// Polystrips with scalp-coverage patching on every synth preset: the mesh is finite and lies
// within 1 m of the head (the patching once widened strips at unpatchable scalp points by
// 1.5^retries without bound: 10^36 m and inf in the .obj), patches respect the width cap, and a
// writer given a non-finite strip refuses it and leaves no file.
#include "algorithms/polystrip/PolystripExport.h"
#include "algorithms/polystrip/PolystripPatching.h"
#include "algorithms/polystrip/Polystrips.h"
#include "algorithms/scene/DefaultHead.h"
#include "algorithms/synth/HairstyleSynthesizer.h"
#include "io/WriteCheck.h"
#include "model/Error.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace hairdig;

namespace {

Eigen::AlignedBox3f headBox() {
  Eigen::AlignedBox3f box;
  for (const Vec3f& v : defaultHead().worldMesh().vertices) box.extend(v);
  return box;
}

}  // namespace

TEST(PolystripPresets, FiniteAndWithinOneMetreOfTheHead) {
  const Eigen::AlignedBox3f head = headBox();
  NullProgress np;
  PatchOptions po;
  // Small maps, 4 views and 12 patches a round keep the test fast; 24 rounds are enough for the
  // unbounded retry widening it guards against to have reached 10^3 m.
  po.imageSize = 64;
  po.views = 4;
  po.stripsPerIteration = 12;
  po.maxIterations = 24;
  PolystripOptions so;
  so.surfaceResolution = {32, 48, 32};
  for (const std::string& preset : hairstylePresetNames()) {
    SCOPED_TRACE(preset);
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<Polystrip> strips = buildPolystrips(synthesizePreset(preset, 150), so, np);
    const auto t1 = std::chrono::steady_clock::now();
    const std::size_t before = strips.size();
    const PatchResult r = patchPolystrips(strips, defaultHead(), po, np);
    const auto t2 = std::chrono::steady_clock::now();
    EXPECT_GE(r.after.coverage, r.before.coverage);
    for (std::size_t i = before; i < strips.size(); ++i) {
      EXPECT_LE(strips[i].leftWidthMm, po.maxHalfWidthMm);
      EXPECT_LE(strips[i].rightWidthMm, po.maxHalfWidthMm);
    }
    const TriangleMesh m = polystripMesh(strips, PolystripAtlasOptions{});
    float farthest = 0;
    std::size_t bad = 0;
    for (const Vec3f& v : m.vertices) {
      bad += !v.allFinite();
      if (v.allFinite()) farthest = std::max(farthest, head.exteriorDistance(v));
    }
    EXPECT_EQ(bad, 0u);
    EXPECT_LT(farthest, 1000.f);
    for (const Vec3f& n : m.normals) EXPECT_TRUE(n.allFinite());
    std::fprintf(stderr, "%-15s strips %zu + %zu patches (%d rounds), coverage %.3f -> %.3f, farthest %.1f mm (%.2f + %.2f s)\n",
                 preset.c_str(), before, r.added, r.iterations, r.before.coverage, r.after.coverage, farthest,
                 std::chrono::duration<double>(t1 - t0).count(), std::chrono::duration<double>(t2 - t1).count());
  }
}

TEST(PolystripPresets, ObjWriterRefusesNonFiniteStrips) {
  NullProgress np;
  std::vector<Polystrip> strips = buildPolystrips(synthesizePreset("wavy", 60), PolystripOptions{}, np);
  ASSERT_GE(strips.size(), 2u);
  strips[1].rightWidthMm = std::numeric_limits<float>::infinity();
  const fs::path path = fs::temp_directory_path() / ("hairdig-inf-strips-" + std::to_string(::getpid()) + ".obj");
  try {
    writePolystripObj(path.string(), strips, PolystripAtlasOptions{});
    ADD_FAILURE() << "wrote a strip of infinite width";
  } catch (const WriteRefused& e) {
    EXPECT_NE(std::string(e.what()).find("writing " + path.string() + ": vertex "), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(path));
  strips[1].rightWidthMm = 1.f;
  strips[0].center[3].y() = 2e7f;  // 20 km
  EXPECT_THROW(writePolystripObj(path.string(), strips, PolystripAtlasOptions{}), WriteRefused);
  EXPECT_FALSE(fs::exists(path));
}

TEST(PolystripPresets, PatchOptionsAreValidated) {
  NullProgress np;
  std::vector<Polystrip> strips = buildPolystrips(synthesizePreset("wavy", 60), PolystripOptions{}, np);
  PatchOptions po;
  po.maxRetries = 0;
  EXPECT_THROW(patchPolystrips(strips, defaultHead(), po, np), InputError);
  po = PatchOptions{};
  po.maxHalfWidthMm = 0;
  EXPECT_THROW(patchPolystrips(strips, defaultHead(), po, np), InputError);
}
