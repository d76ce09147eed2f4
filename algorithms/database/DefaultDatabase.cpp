#include "algorithms/database/DefaultDatabase.h"

#include "algorithms/common/BuildHash.h"
#include "algorithms/database/DatabaseRecipe.h"
#include "algorithms/scene/DefaultHead.h"
#include "algorithms/synth/SynthStyleKeys.h"
#include "model/Error.h"
#include "model/Log.h"

#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace hairdig {

std::vector<HairstyleSynthOptions> defaultDatabaseStyles() { return defaultDatabaseRecipe().styles; }

HairstyleDatabaseOptions defaultDatabaseOptions() { return defaultDatabaseRecipe().build; }

std::uint64_t defaultDatabaseHash(const HairstyleDatabaseOptions& options) {
  return defaultDatabaseHash(options, defaultDatabaseStyles());
}

std::uint64_t defaultDatabaseHash(const HairstyleDatabaseOptions& options, const std::vector<HairstyleSynthOptions>& styles) {
  std::uint64_t h = hashMix(databaseOptionsHash(options), 0xDEFA017ull);
  const auto& keys = synthStyleKeys();
  for (const auto& s : styles) {
    h = hashMixString(h, s.preset);
    h = hashMix(h, s.strands);
    h = hashMix(h, s.samplesPerStrand);
    h = hashMix(h, s.seed);
    // The first six style keys always (unset: a marker), every later key only when set, so a
    // recipe that does not use a key hashes as before the key existed.
    for (std::size_t k = 0; k < keys.size(); ++k) {
      float v = 0;
      const bool set = synthStyleValueSet(s, keys[k], &v);
      if (k < 6) h = set ? hashMixFloat(h, v) : hashMix(h, 0x7FFFFFFFull);
      else if (set) h = hashMixFloat(hashMixString(h, keys[k].key), v);
    }
  }
  return h;
}

namespace {
// `label` starts every progress text ("default hairstyle database").
HairstyleDatabase buildFromRecipe(const DatabaseRecipe& recipe, const HeadModel& head, Progress& progress,
                                  const std::string& label) {
  const auto& styles = recipe.styles;
  const HairstyleDatabaseOptions& options = recipe.build;
  HairstyleDatabase db;
  db.headFingerprint = headFingerprint(head);
  db.examples.resize(styles.size());
  for (std::size_t i = 0; i < styles.size(); ++i) {
    progress.checkCancelled();
    const double a = double(i) / styles.size(), b = double(i + 1) / styles.size();
    const std::string stage = label + ": style " + std::to_string(i + 1) + "/" + std::to_string(styles.size());
    SubProgress synthProgress(progress, a, a + 0.4 * (b - a), stage + " (synthesis)");
    const Hairstyle source = synthesizeHairstyle(head, styles[i], synthProgress);
    SubProgress exampleProgress(progress, a + 0.4 * (b - a), b, stage);
    std::ostringstream name;
    name << styles[i].preset << "-" << (styles[i].seed - recipe.firstSeed);
    db.examples[i] = buildDatabaseExample(source, name.str(), head, options, hashMix(options.seed, i), exampleProgress);
  }
  if (options.mirror) {
    const std::size_t n = db.examples.size();
    for (std::size_t i = 0; i < n; ++i) db.examples.push_back(mirrorExample(db.examples[i]));
  }
  db.hash = defaultDatabaseHash(options, styles);
  return db;
}
}  // namespace

HairstyleDatabase buildDatabaseFromRecipe(const DatabaseRecipe& recipe, const HeadModel& head, Progress& progress) {
  return buildFromRecipe(recipe, head, progress, "hairstyle database");
}

HairstyleDatabase buildDefaultDatabase(const HeadModel& head, const HairstyleDatabaseOptions& options, Progress& progress) {
  DatabaseRecipe recipe = defaultDatabaseRecipe();
  recipe.build = options;
  return buildFromRecipe(recipe, head, progress, "default hairstyle database");
}

std::string defaultDatabaseCacheDir() {
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return std::string(x) + "/hairdig/hairstyles";
  if (const char* h = std::getenv("HOME"); h && *h) return std::string(h) + "/.cache/hairdig/hairstyles";
  return ".hairdig-cache/hairstyles";
}

HairstyleDatabase loadOrBuildDefaultDatabase(const std::string& cacheDir, Progress& progress, bool* built) {
  namespace fs = std::filesystem;
  const HairstyleDatabaseOptions options = defaultDatabaseOptions();
  const std::uint64_t hash = defaultDatabaseHash(options);
  const HeadModel& head = defaultHead();
  const std::string path = (fs::path(cacheDir) / "default.hdb").string();
  std::error_code ec;
  if (fs::exists(path, ec)) {
    try {
      HairstyleDatabase db = readHairstyleDatabase(path, hash);
      if (db.headFingerprint == headFingerprint(head)) {
        if (built) *built = false;
        return db;
      }
    } catch (const InputError& e) {
      logWarning(std::string("rebuilding the default hairstyle database: ") + e.what());
    }
  }
  HairstyleDatabase db = buildDefaultDatabase(head, options, progress);
  fs::create_directories(cacheDir, ec);
  if (ec) throw InputError(cacheDir + ": cannot create the cache folder (" + ec.message() + ")");
  writeHairstyleDatabase(path, db);
  if (built) *built = true;
  return db;
}

}  // namespace hairdig
