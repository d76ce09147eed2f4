// DefaultDatabase: the built-in single-view hairstyle database (thesis sec. 5.2 used 343
// artist-made styles; hairdig synthesises its examples from synth's presets with varied
// parameters, as the compiled-in recipe resources/database/default.json says, DatabaseRecipe),
// its hash, and its cache (~/.cache/hairdig/hairstyles/default.hdb). This library sits between
// the chapter (singleview/: the database structure, one example's build, the cache file format)
// and the generators (synth/), so that the chapter itself does not depend on them.
#pragma once

#include "algorithms/singleview/HairstyleDatabase.h"
#include "algorithms/synth/HairstyleSynthesizer.h"
#include "model/HeadModel.h"
#include "model/Progress.h"

#include <cstdint>
#include <string>
#include <vector>

namespace hairdig {

// The synthetic styles of the default database and its build options (the recipe's "families"
// and "build").
std::vector<HairstyleSynthOptions> defaultDatabaseStyles();
HairstyleDatabaseOptions defaultDatabaseOptions();
std::uint64_t defaultDatabaseHash(const HairstyleDatabaseOptions& options);
// The same hash for any list of styles (what the cache file records).
std::uint64_t defaultDatabaseHash(const HairstyleDatabaseOptions& options, const std::vector<HairstyleSynthOptions>& styles);
HairstyleDatabase buildDefaultDatabase(const HeadModel& head, const HairstyleDatabaseOptions& options, Progress& progress);

// ~/.cache/hairdig/hairstyles (XDG_CACHE_HOME respected).
std::string defaultDatabaseCacheDir();
// Loads "<cacheDir>/default.hdb" when it holds this build, else builds and caches it; *built tells which.
HairstyleDatabase loadOrBuildDefaultDatabase(const std::string& cacheDir, Progress& progress, bool* built = nullptr);

}  // namespace hairdig
