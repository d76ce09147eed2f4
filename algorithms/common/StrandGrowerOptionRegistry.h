// Registry entries of StrandGrowerOptions (StrandGrower.h), shared by every Options tree that grows
// strands through a field (single view H_c, braid strands, regrow): keys relative to the caller's
// current OptionRegistry::Section ("growth.stepMm", "strands.grow.stepMm", "grower.stepMm").
#pragma once

namespace hairdig {

class OptionRegistry;
struct StrandGrowerOptions;

void registerStrandGrowerOptions(OptionRegistry& r, StrandGrowerOptions& o);

}  // namespace hairdig
