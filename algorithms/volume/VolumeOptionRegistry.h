// The volume option registries (1.2.3 / 7.2): HairVolumeOptions (occupancy and flow; `hairdig
// volume`) and RegrowOptions (strands regrown through a volume; `hairdig regrow`) under dotted keys
// ("closingRadiusMm", "resolution.y", "grower.maxTurnDeg"), with the headers' defaults, units and
// ranges. Not registered: box (empty = the default hair box) and headSdf (a function).
#pragma once

namespace hairdig {

class OptionRegistry;
struct HairVolumeOptions;
struct RegrowOptions;

void registerHairVolumeOptions(OptionRegistry& r, HairVolumeOptions& o);
void registerRegrowOptions(OptionRegistry& r, RegrowOptions& o);

}  // namespace hairdig
