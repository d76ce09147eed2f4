#include "algorithms/scene/CpuRasterizer.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace hairdig {

namespace {

struct PreparedTriangle {
  Eigen::Vector2f p[3];   // screen position (raster pixels)
  float invZ[3];          // 1 / camera z
  float yMin, yMax;
  std::uint32_t id;
};

struct PreparedSegment {
  Eigen::Vector2f p0, p1;   // screen positions
  float z0, z1;             // camera z at the (possibly clipped) ends
  float h0, h1;             // half widths in raster pixels
  float ta, tb;             // parameter range of the clipped part on the original segment
  float yMin, yMax;
  std::uint32_t id;
};

struct Pixels {
  int width, height;
  float* depth;
  std::uint32_t* id;
  Eigen::Vector2f* uv;

  inline void write(int x, int y, float z, std::uint32_t pid, float u, float v) const {
    const std::size_t i = static_cast<std::size_t>(y) * width + x;
    if (z < depth[i] || (z == depth[i] && pid < id[i])) {
      depth[i] = z;
      id[i] = pid;
      if (uv) uv[i] = Eigen::Vector2f(u, v);
    }
  }
};

void drawTriangle(const PreparedTriangle& t, const Pixels& px, int rowBegin, int rowEnd) {
  const float xMin = std::min({t.p[0].x(), t.p[1].x(), t.p[2].x()});
  const float xMax = std::max({t.p[0].x(), t.p[1].x(), t.p[2].x()});
  const int x0 = std::max(0, static_cast<int>(std::ceil(xMin)));
  const int x1 = std::min(px.width - 1, static_cast<int>(std::floor(xMax)));
  const int y0 = std::max(rowBegin, static_cast<int>(std::ceil(t.yMin)));
  const int y1 = std::min(rowEnd - 1, static_cast<int>(std::floor(t.yMax)));
  if (x0 > x1 || y0 > y1) return;
  const Eigen::Vector2f& a = t.p[0];
  const Eigen::Vector2f& b = t.p[1];
  const Eigen::Vector2f& c = t.p[2];
  const float area = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
  if (std::abs(area) < 1e-12f) return;
  const float inv = 1.f / area;
  for (int y = y0; y <= y1; ++y) {
    const float fy = static_cast<float>(y);
    for (int x = x0; x <= x1; ++x) {
      const float fx = static_cast<float>(x);
      // Barycentric weights of b and c (signed by the triangle's winding, so both windings fill).
      const float l1 = ((fx - a.x()) * (c.y() - a.y()) - (fy - a.y()) * (c.x() - a.x())) * inv;
      const float l2 = ((b.x() - a.x()) * (fy - a.y()) - (b.y() - a.y()) * (fx - a.x())) * inv;
      const float l0 = 1.f - l1 - l2;
      if (l0 < 0 || l1 < 0 || l2 < 0) continue;
      const float w0 = l0 * t.invZ[0], w1 = l1 * t.invZ[1], w2 = l2 * t.invZ[2];
      const float sum = w0 + w1 + w2;
      if (!(sum > 0)) continue;
      const float z = 1.f / sum;
      px.write(x, y, z, t.id, w1 * z, w2 * z);
    }
  }
}

template <bool kAttributes>
void drawSegment(const PreparedSegment& s, const Pixels& px, int rowBegin, int rowEnd) {
  const Eigen::Vector2f d = s.p1 - s.p0;
  const float len2 = d.squaredNorm();
  const float invLen2 = len2 > 1e-12f ? 1.f / len2 : 0.f;
  const float invLen = std::sqrt(invLen2);
  const float hMax = std::max(s.h0, s.h1), dh = s.h1 - s.h0;
  const float iz0 = 1.f / s.z0, diz = 1.f / s.z1 - iz0;
  const bool slanted = std::abs(d.y()) > 1e-6f;
  const float invDy = slanted ? 1.f / d.y() : 0.f;
  const int y0 = std::max(rowBegin, static_cast<int>(std::ceil(s.yMin)));
  const int y1 = std::min(rowEnd - 1, static_cast<int>(std::floor(s.yMax)));
  for (int y = y0; y <= y1; ++y) {
    const float fy = static_cast<float>(y);
    // Parameter range of the segment whose y lies within hMax of this row, then its x extent.
    float sa = 0.f, sb = 1.f;
    if (slanted) {
      float r0 = (fy - hMax - s.p0.y()) * invDy;
      float r1 = (fy + hMax - s.p0.y()) * invDy;
      if (r0 > r1) std::swap(r0, r1);
      sa = std::max(0.f, r0);
      sb = std::min(1.f, r1);
      if (sa > sb) continue;
    }
    const float xa = s.p0.x() + sa * d.x(), xb = s.p0.x() + sb * d.x();
    const int x0 = std::max(0, static_cast<int>(std::ceil(std::min(xa, xb) - hMax)));
    const int x1 = std::min(px.width - 1, static_cast<int>(std::floor(std::max(xa, xb) + hMax)));
    const float qy = fy - s.p0.y();
    for (int x = x0; x <= x1; ++x) {
      const float qx = static_cast<float>(x) - s.p0.x();
      const float u = std::clamp((qx * d.x() + qy * d.y()) * invLen2, 0.f, 1.f);
      const float rx = qx - u * d.x(), ry = qy - u * d.y();
      const float h = s.h0 + u * dh;
      if (rx * rx + ry * ry > h * h) continue;
      // Perspective-correct depth (1/z is linear in screen space) and 3-D parameter.
      const float iz = iz0 + u * diz;
      const float z = 1.f / iz;
      if constexpr (kAttributes) {
        const float t3 = u * (iz0 + diz) * z;
        const float across = (d.x() * qy - d.y() * qx) * invLen / std::max(h, 1e-6f);
        px.write(x, y, z, s.id, s.ta + t3 * (s.tb - s.ta), std::clamp(across, -1.f, 1.f));
      } else {
        px.write(x, y, z, s.id, 0.f, 0.f);
      }
    }
  }
}

// Bins primitive y-extents into bands: CSR offsets (bands + 1) and primitive indices, each band's
// list in increasing primitive order. Primitives with yMin > yMax are rejected ones.
template <class Prim>
void binByBand(const std::vector<Prim>& prims, int bandRows, int bands, std::vector<std::uint32_t>& counts,
               std::vector<std::uint32_t>& start, std::vector<std::uint32_t>& begin, std::vector<std::uint32_t>& items) {
  const std::size_t chunk = 16384;
  const std::size_t chunks = (prims.size() + chunk - 1) / chunk;
  counts.assign(chunks * bands, 0);
  auto bandRange = [&](const Prim& p, int& b0, int& b1) {
    if (p.yMin > p.yMax) {
      b0 = 1;
      b1 = 0;
      return;
    }
    b0 = std::clamp(static_cast<int>(std::floor(std::ceil(p.yMin) / bandRows)), 0, bands - 1);
    b1 = std::clamp(static_cast<int>(std::floor(std::floor(p.yMax) / bandRows)), 0, bands - 1);
  };
  tbb::parallel_for(std::size_t(0), chunks, [&](std::size_t c) {
    const std::size_t e = std::min(prims.size(), (c + 1) * chunk);
    for (std::size_t i = c * chunk; i < e; ++i) {
      int b0, b1;
      bandRange(prims[i], b0, b1);
      for (int b = b0; b <= b1; ++b) ++counts[c * bands + b];
    }
  });
  begin.assign(bands + 1, 0);
  start.resize(chunks * bands);
  std::uint32_t total = 0;
  for (int b = 0; b < bands; ++b) {
    begin[b] = total;
    for (std::size_t c = 0; c < chunks; ++c) {
      start[c * bands + b] = total;
      total += counts[c * bands + b];
    }
  }
  begin[bands] = total;
  items.resize(total);
  tbb::parallel_for(std::size_t(0), chunks, [&](std::size_t c) {
    const std::size_t e = std::min(prims.size(), (c + 1) * chunk);
    std::uint32_t* cursor = start.data() + c * bands;
    for (std::size_t i = c * chunk; i < e; ++i) {
      int b0, b1;
      bandRange(prims[i], b0, b1);
      for (int b = b0; b <= b1; ++b) items[cursor[b]++] = static_cast<std::uint32_t>(i);
    }
  });
}

// The camera's world -> screen mapping, and the screen-rectangle rejection test.
struct ScreenProjection {
  Eigen::Matrix3f R;
  Eigen::Vector3f T;
  float fx, fy, cx, cy, W, H, nearZ;
  ScreenProjection(const Camera& cam, float nearMm)
      : R(cam.R.cast<float>()), T(cam.t.cast<float>()), fx(static_cast<float>(cam.fx)), fy(static_cast<float>(cam.fy)),
        cx(static_cast<float>(cam.cx)), cy(static_cast<float>(cam.cy)), W(static_cast<float>(cam.width)),
        H(static_cast<float>(cam.height)), nearZ(nearMm) {}
  Eigen::Vector2f toScreen(const Eigen::Vector3f& c) const {
    return Eigen::Vector2f(fx * c.x() / c.z() + cx, fy * c.y() / c.z() + cy);
  }
  bool outside(float xMin, float xMax, float yMin, float yMax) const {
    return yMax < -0.5f || yMin > H - 0.5f || xMax < -0.5f || xMin > W - 0.5f;
  }
};

void checkRasterInputs(std::span<const TriangleBatch> triangles, std::span<const SegmentBatch> segments) {
  for (const auto& batch : triangles)
    for (const auto& face : batch.faces)
      for (int k = 0; k < 3; ++k)
        if (face[k] < 0 || static_cast<std::size_t>(face[k]) >= batch.vertices.size())
          throw std::invalid_argument("rasterize: face index out of range");
  for (const auto& batch : segments) {
    if (batch.offsets.empty() || batch.offsets.back() != batch.points.size() || batch.offsets.front() != 0)
      throw std::invalid_argument("rasterize: segment offsets inconsistent with points");
    for (std::size_t i = 1; i < batch.offsets.size(); ++i)
      if (batch.offsets[i] < batch.offsets[i - 1]) throw std::invalid_argument("rasterize: segment offsets decrease");
  }
}

// Triangles projected to the screen; rejected ones (behind the near plane, off screen) get an
// empty y range and are never binned.
void prepareTriangles(std::span<const TriangleBatch> triangles, const ScreenProjection& proj,
                      std::vector<Eigen::Vector3f>& camPts, std::vector<PreparedTriangle>& tris) {
  const Eigen::Matrix3f& R = proj.R;
  const Eigen::Vector3f& T = proj.T;
  const float nearZ = proj.nearZ;
  auto toScreen = [&](const Eigen::Vector3f& c) { return proj.toScreen(c); };
  auto outside = [&](float xMin, float xMax, float yMin, float yMax) { return proj.outside(xMin, xMax, yMin, yMax); };
  std::size_t triCount = 0;
  for (const auto& batch : triangles) triCount += batch.faces.size();
  tris.resize(triCount);
  std::size_t base = 0;
  for (const auto& batch : triangles) {
    const std::size_t nv = batch.vertices.size();
    camPts.resize(nv);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nv, 4096), [&](const auto& r) {
      for (std::size_t i = r.begin(); i < r.end(); ++i) camPts[i] = R * batch.vertices[i] + T;
    });
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, batch.faces.size(), 2048), [&](const auto& r) {
      for (std::size_t f = r.begin(); f < r.end(); ++f) {
        const Eigen::Vector3i& face = batch.faces[f];
        PreparedTriangle& t = tris[base + f];
        t.yMin = 1.f;
        t.yMax = -1.f;
        bool ok = true;
        for (int k = 0; k < 3 && ok; ++k) {
          const Eigen::Vector3f& c = camPts[face[k]];
          if (!(c.z() >= nearZ)) ok = false;
          else {
            t.p[k] = toScreen(c);
            t.invZ[k] = 1.f / c.z();
          }
        }
        if (!ok) continue;
        const float yMin = std::min({t.p[0].y(), t.p[1].y(), t.p[2].y()});
        const float yMax = std::max({t.p[0].y(), t.p[1].y(), t.p[2].y()});
        const float xMin = std::min({t.p[0].x(), t.p[1].x(), t.p[2].x()});
        const float xMax = std::max({t.p[0].x(), t.p[1].x(), t.p[2].x()});
        if (outside(xMin, xMax, yMin, yMax)) continue;
        t.yMin = yMin;
        t.yMax = yMax;
        t.id = batch.idBase + static_cast<std::uint32_t>(f);
      }
    });
    base += batch.faces.size();
  }
}

