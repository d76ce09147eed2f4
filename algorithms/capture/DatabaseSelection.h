// DatabaseSelection: chooses the example databases that fit the cover strands (thesis Sec. 3.3-3.4:
// "an optimal set of examples is then selected through an iterative scheme based on their fitting
// errors to the cover strands"; "in practice we only need to select 1-5 databases").
// A spread subset of sampleCovers cover strands is fitted to a thinned copy of every database
// (the voting fit of StrandVoting: RANSAC roots, screening, ICP) and each cover strand scores
// min(mean closest-point distance, capFactor T_E) with its best example (mm). Greedy iteration: the database with the lowest
// mean score is taken first; then the database that lowers the mean of the per-cover minimum over
// the selected set most is added while it improves it by at least minImprovement (relative), up to
// maxDatabases.
#pragma once

#include "algorithms/capture/ExampleDatabase.h"
#include "algorithms/capture/ScalpSurface.h"
#include "algorithms/capture/StrandVoting.h"
#include "model/Hairstyle.h"
#include "model/HeadModel.h"
#include "model/Progress.h"

#include <string>
#include <vector>

namespace hairdig {

struct DatabaseSelectionOptions {
  int minDatabases = 1;
  int maxDatabases = 5;          // thesis: 1-5
  std::size_t sampleCovers = 60; // cover strands fitted per database
  int rootCandidates = 2;        // RANSAC roots per cover strand during selection
  int icpIterations = 12;        // ICP iterations of the selection fits
  int screenKeep = 3;            // examples per cover strand fitted fully
  ExampleSubsampling thinning{2, 2, 100};  // every 2nd phi and length of a database
  float capFactor = 4.f;         // score cap, in units of T_E
  float minImprovement = 0.05f;  // relative improvement needed to add another database
};

struct DatabaseScore {
  int database = 0;        // index into the database list
  std::string name;
  double meanScore = 0;    // mean capped matching error (mm) alone
  double fitFraction = 0;  // fraction of sampled cover strands with E <= T_E n
};

struct DatabaseSelection {
  std::vector<int> selected;           // in selection order
  std::vector<DatabaseScore> scores;   // one per database, input order
};

DatabaseSelection selectDatabases(const Hairstyle& cover, const std::vector<ExampleDatabase>& dbs,
                                  const HeadModel& head, const ScalpSurface& scalp,
                                  const ExampleDatabaseOptions& dbOptions, const StrandVotingOptions& voting,
                                  const DatabaseSelectionOptions& options, Progress& progress);

}  // namespace hairdig
