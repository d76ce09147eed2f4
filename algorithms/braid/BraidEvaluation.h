// BraidEvaluation: accuracy of a braid capture against synthetic ground truth (BraidSynthesizer).
//  - Centerline error: for every truth centerline vertex the distance to the nearest predicted
//    centerline (point-to-segment), and for every predicted vertex the distance to the nearest
//    truth centerline; `mean` is the average of the two directed means (mm). `coverage` is the
//    fraction of truth vertices with a predicted centerline within 2x the truth radius.
//  - Strand retention: a synthesised strand "enters" true braid strand j at its first point within
//    the true radius of centerline j; it "stays" when, from there on, every point is inside tube j
//    (centerline j is its nearest true centerline, or it lies within j's radius) and its last point lies within endToleranceMm (arc length) of j's end.
//    retention = stayed / entered.
#pragma once

#include "algorithms/braid/BraidCurves.h"
#include "model/Hairstyle.h"

#include <cstddef>

namespace hairdig {

struct CenterlineError {
  float truthToPred = 0.f, predToTruth = 0.f, mean = 0.f;   // mm
  float coverage = 0.f;                                     // [0, 1]
};

CenterlineError centerlineError(const BraidCurveSet& truth, const BraidCurveSet& predicted);

struct StrandRetention {
  std::size_t entered = 0, stayed = 0;
  float fraction = 0.f;   // stayed / entered (0 when none entered)
};

StrandRetention braidStrandRetention(const Hairstyle& strands, const BraidCurveSet& truth, float endToleranceMm = 15.f);

}  // namespace hairdig
