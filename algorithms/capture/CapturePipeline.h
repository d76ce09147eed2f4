// CapturePipeline: chapter 3 end to end ("robust hair capture using simulated examples"):
// cloud validation -> head fit -> hair segmentation -> cover strands (Sec. 3.2) -> database
// selection (3.3-3.4) -> strand voting and mean-shift clusters (3.4, Eq. 3.3-3.6) -> ribbons,
// wisps and final strands (3.5, Eq. 3.7); sketched examples (3.6) join or replace the simulated
// databases. Every intermediate is kept in CaptureResult so the GUI, `hairdig capture` and
// `hairdig demo` call this one function.
// Front stages: CloudValidation, HeadFitter (unless the head is given as fitted), HairSegmentation,
// PointOrientation (when the cloud has no usable orientations: from the photos with cameras, else
// from the points' line structure) and CoverStrandGrower.
#pragma once

#include "algorithms/capture/CoverStrandGrower.h"
#include "algorithms/capture/DatabaseSelection.h"
#include "algorithms/capture/ExampleDatabase.h"
#include "algorithms/capture/ExampleSet.h"
#include "algorithms/capture/HairSegmentation.h"
#include "algorithms/capture/HeadFitter.h"
#include "algorithms/capture/PointOrientation.h"
#include "algorithms/capture/SketchedExamples.h"
#include "algorithms/capture/StrandSynthesis.h"
#include "algorithms/capture/StrandVoting.h"
#include "model/Camera.h"
#include "model/Hairstyle.h"
#include "model/HeadModel.h"
#include "model/Photo.h"
#include "model/PointCloud.h"
#include "model/Progress.h"
#include "model/Stroke2D.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace hairdig {

struct CaptureInputs {
  PointCloud cloud;                         // world mm, orientations optional
  std::string cloudName = "cloud";          // prefixes validation messages
  HeadModel head;                           // initial head, world placement (callers pass defaultHead()
                                            // of algorithms/scene/DefaultHead.h when none is given)
  bool headIsFitted = false;                // true: use `head` as it is (no head fit)
  std::vector<Photo> photos;                // optional, with cameras (orientation estimation)
  std::vector<Camera> cameras;              // one per photo / per sketch photo index
  const std::vector<ExampleDatabase>* databases = nullptr;  // the simulated databases (18), may be null
  std::vector<Stroke2D> sketchStrokes;      // 3.6: strokes of kind Example (others ignored)
  std::optional<Hairstyle> coverStrands;    // given: skip segmentation and cover growth
};

enum class DatabaseMode { Auto, All, List, None };

struct CaptureOptions {
  DatabaseMode databaseMode = DatabaseMode::Auto;  // auto = DatabaseSelection; none = sketches only
  std::vector<int> databaseList;            // indices into inputs.databases for DatabaseMode::List
  bool sketchReplaces = true;               // sketched examples replace (true) or join the databases
  ExampleDatabaseOptions databaseOptions;   // the options the databases were simulated with
  ExampleSubsampling voteExamples{1, 2, 100};  // voting uses every phi and every 2nd length
  DatabaseSelectionOptions selection;
  StrandVotingOptions voting;
  StrandSynthesisOptions synthesis;
  SketchedExampleOptions sketch;
  // Front stages (their defaults are documented in their headers).
  HeadFitOptions headFit;                   // used unless inputs.headIsFitted
  HairSegmentationOptions segmentation;
  PointOrientationOptions orientation;      // used when the cloud has no usable orientations
  CoverStrandOptions cover;
  std::uint64_t seed = 1;
};

struct CaptureStageTime {
  std::string name;
  double seconds = 0;
  std::size_t count = 0;   // what the stage produced (points, strands, votes, clusters, ...)
};

struct CaptureResult {
  HeadModel head;                           // fitted head (world)
  std::optional<HeadFitQuality> headFit;    // the fit's quality (when the pipeline fitted the head)
  std::vector<std::uint8_t> isHair;         // per cloud point
  std::vector<Eigen::Vector3f> orientations;  // per cloud point: the cloud's own, or estimated
                                            // (PointOrientation) when it had none usable
  bool orientationsEstimated = false;
  std::vector<std::string> warnings;        // validation and fallback notes
  Hairstyle coverStrands;                   // world mm, unrooted
  DatabaseSelection selection;              // scores of every database + chosen ones
  std::vector<std::string> exampleSources;  // names of the example databases used
  ExampleSet examples;                      // the examples that voted (world)
  VotingResult voting;                      // votes, modes, clusters
  SynthesisResult synthesis;                // ribbons, wisps, final strands
  std::vector<CaptureStageTime> stages;
  const Hairstyle& strands() const { return synthesis.strands; }
};

// Throws InputError for unusable input (the messages of CloudValidation: empty cloud, no hair,
// NaN, wrong units, ...), CancelledError when progress is cancelled.
CaptureResult runCapture(const CaptureInputs& inputs, const CaptureOptions& options, Progress& progress);

// Parses a --db value: "auto", "all", "none", or a comma list of database indices (0-17) or names
// ("c0.03_k1.5"); "sketch:FILE" entries are returned in sketchFiles. Throws InputError.
void parseDatabaseSpec(const std::string& spec, const std::vector<ExampleDatabaseParams>& params, CaptureOptions& options,
                       std::vector<std::string>& sketchFiles);

}  // namespace hairdig
