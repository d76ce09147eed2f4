#include "algorithms/singleview/SilhouetteVolumeFit.h"

#include "algorithms/singleview/HairMask.h"
#include "algorithms/singleview/StandardHead.h"
#include "algorithms/common/Smoothstep.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <memory>

namespace hairdig {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Per-sector outer radius (quantile of pixel radii) and a flag for sectors touching the border.
struct SectorRadii {
  std::vector<float> radius;      // -1 = too few pixels
  std::vector<std::uint8_t> border;
};

class SectorGeometry {
 public:
  SectorGeometry(int width, int height, const Eigen::Vector2d& centre, int sectors)
      : w_(width), h_(height), n_(sectors), sector_(std::size_t(width) * height), radius_(std::size_t(width) * height) {
    for (int y = 0; y < h_; ++y)
      for (int x = 0; x < w_; ++x) {
        const double dx = x + 0.5 - centre.x(), dy = y + 0.5 - centre.y();
        const std::size_t i = std::size_t(y) * w_ + x;
        sector_[i] = sectorOf(std::atan2(dy, dx));
        radius_[i] = float(std::sqrt(dx * dx + dy * dy));
      }
  }
  int sectors() const { return n_; }
  // Continuous sector coordinate of an angle (radians): sector k's centre is at k + 0.5.
  double sectorCoordinate(double angle) const {
    double a = angle / (2 * kPi);
    a -= std::floor(a);
    return a * n_;
  }
  int sectorOf(double angle) const { return std::min(n_ - 1, int(sectorCoordinate(angle))); }

  SectorRadii measure(const cv::Mat& m, float quantile, int minPixels, int borderPx, float maxRadius) const {
    std::vector<std::vector<float>> r(static_cast<std::size_t>(n_));
    SectorRadii out{std::vector<float>(std::size_t(n_), -1.f), std::vector<std::uint8_t>(std::size_t(n_), 0)};
    for (int y = 0; y < h_; ++y) {
      const std::uint8_t* row = m.ptr<std::uint8_t>(y);
      for (int x = 0; x < w_; ++x) {
        if (!row[x]) continue;
        const std::size_t i = std::size_t(y) * w_ + x;
        if (radius_[i] > maxRadius) continue;
        r[std::size_t(sector_[i])].push_back(radius_[i]);
        if (x < borderPx || y < borderPx || x >= w_ - borderPx || y >= h_ - borderPx) out.border[std::size_t(sector_[i])] = 1;
      }
    }
    for (int k = 0; k < n_; ++k) {
      auto& v = r[std::size_t(k)];
      if (int(v.size()) < minPixels) continue;
      const std::size_t q = std::min(v.size() - 1, std::size_t(double(quantile) * double(v.size())));
      std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(q), v.end());
      out.radius[std::size_t(k)] = v[q];
    }
    return out;
  }

 private:
  int w_, h_, n_;
  std::vector<int> sector_;
  std::vector<float> radius_;
};

void rasteriseRange(const Hairstyle& hair, const Camera& camera, int lineWidth, std::size_t from, std::size_t to, cv::Mat& m) {
  for (std::size_t s = from; s < to; ++s) {
    const auto pts = hair.strand(s);
    Eigen::Vector2d a, b;
    bool okA = !pts.empty() && camera.project(pts[0].cast<double>(), a);
    if (pts.size() == 1 && okA) cv::circle(m, cv::Point(int(std::lround(a.x())), int(std::lround(a.y()))), 1, cv::Scalar(255), -1);
    for (std::size_t i = 1; i < pts.size(); ++i) {
      const bool okB = camera.project(pts[i].cast<double>(), b);
      if (okA && okB)
        cv::line(m, cv::Point(int(std::lround(a.x())), int(std::lround(a.y()))),
                 cv::Point(int(std::lround(b.x())), int(std::lround(b.y()))), cv::Scalar(255), std::max(1, lineWidth));
      a = b;
      okA = okB;
    }
  }
}

