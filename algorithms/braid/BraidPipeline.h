// BraidPipeline: the whole braid capture of chapter 4 behind one call, shared by `hairdig braid`,
// `hairdig demo` and the GUI.
//   1. database (section 4.3): the chosen procedural types + user patches, each with its tail patch;
//   2. scale (section 4.4): the three scale lines give the per-patch scale estimate, corrected by
//      a calibration refit of the best fits (BraidOptions::calibrateScale);
//   3. patch fitting (Eq. 4.2, BraidPatchFitter): N random starts per patch, candidates per patch;
//   4. structure analysis (Eq. 4.3-4.5, BraidStructure): labels, selected patches, connected
//      centerlines, tubes;
//   5. strand synthesis (section 4.6, BraidStrandSynthesizer).
// The per-type fitting error (the smallest Eq. 4.2 error of its regular and tail patches) tells
// which braid type the scan is (Fig. 4.10).
#pragma once

#include "algorithms/braid/BraidPatch.h"
#include "algorithms/braid/BraidPatchFitter.h"
#include "algorithms/braid/BraidPatchJson.h"
#include "algorithms/braid/BraidScaleLines.h"
#include "algorithms/braid/BraidStrandSynthesizer.h"
#include "algorithms/braid/BraidStructure.h"
#include "model/Hairstyle.h"
#include "model/HeadModel.h"
#include "model/PointCloud.h"
#include "model/Progress.h"

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace hairdig {

struct BraidInputs {
  PointCloud scan;                        // hair points (mm) with orientations (+ normals)
  std::string scanName = "scan";          // for error messages
  BraidScaleLines scaleLines;
  std::string scaleLinesName = "scale lines";
  std::vector<SketchedBraid> extraPatches;  // user patches (BraidPatchJson), added to the database
  const HeadModel* head = nullptr;        // the scalp for the roots; nullptr = the default head
};

struct BraidOptions {
  // Built-in types in the database (default: all four); empty + no extra patches = InputError.
  std::vector<BraidType> types = {BraidType::ThreeStrand, BraidType::FourStrand, BraidType::DutchFiveStrand,
                                  BraidType::Fishtail};
  bool tailPatches = true;                // add a tail patch per patch (section 4.4)
  float scaleFactor = 1.f;                // multiplies the scale-line estimate (robustness tests, Fig. 4.11)
  // Scale calibration (our addition, for the robustness of Fig. 4.11 beyond the 0.9-1.1 jitter), per
  // type: the calibrationFits best distinct fits of each type's regular patch are refitted with their
  // scale times every factor; the factor of least mean Eq. 4.2 error is that type's correction. When
  // it is not 1, the best distinct fits of the type's patches are refitted with it and join the
  // fits (type errors, candidates, propagation); when it differs from 1 by more than
  // fit.scaleJitter and the type fits within typeErrorRatio of the best, its patches also get a
  // second round of random starts with the corrected estimate. Every type is so ranked at its own
  // best scale: one correction from the best type alone (taken at random-start errors) lets a
  // wrong type win when the scale lines are off.
  // No-braid test: a candidate must explain the scan's orientations clearly better than straight
  // hair along its axis (BraidPatchFitter::evidence): patch orientation term <= braidEvidenceRatio
  // x the straight-hair term (braid fits stay well below 0.75, fits on unbraided straight or wavy
  // scans well above 1).
  float braidEvidenceRatio = 0.75f;
  // One braid type per scan: the structure analysis (labels, connection, tubes) uses only the
  // patches (regular and tail) of the type with the lowest fitting error (Fig. 4.10). Patches of
  // different strand counts cannot be connected strand by strand: a type with another strand count
  // that fits nearly as well (a fishtail's patches against Dutch 5-strand ones), mixed into the
  // labelling, cuts the strands into pieces. false = every type within fit.typeErrorRatio competes
  // in the labelling.
  bool singleType = true;
  // Polish (our addition): every candidate's ICP (rigid + non-rigid) is restarted from its own
  // pose up to polishRounds times while that lowers its Eq. 4.2 error; 30 + 30 iterations from a
  // random start leave the fits short of convergence.
  // Each round also tries the cross-section (x, z) scale times 1 -+ polishScaleStep, so the fits
  // follow a braid that narrows toward its end (the period along y stays).
  int polishRounds = 2;
  float polishScaleStep = 0.07f;
  bool calibrateScale = true;
  std::vector<float> calibrationFactors = {0.8f, 0.87f, 0.93f, 1.f, 1.07f, 1.15f, 1.25f};
  int calibrationFits = 6;
  // Only fits of the best type's regular (untapered) patch within this ratio of its best error
  // probe the scale: a tail patch prefers a larger scale wherever it sits (its end is half as
  // wide), and poor fits elsewhere (on the scalp) do not change with the scale.
  float calibrationErrorRatio = 1.5f;
  ScaleLineCheckOptions scaleCheck;
  PatchFitOptions fit;
  BraidStructureOptions structure;
  BraidStrandOptions strands;
  bool synthesizeStrands = true;
  std::uint64_t seed = 1;                 // overrides fit.seed and strands.seed
};

struct BraidTypeError {
  std::string type;     // braidTypeName, or the user patch name
  float error = 0.f;    // smallest Eq. 4.2 error of its patches (mm^2)
};

struct BraidResult {
  std::vector<BraidPatch> database;
  Eigen::Vector3f measuredScale = Eigen::Vector3f::Zero();   // width, period, thickness (mm)
  float scaleCorrection = 1.f;                               // calibration factor of the best type (1 = none)
  std::vector<BraidCandidate> candidates;                    // the labels of the structure analysis
  std::vector<BraidTypeError> typeErrors;                    // sorted by error
  std::string bestType;                                      // lowest fitting error
  BraidStructureResult structure;
  BraidStrandResult strands;
  std::map<std::string, double> stageSeconds;                // database, fitting, structure, strands
};

// Throws InputError for bad scale lines, an empty database, a scan without orientations or
// without any braid ("<scan>: no braid found: ..."); CancelledError when progress is cancelled.
BraidResult runBraidCapture(const BraidInputs& inputs, const BraidOptions& options, Progress& progress);

}  // namespace hairdig