// Polyline segments clipped at the near plane and projected, with their screen half-widths;
// rejected ones get an empty y range.
void prepareSegments(std::span<const SegmentBatch> segments, const ScreenProjection& proj,
                     std::vector<Eigen::Vector3f>& camPts, std::vector<char>& isStart, std::vector<PreparedSegment>& segs) {
  const Eigen::Matrix3f& R = proj.R;
  const Eigen::Vector3f& T = proj.T;
  const float fy = proj.fy, nearZ = proj.nearZ;
  auto toScreen = [&](const Eigen::Vector3f& c) { return proj.toScreen(c); };
  auto outside = [&](float xMin, float xMax, float yMin, float yMax) { return proj.outside(xMin, xMax, yMin, yMax); };
  std::size_t base = 0;
  std::size_t segCount = 0;
  for (const auto& batch : segments) segCount += batch.points.size() > 0 ? batch.points.size() - 1 : 0;
  segs.resize(segCount);
  for (const auto& batch : segments) {
    const std::size_t np = batch.points.size();
    if (np < 2) continue;
    // isStart[k]: points k and k+1 belong to the same polyline.
    isStart.assign(np, 1);
    isStart[np - 1] = 0;
    for (std::size_t i = 1; i < batch.offsets.size(); ++i)
      if (batch.offsets[i] > 0) isStart[batch.offsets[i] - 1] = 0;
    camPts.resize(np);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, np, 4096), [&](const auto& r) {
      for (std::size_t i = r.begin(); i < r.end(); ++i) camPts[i] = R * batch.points[i] + T;
    });
    const float widthMm = std::max(0.f, batch.widthMm), minW = std::max(0.f, batch.minWidthPx);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, np - 1, 4096), [&](const auto& r) {
      for (std::size_t k = r.begin(); k < r.end(); ++k) {
        PreparedSegment& s = segs[base + k];
        s.yMin = 1.f;
        s.yMax = -1.f;
        if (!isStart[k]) continue;
        Eigen::Vector3f a = camPts[k], b = camPts[k + 1];
        float ta = 0.f, tb = 1.f;
        if (!(a.z() >= nearZ) && !(b.z() >= nearZ)) continue;
        if (a.z() < nearZ || b.z() < nearZ) {
          const float tc = (nearZ - a.z()) / (b.z() - a.z());
          const Eigen::Vector3f c = a + tc * (b - a);
          if (a.z() < nearZ) {
            a = c;
            ta = tc;
          } else {
            b = c;
            tb = tc;
          }
        }
        if (!std::isfinite(a.squaredNorm()) || !std::isfinite(b.squaredNorm())) continue;
        s.p0 = toScreen(a);
        s.p1 = toScreen(b);
        s.z0 = std::max(a.z(), nearZ);
        s.z1 = std::max(b.z(), nearZ);
        s.h0 = 0.5f * std::max(widthMm * fy / s.z0, minW);
        s.h1 = 0.5f * std::max(widthMm * fy / s.z1, minW);
        s.ta = ta;
        s.tb = tb;
        const float h = std::max(s.h0, s.h1);
        const float yMin = std::min(s.p0.y(), s.p1.y()) - h, yMax = std::max(s.p0.y(), s.p1.y()) + h;
        const float xMin = std::min(s.p0.x(), s.p1.x()) - h, xMax = std::max(s.p0.x(), s.p1.x()) + h;
        if (outside(xMin, xMax, yMin, yMax)) continue;
        s.yMin = yMin;
        s.yMax = yMax;
        s.id = batch.idBase + static_cast<std::uint32_t>(k);
      }
    });
    base += np - 1;
  }
}

}  // namespace

