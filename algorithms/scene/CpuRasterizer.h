// CpuRasterizer: a deterministic CPU z-buffer for triangles (the head) and strand segments
// (thick lines with round caps and per-pixel depth). It is the visibility engine of the virtual
// scanner (which strand points a camera sees) and the G-buffer of the photo renderer.
//
// Conventions: pixel centres at integer coordinates (OpenCV); depth is camera-space z in mm,
// interpolated perspective-correctly. A pixel keeps the primitive with the smallest depth; equal
// depths keep the smaller id, so the result does not depend on drawing order. Work is split into
// horizontal bands (rows) processed in parallel with oneTBB, each band owned by one task: the
// output is bit-identical for any thread count.
#pragma once

#include "model/Camera.h"

#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace hairdig {

// Per-pixel output, row-major, width * height entries each.
struct RasterBuffer {
  static constexpr std::uint32_t kEmpty = 0xFFFFFFFFu;
  int width = 0, height = 0;
  std::vector<float> depth;          // camera z (mm) of the front-most primitive, +inf where empty
  std::vector<std::uint32_t> id;     // id of that primitive, kEmpty where empty
  // Optional (RasterOptions::attributes). Triangle: perspective-correct barycentrics of the face's
  // vertices 1 and 2. Segment: (t, offset): t in [0,1] along the 3-D segment from its first to its
  // second point, offset in [-1,1] across the line (signed distance / half width, screen space).
  std::vector<Eigen::Vector2f> uv;

  std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * width + x; }
  bool covered(int x, int y) const { return id[index(x, y)] != kEmpty; }
};

// Triangles in world mm; the pixel id is idBase + face index.
struct TriangleBatch {
  std::span<const Eigen::Vector3f> vertices;
  std::span<const Eigen::Vector3i> faces;
  std::uint32_t idBase = 0;
};

// Polylines in Hairstyle layout (points, offsets with offsets.back() == points.size()): a segment
// joins points k and k+1 of the same polyline; its pixel id is idBase + k.
struct SegmentBatch {
  std::span<const Eigen::Vector3f> points;
  std::span<const std::uint32_t> offsets;
  float widthMm = 0.4f;      // world-space line width (mm); projected with the depth of each end
  float minWidthPx = 1.f;    // lines are never thinner than this (raster pixels)
  std::uint32_t idBase = 0;
};

struct RasterOptions {
  int supersample = 1;       // the raster is (camera width, height) * supersample; 1..8
  float nearMm = 1.f;        // segments are clipped at z = nearMm; triangles with a vertex nearer are dropped
  bool attributes = true;    // fill RasterBuffer::uv
  int bandRows = 16;         // rows per parallel band
};

// The camera of a supersampled raster: pixel (x, y) of `camera` covers raster pixels
// [s*x, s*x+s) x [s*y, s*y+s) (integer pixel centres in both).
Camera supersampledCamera(const Camera& camera, int supersample);

// Rasterises every batch into one z-buffer. Throws std::invalid_argument on out-of-range indices
// or options. Ids of different batches must not collide (the caller chooses idBase).
RasterBuffer rasterize(const Camera& camera, std::span<const TriangleBatch> triangles,
                       std::span<const SegmentBatch> segments, const RasterOptions& options = {});

// The same with scratch memory kept between calls (many cameras over one scene: no re-allocation
// of the per-primitive buffers). Not thread-safe: one instance per concurrent caller.
class CpuRasterizer {
 public:
  CpuRasterizer();
  ~CpuRasterizer();
  CpuRasterizer(const CpuRasterizer&) = delete;
  CpuRasterizer& operator=(const CpuRasterizer&) = delete;
  RasterBuffer render(const Camera& camera, std::span<const TriangleBatch> triangles,
                      std::span<const SegmentBatch> segments, const RasterOptions& options = {});

 private:
  struct Scratch;
  std::unique_ptr<Scratch> scratch_;
};

}  // namespace hairdig
