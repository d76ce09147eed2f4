#include "algorithms/database/DatabaseRecipe.h"

#include "algorithms/synth/SynthStyleKeys.h"
#include "io/json/JsonSchema.h"
#include "model/Error.h"

#include <algorithm>

namespace hairdig {

namespace {

constexpr const char* kFormat = "hairdig-database-recipe";
constexpr int kVersion = 1;
constexpr const char* kBuiltInName = "resources/database/default.json (built in)";

HairstyleDatabaseOptions parseBuild(const JsonCursor& b) {
  b.allowOnly({"resample_points", "field_voxel_mm", "occupancy_dilation", "regrow_strands", "stored_strands",
               "stored_points", "grow_step_mm", "mirror", "seed"});
  HairstyleDatabaseOptions o;
  o.resamplePoints = std::size_t(b["resample_points"].integer(2, 4096));
  o.fieldVoxelMm = float(b["field_voxel_mm"].number(0.5, 100));
  o.occupancyDilation = int(b["occupancy_dilation"].integer(0, 16));
  o.regrowStrands = std::size_t(b["regrow_strands"].integer(1, 1000000));
  o.storedStrands = std::size_t(b["stored_strands"].integer(1, 1000000));
  o.storedPoints = std::size_t(b["stored_points"].integer(2, 4096));
  o.growStepMm = float(b["grow_step_mm"].number(0.05, 100));
  o.mirror = b["mirror"].boolean();
  o.seed = std::uint64_t(b["seed"].integer(0, (1ll << 53)));
  return o;
}

const SynthStyleKey& styleKey(const JsonCursor& where, const std::string& key) {
  if (const SynthStyleKey* k = findSynthStyleKey(key)) return *k;
  std::string valid;
  for (const auto& k : synthStyleKeys()) valid += (valid.empty() ? "" : ", ") + std::string(k.key);
  where.fail("unknown style parameter '" + key + "' (valid: " + valid + ")");
}

// Appends the styles of one family: `base` with every combination of the "vary" lists.
void expandFamily(const JsonCursor& family, const HairstyleSynthOptions& base, std::uint64_t firstSeed,
                  std::vector<HairstyleSynthOptions>& out) {
  struct Axis {
    const SynthStyleKey* key;
    std::vector<float> values;
  };
  std::vector<Axis> axes;
  if (family.has("vary")) {
    const JsonCursor vary = family["vary"];
    for (std::size_t i = 0; i < vary.size(); ++i) {
      const JsonCursor entry = vary[i];
      entry.requireObject();
      if (entry.value().size() != 1) entry.fail("expected one key with a list of values");
      const std::string key = entry.value().begin().key();
      Axis a;
      a.key = &styleKey(entry, key);
      const JsonCursor list = entry[key];
      if (list.size() == 0) list.fail("empty list of values");
      for (std::size_t j = 0; j < list.size(); ++j) a.values.push_back(float(list[j].number(a.key->lo, a.key->hi)));
      axes.push_back(std::move(a));
    }
  }
  std::vector<std::size_t> index(axes.size(), 0);
  while (true) {
    HairstyleSynthOptions s = base;
    for (std::size_t a = 0; a < axes.size(); ++a) setSynthStyleValue(s, *axes[a].key, axes[a].values[index[a]]);
    s.seed = firstSeed + out.size();
    out.push_back(s);
    std::size_t a = axes.size();
    while (a > 0 && ++index[a - 1] == axes[a - 1].values.size()) index[--a] = 0;
    if (a == 0) break;
  }
}

}  // namespace

DatabaseRecipe parseDatabaseRecipe(std::string_view text, const std::string& sourceName) {
  const nlohmann::json doc = parseJsonText(std::string(text), sourceName);
  const JsonCursor root(doc, sourceName);
  root.allowOnly({"format", "version", "comment", "build", "source", "families"});
  root.requireFormat(kFormat, kVersion);
  DatabaseRecipe r;
  r.build = parseBuild(root["build"]);
  const JsonCursor src = root["source"];
  src.allowOnly({"strands", "samples_per_strand", "first_seed"});
  HairstyleSynthOptions base;
  base.strands = std::size_t(src["strands"].integer(1, 1000000));
  base.samplesPerStrand = std::size_t(src["samples_per_strand"].integer(2, 4096));
  r.firstSeed = std::uint64_t(src["first_seed"].integer(0, (1ll << 53)));
  const std::vector<std::string> presets = hairstylePresetNames();
  const JsonCursor families = root["families"];
  if (families.size() == 0) families.fail("no family of styles");
  for (std::size_t i = 0; i < families.size(); ++i) {
    const JsonCursor f = families[i];
    f.allowOnly({"comment", "preset", "set", "vary"});
    HairstyleSynthOptions s = base;
    s.preset = f["preset"].string();
    if (std::find(presets.begin(), presets.end(), s.preset) == presets.end())
      f["preset"].fail("unknown hairstyle preset '" + s.preset + "'");
    if (f.has("set")) {
      const JsonCursor set = f["set"];
      set.requireObject();
      for (auto it = set.value().begin(); it != set.value().end(); ++it) {
        const SynthStyleKey& k = styleKey(set, it.key());
        setSynthStyleValue(s, k, float(set[it.key()].number(k.lo, k.hi)));
      }
    }
    expandFamily(f, s, r.firstSeed, r.styles);
  }
  return r;
}

const DatabaseRecipe& defaultDatabaseRecipe() {
  static const DatabaseRecipe recipe = parseDatabaseRecipe(embedded::defaultDatabaseRecipeJson(), kBuiltInName);
  return recipe;
}

}  // namespace hairdig
