// BraidSynthesizer: synthetic braided captures with ground truth (the yardstick for chapter 4).
//
// Method (world = default-head frame, mm, y up, face +z). Each braid hangs from an anchor behind
// the head (x = 0, or x = +-35 mm for two braids) along a spine curve: it starts downward, tilted
// slightly toward the body, bends sideways by `bend` radians over its length and is pushed out of
// the body (defaultHeadSdf) wherever it would penetrate, so it rests on the upper back (where the
// scanner then sees no hair: holes where the braid touches the body). A frame (T along the spine,
// N away from the body = the model's +z face side, B = T x N = the model's x) is twisted about T
// by `twist` radians over the length. The strand centerlines are the procedural model of the type
// (BraidModel.h, Eq. 4.1 family, scaled by sizeScale) with the model's y mapped to spine arc
// length and x, z scaled by f(u) = 1 - widthTaper * u / length (as the tail patches taper), the
// tube radius likewise (BraidPatch tubeRadius * sizeScale * f).
// Hair: scalp roots (ScalpSampler) are split between the braids (by x for two braids) and, sorted
// by x, into as many groups as the braid has strands (tubes sorted by x at the braid start). Each
// hair slides over the scalp (kept 1.5-4.5 mm above the head SDF) toward a point 20 mm before its
// tube's start, enters the tube at a random cross-section position (rho, theta) in the tube's
// parallel-transport frame and keeps that position to the braid's end.
// Scan: the VirtualScanner (synthesizeScan) of that hairstyle with depth-camera-like settings
// (1.5 mm noise, no outliers by default); `hairCloud` keeps only its hair points (label 0), the
// "cleaned" input of section 4.2. Ground truth: centerlines + radius (BraidCurves), their tube
// mesh, strands, per-strand braid/tube ids and the scale lines a user would draw (BraidScaleLines).
#pragma once

#include "algorithms/braid/BraidCurves.h"
#include "algorithms/braid/BraidModel.h"
#include "algorithms/braid/BraidScaleLines.h"
#include "algorithms/synth/VirtualScanner.h"
#include "model/Hairstyle.h"
#include "model/HeadModel.h"
#include "model/PointCloud.h"
#include "model/Progress.h"

#include <cstdint>
#include <vector>

namespace hairdig {

struct BraidSynthOptions {
  BraidType type = BraidType::ThreeStrand;   // any built-in type (not Custom)
  float lengthMm = 180.f;         // braid length along its spine (mm)
  float bend = 0.f;               // total sideways bend over the braid (rad)
  float twist = 0.f;              // total twist about the braid axis over the braid (rad)
  float widthTaper = 0.3f;        // width/thickness/radius shrink to (1 - widthTaper) at the end, in [0, 0.9]
  int braids = 1;                 // 1 (centre back) or 2 (left and right)
  float sizeScale = 1.f;          // uniform scale of the type's default model (BraidModel.h)
  std::size_t hairStrands = 6000; // hair strands in total
  float hairStepMm = 2.f;         // polyline step of the hair strands (mm)
  float scalpLiftMm = 1.5f;       // minimum hair height above the head surface (mm); +0..3 mm per strand
  std::uint64_t seed = 1;
  VirtualScanOptions scan = defaultBraidScanOptions();
  bool runScan = true;            // false: ground truth only (scan and hairCloud stay empty)

  static VirtualScanOptions defaultBraidScanOptions();   // noise 1.5 mm, 8 deg, no outliers, 3% holes
};

struct BraidSynthResult {
  Hairstyle hair;                      // world mm, root -> tip
  std::vector<int> strandBraid;        // per hair strand: braid index
  std::vector<int> strandTube;         // per hair strand: centerline index within its braid
  BraidCurveSet truth;                 // world centerlines (root -> tip) and radius
  float period = 0.f;                  // world y period of the pattern (mm)
  BraidScaleLines scaleLines;          // width / period / thickness lines at 1/3 of braid 0
  VirtualScan scan;                    // full virtual scan (labels 0 hair, 1 body, 2 outlier)
  PointCloud hairCloud;                // scan points with label 0 (the braid pipeline's input)
};

// Throws InputError on bad options (Custom type, length <= 0, taper outside [0, 0.9], braids not 1
// or 2, sizeScale <= 0, no strands). Deterministic for a seed (any thread count).
BraidSynthResult synthesizeBraid(const HeadModel& head, const BraidSynthOptions& options, Progress& progress);

}  // namespace hairdig
