// StandardHead: head helpers shared by the chapter-5 stages (the database, strand growth, cutting
// and visibility all work against the standard head the database is aligned to).
// - headSignedDistance: signed distance grid of the head (mm, negative inside) for growth over
//   hairBox at 4 mm (scene/HeadDistanceField); for the built-in default head it is sampled from the
//   analytic defaultHeadSdf and cached per process.
// - HeadDepthMap: camera-space depth (mm) of the front-most head triangle per pixel (CPU z-buffer),
//   used to tell a hair point hidden behind the head from one that is in view, and to decide the
//   visibility of strand roots (thesis 5.4.1: a strand is visible iff its root is).
// - headDistanceFunction: the same as a function, exact (analytic) for the default head.
// - hairBox: the standard volume the database fields and the combination grid cover.
#pragma once

#include "model/Camera.h"
#include "model/Grid3.h"
#include "model/Hairstyle.h"
#include "model/HeadModel.h"

#include <Eigen/Geometry>

#include <functional>
#include <limits>
#include <memory>
#include <vector>

namespace hairdig {

// True when `head` is the built-in default head (same object or same fingerprint).
bool isDefaultHead(const HeadModel& head);

// A signed distance grid covering `box` at voxelMm (mm). Cached for the default head (4 mm over
// hairBox()); other heads go through MeshDistance (slower, computed per call).
std::shared_ptr<const ScalarGrid> headSignedDistance(const HeadModel& head);

// The head's signed distance as a function (mm, negative inside): the exact analytic
// defaultHeadSdf for the default head, else a sample of headSignedDistance(head) (the function
// keeps the grid alive).
std::function<float(const Vec3f&)> headDistanceFunction(const HeadModel& head);

// The box (mm) that holds the hair of every database example around the standard head:
// x [-190, 190], y [-420, 190], z [-190, 200] for the default head (head bounds + margins).
Eigen::AlignedBox3f hairBox(const HeadModel& head);

struct HeadDepthMap {
  int width = 0, height = 0;
  std::vector<float> depth;   // camera z (mm) of the head per pixel, +inf where the head is not
  float at(int x, int y) const {
    if (x < 0 || y < 0 || x >= width || y >= height) return std::numeric_limits<float>::infinity();
    return depth[std::size_t(y) * width + x];
  }
  // True when the world point is behind the head surface seen from the camera (by marginMm).
  bool occluded(const Camera& camera, const Vec3f& p, float marginMm = 2.f) const;
};

HeadDepthMap renderHeadDepth(const HeadModel& head, const Camera& camera);

}  // namespace hairdig
