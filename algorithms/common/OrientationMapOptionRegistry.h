// Registry entries of OrientationMap2DOptions (OrientationMap2D.h: the Gabor bank and its
// refinement), keys relative to the caller's OptionRegistry::Section. Apart from the rest of the
// single-view registry because capture's photo orientations (PointOrientationOptions::map) use the
// same struct; it moves with OrientationMap2D when that goes to algorithms/common.
#pragma once

namespace hairdig {

class OptionRegistry;
struct OrientationMap2DOptions;

void registerOrientationMapOptions(OptionRegistry& r, OrientationMap2DOptions& o);

}  // namespace hairdig
