// BraidRunArgs: the arguments of `hairdig braid` that shape its result (patch types, seed, random
// starts, strands, scale factor, the head's start placement), in one public struct, so that the
// command line and the desktop application build their BraidOptions with the same function and the
// application records the `braid` step it ran from the same values. Files (scan, scale lines,
// extra patches, truth, output folder) stay with the caller.
#pragma once

#include "algorithms/braid/BraidPipeline.h"
#include "model/Document.h"
#include "model/HeadModel.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace hairdig {

struct BraidRunArgs {
  std::string types = "all";     // --types: all | none | a comma list of braid type names
  std::uint64_t seed = 1;        // --seed
  int starts = 100;              // --starts: random starts per patch
  std::size_t strands = 6000;    // --strands
  float scaleFactor = 1.f;       // --scale-factor
  bool noStrands = false;        // --no-strands
  bool noTails = false;          // --no-tails
  std::optional<SimilarityTransform> headPose;   // --head-pose: where the head is (default: as defined)
};

// "all", "none" or a comma list of three-strand, four-strand, dutch-five-strand, fishtail; and back
// (all four in the canonical order = "all", none = "none"). Throws InputError for an unknown name.
std::vector<BraidType> parseBraidTypes(const std::string& spec);
std::string braidTypesArgument(const std::vector<BraidType>& types);

// The options `hairdig braid` runs with for these arguments.
BraidOptions braidOptionsFrom(const BraidRunArgs& args);

// The `braid` step reading `scan` and `scaleLines`, writing to the folder `out`.
PipelineStep braidStep(const BraidRunArgs& args, const std::string& scan, const std::string& scaleLines, const std::string& out);

}  // namespace hairdig
