// Hairstyle database: regrown examples are rooted on the scalp and follow the source; mirrored
// copies are exact mirrors; the cache file round-trips and rejects damaged or foreign files.
#include "SingleViewFixture.h"

#include "algorithms/common/StrandMetrics.h"
#include "io/AtomicFile.h"
#include "model/Error.h"

#include <gtest/gtest.h>

#include <filesystem>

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
  EXPECT_EQ(presets.size(), hairstylePresetNames().size());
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
