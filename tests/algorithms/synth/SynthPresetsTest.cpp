// The synth presets come from resources/synth/presets.json (compiled in): the built-in table holds
// exactly the values the synthesizer had as code before they moved there, and a bad presets
// document is refused with its name and the key's path.
#include "algorithms/synth/HairstyleSynthesizer.h"
#include "algorithms/synth/SynthPresets.h"
#include "model/Error.h"

#include <gtest/gtest.h>

#include <string>

using namespace hairdig;

namespace {

std::string errorOf(const std::string& text) {
  try {
    parseHairstylePresets(text, "my-presets.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const char* kOne =
    R"({"format": "hairdig-synth-presets", "version": 1, "presets": [{"name": "x", "shape": "wavy",
    "length_mm": 100, "length_variation": 0.1, "wave_amplitude_mm": 1, "wave_period_mm": 50,
    "curl_radius_mm": 0, "curl_period_mm": 26, "clump_strength": 0.5, "volume_mm": 2,
    "bend_length_mm": 10, "gravity": 1, "comb_length_mm": 70, "root_lift": 0.9}]})";

}  // namespace

TEST(SynthPresets, BuiltInTableHoldsTheValuesTheCodeUsedBefore) {
  struct Old {
    const char* name;
    HairShape shape;
    float v[12];
  };
  // The table of HairstyleSynthesizer.cpp before the presets became JSON (commit 00876ae).
  const Old old[] = {
      {"straight-short", HairShape::StraightShort, {70.f, 0.12f, 0.f, 75.f, 0.f, 26.f, 0.45f, 4.f, 10.f, 0.25f, 400.f, 1.3f}},
      {"straight-long", HairShape::StraightLong, {420.f, 0.08f, 0.f, 75.f, 0.f, 26.f, 0.55f, 4.f, 10.f, 1.f, 70.f, 0.8f}},
      {"wavy", HairShape::Wavy, {380.f, 0.08f, 9.f, 75.f, 0.f, 26.f, 0.6f, 5.f, 10.f, 1.f, 70.f, 0.9f}},
      {"curly", HairShape::Curly, {280.f, 0.10f, 0.f, 75.f, 7.f, 26.f, 0.8f, 6.f, 10.f, 0.6f, 90.f, 1.2f}},
      {"bob-bangs", HairShape::BobBangs, {400.f, 0.05f, 0.f, 75.f, 0.f, 26.f, 0.45f, 3.f, 10.f, 1.f, 90.f, 0.8f}},
      {"ponytail", HairShape::Ponytail, {280.f, 0.10f, 0.f, 75.f, 0.f, 26.f, 0.35f, 1.5f, 6.f, 1.f, 1e9f, 0.5f}},
  };
  const auto& table = builtInHairstylePresets();
  for (const Old& o : old) {
    const HairstylePreset* p = nullptr;
    for (const auto& e : table)
      if (e.name == o.name) p = &e;
    ASSERT_NE(p, nullptr) << o.name;
    EXPECT_EQ(p->shape, o.shape) << o.name;
    const float got[12] = {p->length, p->lengthVariation, p->waveAmplitude, p->wavePeriod, p->curlRadius,
                           p->curlPeriod, p->clumpStrength, p->volume, p->bendLength, p->gravity,
                           p->combLength, p->rootLift};
    for (int k = 0; k < 12; ++k) EXPECT_EQ(got[k], o.v[k]) << o.name << " value " << k;   // bit-exact
  }
  // synth hairstyle --preset lists the table's names.
  std::vector<std::string> names;
  for (const auto& e : table) names.push_back(e.name);
  EXPECT_EQ(names, hairstylePresetNames());
}

TEST(SynthPresets, AValidDocumentParses) {
  const auto p = parseHairstylePresets(kOne, "my-presets.json");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].name, "x");
  EXPECT_EQ(p[0].shape, HairShape::Wavy);
  EXPECT_EQ(p[0].length, 100.f);
  EXPECT_EQ(p[0].rootLift, 0.9f);
}

TEST(SynthPresets, ABadDocumentIsAClearErrorNamingIt) {
  std::string one = kOne;
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string s = one;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  const std::string unknownKey = errorOf(replaced("\"root_lift\"", "\"root_lyft\""));
  EXPECT_NE(unknownKey.find("my-presets.json"), std::string::npos) << unknownKey;
  EXPECT_NE(unknownKey.find("/presets/0/root_lyft"), std::string::npos) << unknownKey;
  const std::string badShape = errorOf(replaced("\"wavy\"", "\"frizzy\""));
  EXPECT_NE(badShape.find("my-presets.json: /presets/0/shape: unknown shape 'frizzy'"), std::string::npos) << badShape;
  const std::string range = errorOf(replaced("\"clump_strength\": 0.5", "\"clump_strength\": 3"));
  EXPECT_NE(range.find("/presets/0/clump_strength"), std::string::npos) << range;
  const std::string type = errorOf(replaced("\"length_mm\": 100", "\"length_mm\": \"long\""));
  EXPECT_NE(type.find("/presets/0/length_mm"), std::string::npos) << type;
  const std::string missing = errorOf(replaced("\"gravity\": 1,", ""));
  EXPECT_NE(missing.find("/presets/0/gravity"), std::string::npos) << missing;
  const std::string syntax = errorOf(one.substr(0, 40));
  EXPECT_NE(syntax.find("my-presets.json"), std::string::npos) << syntax;
  const std::string twice = errorOf(replaced("}]}", "}, " + std::string(kOne).substr(std::string(kOne).find("{\"name\"")) ));
  EXPECT_NE(twice.find("defined twice"), std::string::npos) << twice;
}
