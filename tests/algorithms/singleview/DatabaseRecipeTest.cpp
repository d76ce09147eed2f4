// The default database recipe comes from resources/database/default.json (compiled in): its first
// 70 styles are exactly those the code generated before the recipe became JSON (so the cached
// database of that time keeps its hash), and a bad recipe is refused with its name and key path.
#include "algorithms/database/DatabaseRecipe.h"
#include "algorithms/database/DefaultDatabase.h"
#include "model/Error.h"

#include <gtest/gtest.h>

#include <optional>
#include <string>

using namespace hairdig;

namespace {

// defaultDatabaseStyles() as code, before commit "resources: ..." (commit 00876ae).
std::vector<HairstyleSynthOptions> oldDefaultStyles() {
  std::vector<HairstyleSynthOptions> styles;
  auto add = [&](const std::string& preset, std::uint64_t seed, std::optional<float> length,
                 std::optional<float> wave, std::optional<float> curl, std::optional<float> volume,
                 std::optional<float> gravity, std::optional<float> fringeSweep = {}) {
    HairstyleSynthOptions s;
    s.preset = preset;
    s.strands = 2500;
    s.samplesPerStrand = 48;
    s.seed = 1000 + seed;
    s.length = length;
    s.waveAmplitude = wave;
    s.curlRadius = curl;
    s.volume = volume;
    s.gravity = gravity;
    s.fringeSweep = fringeSweep;
    styles.push_back(s);
  };
  std::uint64_t k = 0;
  for (float len : {50.f, 70.f, 90.f, 120.f, 150.f, 180.f})
    for (float vol : {3.f, 6.f}) add("straight-short", k++, len, {}, {}, vol, {});
  for (float len : {220.f, 300.f, 380.f, 460.f})
    for (float g : {0.7f, 1.0f}) add("straight-long", k++, len, {}, {}, {}, g);
  for (float len : {200.f, 300.f, 400.f})
    for (float amp : {5.f, 10.f, 15.f}) add("wavy", k++, len, amp, {}, {}, {});
  for (float len : {120.f, 200.f, 280.f})
    for (float r : {4.f, 7.f, 10.f}) add("curly", k++, len, {}, r, {}, {});
  for (float len : {250.f, 320.f, 400.f, 460.f})
    for (float vol : {2.f, 4.f}) add("bob-bangs", k++, len, {}, {}, vol, {});
  for (float len : {150.f, 220.f, 280.f, 360.f})
    for (float vol : {1.f, 2.5f}) add("ponytail", k++, len, {}, {}, vol, {});
  for (float len : {90.f, 160.f, 240.f, 330.f})
    for (float amp : {4.f, 8.f}) add("wavy", k++, len, amp, {}, 7.f, 0.6f);
  for (float len : {100.f, 140.f, 180.f})
    for (float vol : {3.f, 6.f}) add("straight-short", k++, len, {}, {}, vol, {}, 1.2f);
  for (float len : {250.f, 400.f}) add("bob-bangs", k++, len, {}, {}, 3.f, {}, 1.2f);
  return styles;
}

bool sameStyle(const HairstyleSynthOptions& a, const HairstyleSynthOptions& b) {
  return a.preset == b.preset && a.strands == b.strands && a.samplesPerStrand == b.samplesPerStrand &&
         a.seed == b.seed && a.length == b.length && a.lengthVariation == b.lengthVariation &&
         a.waveAmplitude == b.waveAmplitude && a.wavePeriod == b.wavePeriod && a.curlRadius == b.curlRadius &&
         a.curlPeriod == b.curlPeriod && a.clumps == b.clumps && a.clumpStrength == b.clumpStrength &&
         a.volume == b.volume && a.bendLength == b.bendLength && a.gravity == b.gravity && a.margin == b.margin &&
         a.jitter == b.jitter && a.bobCutHeight == b.bobCutHeight && a.bangsCutHeight == b.bangsCutHeight &&
         a.fringeSweep == b.fringeSweep && a.ponytailBand == b.ponytailBand && a.bandRadius == b.bandRadius;
}

std::string errorOf(const std::string& text) {
  try {
    parseDatabaseRecipe(text, "my-recipe.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const std::string kRecipe =
    R"({"format": "hairdig-database-recipe", "version": 1,
  "build": {"resample_points": 64, "field_voxel_mm": 6, "occupancy_dilation": 1, "regrow_strands": 100,
            "stored_strands": 100, "stored_points": 24, "grow_step_mm": 2, "mirror": false, "seed": 1},
  "source": {"strands": 300, "samples_per_strand": 32, "first_seed": 7},
  "families": [{"preset": "wavy", "set": {"volume_mm": 12}, "vary": [{"length_mm": [100, 200]}, {"wave_amplitude_mm": [3, 6, 9]}]},
               {"preset": "curly"}]})";

}  // namespace

TEST(DatabaseRecipe, DefaultRecipeStartsWithTheStylesTheCodeMadeBefore) {
  const DatabaseRecipe& r = defaultDatabaseRecipe();
  const auto old = oldDefaultStyles();
  ASSERT_GE(r.styles.size(), old.size());
  for (std::size_t i = 0; i < old.size(); ++i) EXPECT_TRUE(sameStyle(r.styles[i], old[i])) << "style " << i;
  EXPECT_EQ(r.firstSeed, 1000u);
  // The build options of before, and the hash of the database cached before (built by 00876ae):
  // a cache of those 70 styles is still recognised.
  HairstyleDatabaseOptions before;
  before.regrowStrands = 2000;
  before.storedStrands = 2000;
  EXPECT_EQ(defaultDatabaseHash(before, old), 0x5eb5dbfd202f8297ull);
  std::vector<HairstyleSynthOptions> first(r.styles.begin(), r.styles.begin() + std::ptrdiff_t(old.size()));
  EXPECT_EQ(defaultDatabaseHash(r.build, first), 0x5eb5dbfd202f8297ull);
}

TEST(DatabaseRecipe, FamiliesExpandOutermostFirstWithConsecutiveSeeds) {
  const DatabaseRecipe r = parseDatabaseRecipe(kRecipe, "my-recipe.json");
  ASSERT_EQ(r.styles.size(), 7u);
  EXPECT_EQ(r.build.regrowStrands, 100u);
  EXPECT_FALSE(r.build.mirror);
  const float len[] = {100, 100, 100, 200, 200, 200};
  const float amp[] = {3, 6, 9, 3, 6, 9};
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(r.styles[i].preset, "wavy");
    EXPECT_EQ(*r.styles[i].length, len[i]);
    EXPECT_EQ(*r.styles[i].waveAmplitude, amp[i]);
    EXPECT_EQ(*r.styles[i].volume, 12.f);
    EXPECT_EQ(r.styles[i].seed, 7 + i);
    EXPECT_EQ(r.styles[i].strands, 300u);
    EXPECT_EQ(r.styles[i].samplesPerStrand, 32u);
  }
  EXPECT_EQ(r.styles[6].preset, "curly");
  EXPECT_FALSE(r.styles[6].length.has_value());
  // Another order of the lists, another hash.
  DatabaseRecipe swapped = r;
  std::swap(swapped.styles[0], swapped.styles[1]);
  EXPECT_NE(defaultDatabaseHash(r.build, r.styles), defaultDatabaseHash(r.build, swapped.styles));
}