// The projection of every strand segment (0/255); chunks are drawn in parallel and OR-ed (order-free).
cv::Mat rasterise(const Hairstyle& hair, const Camera& camera, int lineWidth) {
  constexpr std::size_t kChunks = 8;
  std::vector<cv::Mat> parts(kChunks);
  const std::size_t n = hair.strandCount();
  tbb::parallel_for(std::size_t(0), kChunks, [&](std::size_t c) {
    parts[c] = cv::Mat(camera.height, camera.width, CV_8UC1, cv::Scalar(0));
    rasteriseRange(hair, camera, lineWidth, n * c / kChunks, n * (c + 1) / kChunks, parts[c]);
  });
  cv::Mat m = parts[0];
  for (std::size_t c = 1; c < kChunks; ++c) cv::bitwise_or(m, parts[c], m);
  return m;
}

double iou(const cv::Mat& a, const cv::Mat& b) {
  std::size_t inter = 0, uni = 0;
  for (int y = 0; y < a.rows; ++y) {
    const std::uint8_t *ra = a.ptr<std::uint8_t>(y), *rb = b.ptr<std::uint8_t>(y);
    for (int x = 0; x < a.cols; ++x) inter += ra[x] && rb[x], uni += ra[x] || rb[x];
  }
  return uni ? double(inter) / double(uni) : 0.0;
}

// Circular Gaussian smoothing over sectors.
std::vector<float> smoothCircular(const std::vector<float>& v, float sigmaSectors) {
  if (sigmaSectors <= 0) return v;
  const int n = int(v.size()), r = std::min(n / 2, int(std::ceil(3 * sigmaSectors)));
  std::vector<float> out(v.size(), 0.f);
  for (int k = 0; k < n; ++k) {
    double s = 0, w = 0;
    for (int d = -r; d <= r; ++d) {
      const double g = std::exp(-0.5 * d * d / (double(sigmaSectors) * sigmaSectors));
      s += g * v[std::size_t(((k + d) % n + n) % n)];
      w += g;
    }
    out[std::size_t(k)] = float(s / w);
  }
  return out;
}

// Per point of the original style: its sector coordinate (from the original projection, -1 =
// unprojectable), its arc-length ramp (faded beyond maxRadiusMm from the head centre), its pixel
// radius, its head distance and its outward direction from the head centre.
struct PointFrames {
  std::vector<float> secCoord, ramp, radius, sdf0;
  std::vector<Vec3f> dir;
};

PointFrames pointFrames(const Hairstyle& hair, const Camera& camera, const SectorGeometry& geo, const Eigen::Vector2d& c2,
                        const Eigen::Vector3f& c3, const std::function<float(const Vec3f&)>& sdf,
                        const SilhouetteVolumeFitOptions& o) {
  const std::size_t nPts = hair.pointCount();
  PointFrames f{std::vector<float>(nPts, -1.f), std::vector<float>(nPts, 0.f), std::vector<float>(nPts, 0.f),
                std::vector<float>(nPts, 0.f), std::vector<Vec3f>(nPts, Vec3f::Zero())};
  const auto& P = hair.points();
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, hair.strandCount()), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t s = r.begin(); s < r.end(); ++s) {
      float arc = 0;
      for (std::size_t i = hair.strandBegin(s); i < hair.strandEnd(s); ++i) {
        if (i > hair.strandBegin(s)) arc += (P[i] - P[i - 1]).norm();
        f.ramp[i] = o.rampMm > 0 ? smoothstep01(arc / o.rampMm) : (i > hair.strandBegin(s) ? 1.f : 0.f);
        f.sdf0[i] = sdf(P[i]);
        const Vec3f d = P[i] - c3;
        const float far = d.norm() - o.maxRadiusMm;
        if (far > 0) f.ramp[i] *= o.falloffMm > 0 ? 1 - smoothstep01(far / o.falloffMm) : 0.f;
        f.dir[i] = d.norm() > 1e-6f ? Vec3f(d.normalized()) : Vec3f(0, 1, 0);
        Eigen::Vector2d px;
        if (camera.project(P[i].cast<double>(), px)) {
          f.secCoord[i] = float(geo.sectorCoordinate(std::atan2(px.y() - c2.y(), px.x() - c2.x())));
          f.radius[i] = float((px - c2).norm());
        }
      }
    }
  });
  return f;
}

