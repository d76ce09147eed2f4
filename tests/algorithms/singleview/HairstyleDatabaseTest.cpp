// Hairstyle database: regrown examples are rooted on the scalp and follow the source; mirrored
// copies are exact mirrors; the cache file round-trips and rejects damaged or foreign files.
#include "TestPaths.h"
#include "SingleViewFixture.h"

#include "algorithms/common/StrandMetrics.h"
#include "algorithms/database/DatabaseRecipe.h"
#include "algorithms/database/DefaultDatabase.h"
#include "io/AtomicFile.h"
#include "model/Error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>

using namespace hairdig;
namespace fs = std::filesystem;

TEST(HairstyleDatabase, ExamplesAreRegrownFromTheScalpAndResembleTheSource) {
  const HairstyleDatabase& db = test::tinyDatabase();
  ASSERT_EQ(db.size(), 6u);
  for (const auto& e : db.examples) {
    EXPECT_GT(e.strands.strandCount(), 300u) << e.name;
    for (std::size_t s = 0; s < e.strands.strandCount(); ++s) {
      ASSERT_EQ(e.strands.strandSize(s), 16u);
      EXPECT_LT(std::abs(defaultHeadSdf(e.mirrored ? Vec3f(-e.strands.root(s).x(), e.strands.root(s).y(), e.strands.root(s).z())
                                                   : e.strands.root(s))), 3.f);
    }
  }
  // The long style's regrown strands lie near its source (coarse F1 at 8 mm / 40 deg).
  const Hairstyle src = test::tinyStyle("straight-long", 11);
  EvalOptions eo;
  eo.thresholds = {{8.f, 40.f}};
  NullProgress np;
  const auto r = evaluateStrands(db.examples[1].strands, src, eo, np);
  EXPECT_GT(r.thresholds[0].precision, 0.7);
  // Long regrown strands are longer than short-style ones.
  double shortLen = 0, longLen = 0;
  for (std::size_t s = 0; s < db.examples[0].strands.strandCount(); ++s) shortLen += db.examples[0].strands.strandLength(s);
  for (std::size_t s = 0; s < db.examples[1].strands.strandCount(); ++s) longLen += db.examples[1].strands.strandLength(s);
  EXPECT_GT(longLen / db.examples[1].strands.strandCount(), 2.5 * shortLen / db.examples[0].strands.strandCount());
}

TEST(HairstyleDatabase, MirrorFlipsX) {
  const HairstyleDatabase& db = test::tinyDatabase();
  const auto& a = db.examples[0];
  const auto& m = db.examples[3];
  ASSERT_TRUE(m.mirrored);
  ASSERT_EQ(a.strands.pointCount(), m.strands.pointCount());
  for (std::size_t i = 0; i < a.strands.pointCount(); ++i) {
    EXPECT_EQ(a.strands.points()[i].x(), -m.strands.points()[i].x());
    EXPECT_EQ(a.strands.points()[i].y(), m.strands.points()[i].y());
  }
}

