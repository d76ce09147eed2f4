#include "algorithms/singleview/TipExtension.h"

#include "algorithms/singleview/StandardHead.h"

#include <opencv2/imgproc.hpp>

#include <tbb/parallel_for.h>

#include <cmath>
#include <cstring>

namespace hairdig {

namespace {

struct ExtensionContext {
  const Camera& camera;
  const Photo& mask;
  cv::Mat outlineDistance;   // px from the mask's outline, inside the mask (CV_32F)
  const OrientationMap& orientation;
  const ScalarGrid* sdf;
  const HeadDepthMap* headDepth;
  const TipExtensionOptions& o;

  bool insideMask(const Eigen::Vector2d& px, float margin) const {
    const int x = int(std::floor(px.x())), y = int(std::floor(px.y()));
    if (x < 0 || y < 0 || x >= mask.width || y >= mask.height) return false;
    return outlineDistance.at<float>(y, x) > margin;
  }

  Eigen::Vector3d backProject(const Eigen::Vector2d& px, double depth) const {
    const Eigen::Vector3d c((px.x() - camera.cx) / camera.fx * depth, (px.y() - camera.cy) / camera.fy * depth, depth);
    return camera.R.transpose() * (c - camera.t);
  }

  // The added points of one strand (empty when it is not extended).
  std::vector<Vec3f> extend(std::span<const Vec3f> pts) const {
    std::vector<Vec3f> out;
    if (pts.size() < 2) return out;
    Eigen::Vector3d p = pts.back().cast<double>();
    Eigen::Vector3d d = (p - pts[pts.size() - 2].cast<double>());
    if (!(d.norm() > 1e-9)) return out;
    d.normalize();
    Eigen::Vector2d x;
    if (!camera.project(p, x) || !insideMask(x, o.marginPx)) return out;
    if (headDepth && headDepth->occluded(camera, pts.back(), 2.f)) return out;
    const double cosTurn = std::cos(double(o.maxTurnDeg) * M_PI / 180.0);
    const int steps = int(o.maxExtensionMm / std::max(0.1f, o.stepMm));
    for (int k = 0; k < steps; ++k) {
      const Eigen::Vector3d ahead = p + d * double(o.stepMm);
      Eigen::Vector2d xa;
      double depth = 0;
      if (!camera.project(ahead, xa, &depth)) break;
      Eigen::Vector2d t2 = xa - x;
      const double lenPx = t2.norm();
      Eigen::Vector3d next = ahead;
      if (lenPx > 1e-6 && !orientation.empty()) {
        t2 /= lenPx;
        const int ix = int(std::floor(x.x())), iy = int(std::floor(x.y()));
        const std::size_t i = orientation.index(ix, iy);
        if (orientation.confidence[i] >= o.minConfidence) {
          Eigen::Vector2d u(std::cos(double(orientation.angle[i])), std::sin(double(orientation.angle[i])));
          if (u.dot(t2) < 0) u = -u;
          if (u.dot(t2) < cosTurn) break;   // the photo's strands turn away from this one here
          next = backProject(x + u * lenPx, depth);
        }
      }
      Eigen::Vector2d xn;
      if (!camera.project(next, xn) || !insideMask(xn, 0.5f)) break;
      const Vec3f nf = next.cast<float>();
      if (sdf && sdf->sample(nf) < 0.f) break;   // inside the head
      out.push_back(nf);
      d = (next - p).normalized();
      p = next;
      x = xn;
    }
    return out;
  }
};

}  // namespace

Hairstyle extendTipsToMask(const Hairstyle& hair, const Photo& mask, const OrientationMap& orientation, const Camera& camera,
                           const HeadModel& head, const HeadDepthMap* headDepth, const TipExtensionOptions& o,
                           TipExtensionStats* stats) {
  if (stats) *stats = {};
  if (mask.empty() || mask.channels != 1 || mask.width != camera.width || mask.height != camera.height) return hair;
  cv::Mat m(mask.height, mask.width, CV_8UC1, const_cast<std::uint8_t*>(mask.pixels.data()));
  cv::Mat bin = m > 0;
  cv::Mat outline;
  cv::distanceTransform(bin, outline, cv::DIST_L2, 3);
  static const OrientationMap none;
  const bool mapFits = orientation.width == mask.width && orientation.height == mask.height;
  const auto sdf = headSignedDistance(head);
  const ExtensionContext c2{camera, mask, outline, mapFits ? orientation : none, sdf.get(), headDepth, o};
  std::vector<std::vector<Vec3f>> added(hair.strandCount());
  tbb::parallel_for(std::size_t(0), hair.strandCount(), [&](std::size_t s) { added[s] = c2.extend(hair.strand(s)); });
  Hairstyle out;
  double total = 0;
  std::size_t extended = 0;
  for (std::size_t s = 0; s < hair.strandCount(); ++s) {
    const auto pts = hair.strand(s);
    if (added[s].empty()) {
      out.addStrand(pts);
      continue;
    }
    std::vector<Vec3f> grown(pts.begin(), pts.end());
    grown.insert(grown.end(), added[s].begin(), added[s].end());
    ++extended;
    total += double(added[s].size()) * double(o.stepMm);
    out.addStrand(grown);
  }
  if (stats) {
    stats->strandsExtended = extended;
    stats->meanExtensionMm = extended ? total / double(extended) : 0.0;
  }
  return out;
}

}  // namespace hairdig
