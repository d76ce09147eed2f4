// BraidPatch and the example-patch database (Hu 2019, thesis sections 4.3 and 4.4).
//
// A patch is a group of surface tubes with their centerlines (Fig. 4.4): the centerlines of one
// braid segment in its natural frame (y = braiding direction, x = width, z = thickness, mm), the
// union of their tubes (radius grown until the tubes touch, BraidTubes.h) and one orientation per
// surface vertex, along the centerline (section 4.3, "the vertex orientation is defined to be along
// the direction of the centerline").
//
// Tail patches (section 4.4): "created by linearly tapering the example patch towards the end such
// that the width and the thickness of the tubes are halved compared to the beginning along the
// y-axis". We scale x and z about the patch axis by f(y) = 1 - (1 - tailScale) * (y - y0)/(y1 - y0)
// (tailScale = 0.5) and the tube radius by the same f, so both the braid's width/thickness and each
// tube's cross-section halve from y0 to y1; orientations are the tangents of the tapered centerlines.
#pragma once

#include "algorithms/braid/BraidModel.h"
#include "algorithms/braid/BraidTubes.h"
#include "model/TriangleMesh.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace hairdig {

struct BraidPatch {
  BraidType type = BraidType::ThreeStrand;
  std::string name;                                // "three-strand", "three-strand-tail", or the user's name
  bool tail = false;
  std::vector<Centerline> centerlines;             // mm, natural frame
  float period = 0.f;                              // y repeat length of the (untapered) model (mm); 0 for user patches
  float tubeRadius = 0.f;                          // radius at the start of the patch (mm): half the min centerline distance
  TriangleMesh surface;                            // union (concatenation) of the closed tubes
  std::vector<int> tubeOfVertex;                   // per surface vertex: index of its centerline
  std::vector<Eigen::Vector3f> orientations;       // per surface vertex: unit centerline tangent
  Eigen::Vector3f scale = Eigen::Vector3f::Zero(); // x, y, z extents of the surface (mm), for scale-line fitting
};

struct BraidPatchOptions {
  TubeOptions tube;
  float tailScale = 0.5f;   // width/thickness factor at the end of a tail patch (thesis: halved)
};

// Builds a patch from centerlines (each >= 2 points, no repeated consecutive points, >= 2 lines
// that do not touch). tail == true tapers them first (see the header comment). Throws
// std::invalid_argument on bad centerlines.
BraidPatch buildBraidPatch(std::vector<Centerline> centerlines, BraidType type, std::string name, bool tail,
                           const BraidPatchOptions& opt = {});

// The procedural patch of one model (regular or tail).
BraidPatch buildBraidPatch(const BraidModelOptions& model, bool tail, const BraidPatchOptions& opt = {});

struct PatchDatabaseOptions {
  // The procedural models; default: defaultBraidModel() of the four built-in types.
  std::vector<BraidModelOptions> models = {defaultBraidModel(BraidType::ThreeStrand),
                                           defaultBraidModel(BraidType::FourStrand),
                                           defaultBraidModel(BraidType::DutchFiveStrand),
                                           defaultBraidModel(BraidType::Fishtail)};
  // Extra user patches (sketched / JSON centerlines); each also gets a tail patch when withTails.
  struct UserPatch {
    std::string name;
    std::vector<Centerline> centerlines;
  };
  std::vector<UserPatch> user;
  bool withTails = true;
  BraidPatchOptions patch;
};

// Order: for every model, then every user patch: the regular patch, followed by its tail patch.
// Built in parallel (oneTBB), deterministic.
std::vector<BraidPatch> buildPatchDatabase(const PatchDatabaseOptions& opt = {});

}  // namespace hairdig