// Sectors without a measured radius take the nearest sector's that has one (the larger of the two
// at equal distance).
std::vector<float> filledSectorRadii(const std::vector<float>& measured) {
  const int nSec = int(measured.size());
  std::vector<float> outer = measured;
  for (int k = 0; k < nSec; ++k) {
    if (measured[std::size_t(k)] > 0) continue;
    for (int d = 1; d <= nSec / 2; ++d) {
      const float a = measured[std::size_t((k + d) % nSec)], b = measured[std::size_t(((k - d) % nSec + nSec) % nSec)];
      if (a > 0 || b > 0) {
        outer[std::size_t(k)] = std::max(a, b);
        break;
      }
    }
  }
  return outer;
}

// Moves the original points by the sector offsets (see the header): outward from the head centre
// by the offset interpolated between sector centres, weighted by the ramp and (radius / the
// sector's original outer radius)^radialPower, kept out of the head, and (preserveLength) cut back
// to the original arc length.
struct OffsetMover {
  const Hairstyle& hair;
  const PointFrames& f;
  const std::vector<float>& outer0;
  const std::function<float(const Vec3f&)>& sdf;
  const SilhouetteVolumeFitOptions& o;

  Vec3f normalAt(const Vec3f& p) const {
    const float e = 1.f;
    Vec3f n(sdf(p + Vec3f(e, 0, 0)) - sdf(p - Vec3f(e, 0, 0)), sdf(p + Vec3f(0, e, 0)) - sdf(p - Vec3f(0, e, 0)),
            sdf(p + Vec3f(0, 0, e)) - sdf(p - Vec3f(0, 0, e)));
    const float len = n.norm();
    return len > 1e-6f ? Vec3f(n / len) : Vec3f(0, 1, 0);
  }

  // Pushes q out to min(clearanceMm, the original point's head distance) along the head's normal
  // (4 steps), else back to the original point idx; counts the pushes.
  void guard(Vec3f& q, std::size_t idx, std::size_t& pushes) const {
    const Vec3f& original = hair.points()[idx];
    const float limit = std::min(o.clearanceMm, f.sdf0[idx]);
    float d = sdf(q);
    if (d >= limit) return;
    for (int it = 0; it < 4 && d < limit; ++it) {
      q += (limit - d + 0.05f) * normalAt(q);
      d = sdf(q);
    }
    if (d < limit) q = original;
    ++pushes;
  }

  // Keeps the original arc length L0: the moved polyline cut there and re-sampled to the point
  // count; the re-sampled points interpolate moved points, so they are guarded again against the
  // original point of the same index.
  void preserveLength(std::size_t s, std::vector<Vec3f>& pts, std::size_t& pushes) const {
    const std::size_t b = hair.strandBegin(s);
    const float L0 = hair.strandLength(s);
    std::vector<float> cum(pts.size(), 0.f);
    for (std::size_t i = 1; i < pts.size(); ++i) cum[i] = cum[i - 1] + (pts[i] - pts[i - 1]).norm();
    if (!(cum.back() > L0 * 1.001f && L0 > 0)) return;
    std::size_t j = 1;
    while (j + 1 < pts.size() && cum[j] < L0) ++j;
    std::vector<Vec3f> trunc(pts.begin(), pts.begin() + std::ptrdiff_t(j));
    const float seg = cum[j] - cum[j - 1];
    const float t = seg > 0 ? std::clamp((L0 - cum[j - 1]) / seg, 0.f, 1.f) : 0.f;
    trunc.push_back(pts[j - 1] + t * (pts[j] - pts[j - 1]));
    if (trunc.size() < 2) return;
    std::vector<Vec3f> rs = resamplePolyline(trunc, pts.size());
    rs.front() = hair.points()[b];
    for (std::size_t i = 1; i < rs.size(); ++i) guard(rs[i], b + i, pushes);
    pts = std::move(rs);
  }

