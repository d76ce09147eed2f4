#include "algorithms/polystrip/PolystripPatching.h"

#include "algorithms/common/MeshDistance.h"
#include "algorithms/scene/CpuRasterizer.h"
#include "model/Error.h"

#include <Eigen/Geometry>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace hairdig {

namespace {

struct StripTriangles {
  std::vector<Vec3f> vertices;
  std::vector<Eigen::Vector3i> faces;
};

StripTriangles triangulate(const std::vector<Polystrip>& strips) {
  StripTriangles t;
  for (const Polystrip& s : strips) {
    const int base = int(t.vertices.size());
    const int rows = int(s.center.size());
    for (int i = 0; i < rows; ++i)
      for (int j = 0; j < 3; ++j) t.vertices.push_back(s.vertex(std::size_t(i), j));
    for (int i = 0; i + 1 < rows; ++i)
      for (int j = 0; j < 2; ++j) {
        const int a = base + 3 * i + j, b = a + 1, c = a + 3, d = a + 4;
        t.faces.emplace_back(a, b, d);
        t.faces.emplace_back(a, d, c);
      }
  }
  return t;
}

struct HeadScene {
  TriangleMesh mesh;
  std::vector<char> scalpFace;
};

HeadScene headScene(const HeadModel& head) {
  if (!head.hasScalp()) throw InputError("polystrips: the head has no scalp");
  HeadScene h;
  h.mesh = head.worldMesh();
  h.scalpFace.resize(h.mesh.faces.size());
  for (std::size_t f = 0; f < h.mesh.faces.size(); ++f) h.scalpFace[f] = head.isScalpFace(int(f));
  return h;
}

// The head alone from one view (ids, depths, barycentrics), rendered once per view.
RasterBuffer renderHead(const Camera& cam, const HeadScene& head, CpuRasterizer& raster) {
  const TriangleBatch batch{head.mesh.vertices, head.mesh.faces, 0};
  RasterOptions ro;
  ro.attributes = true;
  return raster.render(cam, std::span<const TriangleBatch>(&batch, 1), {}, ro);
}

// Error map of one view: 1 where the head's front-most surface is scalp and no strip lies in
// front of it (strips are opaque: rendered without transparency).
cv::Mat errorMap(const Camera& cam, const HeadScene& head, const RasterBuffer& headBuf, const StripTriangles& strips,
                 CpuRasterizer& raster) {
  RasterBuffer stripBuf;
  if (!strips.faces.empty()) {
    const TriangleBatch batch{strips.vertices, strips.faces, 0};
    RasterOptions ro;
    ro.attributes = false;
    stripBuf = raster.render(cam, std::span<const TriangleBatch>(&batch, 1), {}, ro);
  }
  cv::Mat err(headBuf.height, headBuf.width, CV_32F, cv::Scalar(0));
  for (int y = 0; y < headBuf.height; ++y)
    for (int x = 0; x < headBuf.width; ++x) {
      const std::size_t i = headBuf.index(x, y);
      const std::uint32_t id = headBuf.id[i];
      if (id == RasterBuffer::kEmpty || !head.scalpFace[id]) continue;
      if (!stripBuf.depth.empty() && stripBuf.depth[i] < headBuf.depth[i]) continue;
      err.at<float>(y, x) = 1.f;
    }
  return err;
}

// Distance from p to a strip's surface (rows as quads, approximately).
float distanceToStrip(const Polystrip& s, const Vec3f& p) {
  float best = std::numeric_limits<float>::infinity();
  for (std::size_t i = 0; i < s.center.size(); ++i) {
    const Vec3f d = p - s.center[i];
    const float a = std::clamp(d.dot(s.binormal[i]), -s.leftWidthMm, s.rightWidthMm);
    best = std::min(best, (d - a * s.binormal[i]).norm());
  }
  return best;
}

// The head as the patches' lift needs it: nearest faces, and a box outside which (grown by the
// clearance) a vertex is clear of the head without a query.
struct HeadClearance {
  const MeshDistance& mesh;
  Eigen::AlignedBox3f box;
  float clearance;
};

// Moves every row of s whose vertices come closer to the head than the clearance (or lie inside
// it) outward along the normal of the head's face nearest to its deepest vertex, so that vertex
// ends at the clearance. Near the smooth head the side of the nearest face tells inside from
// outside, so no ray-parity test is needed. Only rows within `radius` of `near` when given.
void liftAboveHead(Polystrip& s, const HeadClearance& head, const Vec3f* near = nullptr, float radius = 0.f) {
  for (std::size_t i = 0; i < s.center.size(); ++i) {
    if (near && (s.center[i] - *near).norm() > radius) continue;
    for (int pass = 0; pass < 2; ++pass) {
      float deepest = std::numeric_limits<float>::infinity();
      Vec3f normal = Vec3f::Zero();
      for (int j = 0; j < 3; ++j) {
        const Vec3f v = s.vertex(i, j);
        if (head.box.exteriorDistance(v) > head.clearance) continue;
        Vec3f n;
        const Vec3f c = head.mesh.closestPoint(v, &n);
        const float d = (v - c).dot(n) < 0 ? -(v - c).norm() : (v - c).norm();
        if (d < deepest) deepest = d, normal = n;
      }
      if (!(deepest < head.clearance)) break;
      s.center[i] += (head.clearance - deepest) * normal;
    }
  }
}

// Of the pairs among the k strips closest to p (by vertex distance), the average (lifted above
// the head) that passes closest to p; nothing when no pair gives a strip at a finite distance.
std::optional<Polystrip> bestPairAverage(const std::vector<Polystrip>& strips, const Vec3f& p, const HeadClearance& head,
                                         const PatchOptions& o) {
  std::vector<std::pair<float, std::size_t>> dist;
  for (std::size_t s = 0; s < strips.size(); ++s) {
    float d = std::numeric_limits<float>::infinity();
    for (std::size_t i = 0; i < strips[s].center.size(); ++i)
      for (int j = 0; j < 3; ++j) d = std::min(d, (strips[s].vertex(i, j) - p).squaredNorm());
    dist.emplace_back(d, s);
  }
  const std::size_t k = std::min<std::size_t>(std::size_t(o.k), dist.size());
  std::partial_sort(dist.begin(), dist.begin() + std::ptrdiff_t(k), dist.end());
  std::optional<Polystrip> best;
  float bestD = std::numeric_limits<float>::infinity();
  for (std::size_t a = 0; a < k; ++a)
    for (std::size_t c = a + 1; c < k; ++c) {
      Polystrip avg = averagePolystrips(strips[dist[a].second], strips[dist[c].second], o.samples);
      liftAboveHead(avg, head, &p, 2.f * o.maxHalfWidthMm);  // the rows that decide the distance to p
      const float d = distanceToStrip(avg, p);
      if (d < bestD) bestD = d, best = std::move(avg);
    }
  return best;
}

}  // namespace