Camera supersampledCamera(const Camera& camera, int s) {
  Camera c = camera;
  c.width = camera.width * s;
  c.height = camera.height * s;
  c.fx = camera.fx * s;
  c.fy = camera.fy * s;
  c.cx = camera.cx * s + 0.5 * (s - 1);
  c.cy = camera.cy * s + 0.5 * (s - 1);
  return c;
}

struct CpuRasterizer::Scratch {
  std::vector<Eigen::Vector3f> camPts;
  std::vector<PreparedTriangle> tris;
  std::vector<PreparedSegment> segs;
  std::vector<char> isStart;
  std::vector<std::uint32_t> triBegin, triItems, segBegin, segItems, counts, start;
};

CpuRasterizer::CpuRasterizer() : scratch_(std::make_unique<Scratch>()) {}
CpuRasterizer::~CpuRasterizer() = default;

RasterBuffer rasterize(const Camera& camera, std::span<const TriangleBatch> triangles,
                       std::span<const SegmentBatch> segments, const RasterOptions& options) {
  CpuRasterizer r;
  return r.render(camera, triangles, segments, options);
}

RasterBuffer CpuRasterizer::render(const Camera& cameraIn, std::span<const TriangleBatch> triangles,
                                   std::span<const SegmentBatch> segments, const RasterOptions& options) {
  if (options.supersample < 1 || options.supersample > 8)
    throw std::invalid_argument("rasterize: supersample must be in 1..8");
  if (options.bandRows < 1) throw std::invalid_argument("rasterize: bandRows must be >= 1");
  if (!(options.nearMm > 0)) throw std::invalid_argument("rasterize: nearMm must be > 0");
  const Camera cam = supersampledCamera(cameraIn, options.supersample);
  if (cam.width < 1 || cam.height < 1) throw std::invalid_argument("rasterize: empty camera image");
  checkRasterInputs(triangles, segments);
  Scratch& sc = *scratch_;
  const ScreenProjection proj(cam, options.nearMm);
  prepareTriangles(triangles, proj, sc.camPts, sc.tris);
  prepareSegments(segments, proj, sc.camPts, sc.isStart, sc.segs);

  // ---- bin and draw band by band
  RasterBuffer out;
  out.width = cam.width;
  out.height = cam.height;
  const std::size_t n = static_cast<std::size_t>(cam.width) * cam.height;
  out.depth.assign(n, std::numeric_limits<float>::infinity());
  out.id.assign(n, RasterBuffer::kEmpty);
  if (options.attributes) out.uv.assign(n, Eigen::Vector2f::Zero());
  const int bandRows = options.bandRows;
  const int bands = (cam.height + bandRows - 1) / bandRows;
  binByBand(sc.tris, bandRows, bands, sc.counts, sc.start, sc.triBegin, sc.triItems);
  binByBand(sc.segs, bandRows, bands, sc.counts, sc.start, sc.segBegin, sc.segItems);
  const Pixels px{cam.width, cam.height, out.depth.data(), out.id.data(),
                  options.attributes ? out.uv.data() : nullptr};
  tbb::parallel_for(0, bands, [&](int b) {
    const int r0 = b * bandRows, r1 = std::min(cam.height, r0 + bandRows);
    for (std::uint32_t k = sc.triBegin[b]; k < sc.triBegin[b + 1]; ++k) drawTriangle(sc.tris[sc.triItems[k]], px, r0, r1);
    if (px.uv)
      for (std::uint32_t k = sc.segBegin[b]; k < sc.segBegin[b + 1]; ++k) drawSegment<true>(sc.segs[sc.segItems[k]], px, r0, r1);
    else
      for (std::uint32_t k = sc.segBegin[b]; k < sc.segBegin[b + 1]; ++k) drawSegment<false>(sc.segs[sc.segItems[k]], px, r0, r1);
  });
  return out;
}

}  // namespace hairdig
