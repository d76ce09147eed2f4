// BraidCurves: the extracted (or ground-truth) structure of braided hair, the connected strand
// centerlines of section 4.5 (Fig. 4.6f) with the tube radius along them (Fig. 4.6g), in world
// coordinates (mm), ordered root -> tip (the end nearest the head first).
//
// JSON (strict; unknown keys, wrong types, non-finite or absurd values are InputErrors naming the
// JSON path):
//   {"format": "hairdig-braid-centerlines", "version": 1, "type": "three-strand",
//    "braids": [{"centerlines": [[[x, y, z], ...], ...], "radius": [[r, ...], ...]}, ...]}
// radius has one list per centerline with one value (mm, > 0) per point.
#pragma once

#include "algorithms/braid/BraidModel.h"
#include "model/TriangleMesh.h"

#include <string>
#include <vector>

namespace hairdig {

struct BraidCurves {
  std::vector<Centerline> centerlines;        // mm, world, root -> tip
  std::vector<std::vector<float>> radius;     // per centerline point (mm)
};

struct BraidCurveSet {
  std::string type = "custom";                // braidTypeName of the (best) type
  std::vector<BraidCurves> braids;
  std::size_t centerlineCount() const;
};

// The union of the closed tubes (BraidTubes.h buildTube) of every centerline; tubeOfVertex (optional)
// receives the global centerline index (braid-major) of each vertex.
TriangleMesh braidTubeMesh(const BraidCurveSet& set, int sides = 12, std::vector<int>* tubeOfVertex = nullptr);

BraidCurveSet parseBraidCurvesJson(const std::string& text, const std::string& path);
BraidCurveSet readBraidCurvesJson(const std::string& path);
void writeBraidCurvesJson(const std::string& path, const BraidCurveSet& set);   // atomic

}  // namespace hairdig