std::vector<Camera> patchCameras(const PatchOptions& o) {
  if (o.views < 1 || o.imageSize < 8) throw InputError("polystrips: need >= 1 view and >= 8 pixels");
  std::vector<Camera> cams;
  const Eigen::Vector3d target = o.target.cast<double>();
  for (int v = 0; v < o.views; ++v) {
    const double az = 2.0 * M_PI * double(v) / double(o.views);
    const double el = (v % 2 == 0 ? 20.0 : 55.0) * M_PI / 180.0;
    const Eigen::Vector3d dir(std::sin(az) * std::cos(el), std::sin(el), std::cos(az) * std::cos(el));
    cams.push_back(Camera::lookAt(target + o.cameraDistanceMm * dir, target, Eigen::Vector3d::UnitY(), o.fovDeg,
                                  o.imageSize, o.imageSize));
  }
  return cams;
}

ScalpCoverage scalpCoverage(const std::vector<Polystrip>& strips, const HeadModel& head, const PatchOptions& o) {
  const HeadScene hs = headScene(head);
  const StripTriangles st = triangulate(strips), none;
  CpuRasterizer raster;
  ScalpCoverage c;
  for (const Camera& cam : patchCameras(o)) {
    const RasterBuffer hb = renderHead(cam, hs, raster);
    c.scalpPixels += std::size_t(cv::countNonZero(errorMap(cam, hs, hb, none, raster) > o.errorThreshold));
    c.exposedPixels += std::size_t(cv::countNonZero(errorMap(cam, hs, hb, st, raster) > o.errorThreshold));
  }
  c.coverage = c.scalpPixels ? 1.0 - double(c.exposedPixels) / double(c.scalpPixels) : 1.0;
  return c;
}

