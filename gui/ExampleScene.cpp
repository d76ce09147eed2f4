#include "gui/ExampleScene.h"

#include "algorithms/pipeline/PipelineStepBuilder.h"
#include "algorithms/scene/DefaultHead.h"
#include "algorithms/synth/HairstyleSynthesizer.h"
#include "algorithms/synth/VirtualScanner.h"

#include <algorithm>

namespace hairdig {

ExampleScene makeExampleScene(const ExampleSceneOptions& o, Progress& progress) {
  ExampleScene out;
  progress.report(0.0, "default head");
  auto head = std::make_shared<const HeadModel>(defaultHead());
  progress.checkCancelled();

  HairstyleSynthOptions hs;
  hs.preset = o.preset;
  hs.strands = std::size_t(std::max(1, o.strands));
  hs.seed = o.seed;
  SubProgress hairProgress(progress, 0.1, 0.55, "ground-truth hairstyle");
  auto truth = std::make_shared<const Hairstyle>(synthesizeHairstyle(*head, hs, hairProgress));

  VirtualScanOptions sc;
  sc.cameras = o.cameras;
  sc.positionNoiseMm = o.noiseMm;
  sc.orientationNoiseDeg = o.orientationNoiseDeg;
  sc.outlierFraction = o.outlierFraction;
  sc.holeFraction = o.holeFraction;
  sc.pointSpacingMm = o.spacingMm;
  sc.seed = o.seed;
  SubProgress scanProgress(progress, 0.55, 1.0, "virtual scan");
  VirtualScan scan = synthesizeScan(*truth, *head, sc, scanProgress);

  out.head = head;
  out.truth = truth;
  out.scan = std::make_shared<const PointCloud>(std::move(scan.cloud));
  PipelineStepBuilder hairstyle("synth", "hairstyle");
  hairstyle.set("preset", o.preset).set("strands", hs.strands).set("seed", o.seed).set("out", kExampleTruthFile);
  out.steps.push_back(hairstyle.step());
  PipelineStepBuilder scanStep("synth", "scan");
  scanStep.set("hairstyle", kExampleTruthFile).set("out", kExampleScanFile).set("cameras", o.cameras).set("noise", o.noiseMm);
  scanStep.set("orientation-noise", o.orientationNoiseDeg).set("outliers", o.outlierFraction).set("holes", o.holeFraction);
  scanStep.set("spacing", o.spacingMm).set("seed", o.seed);
  out.steps.push_back(scanStep.step());
  return out;
}

}  // namespace hairdig
