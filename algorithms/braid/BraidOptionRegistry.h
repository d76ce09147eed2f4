// The braid option registry (chapter 4): the bools and numbers of BraidOptions and its nested
// Options structs (scale-line checks, patch fitting, structure analysis, strand synthesis) under
// dotted keys ("fit.starts", "structure.coverThreshold", "strands.grow.maxTurnDeg"), with the
// headers' defaults, units and ranges. `hairdig braid --tune` / `--tune-list` go through it. Not
// registered: types (--types), calibrationFactors (a list), fit.seed and strands.seed (runBraidCapture
// overrides them with seed).
#pragma once

namespace hairdig {

class OptionRegistry;
struct BraidOptions;

void registerBraidOptions(OptionRegistry& r, BraidOptions& o);

}  // namespace hairdig
