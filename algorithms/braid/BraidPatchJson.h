// BraidPatchJson: user-sketched braid centerlines (thesis section 4.3: users can provide additional
// forms "manually (e.g. sketching a few curves via 3D authoring tools)").
//
// Format (strict; unknown keys, wrong types and bad values are InputErrors naming the JSON path):
//   {"format": "hairdig-braid-patch", "version": 1, "name": "my-braid",
//    "centerlines": [[[x, y, z], ...], ...]}          mm, natural frame (y = braiding direction)
// At least 2 centerlines of at least 2 points each; coordinates finite, |c| <= 1e6 mm; no repeated
// consecutive points; different centerlines must not touch. Long segments are subdivided so no
// segment exceeds maxSegment (tube rings follow the sketch closely).
#pragma once

#include "algorithms/braid/BraidModel.h"

#include <string>
#include <vector>

namespace hairdig {

struct SketchedBraid {
  std::string name;
  std::vector<Centerline> centerlines;
};

constexpr float kSketchMaxSegment = 1.f;   // mm, subdivision length for sketched centerlines

SketchedBraid readSketchedBraidJson(const std::string& path, float maxSegment = kSketchMaxSegment);
SketchedBraid parseSketchedBraidJson(const std::string& text, const std::string& path,
                                     float maxSegment = kSketchMaxSegment);
// Writes the same format (atomic); throws std::invalid_argument for an invalid braid.
void writeSketchedBraidJson(const std::string& path, const SketchedBraid& braid);

}  // namespace hairdig
