// CloudValidation: the robustness checks run on a capture point cloud before chapter 3's pipeline
// (thesis 3.1-3.2: the input is an unprocessed multi-view-stereo cloud with outliers, so the
// pipeline must accept noise and outliers but refuse input it cannot work with, saying why).
//
// Fatal (InputError "source: what is wrong (likely cause)"): an empty or tiny cloud, attribute
// arrays whose size differs from the point count, NaN/Inf positions, all points coinciding, and a
// cloud whose robust extent (the 2nd..98th percentile box, so outliers do not hide it) is far too
// small for a head in millimetres (metres or centimetres: "pass --units m" / "--units cm"; a
// warning plus unitsScaleHint instead when throwOnWrongUnits is false).
// Not fatal (CloudCheck::warnings): missing, all-zero or mostly non-finite orientations
// (orientationsUsable = false: the caller estimates them from the points' line structure or from
// photos), non-finite normals / confidences, and an extent larger than any head capture.
#pragma once

#include "model/PointCloud.h"

#include <cstddef>
#include <string>
#include <vector>

namespace hairdig {

struct CloudValidationOptions {
  std::size_t minPoints = 200;          // fewer points cannot describe a head and its hair
  float minUsableOrientations = 0.5f;   // fraction of points with a finite, non-zero orientation
  float metresBelowMm = 5.f;            // robust box diagonal below this (mm): the cloud is in metres
  float centimetresBelowMm = 100.f;     // robust box diagonal below this (mm): the cloud is in cm
  float tooLargeAboveMm = 5000.f;       // robust box diagonal above this (mm): warning only
  bool throwOnWrongUnits = true;        // false: metres / cm become a warning + unitsScaleHint
};

struct CloudCheck {
  bool orientationsUsable = false;   // true: >= minUsableOrientations of the points have one
  float unitsScaleHint = 1.f;        // factor that would bring the cloud to mm (1 = looks like mm;
                                     // 1000 / 10 only with throwOnWrongUnits = false)
  float robustDiagonalMm = 0.f;      // diagonal of the 2nd..98th percentile box (mm)
  std::size_t usableOrientations = 0;  // points with a finite orientation of norm >= 0.5
  std::vector<std::string> warnings;   // user-facing, each complete ("source: ...")
};

// Throws InputError (message starts with `source`) for unusable input; see the header comment.
CloudCheck validateCaptureCloud(const PointCloud& cloud, const std::string& source,
                                const CloudValidationOptions& options = {});

}  // namespace hairdig