  void apply(const std::vector<float>& offset, Hairstyle& out, std::vector<std::size_t>& pushedCount) const {
    const auto& P = hair.points();
    const int nSec = int(offset.size());
    std::vector<Vec3f>& Q = out.points();
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, hair.strandCount()), [&](const tbb::blocked_range<std::size_t>& r) {
      for (std::size_t s = r.begin(); s < r.end(); ++s) {
        const std::size_t b = hair.strandBegin(s), e = hair.strandEnd(s);
        std::size_t pushes = 0;
        bool moved = false;
        std::vector<Vec3f> pts(P.begin() + std::ptrdiff_t(b), P.begin() + std::ptrdiff_t(e));
        for (std::size_t i = b; i < e; ++i) {
          if (f.secCoord[i] < 0 || f.ramp[i] <= 0) continue;
          // Linear interpolation between sector centres (circular).
          const float c = f.secCoord[i] - 0.5f;
          const int k0 = int(std::floor(c));
          const float fr = c - float(k0);
          const float off = (1 - fr) * offset[std::size_t((k0 % nSec + nSec) % nSec)] +
                            fr * offset[std::size_t(((k0 + 1) % nSec + nSec) % nSec)];
          if (off <= 0) continue;
          const float R0 = (1 - fr) * outer0[std::size_t((k0 % nSec + nSec) % nSec)] +
                           fr * outer0[std::size_t(((k0 + 1) % nSec + nSec) % nSec)];
          const float wr = R0 > 0 ? std::pow(std::clamp(f.radius[i] / R0, 0.f, 1.f), o.radialPower) : 1.f;
          if (wr * f.ramp[i] <= 0) continue;
          pts[i - b] = P[i] + f.ramp[i] * wr * off * f.dir[i];
          guard(pts[i - b], i, pushes);
          moved = true;
        }
        if (moved && o.preserveLength && pts.size() >= 2) preserveLength(s, pts, pushes);
        std::copy(pts.begin(), pts.end(), Q.begin() + std::ptrdiff_t(b));
        pushedCount[s] = pushes;
      }
    });
  }
};

// The offset increments (mm) of one iteration: per sector the mask's outer radius (less marginPx)
// minus the hair's, where both are measured away from the image border (the first iteration only
// beyond minShortfallPx), smoothed circularly over smoothingDeg.
std::vector<float> offsetIncrements(const SectorRadii& maskR, const SectorRadii& hairR, bool first, double mmPerPx,
                                    const SilhouetteVolumeFitOptions& o) {
  const int nSec = int(maskR.radius.size());
  std::vector<float> inc(std::size_t(nSec), 0.f);
  for (int k = 0; k < nSec; ++k) {
    const std::size_t ks = std::size_t(k);
    if (maskR.radius[ks] < 0 || hairR.radius[ks] < 0 || maskR.border[ks] || hairR.border[ks]) continue;
    const float shortfall = maskR.radius[ks] - o.marginPx - hairR.radius[ks];
    if (shortfall > (first ? o.minShortfallPx : 0.f)) inc[ks] = float(shortfall * mmPerPx);
  }
  return smoothCircular(inc, o.smoothingDeg / (360.f / float(nSec)));
}

}  // namespace