TEST(DatabaseRecipe, ABadRecipeIsAClearErrorNamingIt) {
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string s = kRecipe;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  const std::string key = errorOf(replaced("\"volume_mm\": 12", "\"volum_mm\": 12"));
  EXPECT_NE(key.find("my-recipe.json: /families/0/set: unknown style parameter 'volum_mm'"), std::string::npos) << key;
  const std::string preset = errorOf(replaced("\"curly\"", "\"afro\""));
  EXPECT_NE(preset.find("my-recipe.json: /families/1/preset: unknown hairstyle preset 'afro'"), std::string::npos) << preset;
  const std::string range = errorOf(replaced("[3, 6, 9]", "[3, -6, 9]"));
  EXPECT_NE(range.find("/families/0/vary/1/wave_amplitude_mm/1"), std::string::npos) << range;
  const std::string empty = errorOf(replaced("[100, 200]", "[]"));
  EXPECT_NE(empty.find("/families/0/vary/0/length_mm"), std::string::npos) << empty;
  const std::string build = errorOf(replaced("\"mirror\": false", "\"mirror\": 0"));
  EXPECT_NE(build.find("/build/mirror"), std::string::npos) << build;
  const std::string format = errorOf(replaced("hairdig-database-recipe", "hairdig-strokes"));
  EXPECT_NE(format.find("my-recipe.json"), std::string::npos) << format;
}
