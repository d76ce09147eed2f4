// `hairdig database --recipe FILE --out db.hdb`: a database from a recipe of synthetic styles (the
// format of resources/database/default.json), its examples named after the recipe's styles and
// mirrored; a bad recipe exits 2 naming the file; `synth hairstyle --style` takes the same keys.
#include "algorithms/singleview/HairstyleDatabase.h"

#include "CliTestUtil.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <string>

using namespace hairdig;

namespace {
class DatabaseRecipeCli : public test::CliFixture {
 public:
  DatabaseRecipeCli() : CliFixture("hairdig-recipe-cli") {}
};

const char* kRecipe = R"({"format": "hairdig-database-recipe", "version": 1,
 "build": {"resample_points": 64, "field_voxel_mm": 8, "occupancy_dilation": 1, "regrow_strands": 150,
           "stored_strands": 150, "stored_points": 24, "grow_step_mm": 2, "mirror": true, "seed": 1},
 "source": {"strands": 200, "samples_per_strand": 32, "first_seed": 1000},
 "families": [{"preset": "bob", "set": {"volume_mm": 12}, "vary": [{"bob_cut_height_mm": [-35, -110]}]}]})";
}  // namespace

TEST_F(DatabaseRecipeCli, BuildsTheRecipesStylesAndRefusesABadOne) {
  std::ofstream(path("recipe.json")) << kRecipe;
  const test::CliResult r = run("database --recipe recipe.json --out db.hdb");
  ASSERT_EQ(r.code, 0) << r.err;
  const HairstyleDatabase db = readHairstyleDatabase(path("db.hdb").string());
  ASSERT_EQ(db.size(), 4u);
  EXPECT_EQ(db.examples[0].name, "bob-0");
  EXPECT_EQ(db.examples[1].name, "bob-1");
  EXPECT_TRUE(db.examples[3].mirrored);
  // The ear-length bob ends higher than the chin-length one.
  auto lowest = [](const Hairstyle& h) {
    float y = 1e9f;
    for (const auto& p : h.points()) y = std::min(y, p.y());
    return y;
  };
  EXPECT_GT(lowest(db.examples[0].strands), lowest(db.examples[1].strands) + 30.f);

  std::ofstream(path("bad.json")) << std::string(kRecipe).replace(std::string(kRecipe).find("bob_cut"), 7, "bob_cot");
  const test::CliResult bad = run("database --recipe bad.json --out x.hdb");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("bad.json"), std::string::npos) << bad.err;
  EXPECT_EQ(run("synth hairstyle --preset bob --strands 50 --style parting_x_mm=25 --out s.hair").code, 0);
  EXPECT_EQ(run("synth hairstyle --preset bob --strands 50 --style parting=25 --out s.hair").code, 2);
}
