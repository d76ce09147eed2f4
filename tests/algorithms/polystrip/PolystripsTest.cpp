// Polystrips (6.3.1) and scalp-coverage patching (6.3.5).
#include "algorithms/polystrip/PolystripExport.h"
#include "algorithms/polystrip/PolystripPatching.h"
#include "algorithms/polystrip/Polystrips.h"
#include "algorithms/scene/DefaultHead.h"
#include "algorithms/synth/HairstyleSynthesizer.h"
#include "model/Error.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using namespace hairdig;

TEST(Polystrips, EveryStrandCoveredOnceLongestFirst) {
  const Hairstyle h = synthesizePreset("straight-short", 1500);
  NullProgress np;
  const std::vector<Polystrip> strips = buildPolystrips(h, PolystripOptions{}, np);
  ASSERT_FALSE(strips.empty());
  EXPECT_LT(strips.size(), h.strandCount() / 2) << "strands are grouped, not one strip each";
  std::size_t covered = 0;
  float longest = 0;
  for (std::size_t s = 0; s < h.strandCount(); ++s) longest = std::max(longest, h.strandLength(s));
  EXPECT_NEAR(strips[0].lengthMm(), longest, 0.05f * longest);
  const PolystripOptions o;
  for (const Polystrip& s : strips) {
    covered += s.strands;
    EXPECT_GE(s.strands, 1u);
    EXPECT_FALSE(s.patch);
    EXPECT_GE(s.leftWidthMm, o.initialHalfWidthMm);
    EXPECT_LE(s.rightWidthMm, o.maxHalfWidthMm);
    ASSERT_EQ(s.center.size(), o.samples);
    for (std::size_t i = 0; i < s.center.size(); ++i) {
      const Vec3f t = (s.center[std::min(i + 1, s.center.size() - 1)] - s.center[i > 0 ? i - 1 : 0]).normalized();
      EXPECT_NEAR(s.binormal[i].norm(), 1.f, 1e-4f);
      EXPECT_LT(std::abs(s.binormal[i].dot(t)), 0.05f);
      EXPECT_LT(std::abs(s.binormal[i].dot(s.normal[i])), 1e-3f);
    }
  }
  EXPECT_EQ(covered, h.strandCount());
  EXPECT_THROW(buildPolystrips(Hairstyle{}, PolystripOptions{}, np), InputError);
}

TEST(Polystrips, AverageOfAStripWithItselfIsItself) {
  const Hairstyle h = synthesizePreset("wavy", 200);
  NullProgress np;
  const std::vector<Polystrip> strips = buildPolystrips(h, PolystripOptions{}, np);
  const Polystrip avg = averagePolystrips(strips[0], strips[0], strips[0].center.size());
  for (std::size_t i = 0; i < avg.center.size(); ++i) EXPECT_LT((avg.center[i] - strips[0].center[i]).norm(), 1e-3f);
  EXPECT_NEAR(avg.widthMm(), strips[0].widthMm(), 1e-5f);
  EXPECT_TRUE(avg.patch);
}

TEST(PolystripPatching, CoverageIncreasesWithPatching) {
  const Hairstyle h = synthesizePreset("straight-short", 600);
  NullProgress np;
  std::vector<Polystrip> strips = buildPolystrips(h, PolystripOptions{}, np);
  const std::size_t before = strips.size();
  PatchOptions po;
  po.imageSize = 128;
  po.maxIterations = 12;
  const PatchResult r = patchPolystrips(strips, defaultHead(), po, np);
  EXPECT_GT(r.before.scalpPixels, 1000u);
  EXPECT_LT(r.before.coverage, 0.999);
  EXPECT_GT(r.after.coverage, r.before.coverage + 0.05);
  EXPECT_GT(r.added, 0u);
  EXPECT_EQ(strips.size(), before + r.added);
  for (std::size_t i = before; i < strips.size(); ++i) EXPECT_TRUE(strips[i].patch);
  // The reported coverage is the coverage of the final strips.
  EXPECT_DOUBLE_EQ(scalpCoverage(strips, defaultHead(), po).coverage, r.after.coverage);
  // No strips: no coverage at all.
  EXPECT_DOUBLE_EQ(scalpCoverage({}, defaultHead(), po).coverage, 0.0);
}

TEST(PolystripExport, MeshUvsObjAndAtlasAgree) {
  const Hairstyle h = synthesizePreset("bob-bangs", 300);
  NullProgress np;
  const std::vector<Polystrip> strips = buildPolystrips(h, PolystripOptions{}, np);
  const PolystripAtlasOptions ao;
  const TriangleMesh m = polystripMesh(strips, ao);
  m.checkInvariants();
  ASSERT_EQ(m.texcoords.size(), m.vertices.size());
  std::size_t v = 0;
  for (const Polystrip& s : strips) {
    const PolystripCategory c = polystripCategory(s, ao);
    for (std::size_t i = 0; i < 3 * s.center.size(); ++i, ++v) {
      const Eigen::Vector2f uv = m.texcoords[v];
      EXPECT_GE(uv.x(), c.width / 3.f);
      EXPECT_LE(uv.x(), (c.width + 1) / 3.f);
      EXPECT_GE(uv.y(), c.length / 3.f);
      EXPECT_LE(uv.y(), (c.length + 1) / 3.f);
    }
  }
  const auto j = polystripAtlasJson(strips, ao);
  EXPECT_EQ(j["triangles"].get<std::size_t>(), m.faces.size());
  EXPECT_EQ(j["strips"].size(), strips.size());
  const fs::path path = fs::temp_directory_path() / ("hairdig-strips-" + std::to_string(::getpid()) + ".obj");
  writePolystripObj(path.string(), strips, ao);
  std::ifstream in(path);
  std::string line;
  std::size_t nv = 0, nvt = 0, nf = 0;
  while (std::getline(in, line)) {
    nv += line.rfind("v ", 0) == 0;
    nvt += line.rfind("vt ", 0) == 0;
    nf += line.rfind("f ", 0) == 0;
  }
  fs::remove(path);
  EXPECT_EQ(nv, m.vertices.size());
  EXPECT_EQ(nvt, m.vertices.size());
  EXPECT_EQ(nf, m.faces.size());
}

TEST(PolystripExperiment, AllPresets) {
  if (!std::getenv("HAIRDIG_POLY_EXPERIMENT")) GTEST_SKIP();
  const std::size_t n = std::getenv("N") ? std::atoi(std::getenv("N")) : 3000;
  for (const std::string& p : hairstylePresetNames()) {
    const Hairstyle h = synthesizePreset(p, n);
    NullProgress np;
    auto t0 = std::chrono::steady_clock::now();
    std::vector<Polystrip> strips = buildPolystrips(h, PolystripOptions{}, np);
    auto t1 = std::chrono::steady_clock::now();
    const std::size_t before = strips.size();
    CallbackProgress cp([](double f, const std::string& st) { std::fprintf(stderr, "  %.2f %s\n", f, st.c_str()); });
    PatchResult r = patchPolystrips(strips, defaultHead(), PatchOptions{}, std::getenv("VERBOSE") ? static_cast<Progress&>(cp) : np);
    auto t2 = std::chrono::steady_clock::now();
    std::fprintf(stderr, "%-15s strips %zu (+%zu patches, %d it) tris %zu coverage %.4f -> %.4f  build %.2fs patch %.2fs\n",
                p.c_str(), before, r.added, r.iterations, polystripMesh(strips, {}).faces.size(), r.before.coverage,
                r.after.coverage, std::chrono::duration<double>(t1 - t0).count(),
                std::chrono::duration<double>(t2 - t1).count());
  }
}
