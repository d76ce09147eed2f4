#include "gui/Picking.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace hairdig {

namespace {

struct Best {
  double score = std::numeric_limits<double>::max();   // squared pixel distance + tiny depth term
  std::size_t point = 0;
  float pixels = 0;
  bool found = false;
};

Best better(const Best& a, const Best& b) {
  if (!b.found) return a;
  if (!a.found) return b;
  if (b.score < a.score || (b.score == a.score && b.point < a.point)) return b;
  return a;
}

Best nearestIn(const std::vector<Eigen::Vector3f>& pts, const Eigen::Matrix4d& m, int w, int h, double x, double y,
               double r2) {
  return tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, pts.size(), 65536), Best{},
      [&](const tbb::blocked_range<std::size_t>& range, Best best) {
        for (std::size_t i = range.begin(); i != range.end(); ++i) {
          const Eigen::Vector4d c = m * Eigen::Vector4d(pts[i].x(), pts[i].y(), pts[i].z(), 1.0);
          if (c.w() <= 1e-9) continue;
          const double nx = c.x() / c.w(), ny = c.y() / c.w(), nz = c.z() / c.w();
          if (nz < -1.0 || nz > 1.0) continue;
          const double px = (nx + 1.0) * 0.5 * w, py = (1.0 - ny) * 0.5 * h;
          const double d2 = (px - x) * (px - x) + (py - y) * (py - y);
          if (d2 > r2) continue;
          // Points within about a pixel of each other: the nearer one to the camera wins.
          const double score = std::floor(d2) + 0.5 * (nz + 1.0);
          if (!best.found || score < best.score) best = Best{score, i, float(std::sqrt(d2)), true};
        }
        return best;
      },
      better);
}

}  // namespace

std::optional<PickHit> pickNearest(const Document& doc, const Eigen::Matrix4d& worldToNdc, int width, int height,
                                   double x, double y, const PickOptions& options) {
  const double r2 = double(options.radiusPixels) * options.radiusPixels;
  std::optional<PickHit> hit;
  double bestScore = std::numeric_limits<double>::max();
  for (const Layer& l : doc.layers()) {
    if (!l.display.visible) continue;
    const std::vector<Eigen::Vector3f>* pts = nullptr;
    auto style = l.get<Hairstyle>();
    auto cloud = l.get<PointCloud>();
    if (style) pts = &style->points();
    else if (cloud) pts = &cloud->positions;
    else continue;
    const Best b = nearestIn(*pts, worldToNdc, width, height, x, y, r2);
    if (!b.found || b.score >= bestScore) continue;
    bestScore = b.score;
    PickHit h;
    h.layer = l.id;
    h.kind = l.kind();
    h.point = b.point;
    h.position = (*pts)[b.point];
    h.pixelDistance = b.pixels;
    if (style) {
      const auto& off = style->offsets();
      h.element = std::size_t(std::upper_bound(off.begin(), off.end(), std::uint32_t(b.point)) - off.begin()) - 1;
    } else {
      h.element = b.point;
    }
    hit = h;
  }
  return hit;
}

}  // namespace hairdig