TEST(HairstyleDatabase, CacheRoundTripAndDamage) {
  const HairstyleDatabase& db = test::tinyDatabase();
  const fs::path dir = fs::temp_directory_path() / ("hairdig-hdb-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / "db.hdb").string();
  writeHairstyleDatabase(path, db);
  const HairstyleDatabase back = readHairstyleDatabase(path, db.hash);
  ASSERT_EQ(back.size(), db.size());
  EXPECT_EQ(back.headFingerprint, db.headFingerprint);
  for (std::size_t i = 0; i < db.size(); ++i) {
    EXPECT_EQ(back.examples[i].name, db.examples[i].name);
    EXPECT_EQ(back.examples[i].mirrored, db.examples[i].mirrored);
    EXPECT_EQ(back.examples[i].strands.points(), db.examples[i].strands.points());
  }
  EXPECT_THROW(readHairstyleDatabase(path, db.hash + 1), InputError);
  std::string bytes = readWholeFile(path);
  writeFileAtomically(path, bytes.substr(0, bytes.size() / 2));
  try {
    readHairstyleDatabase(path);
    FAIL() << "truncated file accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("byte offset"), std::string::npos) << e.what();
  }
  bytes[0] = 'X';
  writeFileAtomically(path, bytes);
  EXPECT_THROW(readHairstyleDatabase(path), InputError);
  writeFileAtomically(path, std::string("HDHSDB\r\n\x07\x00\x00\x00", 12));
  try {
    readHairstyleDatabase(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("version 7"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

TEST(HairstyleDatabase, DefaultStylesAreVariedAndAtLeastSixty) {
  const auto styles = defaultDatabaseStyles();
  EXPECT_GE(styles.size(), 60u);
  std::set<std::string> presets;
  for (const auto& s : styles) presets.insert(s.preset);
  EXPECT_GE(presets.size(), 6u);
}

// Issue 26: the larger recipe resources/database/portraits.json (not the default, see
// docs/experiments.md) holds >= 300 styles spanning what portraits show: lengths from pixie to
// chest, bobs at ear, chin and shoulder, full / side-swept / curtain fringes and none, left /
// centre / right partings and none (right = the mirrored copies of left), layers, waves, curls and
// 10-40 mm of volume.
TEST(HairstyleDatabase, PortraitsRecipeSpansWhatPortraitsShow) {
  const std::string path = std::string(HAIRDIG_TEST_DATA_DIR) + "/../../resources/database/portraits.json";
  const auto styles = parseDatabaseRecipe(readWholeFile(path), path).styles;
  EXPECT_GE(styles.size(), 300u);
  std::set<std::string> presets;
  std::set<float> bobCuts;
  int pixie = 0, chest = 0, full = 0, side = 0, curtain = 0, parted = 0, noParting = 0, layered = 0, wavy = 0,
      curly = 0, voluminous = 0, veryVoluminous = 0;
  for (const auto& s : styles) {
    presets.insert(s.preset);
    if (s.preset.rfind("bob", 0) == 0) bobCuts.insert(s.bobCutHeight);
    const float len = s.length.value_or(0.f);
    pixie += s.preset == "straight-short" && len > 0 && len <= 60;
    chest += len >= 420;
    full += (s.fringeSweep && *s.fringeSweep == 0 && !s.fringeSplay) || (s.preset == "bob-bangs" && !s.fringeSweep);
    side += s.fringeSweep && std::abs(*s.fringeSweep) >= 1;
    curtain += s.fringeSplay && *s.fringeSplay >= 0.5f;
    parted += s.partingX && std::abs(*s.partingX) >= 15;
    noParting += s.partingStrength && *s.partingStrength < 0.5f;
    layered += s.layering && *s.layering >= 0.3f;
    wavy += s.waveAmplitude && *s.waveAmplitude > 0;
    curly += s.curlRadius && *s.curlRadius > 0;
    voluminous += s.volume && *s.volume >= 10;
    veryVoluminous += s.volume && *s.volume >= 30;
  }
  EXPECT_EQ(presets.size(), hairstylePresetNames().size());
  EXPECT_TRUE(bobCuts.count(-35.f) && bobCuts.count(-110.f) && bobCuts.count(-200.f));   // ear, chin, shoulder
  for (int n : {pixie, chest, full, side, curtain, parted, noParting, layered, wavy, curly}) EXPECT_GE(n, 6);
  EXPECT_GE(voluminous, 100);
  EXPECT_GE(veryVoluminous, 15);
}

TEST(HairstyleDatabase, FolderWithoutStrandsIsAClearError) {
  const fs::path dir = fs::temp_directory_path() / ("hairdig-hdb-empty-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  NullProgress np;
  try {
    buildDatabaseFromFolder(dir.string(), {}, defaultHead(), test::tinyDatabaseOptions(), np);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no strand file"), std::string::npos);
  }
  fs::remove_all(dir);
}
