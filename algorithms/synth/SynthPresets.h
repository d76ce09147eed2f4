// SynthPresets: the named parameter sets of the procedural hairstyles (HairstyleSynthesizer).
// They live in resources/synth/presets.json, compiled into the binary at build time
// (cmake/EmbedResource.cmake), so a preset is data a reader can see and change without touching
// the growth code, and an installed hairdig needs no path to find them.
//
// Document: {"format": "hairdig-synth-presets", "version": 1, "comment"?: "...",
//            "presets": [{"name", "shape", <every parameter below>}]}; strict (unknown or missing
// keys, wrong types, out-of-range values are errors naming the source and the key's JSON Pointer).
// "shape" is the growth rule the preset uses (one of hairShapeNames()); several presets may share
// one shape with other parameters.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace hairdig {

// The growth rules of HairstyleSynthesizer: how a wisp is combed, cut or gathered.
// Bob: the bob of BobBangs cut at the jaw line, without bangs (a fringe only with fringeSweep).
enum class HairShape { StraightShort, StraightLong, Wavy, Curly, BobBangs, Ponytail, Bob };

std::vector<std::string> hairShapeNames();   // "straight-short", ... in enum order

struct HairstylePreset {
  std::string name;
  HairShape shape = HairShape::StraightLong;
  float length = 0;           // length_mm: arc length of the wisp centre line
  float lengthVariation = 0;  // length_variation: relative std-dev of the per-wisp length factor
  float waveAmplitude = 0;    // wave_amplitude_mm: planar wave in the hair sheet
  float wavePeriod = 0;       // wave_period_mm: strand length per wave
  float curlRadius = 0;       // curl_radius_mm: helix radius
  float curlPeriod = 0;       // curl_period_mm: strand length per turn
  float clumpStrength = 0;    // clump_strength [0,1]: pull toward the wisp at the tip
  float volume = 0;           // volume_mm: random lift of the hair layer above the scalp
  float bendLength = 0;       // bend_length_mm: how fast a strand turns toward its combed direction
  float gravity = 0;          // gravity: weight of gravity against the comb
  float combLength = 0;       // comb_length_mm: strand length over which the comb fades into gravity
  float rootLift = 0;         // root_lift: weight of the scalp normal in a strand's first direction
};

// Parses a presets document; `sourceName` names it in every error (InputError).
std::vector<HairstylePreset> parseHairstylePresets(std::string_view text, const std::string& sourceName);

// The presets compiled in from resources/synth/presets.json (parsed once).
const std::vector<HairstylePreset>& builtInHairstylePresets();

namespace embedded {
std::string_view synthPresetsJson();   // generated from resources/synth/presets.json
}

}  // namespace hairdig