PatchResult patchPolystrips(std::vector<Polystrip>& strips, const HeadModel& head, const PatchOptions& o,
                            Progress& progress) {
  if (o.k < 2) throw InputError("polystrips: k must be >= 2");
  if (!(o.maxHalfWidthMm > 0) || !(o.retryWidening >= 1) || o.maxRetries < 1 || !(o.clearanceMm >= 0))
    throw InputError("polystrips: patch width cap must be > 0, retry widening >= 1, retries >= 1, clearance >= 0");
  PatchResult res;
  res.before = scalpCoverage(strips, head, o);
  if (strips.size() < 2) {
    res.after = res.before;
    return res;
  }
  const HeadScene hs = headScene(head);
  const MeshDistance headDistance(hs.mesh);
  Eigen::AlignedBox3f headBox;
  for (const Vec3f& v : hs.mesh.vertices) headBox.extend(v);
  const HeadClearance clearance{headDistance, headBox, o.clearanceMm};
  const std::vector<Camera> cams = patchCameras(o);
  CpuRasterizer raster;
  std::vector<RasterBuffer> headBufs;
  for (const Camera& cam : cams) headBufs.push_back(renderHead(cam, hs, raster));
  std::vector<Vec3f> patched;  // points patched so far (retry widening)
  for (int it = 0; it < o.maxIterations; ++it) {
    progress.checkCancelled();
    progress.report(double(it) / o.maxIterations, "patching scalp coverage");
    const StripTriangles st = triangulate(strips);
    struct Blob {
      int area;
      Vec3f point;
    };
    std::vector<Blob> blobs;
    for (std::size_t v = 0; v < cams.size(); ++v) {
      const RasterBuffer& buf = headBufs[v];
      const cv::Mat err = errorMap(cams[v], hs, buf, st, raster);
      cv::Mat bin = err > o.errorThreshold, labels, stats, centroids;
      const int n = cv::connectedComponentsWithStats(bin, labels, stats, centroids, 8, CV_32S);
      for (int l = 1; l < n; ++l) {
        const int area = stats.at<int>(l, cv::CC_STAT_AREA);
        if (area < o.minBlobPixels) continue;
        const double cx = centroids.at<double>(l, 0), cy = centroids.at<double>(l, 1);
        int bx = -1, by = -1;
        double bd = 1e300;
        const int x0 = stats.at<int>(l, cv::CC_STAT_LEFT), y0 = stats.at<int>(l, cv::CC_STAT_TOP);
        for (int y = y0; y < y0 + stats.at<int>(l, cv::CC_STAT_HEIGHT); ++y)
          for (int x = x0; x < x0 + stats.at<int>(l, cv::CC_STAT_WIDTH); ++x)
            if (labels.at<int>(y, x) == l) {
              const double d = (x - cx) * (x - cx) + (y - cy) * (y - cy);
              if (d < bd) bd = d, bx = x, by = y;
            }
        const std::uint32_t f = buf.id[buf.index(bx, by)];
        const Eigen::Vector3i& F = hs.mesh.faces[f];
        const Eigen::Vector2f uv = buf.uv[buf.index(bx, by)];
        const Vec3f p = (1.f - uv.x() - uv.y()) * hs.mesh.vertices[F[0]] + uv.x() * hs.mesh.vertices[F[1]] +
                        uv.y() * hs.mesh.vertices[F[2]];
        blobs.push_back({area, p});
      }
    }
    if (blobs.empty()) break;
    res.iterations = it + 1;
    progress.report(double(it) / o.maxIterations, "patching scalp coverage: " + std::to_string(blobs.size()) + " blobs");
    std::stable_sort(blobs.begin(), blobs.end(), [](const Blob& a, const Blob& b) { return a.area > b.area; });
    std::vector<Vec3f> chosen;
    std::size_t addedNow = 0;
    for (const Blob& b : blobs) {
      if (int(chosen.size()) >= o.stripsPerIteration) break;
      bool near = false;
      for (const Vec3f& q : chosen) near = near || (q - b.point).norm() < 6.f;
      if (near) continue;
      int retries = 0;
      for (const Vec3f& q : patched) retries += (q - b.point).norm() < 4.f;
      if (retries >= o.maxRetries) continue;  // given up: the patches here do not cover it
      chosen.push_back(b.point);
      std::optional<Polystrip> best = bestPairAverage(strips, b.point, clearance, o);
      if (!best) continue;
      const float widen = std::pow(o.retryWidening, float(retries));
      best->leftWidthMm = std::min(best->leftWidthMm * widen, o.maxHalfWidthMm);
      best->rightWidthMm = std::min(best->rightWidthMm * widen, o.maxHalfWidthMm);
      liftAboveHead(*best, clearance);  // all rows; wider rows sag into the curved scalp
      patched.push_back(b.point);
      strips.push_back(std::move(*best));
      ++res.added;
      ++addedNow;
    }
    if (addedNow == 0) break;  // every exposed point was given up
  }
  res.after = scalpCoverage(strips, head, o);
  progress.report(1.0, "patching scalp coverage");
  return res;
}

}  // namespace hairdig
