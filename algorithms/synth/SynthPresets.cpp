#include "algorithms/synth/SynthPresets.h"

#include "io/json/JsonSchema.h"
#include "model/Error.h"

#include <set>

namespace hairdig {

namespace {
constexpr const char* kFormat = "hairdig-synth-presets";
constexpr int kVersion = 1;
constexpr const char* kBuiltInName = "resources/synth/presets.json (built in)";
}  // namespace

std::vector<std::string> hairShapeNames() {
  return {"straight-short", "straight-long", "wavy", "curly", "bob-bangs", "ponytail", "bob"};
}

std::vector<HairstylePreset> parseHairstylePresets(std::string_view text, const std::string& sourceName) {
  const nlohmann::json doc = parseJsonText(std::string(text), sourceName);
  const JsonCursor root(doc, sourceName);
  root.allowOnly({"format", "version", "comment", "presets"});
  root.requireFormat(kFormat, kVersion);
  const JsonCursor list = root["presets"];
  if (list.size() == 0) list.fail("no preset");
  const std::vector<std::string> shapes = hairShapeNames();
  std::vector<HairstylePreset> out;
  std::set<std::string> names;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const JsonCursor e = list[i];
    e.allowOnly({"name", "shape", "length_mm", "length_variation", "wave_amplitude_mm", "wave_period_mm",
                 "curl_radius_mm", "curl_period_mm", "clump_strength", "volume_mm", "bend_length_mm", "gravity",
                 "comb_length_mm", "root_lift"});
    HairstylePreset p;
    p.name = e["name"].string();
    if (p.name.empty()) e["name"].fail("empty preset name");
    if (!names.insert(p.name).second) e["name"].fail("preset '" + p.name + "' is defined twice");
    const std::string shape = e["shape"].string();
    std::size_t k = 0;
    while (k < shapes.size() && shapes[k] != shape) ++k;
    if (k == shapes.size()) e["shape"].fail("unknown shape '" + shape + "'");
    p.shape = HairShape(k);
    auto num = [&](const char* key, double lo, double hi) { return float(e[key].number(lo, hi)); };
    constexpr double kBig = 1e12;
    p.length = num("length_mm", 1e-3, 1e5);
    p.lengthVariation = num("length_variation", 0, 10);
    p.waveAmplitude = num("wave_amplitude_mm", 0, 1e4);
    p.wavePeriod = num("wave_period_mm", 1e-3, 1e5);
    p.curlRadius = num("curl_radius_mm", 0, 1e4);
    p.curlPeriod = num("curl_period_mm", 1e-3, 1e5);
    p.clumpStrength = num("clump_strength", 0, 1);
    p.volume = num("volume_mm", 0, 1e3);
    p.bendLength = num("bend_length_mm", 1e-3, 1e5);
    p.gravity = num("gravity", 0, 1e3);
    p.combLength = num("comb_length_mm", 1e-3, kBig);
    p.rootLift = num("root_lift", 0, 1e3);
    out.push_back(p);
  }
  return out;
}

const std::vector<HairstylePreset>& builtInHairstylePresets() {
  static const std::vector<HairstylePreset> presets = parseHairstylePresets(embedded::synthPresetsJson(), kBuiltInName);
  return presets;
}

}  // namespace hairdig
