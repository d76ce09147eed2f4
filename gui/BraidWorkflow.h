// BraidWorkflow: the GUI's entry to the chapter 4 algorithms (algorithms/braid), run on a worker
// thread by BraidWorkspace: it only reads its (shared, immutable) inputs and returns new layers.
//  - makeBraidExample: a synthetic braid on the default head (BraidSynthesizer: its hair-point
//    scan, ground-truth centerlines, tubes and strands, and the scale lines a user would draw), with
//    the `hairdig synth braid` pipeline step that writes the same data headless.
//  - runBraidFitting: runBraidCapture (BraidPipeline.h) on a scan with the three scale lines,
//    returned as layers: the per-point label colouring of the multi-label result (Fig. 4.6c: every
//    scan point in the colour of its patch label, unbraided points grey), the candidate patches,
//    the selected patches (centerlines and surfaces), the connected centerlines, the tubes and the
//    strands; plus a table of the candidates for the inspector, the result's counts and a one-line summary.
#pragma once

#include "algorithms/braid/BraidPipeline.h"
#include "algorithms/synth/BraidSynthesizer.h"
#include "algorithms/pipeline/BraidRunArgs.h"
#include "model/Document.h"
#include "model/Progress.h"

#include <QString>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace hairdig {

struct BraidExampleOptions {
  BraidType type = BraidType::ThreeStrand;
  float lengthMm = 180.f;        // braid length (mm)
  std::size_t hairStrands = 3000;// ground-truth hair strands
  std::uint64_t seed = 1;
};

struct BraidExample {
  std::vector<Layer> layers;          // head, scan (input), truth centerlines / tubes / strands (hidden)
  BraidScaleLines suggestedLines;     // the lines the synthesizer would draw (for tests and hints)
  BraidCurveSet truth;
  std::vector<PipelineStep> steps;    // synth braid ... --out braid
  QString summary;
};

BraidExample makeBraidExample(const BraidExampleOptions& options, Progress& progress);

// The fit runs as `hairdig braid` would with `args` (braidOptionsFrom): the head is the built-in
// default head (the only head the application makes) at the head layer's placement (--head-pose
// when it is not the default one; set by runBraidFitting from `head`).
struct BraidFitRequest {
  std::shared_ptr<const PointCloud> scan;
  std::string scanName = "scan";
  std::string scanPath;                    // the scan's file for the pipeline step ("" = kBraidScanFile)
  std::string scaleLinesPath = "scale-lines.json";   // the step's scale lines, written beside the script
  std::string outPath = "braid-fit";       // the step's output folder
  BraidScaleLines lines;
  std::shared_ptr<const HeadModel> head;   // null = the default head where it is defined
  BraidRunArgs args;
};

// The file a scan without one is written to beside a saved pipeline.
inline constexpr const char* kBraidScanFile = "braid-scan.ply";

// One fitted candidate patch as the inspector lists it.
struct BraidCandidateInfo {
  int label = 0;                     // candidate index (= the point label)
  std::string name;                  // database patch name ("three-strand-tail")
  float error = 0;                   // Eq. 4.2 (mm^2)
  int points = 0;                    // scan points with this label
  bool selected = false;
  int braid = -1;                    // braid (chain) it belongs to, -1 none
  Eigen::Vector3f color = Eigen::Vector3f::Ones();   // its label colour (labels layer, inspector)
  Hairstyle centerlines;             // its fitted centerlines (world mm)
  Eigen::Vector3f center = Eigen::Vector3f::Zero();
};

struct BraidFitOutput {
  std::vector<Layer> layers;
  std::vector<BraidCandidateInfo> candidates;
  BraidCurveSet curves;              // the connected centerlines
  Eigen::Vector3f measuredScale = Eigen::Vector3f::Zero();
  std::vector<BraidTypeError> typeErrors;
  std::string bestType;
  // The counts the Braid panel lists (and the summary line names).
  std::size_t candidateCount = 0;    // candidate patches of the structure analysis
  std::size_t selectedCount = 0;     // selected patches
  std::size_t braidCount = 0;        // connected braids
  std::size_t centerlineCount = 0;   // their centerlines
  std::size_t braidedPoints = 0;     // scan points inside a braid (|C_b|)
  std::size_t scanPoints = 0;
  bool strandsGrown = false;         // strands were synthesized (Strands > 0)
  std::size_t strandCount = 0;
  std::size_t strandsInBraid = 0;    // of them, strands that entered a tube
  QString summary;                   // one line for the status bar
  std::map<std::string, double> stageSeconds;
  PipelineStep step;                 // `hairdig braid` with the same arguments (braidStep)
};

// Throws InputError for bad scale lines / no braid found (runBraidCapture's messages).
BraidFitOutput runBraidFitting(const BraidFitRequest& request, Progress& progress);

// Layer names the workflow uses (tests and the workspace look layers up by them).
inline constexpr const char* kBraidScanLayerName = "braid scan (hair points)";
inline constexpr const char* kBraidLabelsLayerName = "patch labels (Fig. 4.6c)";
inline constexpr const char* kBraidCandidatesLayerName = "candidate patches";
inline constexpr const char* kBraidSelectedLayerName = "selected patches";
inline constexpr const char* kBraidSelectedSurfacesLayerName = "selected patch surfaces";
inline constexpr const char* kBraidCenterlinesLayerName = "braid centerlines";
inline constexpr const char* kBraidTubesLayerName = "braid tubes";
inline constexpr const char* kBraidStrandsLayerName = "braid strands";
inline constexpr const char* kBraidTruthCenterlinesLayerName = "ground truth centerlines";

// Label colours: the selected patches (in order) take well separated palette colours, the
// others a hashed colour; -1 (unbraided) is grey.
Eigen::Vector3f braidLabelColor(int label, const std::vector<int>& selected);

// Centerlines as a Hairstyle (one strand per centerline, root -> tip).
Hairstyle centerlinesToHairstyle(const BraidCurveSet& curves);
// Back (single braid; radius 1 mm), for evaluating a centerlines layer against the truth.
BraidCurveSet hairstyleToCenterlines(const Hairstyle& style);

}  // namespace hairdig
