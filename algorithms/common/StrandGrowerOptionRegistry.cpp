#include "algorithms/common/StrandGrowerOptionRegistry.h"

#include "algorithms/common/OptionRegistry.h"
#include "algorithms/common/StrandGrower.h"

namespace hairdig {

void registerStrandGrowerOptions(OptionRegistry& r, StrandGrowerOptions& o) {
  using R = OptionRange;
  r.add("stepMm", o.stepMm, R::positive(), "integration step (mm)");
  r.add("maxLengthMm", o.maxLengthMm, R::positive(), "length cap per growth direction (mm)");
  r.add("minLengthMm", o.minLengthMm, R::nonNegative(), "shorter results are dropped (mm)");
  r.add("maxTurnDeg", o.maxTurnDeg, R::between(0, 180), "growth stops where one step turns more than this (degrees)");
  r.add("occupancyThreshold", o.occupancyThreshold, R::fraction(),
        "growth stops where the occupancy (trilinear) falls below this");
  r.add("minFieldDensity", o.minFieldDensity, R::nonNegative(),
        "growth stops where the field density falls below this (0 = ignore)");
  r.add("headClearanceMm", o.headClearanceMm, R::nonNegative(), "strands keep at least this far outside the head (mm)");
  r.add("bidirectional", o.bidirectional, "grow forward and backward from the seed and join the halves");
  r.add("resampleTo", o.resampleTo, R::between(0, 65535),
        "uniform samples per output strand (0 = keep the raw steps)");
}

}  // namespace hairdig
