#include "gui/DemoScene.h"

#include "algorithms/scene/DefaultHead.h"
#include "algorithms/synth/HairstyleSynthesizer.h"

#include <algorithm>

namespace hairdig {

HeadModel demoHead() { return defaultHead(); }

Hairstyle demoHairstyle(const HeadModel& head, const DemoSceneOptions& options, Progress& progress) {
  HairstyleSynthOptions synth;
  synth.preset = options.preset;
  synth.strands = std::size_t(std::max(0, options.strands));
  synth.seed = options.seed;
  return synthesizeHairstyle(head, synth, progress);
}

}  // namespace hairdig
