#include "algorithms/singleview/StrokeCheck.h"

#include "algorithms/singleview/StandardHead.h"
#include "algorithms/singleview/StrokeRetrieval.h"
#include "algorithms/singleview/VisibleSilhouette.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace hairdig {

namespace {

struct Segment {
  Eigen::Vector2f a, b;
};

// The visible projected segments, bucketed on a grid of searchRadius-sized cells.
class SegmentGrid {
 public:
  SegmentGrid(const Hairstyle& hair, const Camera& camera, const HeadDepthMap* depth, float cell)
      : cell_(cell), nx_(std::max(1, int(std::ceil(camera.width / cell)))), ny_(std::max(1, int(std::ceil(camera.height / cell)))),
        buckets_(std::size_t(nx_) * std::size_t(ny_)) {
    forEachVisibleSegment(hair, camera, depth, [this](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
      add({a.cast<float>(), b.cast<float>()});
    });
  }

  // Nearest segment to p within radius: distance and unit direction (false when none).
  bool nearest(const Eigen::Vector2f& p, float radius, float& dist, Eigen::Vector2f& dir) const {
    const int cx = int(std::floor(p.x() / cell_)), cy = int(std::floor(p.y() / cell_));
    float best = radius * radius;
    bool found = false;
    for (int y = cy - 1; y <= cy + 1; ++y)
      for (int x = cx - 1; x <= cx + 1; ++x) {
        if (x < 0 || y < 0 || x >= nx_ || y >= ny_) continue;
        for (const Segment& s : buckets_[std::size_t(y) * std::size_t(nx_) + std::size_t(x)]) {
          const Eigen::Vector2f ab = s.b - s.a;
          const float l2 = ab.squaredNorm();
          if (!(l2 > 1e-8f)) continue;
          const float t = std::clamp((p - s.a).dot(ab) / l2, 0.f, 1.f);
          const float d2 = (p - (s.a + t * ab)).squaredNorm();
          if (d2 <= best) {
            best = d2;
            dir = ab / std::sqrt(l2);
            found = true;
          }
        }
      }
    dist = std::sqrt(best);
    return found;
  }

 private:
  void add(const Segment& s) {
    const Eigen::Vector2f c = 0.5f * (s.a + s.b);
    const int x = int(std::floor(c.x() / cell_)), y = int(std::floor(c.y() / cell_));
    if (x < 0 || y < 0 || x >= nx_ || y >= ny_) return;
    // A segment longer than a cell is rare (strands are sampled about every mm); its centre's
    // bucket is searched with its neighbours, which covers segments up to a cell long.
    buckets_[std::size_t(y) * std::size_t(nx_) + std::size_t(x)].push_back(s);
  }

  float cell_;
  int nx_, ny_;
  std::vector<std::vector<Segment>> buckets_;
};

}  // namespace

std::vector<StrokeCheck> checkStrokes(const Hairstyle& strands, const Camera& camera, const HeadDepthMap* headDepth,
                                      std::span<const Stroke2D> strokes, const StrokeCheckOptions& o) {
  std::vector<StrokeCheck> out(strokes.size());
  if (strokes.empty()) return out;
  const float radius = std::max(1.f, o.searchRadiusPx);
  const SegmentGrid grid(strands, camera, headDepth, radius);
  tbb::parallel_for(std::size_t(0), strokes.size(), [&](std::size_t k) {
    const std::vector<Eigen::Vector2f> p = resampleStroke(strokes[k], std::max(2, o.samples));
    double dist = 0, angle = 0;
    int found = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Eigen::Vector2f t = (p[std::min(i + 1, p.size() - 1)] - p[i == 0 ? 0 : i - 1]);
      if (!(t.squaredNorm() > 1e-12f)) continue;
      float d;
      Eigen::Vector2f dir;
      if (!grid.nearest(p[i], radius, d, dir)) continue;
      const float c = std::min(1.f, std::abs(t.normalized().dot(dir)));
      dist += d;
      angle += std::acos(c) * 180.0 / M_PI;
      ++found;
    }
    StrokeCheck& r = out[k];
    r.coverage = double(found) / double(p.size());
    if (found) {
      r.distancePx = dist / found;
      r.angleDeg = angle / found;
    } else {
      r.distancePx = std::numeric_limits<double>::infinity();
    }
    r.followed = r.coverage >= o.minCoverage && r.distancePx <= o.maxDistancePx && r.angleDeg <= o.maxAngleDeg;
  });
  return out;
}

std::string describeStrokeCheck(std::size_t k, const StrokeCheck& c) {
  char buf[200];
  if (c.coverage <= 0)
    std::snprintf(buf, sizeof buf, "stroke %zu is not followed: no strand of the result shows near it", k + 1);
  else
    std::snprintf(buf, sizeof buf, "stroke %zu is %sfollowed: the result's strands run %.0f deg off it, %.1f px away (%.0f %% of it covered)",
                  k + 1, c.followed ? "" : "not ", c.angleDeg, c.distancePx, 100 * c.coverage);
  return buf;
}

}  // namespace hairdig
