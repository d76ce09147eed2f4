// SynthStyleKeys: the per-style parameters of HairstyleSynthOptions under their JSON keys (the
// "set" and "vary" entries of a database recipe, resources/database/default.json), with their
// valid ranges, so a recipe names a parameter the way the presets file does ("length_mm").
#pragma once

#include "algorithms/synth/HairstyleSynthesizer.h"

#include <optional>
#include <string_view>
#include <vector>

namespace hairdig {

struct SynthStyleKey {
  const char* key;
  std::optional<float> HairstyleSynthOptions::*optional = nullptr;   // an optional override, or
  float HairstyleSynthOptions::*plain = nullptr;                     // a plain option with a default
  double lo = 0, hi = 0;                                             // valid range
};

// Every key, in a fixed order (the database hash depends on it: append new keys at the end).
const std::vector<SynthStyleKey>& synthStyleKeys();
const SynthStyleKey* findSynthStyleKey(std::string_view key);   // nullptr when unknown
void setSynthStyleValue(HairstyleSynthOptions& o, const SynthStyleKey& k, float value);
// True when `o` sets this key to something other than a default-constructed option's value.
bool synthStyleValueSet(const HairstyleSynthOptions& o, const SynthStyleKey& k, float* value);

}  // namespace hairdig
