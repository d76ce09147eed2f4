#include "algorithms/singleview/StandardHead.h"

#include "algorithms/scene/CpuRasterizer.h"
#include "algorithms/scene/DefaultHead.h"
#include "algorithms/scene/HeadDistanceField.h"
#include "algorithms/singleview/HairstyleDatabase.h"

#include <cmath>
#include <mutex>

namespace hairdig {

bool isDefaultHead(const HeadModel& head) {
  const HeadModel& d = defaultHead();
  return &head == &d || (head.transform.isIdentity() && headFingerprint(head) == headFingerprint(d));
}

Eigen::AlignedBox3f hairBox(const HeadModel& head) {
  Eigen::AlignedBox3f b;
  for (const auto& v : head.mesh.vertices) b.extend(head.transform.apply(v));
  if (b.isEmpty()) return Eigen::AlignedBox3f(Eigen::Vector3f(-190, -420, -190), Eigen::Vector3f(190, 190, 200));
  // Hair extends beyond the cranium (volume) and below the shoulders (long styles).
  Eigen::Vector3f lo = b.min(), hi = b.max();
  const float s = head.transform.scale;
  lo.x() = std::min(lo.x(), -190.f * s);
  hi.x() = std::max(hi.x(), 190.f * s);
  lo.y() = std::max(lo.y(), -420.f * s);
  hi.y() += 60.f * s;
  lo.z() -= 60.f * s;
  hi.z() += 40.f * s;
  return Eigen::AlignedBox3f(lo, hi);
}

std::shared_ptr<const ScalarGrid> headSignedDistance(const HeadModel& head) {
  static std::mutex mutex;
  static std::shared_ptr<const ScalarGrid> cached;
  const bool isDefault = isDefaultHead(head);
  if (isDefault) {
    std::lock_guard<std::mutex> lock(mutex);
    if (cached) return cached;
  }
  const Eigen::AlignedBox3f box = hairBox(head);
  const float voxel = 4.f * head.transform.scale;
  NullProgress np;
  std::shared_ptr<const ScalarGrid> grid = std::make_shared<ScalarGrid>(headDistanceGrid(
      head, box, voxel, isDefault ? HeadDistanceSource::DefaultHeadAnalytic : HeadDistanceSource::Mesh, np));
  if (isDefault) {
    std::lock_guard<std::mutex> lock(mutex);
    cached = grid;
  }
  return grid;
}

std::function<float(const Vec3f&)> headDistanceFunction(const HeadModel& head) {
  if (isDefaultHead(head)) return [](const Vec3f& p) { return defaultHeadSdf(p); };
  return [grid = headSignedDistance(head)](const Vec3f& p) { return grid->sample(p); };
}

bool HeadDepthMap::occluded(const Camera& camera, const Vec3f& p, float marginMm) const {
  Eigen::Vector2d px;
  double z = 0;
  if (!camera.project(p.cast<double>(), px, &z)) return false;
  const float d = at(int(std::lround(px.x())), int(std::lround(px.y())));
  return std::isfinite(d) && float(z) > d + marginMm;
}

HeadDepthMap renderHeadDepth(const HeadModel& head, const Camera& camera) {
  const TriangleMesh world = head.worldMesh();
  TriangleBatch batch{world.vertices, world.faces, 0};
  RasterOptions ro;
  ro.attributes = false;
  const RasterBuffer buf = rasterize(camera, std::span<const TriangleBatch>(&batch, 1), {}, ro);
  HeadDepthMap m;
  m.width = buf.width;
  m.height = buf.height;
  m.depth = buf.depth;
  return m;
}

}  // namespace hairdig