Hairstyle fitVolumeToSilhouette(const Hairstyle& hair, const Photo& maskIn, const Camera& camera, const HeadModel& head,
                                const SilhouetteVolumeFitOptions& o, SilhouetteVolumeFitStats* stats) {
  const Photo mask = normalizeHairMask(maskIn, camera.width, camera.height);
  SilhouetteVolumeFitStats st;
  const int nSec = std::max(8, o.sectors);
  st.sectorOffsetMm.assign(std::size_t(nSec), 0.f);
  if (hair.empty()) {
    if (stats) *stats = st;
    return hair;
  }
  const cv::Mat maskMat(mask.height, mask.width, CV_8UC1, const_cast<std::uint8_t*>(mask.pixels.data()));

  // Head centre (the head frame's origin) in the world and in the image; mm per pixel at its depth.
  const Eigen::Vector3f c3 = head.transform.apply(Eigen::Vector3f::Zero());
  Eigen::Vector2d c2;
  double depth = 0;
  if (!camera.project(c3.cast<double>(), c2, &depth) || depth <= 0) {
    const cv::Mat m0 = rasterise(hair, camera, o.lineWidthPx);
    st.silhouetteIoUBefore = st.silhouetteIoUAfter = iou(m0, maskMat);
    if (stats) *stats = st;
    return hair;
  }
  const double mmPerPx = depth / camera.fx;
  const SectorGeometry geo(camera.width, camera.height, c2, nSec);
  const float limitPx = float(o.maxRadiusMm / mmPerPx);
  const std::function<float(const Vec3f&)> sdf = headDistanceFunction(head);
  const PointFrames frames = pointFrames(hair, camera, geo, c2, c3, sdf, o);
  const SectorRadii maskR = geo.measure(maskMat, o.quantile, o.minPixels, o.borderPx, limitPx);
  // The original outer radius per sector (for the radial weight).
  const std::vector<float> outer0 =
      filledSectorRadii(geo.measure(rasterise(hair, camera, o.lineWidthPx), o.quantile, 1, o.borderPx, limitPx).radius);
  std::vector<float> offset(std::size_t(nSec), 0.f);
  Hairstyle out = hair;
  std::vector<std::size_t> pushedCount(hair.strandCount(), 0);
  const OffsetMover mover{hair, frames, outer0, sdf, o};
  for (int it = 0; it < std::max(1, o.iterations); ++it) {
    const cv::Mat proj = rasterise(out, camera, o.lineWidthPx);
    if (it == 0) st.silhouetteIoUBefore = iou(proj, maskMat);
    const SectorRadii hairR = geo.measure(proj, o.quantile, o.minPixels, o.borderPx, limitPx);
    const std::vector<float> sm = offsetIncrements(maskR, hairR, it == 0, mmPerPx, o);
    bool any = false;
    for (int k = 0; k < nSec; ++k) {
      const float before = offset[std::size_t(k)];
      offset[std::size_t(k)] = std::min(o.maxOffsetMm, before + sm[std::size_t(k)]);
      any = any || offset[std::size_t(k)] > before + 1e-3f;
    }
    if (!any) break;
    mover.apply(offset, out, pushedCount);
  }
  st.silhouetteIoUAfter = iou(rasterise(out, camera, o.lineWidthPx), maskMat);
  double sum = 0;
  for (int k = 0; k < nSec; ++k) {
    const float v = offset[std::size_t(k)];
    st.sectorOffsetMm[std::size_t(k)] = v;
    if (v > 0.05f) ++st.sectorsExpanded, sum += v;
    st.maxOffsetMm = std::max(st.maxOffsetMm, v);
  }
  st.meanOffsetMm = st.sectorsExpanded ? float(sum / double(st.sectorsExpanded)) : 0.f;
  for (std::size_t i = 0; i < hair.pointCount(); ++i) st.movedPoints += (out.points()[i] - hair.points()[i]).norm() > 0.1f;
  for (std::size_t c : pushedCount) st.pushedOut += c;
  if (stats) *stats = std::move(st);
  return out;
}

}  // namespace hairdig
