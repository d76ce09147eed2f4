// CaptureRunArgs: the arguments of `hairdig capture` that shape its result (seeds, strand count,
// thresholds, the databases and the head's start placement), in one public struct, so that the
// command line and the desktop application build their CaptureOptions with the same function and
// the application records the step it ran from the same values. What only the command line has
// (files to read and write, --tune) stays in CaptureCommand.
//
// captureOptionsFrom is the command's option mapping (applied before --tune); captureStep writes
// the arguments back as a `capture` pipeline step through PipelineStepBuilder, so a renamed option
// fails where the step is recorded. loadCaptureDatabases loads (or simulates into the cache) the
// databases the options read: all of them for --db auto|all, only the listed ones for a list.
#pragma once

#include "algorithms/capture/CapturePipeline.h"
#include "model/Document.h"
#include "model/HeadModel.h"

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace hairdig {

struct CaptureRunArgs {
  std::string db = "auto";       // --db: auto | all | none | a comma list of indices or names | sketch:FILE
  std::string dbSet = "thesis";  // --db-set: thesis (18) | extended (36)
  std::uint64_t seed = 1;        // --seed: capture, voting and synthesis
  std::size_t strands = 30000;   // --strands
  bool sketchJoins = false;      // --sketch-joins
  bool noHeadFit = false;        // --no-head-fit: the default head is used where it is
  std::optional<SimilarityTransform> headPose;   // --head-pose: where the head starts (default: as defined)
  float errorThreshold = 10.f;   // --error-threshold (T_E of Eq. 3.4, mm)
  float memberThreshold = 6.f;   // --member-threshold (mm)
  std::size_t votingCovers = 1200;   // --voting-covers
  float wispMaxWidth = 12.f;     // --wisp-max-width (mm)
  int tipExtension = -1;         // --tip-extension
};

// The databases --db chooses from (--db-set). Throws InputError for an unknown set.
std::vector<ExampleDatabaseParams> captureDatabaseParameters(const CaptureRunArgs& args);

// The options `hairdig capture` runs with for these arguments. sketchFiles (may be null) receives
// the sketch:FILE entries of --db. `adjust` (the command's --tune) runs on the options before --db
// is parsed, so a bad key is reported before a bad database. Throws InputError for a bad --db.
CaptureOptions captureOptionsFrom(const CaptureRunArgs& args, std::vector<std::string>* sketchFiles = nullptr,
                                  const std::function<void(CaptureOptions&)>& adjust = {});

// The example databases the options read, loaded from `cacheDir` or simulated into it. For
// DatabaseMode::List only the listed ones are loaded and options.databaseList is renumbered into
// the returned vector (same databases in the same order: the capture is unchanged).
std::vector<ExampleDatabase> loadCaptureDatabases(const std::string& cacheDir, const std::vector<ExampleDatabaseParams>& params,
                                                  CaptureOptions& options, Progress& progress,
                                                  ExampleCacheStats* stats = nullptr);

// The `capture` step reading `cloud` and writing `out` with these arguments (every one written,
// defaults included: the script says everything it depends on).
PipelineStep captureStep(const CaptureRunArgs& args, const std::string& cloud, const std::string& out);

}  // namespace hairdig
