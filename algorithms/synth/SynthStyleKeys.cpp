#include "algorithms/synth/SynthStyleKeys.h"

namespace hairdig {

const std::vector<SynthStyleKey>& synthStyleKeys() {
  using O = HairstyleSynthOptions;
  static const std::vector<SynthStyleKey> keys = {
      {"length_mm", &O::length, nullptr, 1e-3, 1e5},
      {"wave_amplitude_mm", &O::waveAmplitude, nullptr, 0, 1e3},
      {"curl_radius_mm", &O::curlRadius, nullptr, 0, 1e3},
      {"volume_mm", &O::volume, nullptr, 0, 200},
      {"gravity", &O::gravity, nullptr, 0, 100},
      {"fringe_sweep", &O::fringeSweep, nullptr, -10, 10},
      {"length_variation", &O::lengthVariation, nullptr, 0, 10},
      {"wave_period_mm", &O::wavePeriod, nullptr, 1e-3, 1e5},
      {"curl_period_mm", &O::curlPeriod, nullptr, 1e-3, 1e5},
      {"clump_strength", &O::clumpStrength, nullptr, 0, 1},
      {"bend_length_mm", &O::bendLength, nullptr, 1e-3, 1e5},
      {"margin_mm", nullptr, &O::margin, 0, 100},
      {"jitter_mm", nullptr, &O::jitter, 0, 100},
      {"bob_cut_height_mm", nullptr, &O::bobCutHeight, -1e3, 1e3},
      {"bangs_cut_height_mm", nullptr, &O::bangsCutHeight, -1e3, 1e3},
      {"band_radius_mm", nullptr, &O::bandRadius, 1e-3, 1e3},
      {"fringe_splay", &O::fringeSplay, nullptr, -10, 10},
      {"parting_x_mm", &O::partingX, nullptr, -100, 100},
      {"parting_strength", &O::partingStrength, nullptr, 0, 10},
      {"layering", &O::layering, nullptr, 0, 0.9},
      {"curl_wander_mm", nullptr, &O::curlWander, 0, 100},
      {"curl_wander_period_mm", nullptr, &O::curlWanderPeriod, 1, 1e4},
      {"curl_variation", nullptr, &O::curlVariation, 0, 0.9},
  };
  return keys;
}

const SynthStyleKey* findSynthStyleKey(std::string_view key) {
  for (const auto& k : synthStyleKeys())
    if (key == k.key) return &k;
  return nullptr;
}

void setSynthStyleValue(HairstyleSynthOptions& o, const SynthStyleKey& k, float value) {
  if (k.optional) o.*(k.optional) = value;
  else o.*(k.plain) = value;
}

bool synthStyleValueSet(const HairstyleSynthOptions& o, const SynthStyleKey& k, float* value) {
  static const HairstyleSynthOptions defaults;
  if (k.optional) {
    if (!(o.*(k.optional))) return false;
    if (value) *value = *(o.*(k.optional));
    return true;
  }
  if (o.*(k.plain) == defaults.*(k.plain)) return false;
  if (value) *value = o.*(k.plain);
  return true;
}

}  // namespace hairdig
