// The single-view option registry (chapter 5): every bool and number of SingleViewOptions and of
// its nested Options structs under a dotted key ("strands", "retrieval.coverageWeight",
// "shapes.helix.depthWeight", "frontOrientation.sigma"), with the defaults, units and ranges of
// the headers in algorithms/singleview/. `hairdig single-view --tune` / `--tune-list` and the
// accuracy harness's HAIRDIG_SV_OPT go through it. Not registered: alignment.cascadeDir (a path)
// and combination.box (empty = the head's hair box).
#pragma once

namespace hairdig {

class OptionRegistry;
struct SingleViewOptions;
struct StrandDeformationOptions;

void registerSingleViewOptions(OptionRegistry& r, SingleViewOptions& o);
// Eq. 5.6 weights and steps, relative to the current section (used twice above: "deformation",
// "frontAlignment"; and by the orientation probes on their own).
void registerStrandDeformationOptions(OptionRegistry& r, StrandDeformationOptions& o);

}  // namespace hairdig
