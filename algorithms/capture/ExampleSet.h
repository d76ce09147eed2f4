// ExampleSet: the example strands {S_e} that strand fitting (thesis Sec. 3.4) votes for, in WORLD
// coordinates (mm), each resampled to the same number of samples, with their origin (which
// database, which strand of it). Simulated databases (Sec. 3.3) live in a canonical frame (boundary
// sphere centred at RodBoundary::centre, root on top, azimuth 0); placeExampleDatabases maps that
// frame onto the head: the head transform (scale, rotation, translation) applied to the canonical
// strands shifted along the head's up axis so that the sphere top meets the highest scalp point.
// User-sketched examples (Sec. 3.6) are already in world coordinates and are appended as they are.
#pragma once

#include "algorithms/capture/ExampleDatabase.h"
#include "model/Hairstyle.h"
#include "model/HeadModel.h"

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace hairdig {

struct ExampleSubsampling {
  int phiStride = 1;      // keep every phiStride-th phi of a database (1 = all)
  int lengthStride = 1;   // keep every lengthStride-th length (1 = all; the longest is always kept)
  std::size_t samples = 100;  // samples per example strand (arc-length resampling)
};

struct ExampleSet {
  Hairstyle strands;                 // world, mm, root -> tip, `samples` points each
  std::vector<int> database;         // per strand: index into databaseNames (sketches have their own)
  std::vector<int> sourceStrand;     // per strand: index inside its database / sketch
  std::vector<std::uint8_t> canonical;  // per strand: 1 = simulated (rotates about the head axis), 0 = sketched
  std::vector<std::string> databaseNames;  // per database index, e.g. "c0.03_k1.5"
  Eigen::Vector3f pivot = Eigen::Vector3f::Zero();  // rotation centre of the votes (head centre)

  std::size_t size() const { return strands.strandCount(); }
};

// Short database name "c<kappa1^0>_k<k>" as used by --db lists and the votes file.
std::string exampleDatabaseName(const ExampleDatabaseParams& p);

// The canonical-to-world similarity: world = scale * R * (canonical + offset) + translation.
SimilarityTransform canonicalExampleToWorld(const HeadModel& head, const ExampleDatabaseOptions& dbOptions,
                                            float scalpTopLocalY);

// Appends the selected databases (indices into dbs) to `set`, placed on the head.
// scalpTopLocalY: height of the highest scalp point in the head's local frame (mm).
void placeExampleDatabases(ExampleSet& set, const std::vector<ExampleDatabase>& dbs, const std::vector<int>& selected,
                           const HeadModel& head, const ExampleDatabaseOptions& dbOptions, float scalpTopLocalY,
                           const ExampleSubsampling& sub);

// Appends world-space example strands (sketched examples) as one more named database.
void appendWorldExamples(ExampleSet& set, const Hairstyle& strands, const std::string& name, std::size_t samples);

// Highest local-frame y of the head's scalp vertices.
float scalpTopLocalY(const HeadModel& head);

}  // namespace hairdig
