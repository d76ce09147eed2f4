// DatabaseRecipe: what the built-in single-view database is made of (thesis sec. 5.2 used 343
// artist-made styles; hairdig synthesises its examples), read from resources/database/default.json,
// which is compiled into the binary at build time (cmake/EmbedResource.cmake).
//
// Document: {"format": "hairdig-database-recipe", "version": 1, "comment"?,
//   "build": {resample_points, field_voxel_mm, occupancy_dilation, regrow_strands, stored_strands,
//             stored_points, grow_step_mm, mirror, seed}           (HairstyleDatabaseOptions)
//   "source": {strands, samples_per_strand, first_seed}            (per synthesised style)
//   "families": [{"comment"?, "preset": name, "set"?: {key: value}, "vary"?: [{key: [values]}, ...]}]}
// A family expands to the product of its "vary" lists (the first list outermost); "set" and
// "vary" keys are those of SynthStyleKeys ("length_mm", "volume_mm", ...). Every expanded style
// takes the next seed from first_seed and is named "<preset>-<seed - first_seed>". Strict: unknown
// keys, wrong types and out-of-range values are InputErrors naming the source and the key's path.
#pragma once

#include "algorithms/singleview/HairstyleDatabase.h"
#include "algorithms/synth/HairstyleSynthesizer.h"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace hairdig {

struct DatabaseRecipe {
  HairstyleDatabaseOptions build;
  std::vector<HairstyleSynthOptions> styles;   // expanded, in build order
  std::uint64_t firstSeed = 1000;
};

DatabaseRecipe parseDatabaseRecipe(std::string_view text, const std::string& sourceName);

// Synthesises every style of the recipe on `head`, builds its example (buildDatabaseExample), adds
// the mirrored copies when recipe.build.mirror; the hash is defaultDatabaseHash(build, styles).
HairstyleDatabase buildDatabaseFromRecipe(const DatabaseRecipe& recipe, const HeadModel& head, Progress& progress);

// The recipe compiled in from resources/database/default.json (parsed once).
const DatabaseRecipe& defaultDatabaseRecipe();

namespace embedded {
std::string_view defaultDatabaseRecipeJson();   // generated from resources/database/default.json
}

}  // namespace hairdig
