// ExampleScene: File > New from example (chapter 3 workflow input): the default head, a synthetic
// ground-truth hairstyle (HairstyleSynthesizer preset) and its virtual multi-view-stereo scan
// (VirtualScanner), together with the two `hairdig synth` pipeline steps that reproduce the same
// files headless (same options, same seeds, so `hairdig run` gives identical bytes).
#pragma once

#include "model/Document.h"
#include "model/Hairstyle.h"
#include "model/HeadModel.h"
#include "model/PointCloud.h"
#include "model/Progress.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace hairdig {

struct ExampleSceneOptions {
  std::string preset = "wavy";   // hairstylePresetNames()
  int strands = 3000;            // strands of the ground truth
  std::uint64_t seed = 1;        // seed of hairstyle and scan
  int cameras = 12;              // virtual cameras of the scan
  float noiseMm = 0.5f;          // position noise sigma (mm)
  float orientationNoiseDeg = 10.f;
  float outlierFraction = 0.3f;  // fraction of the cloud that is outliers
  float holeFraction = 0.1f;     // fraction of the surface dropped in blobs
  float spacingMm = 1.5f;        // approximate point spacing (mm)
};

struct ExampleScene {
  std::shared_ptr<const HeadModel> head;
  std::shared_ptr<const Hairstyle> truth;
  std::shared_ptr<const PointCloud> scan;
  // "synth hairstyle ... --out truth.hair", "synth scan --hairstyle truth.hair ... --out scan.ply"
  std::vector<PipelineStep> steps;
};

// File names the example's pipeline steps write (relative to the pipeline script's folder).
inline constexpr const char* kExampleTruthFile = "truth.hair";
inline constexpr const char* kExampleScanFile = "scan.ply";

ExampleScene makeExampleScene(const ExampleSceneOptions& options, Progress& progress);

}  // namespace hairdig
