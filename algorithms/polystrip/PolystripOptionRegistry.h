// The polystrip option registry (6.3): PolystripOptions ("strips."), the scalp-coverage
// PatchOptions ("patch.") and the atlas export's PolystripAtlasOptions ("atlas."), the three
// Options `hairdig polystrips` runs with, under dotted keys with the headers' defaults, units and
// ranges. `hairdig polystrips --tune` / `--tune-list` go through it.
#pragma once

namespace hairdig {

class OptionRegistry;
struct PolystripOptions;
struct PatchOptions;
struct PolystripAtlasOptions;

void registerPolystripOptions(OptionRegistry& r, PolystripOptions& strips, PatchOptions& patch,
                              PolystripAtlasOptions& atlas);

}  // namespace hairdig
