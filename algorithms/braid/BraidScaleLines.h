// BraidScaleLines: the rough scale of the input braid from three user-drawn lines (Hu 2019,
// section 4.4: "a simple interactive tool by drawing three lines on the mesh surface to indicate
// the x, y, z scales"). Each line is a 3-D segment (mm, world) whose endpoints lie on the scanned
// surface:
//   x: across the braid, from one side to the other (its full width),
//   y: along the braid, one full pattern period (a strand returns to the same side),
//   z: through the braid, front to back (its thickness).
// The lengths give the measured size (width, period, thickness); braidPatchScale divides them by
// a patch's own width, period and thickness (BraidPatch::scale.x, period, scale.z) to get the
// per-axis scale of that patch, the "estimated scale" that the random starts jitter by 0.9-1.1.
//
// JSON (strict, unknown keys rejected with their path):
//   {"format": "hairdig-braid-scale-lines", "version": 1,
//    "x": [[x, y, z], [x, y, z]], "y": [[...], [...]], "z": [[...], [...]]}
// Validation (InputError naming the file and the line): zero (< minLengthMm) length, an endpoint
// farther than maxSurfaceDistanceMm from every scan point, or two lines whose directions have
// |cos| > maxAbsCos (not roughly orthogonal).
#pragma once

#include "algorithms/braid/BraidPatch.h"
#include "model/PointCloud.h"

#include <Eigen/Core>

#include <string>

namespace hairdig {

class KdTree3;

struct ScaleSegment {
  Eigen::Vector3f a = Eigen::Vector3f::Zero(), b = Eigen::Vector3f::Zero();
  float length() const { return (b - a).norm(); }
};

struct BraidScaleLines {
  ScaleSegment x, y, z;
};

struct ScaleLineCheckOptions {
  float minLengthMm = 1.f;             // shorter lines count as zero length (mm)
  float maxSurfaceDistanceMm = 10.f;   // endpoints must lie within this of a scan point (mm)
  float maxAbsCos = 0.5f;              // |cos| between line directions above this (< 60 deg) is rejected
};

BraidScaleLines parseScaleLinesJson(const std::string& text, const std::string& path);
BraidScaleLines readScaleLinesJson(const std::string& path);
void writeScaleLinesJson(const std::string& path, const BraidScaleLines& lines);   // atomic

// Validates the lines against the scan (KD-tree over its positions) and returns the measured
// (width, period, thickness) in mm. Throws InputError "<name>: line x: ..." on a bad line.
Eigen::Vector3f measureBraidScale(const BraidScaleLines& lines, const KdTree3& scan, const std::string& nameForErrors,
                                  const ScaleLineCheckOptions& options = {});

// Per-axis scale of a patch for the measured size: (width / patch.scale.x, period / patch.period
// (patch.scale.y for user patches without a period), thickness / patch.scale.z).
Eigen::Vector3f braidPatchScale(const BraidPatch& patch, const Eigen::Vector3f& measured);

}  // namespace hairdig
