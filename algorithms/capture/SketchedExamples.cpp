#include "algorithms/capture/SketchedExamples.h"

#include "model/Error.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hairdig {

Hairstyle sketchedExampleStrands(const std::vector<Stroke2D>& strokes, const std::vector<Camera>& cameras,
                                 const PointCloud& cloud, const std::vector<std::uint8_t>& isHair,
                                 const SketchedExampleOptions& o) {
  Hairstyle out;
  for (std::size_t si = 0; si < strokes.size(); ++si) {
    const Stroke2D& s = strokes[si];
    if (s.kind != StrokeKind::Example || s.points.size() < 2) continue;
    if (s.photoIndex < 0 || static_cast<std::size_t>(s.photoIndex) >= cameras.size())
      throw InputError("sketched strokes: stroke " + std::to_string(si) + " is drawn on photo " +
                       std::to_string(s.photoIndex) + " but only " + std::to_string(cameras.size()) +
                       " camera(s) were given (--camera)");
    const Camera& cam = cameras[static_cast<std::size_t>(s.photoIndex)];
    // Front-most depth per pixel.
    const int W = cam.width, H = cam.height;
    std::vector<float> depth(static_cast<std::size_t>(W) * H, std::numeric_limits<float>::infinity());
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      if (!isHair.empty() && !isHair[i]) continue;
      Eigen::Vector2d px;
      double d = 0;
      if (!cam.project(cloud.positions[i].cast<double>(), px, &d)) continue;
      const int x = static_cast<int>(std::floor(px.x())), y = static_cast<int>(std::floor(px.y()));
      if (x < 0 || y < 0 || x >= W || y >= H) continue;
      float& z = depth[static_cast<std::size_t>(y) * W + x];
      z = std::min(z, static_cast<float>(d));
    }
    // Resample the stroke in pixels.
    const float len = s.length();
    const std::size_t n = std::clamp<std::size_t>(static_cast<std::size_t>(len / std::max(o.strokeStepPx, 0.5f)) + 1, 2, 2000);
    std::vector<Vec3f> pts2;
    for (const auto& p : s.points) pts2.emplace_back(p.x(), p.y(), 0.f);
    const std::vector<Vec3f> samp = resamplePolyline(pts2, n);
    std::vector<float> z(n, std::numeric_limits<float>::quiet_NaN());
    const int r = static_cast<int>(std::ceil(o.searchRadiusPx));
    for (std::size_t k = 0; k < n; ++k) {
      const int cx = static_cast<int>(std::floor(samp[k].x())), cy = static_cast<int>(std::floor(samp[k].y()));
      float best = std::numeric_limits<float>::infinity();
      for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx) {
          if (dx * dx + dy * dy > r * r) continue;
          const int x = cx + dx, y = cy + dy;
          if (x < 0 || y < 0 || x >= W || y >= H) continue;
          best = std::min(best, depth[static_cast<std::size_t>(y) * W + x]);
        }
      if (std::isfinite(best)) z[k] = best;
    }
    // Interpolate missing depths along the stroke.
    int firstHit = -1, lastHit = -1;
    for (std::size_t k = 0; k < n; ++k)
      if (!std::isnan(z[k])) {
        if (firstHit < 0) firstHit = static_cast<int>(k);
        lastHit = static_cast<int>(k);
      }
    if (firstHit < 0) continue;
    for (int k = 0; k < firstHit; ++k) z[static_cast<std::size_t>(k)] = z[static_cast<std::size_t>(firstHit)];
    for (std::size_t k = static_cast<std::size_t>(lastHit) + 1; k < n; ++k) z[k] = z[static_cast<std::size_t>(lastHit)];
    int prev = firstHit;
    for (int k = firstHit + 1; k <= lastHit; ++k) {
      if (std::isnan(z[static_cast<std::size_t>(k)])) continue;
      for (int j = prev + 1; j < k; ++j) {
        const float t = float(j - prev) / float(k - prev);
        z[static_cast<std::size_t>(j)] = (1 - t) * z[static_cast<std::size_t>(prev)] + t * z[static_cast<std::size_t>(k)];
      }
      prev = k;
    }
    // Lift to 3-D: a point at camera depth z along the pixel ray.
    std::vector<Vec3f> p3(n);
    const Eigen::Vector3d c = cam.center();
    for (std::size_t k = 0; k < n; ++k) {
      const Eigen::Vector3d dir = cam.rayDirection(Eigen::Vector2d(samp[k].x(), samp[k].y()));
      const double dz = (cam.R * dir).z();  // depth per unit ray length
      p3[k] = (c + dir * (z[k] / std::max(dz, 1e-6))).cast<float>();
    }
    std::vector<Vec3f> res = resamplePolyline(p3, std::max<std::size_t>(o.samples, 2));
    const std::vector<std::uint8_t> fixed(res.size(), 0);
    res = connectWisp(res, res, fixed, o.smoothing);
    out.addStrand(res);
  }
  return out;
}

}  // namespace hairdig
