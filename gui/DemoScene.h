// DemoScene: the content the main window opens with: the default head and a synthetic
// hairstyle grown on its scalp. Both are produced off the GUI thread by the caller; these are
// plain functions with no Qt or VTK dependency: DefaultHead and HairstyleSynthesizer of
// algorithms/synth.
#pragma once

#include "model/Hairstyle.h"
#include "model/HeadModel.h"
#include "model/Progress.h"

#include <cstdint>
#include <string>

namespace hairdig {

struct DemoSceneOptions {
  int strands = 3000;             // strands of the synthetic hairstyle
  std::string preset = "wavy";    // a hairstylePresetNames() preset (algorithms/synth)
  std::uint64_t seed = 1;         // random seed; the same seed gives the same hairstyle
};

// The head shown at start-up (millimetres, y up, face toward +z).
HeadModel demoHead();

// A synthetic hairstyle on `head`'s scalp; reports progress and throws CancelledError when
// progress.cancelled() turns true.
Hairstyle demoHairstyle(const HeadModel& head, const DemoSceneOptions& options, Progress& progress);

}  // namespace hairdig
