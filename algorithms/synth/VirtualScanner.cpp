#include "algorithms/synth/VirtualScanner.h"

#include "algorithms/common/Random.h"
#include "algorithms/scene/CaptureRig.h"
#include "algorithms/scene/CpuRasterizer.h"
#include "model/Error.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <string>
#include <tuple>
#include <unordered_map>

namespace hairdig {

namespace {

constexpr double kPi = 3.14159265358979323846;
// Salts separating the random streams of the stages.
constexpr std::uint64_t kSaltSkin = 0x51A7u, kSaltThin = 0x7417u, kSaltHoles = 0x401Eu, kSaltNoise = 0x9015Eu,
                        kSaltOutliers = 0x0071u, kSaltShuffle = 0x5FF1Eu;

struct Sample {
  Eigen::Vector3f position;
  Eigen::Vector3f direction;   // hair: unit tangent; skin: unit surface normal
  bool hair;
};

struct Seen {
  Eigen::Vector3f viewSum = Eigen::Vector3f::Zero();   // sum of unit directions to seeing cameras
  int views = 0;
};

void validate(const VirtualScanOptions& o) {
  const std::string w = "scan options";
  if (o.cameras < 2) throwInputError(w, "cameras must be at least 2 (multi-view stereo)");
  if (o.imageSize < 16 || o.imageSize > 8192) throwInputError(w, "imageSize must be in 16..8192 pixels");
  if (!(o.cameraDistanceMm > 0)) throwInputError(w, "cameraDistanceMm must be > 0");
  if (!(o.strandThicknessMm >= 0)) throwInputError(w, "strandThicknessMm must be >= 0");
  if (!(o.visibilityEpsilonMm >= 0)) throwInputError(w, "visibilityEpsilonMm must be >= 0");
  if (o.minViews < 1 || o.minViews > o.cameras) throwInputError(w, "minViews must be in 1..cameras");
  if (!(o.truthSampleStepMm > 0.01f)) throwInputError(w, "truthSampleStepMm must be > 0.01 mm");
  if (!(o.pointSpacingMm > 0.01f)) throwInputError(w, "pointSpacingMm must be > 0.01 mm");
  if (!(o.positionNoiseMm >= 0) || !std::isfinite(o.positionNoiseMm)) throwInputError(w, "positionNoiseMm must be >= 0");
  if (!(o.orientationNoiseDeg >= 0) || !(o.orientationNoiseDeg <= 180))
    throwInputError(w, "orientationNoiseDeg must be in [0, 180]");
  if (!(o.outlierFraction >= 0 && o.outlierFraction < 1)) throwInputError(w, "outlierFraction must be in [0, 1)");
  if (!(o.floaterShare >= 0 && o.floaterShare <= 1)) throwInputError(w, "floaterShare must be in [0, 1]");
  if (!(o.floaterOffsetMm >= 1)) throwInputError(w, "floaterOffsetMm must be >= 1");
  if (!(o.floaterSpreadMm >= 0)) throwInputError(w, "floaterSpreadMm must be >= 0");
  if (!(o.holeFraction >= 0 && o.holeFraction < 1)) throwInputError(w, "holeFraction must be in [0, 1)");
  if (!(o.holeRadiusMm > 0)) throwInputError(w, "holeRadiusMm must be > 0");
}

Eigen::Vector3f randomUnit(Rng& rng) {
  for (;;) {
    Eigen::Vector3f v(gaussian(rng), gaussian(rng), gaussian(rng));
    const float n = v.norm();
    if (n > 1e-6f) return v / n;
  }
}

// A unit vector perpendicular to unit n.
Eigen::Vector3f anyPerpendicular(const Eigen::Vector3f& n) {
  const Eigen::Vector3f a = std::abs(n.x()) < 0.9f ? Eigen::Vector3f::UnitX() : Eigen::Vector3f::UnitY();
  return n.cross(a).normalized();
}

// Rotates unit v by a half-normal angle |N(0, sigma)| about a uniformly random axis perpendicular to v.
Eigen::Vector3f perturbDirection(const Eigen::Vector3f& v, float sigmaRad, Rng& rng) {
  const float theta = std::abs(gaussian(rng, 1.f)) * sigmaRad;
  const float phi = uniform(rng, 0.f, static_cast<float>(2 * kPi));
  const Eigen::Vector3f b1 = anyPerpendicular(v), b2 = v.cross(b1);
  const Eigen::Vector3f axis = std::cos(phi) * b1 + std::sin(phi) * b2;
  return (v * std::cos(theta) + axis.cross(v) * std::sin(theta)).normalized();
}

void checkFinite(const std::vector<Eigen::Vector3f>& pts, const std::string& what) {
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (!std::isfinite(pts[i].squaredNorm()))
      throwInputError(what, "point " + std::to_string(i) + " is not finite");
}

std::uint64_t voxelKey(const Eigen::Vector3f& p, float cell) {
  const auto q = [cell](float v) {
    return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(v / cell)) + (1 << 20)) & 0x1FFFFFu;
  };
  return (q(p.x()) << 42) | (q(p.y()) << 21) | q(p.z());
}

// Samples every `step` mm of arc length along each strand (position + unit tangent).
std::vector<Sample> sampleStrands(const Hairstyle& hair, float step) {
  const std::size_t ns = hair.strandCount();
  std::vector<std::uint32_t> count(ns + 1, 0);
  tbb::parallel_for(std::size_t(0), ns, [&](std::size_t i) {
    if (hair.strandSize(i) < 2) return;
    count[i] = static_cast<std::uint32_t>(std::floor(hair.strandLength(i) / step)) + 1;
  });
  std::vector<std::uint32_t> begin(ns + 1, 0);
  for (std::size_t i = 0; i < ns; ++i) begin[i + 1] = begin[i] + count[i];
  std::vector<Sample> out(begin[ns]);
  tbb::parallel_for(std::size_t(0), ns, [&](std::size_t i) {
    if (count[i] == 0) return;
    const auto s = hair.strand(i);
    std::size_t seg = 0;
    float segStart = 0.f, segLen = (s[1] - s[0]).norm();
    Eigen::Vector3f lastTangent = Eigen::Vector3f::UnitY();
    for (std::uint32_t k = 0; k < count[i]; ++k) {
      const float arc = step * static_cast<float>(k);
      while (seg + 2 < s.size() && arc > segStart + segLen) {
        segStart += segLen;
        ++seg;
        segLen = (s[seg + 1] - s[seg]).norm();
      }
      const float t = segLen > 0 ? std::clamp((arc - segStart) / segLen, 0.f, 1.f) : 0.f;
      Sample& out1 = out[begin[i] + k];
      out1.position = s[seg] + t * (s[seg + 1] - s[seg]);
      if (segLen > 1e-9f) lastTangent = (s[seg + 1] - s[seg]) / segLen;
      out1.direction = lastTangent;
      out1.hair = true;
    }
  });
  return out;
}

// Uniform samples on the head surface, about one per step^2 of area (position + face normal).
std::vector<Sample> sampleSkin(const TriangleMesh& mesh, float step, std::uint64_t seed) {
  const std::size_t nf = mesh.faces.size();
  std::vector<std::uint32_t> count(nf, 0);
  tbb::parallel_for(std::size_t(0), nf, [&](std::size_t f) {
    const auto& face = mesh.faces[f];
    const Eigen::Vector3f a = mesh.vertices[face[0]], b = mesh.vertices[face[1]], c = mesh.vertices[face[2]];
    const float area = 0.5f * (b - a).cross(c - a).norm();
    Rng rng = itemRng(seed ^ kSaltSkin, f);
    count[f] = static_cast<std::uint32_t>(std::floor(area / (step * step) + uniform01(rng)));
  });
  std::vector<std::uint32_t> begin(nf + 1, 0);
  for (std::size_t f = 0; f < nf; ++f) begin[f + 1] = begin[f] + count[f];
  std::vector<Sample> out(begin[nf]);
  tbb::parallel_for(std::size_t(0), nf, [&](std::size_t f) {
    if (count[f] == 0) return;
    const auto& face = mesh.faces[f];
    const Eigen::Vector3f a = mesh.vertices[face[0]], b = mesh.vertices[face[1]], c = mesh.vertices[face[2]];
    Eigen::Vector3f n = (b - a).cross(c - a);
    n = n.norm() > 0 ? n.normalized() : Eigen::Vector3f::UnitY();
    Rng rng = itemRng(seed ^ kSaltSkin, f);
    uniform01(rng);  // the draw used for the count
    for (std::uint32_t k = 0; k < count[f]; ++k) {
      const float r1 = std::sqrt(uniform01(rng)), r2 = uniform01(rng);
      Sample& s = out[begin[f] + k];
      s.position = (1 - r1) * a + r1 * (1 - r2) * b + r1 * r2 * c;
      s.direction = n;
      s.hair = false;
    }
  });
  return out;
}

// Cameras on a ring framing the hair (or the head when there is no hair); false without either.
bool placeCameras(const Hairstyle& truth, const TriangleMesh& mesh, const VirtualScanOptions& o, VirtualScan& scan) {
  Eigen::Vector3f lo, hi;
  if (!truth.bounds(lo, hi)) {
    if (mesh.vertices.empty()) return false;
    lo = hi = mesh.vertices.front();
    for (const auto& v : mesh.vertices) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
  }
  const Eigen::Vector3d target = (0.5f * (lo + hi)).cast<double>();
  const double radius = std::max(1.0, 0.5 * static_cast<double>((hi - lo).norm()));
  const double distance = std::max(o.cameraDistanceMm, 1.25 * radius);
  const double fov = 2.0 * std::asin(std::min(0.98, 1.05 * radius / distance)) * 180.0 / kPi;
  scan.cameras = captureRing(o.cameras, distance, target.y(), target, o.imageSize, o.imageSize, fov);
  return true;
}

// The z-buffers of head + strands, one per camera.
std::vector<std::vector<float>> cameraDepths(const std::vector<Camera>& cameras, const TriangleMesh& mesh,
                                             const Hairstyle& truth, const VirtualScanOptions& o, Progress& progress) {
  const int K = static_cast<int>(cameras.size());
  std::vector<std::vector<float>> zbuf(K);
  const TriangleBatch tri{mesh.vertices, mesh.faces, 0};
  const SegmentBatch seg{truth.points(), truth.offsets(), o.strandThicknessMm, 1.f, 0x80000000u};
  RasterOptions ro;
  ro.attributes = false;
  CpuRasterizer raster;
  for (int c = 0; c < K; ++c) {
    progress.checkCancelled();
    progress.report(0.05 + 0.35 * c / K, "rendering camera z-buffers");
    RasterBuffer rb = raster.render(cameras[c], std::span(&tri, 1),
                                    truth.pointCount() > 1 ? std::span(&seg, 1) : std::span<const SegmentBatch>(), ro);
    zbuf[c] = std::move(rb.depth);
  }
  return zbuf;
}

// Per sample, the cameras that see it: in the image, not behind the z-buffer by more than
// visibilityEpsilonMm, and (skin) facing the camera.
std::vector<Seen> sampleVisibility(const std::vector<Sample>& samples, const std::vector<Camera>& cameras,
                                   const std::vector<std::vector<float>>& zbuf, const VirtualScanOptions& o) {
  struct CamF {
    Eigen::Matrix3f R;
    Eigen::Vector3f t, centre;
    float fx, fy, cx, cy;
    int w, h;
  };
  const int K = static_cast<int>(cameras.size());
  std::vector<CamF> cams(K);
  for (int c = 0; c < K; ++c) {
    const Camera& cam = cameras[c];
    cams[c] = {cam.R.cast<float>(), cam.t.cast<float>(), cam.center().cast<float>(), float(cam.fx), float(cam.fy),
               float(cam.cx), float(cam.cy), cam.width, cam.height};
  }
  std::vector<Seen> seen(samples.size());
  const float eps = o.visibilityEpsilonMm;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, samples.size(), 4096), [&](const auto& r) {
    for (std::size_t i = r.begin(); i < r.end(); ++i) {
      const Eigen::Vector3f& p = samples[i].position;
      Seen s;
      for (int c = 0; c < K; ++c) {
        const CamF& cam = cams[c];
        const Eigen::Vector3f q = cam.R * p + cam.t;
        if (q.z() <= 1.f) continue;
        const float iz = 1.f / q.z();
        const float u = cam.fx * q.x() * iz + cam.cx + 0.5f, v = cam.fy * q.y() * iz + cam.cy + 0.5f;
        if (!(u >= 0.f && v >= 0.f && u < float(cam.w) && v < float(cam.h))) continue;
        const int x = static_cast<int>(u), y = static_cast<int>(v);
        if (q.z() > zbuf[c][static_cast<std::size_t>(y) * cam.w + x] + eps) continue;
        // Skin facing away from the camera is not reconstructed (it is seen edge-on at best).
        if (!samples[i].hair && samples[i].direction.dot(cam.centre - p) <= 0) continue;
        ++s.views;
        s.viewSum += (cam.centre - p).normalized();
      }
      seen[i] = s;
    }
  });
  return seen;
}

// Thinning: one random sample per voxel of pointSpacingMm; sorted sample indices.
std::vector<std::uint32_t> thinToSpacing(const std::vector<Sample>& samples, const std::vector<std::uint32_t>& visible,
                                         const VirtualScanOptions& o) {
  std::vector<std::uint32_t> kept;
  std::vector<std::tuple<std::uint64_t, std::uint64_t, std::uint32_t>> keyed(visible.size());
  tbb::parallel_for(std::size_t(0), visible.size(), [&](std::size_t k) {
    const std::uint32_t i = visible[k];
    keyed[k] = {voxelKey(samples[i].position, o.pointSpacingMm), splitmix64(o.seed ^ splitmix64(kSaltThin + i)), i};
  });
  tbb::parallel_sort(keyed.begin(), keyed.end());
  for (std::size_t k = 0; k < keyed.size(); ++k)
    if (k == 0 || std::get<0>(keyed[k]) != std::get<0>(keyed[k - 1])) kept.push_back(std::get<2>(keyed[k]));
  std::sort(kept.begin(), kept.end());
  return kept;
}

// Holes: random blobs (radius holeRadiusMm x U(0.5, 1.5)) removed until holeFraction of the kept
// points are gone.
void cutHoles(const std::vector<Sample>& samples, std::vector<std::uint32_t>& kept, const VirtualScanOptions& o) {
  const std::size_t target = static_cast<std::size_t>(std::llround(o.holeFraction * kept.size()));
  if (target == 0) return;
  const float cell = 1.5f * o.holeRadiusMm;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> grid;
  for (std::uint32_t k = 0; k < kept.size(); ++k) grid[voxelKey(samples[kept[k]].position, cell)].push_back(k);
  std::vector<char> removed(kept.size(), 0);
  std::size_t removedCount = 0;
  Rng rng = itemRng(o.seed, kSaltHoles);
  for (std::size_t attempt = 0; removedCount < target && attempt < 100 * kept.size(); ++attempt) {
    const std::uint32_t c = static_cast<std::uint32_t>(rng() % kept.size());
    if (removed[c]) continue;
    const float rad = o.holeRadiusMm * uniform(rng, 0.5f, 1.5f);
    const Eigen::Vector3f centre = samples[kept[c]].position;
    const int reach = static_cast<int>(std::ceil(rad / cell));
    const Eigen::Vector3i base = (centre / cell).array().floor().cast<int>();
    for (int dz = -reach; dz <= reach && removedCount < target; ++dz)
      for (int dy = -reach; dy <= reach && removedCount < target; ++dy)
        for (int dx = -reach; dx <= reach && removedCount < target; ++dx) {
          const Eigen::Vector3f probe = (base + Eigen::Vector3i(dx, dy, dz)).cast<float>() * cell +
                                        Eigen::Vector3f::Constant(0.5f * cell);
          const auto it = grid.find(voxelKey(probe, cell));
          if (it == grid.end()) continue;
          for (std::uint32_t k : it->second) {
            if (removed[k] || (samples[kept[k]].position - centre).norm() > rad) continue;
            removed[k] = 1;
            if (++removedCount >= target) break;
          }
        }
  }
  std::vector<std::uint32_t> survivors;
  survivors.reserve(kept.size() - removedCount);
  for (std::size_t k = 0; k < kept.size(); ++k)
    if (!removed[k]) survivors.push_back(kept[k]);
  kept.swap(survivors);
}

// The noisy surface points 0..kept.size() of the cloud: positions with Gaussian noise, hair
// orientations perturbed and sign-flipped, normals from the seeing cameras (hair) or the surface
// (skin), confidence from the view count; outward receives the noise-free normals.
void noisySurfacePoints(const std::vector<Sample>& samples, const std::vector<Seen>& seen,
                        const std::vector<std::uint32_t>& kept, const std::vector<std::int32_t>& truthIdOfSample,
                        const VirtualScanOptions& o, PointCloud& cloud, std::vector<std::int32_t>& truthIndex,
                        std::vector<Eigen::Vector3f>& outward) {
  const std::size_t nSurface = kept.size();
  const float sigmaRad = static_cast<float>(o.orientationNoiseDeg * kPi / 180.0);
  outward.resize(nSurface);
  // One generator per fixed block of points (seeding per point would dominate the run time).
  constexpr std::size_t kBlock = 256;
  tbb::parallel_for(std::size_t(0), (nSurface + kBlock - 1) / kBlock, [&](std::size_t blk) {
    Rng rng = itemRng(o.seed ^ kSaltNoise, blk);
    for (std::size_t k = blk * kBlock; k < std::min(nSurface, (blk + 1) * kBlock); ++k) {
      const std::uint32_t i = kept[k];
      const Sample& s = samples[i];
      cloud.positions[k] = s.position + Eigen::Vector3f(gaussian(rng, o.positionNoiseMm), gaussian(rng, o.positionNoiseMm),
                                                        gaussian(rng, o.positionNoiseMm));
      Eigen::Vector3f normal;
      if (s.hair) {
        const Eigen::Vector3f& t = s.direction;
        Eigen::Vector3f n = seen[i].viewSum - seen[i].viewSum.dot(t) * t;
        normal = n.norm() > 1e-6f ? n.normalized() : anyPerpendicular(t);
        Eigen::Vector3f d = perturbDirection(t, sigmaRad, rng);
        cloud.orientations[k] = uniform01(rng) < 0.5f ? d : Eigen::Vector3f(-d);
        cloud.labels[k] = 0;
        truthIndex[k] = truthIdOfSample[i];
      } else {
        normal = s.direction;
        const Eigen::Vector3f b1 = anyPerpendicular(normal), b2 = normal.cross(b1);
        const float phi = uniform(rng, 0.f, static_cast<float>(2 * kPi));
        cloud.orientations[k] = std::cos(phi) * b1 + std::sin(phi) * b2;
        cloud.labels[k] = 1;
      }
      outward[k] = normal;
      cloud.normals[k] = perturbDirection(normal, 0.5f * sigmaRad, rng);
      cloud.confidence[k] = std::clamp(0.25f + 0.08f * seen[i].views + gaussian(rng, 0.08f), 0.05f, 1.f);
    }
  });
}

// Outliers nSurface..size(): floater clusters (floaterShare of them) off the hair along the outward
// normal, the rest uniform in the bounding box of the surface points inflated by 10 % (>= 10 mm).
void addOutliers(const std::vector<Sample>& samples, const std::vector<std::uint32_t>& kept,
                 const std::vector<Eigen::Vector3f>& outward, std::size_t nOutliers, const VirtualScanOptions& o,
                 PointCloud& cloud) {
  const std::size_t nSurface = kept.size(), total = cloud.positions.size();
  Eigen::Vector3f blo = cloud.positions.front(), bhi = blo;
  for (std::size_t k = 0; k < nSurface; ++k) {
    blo = blo.cwiseMin(cloud.positions[k]);
    bhi = bhi.cwiseMax(cloud.positions[k]);
  }
  const Eigen::Vector3f margin = (0.1f * (bhi - blo)).cwiseMax(Eigen::Vector3f::Constant(10.f));
  blo -= margin;
  bhi += margin;
  std::vector<std::uint32_t> hairKept;
  for (std::size_t k = 0; k < nSurface; ++k)
    if (cloud.labels[k] == 0) hairKept.push_back(static_cast<std::uint32_t>(k));
  if (hairKept.empty())
    for (std::size_t k = 0; k < nSurface; ++k) hairKept.push_back(static_cast<std::uint32_t>(k));
  const std::size_t nFloat = static_cast<std::size_t>(std::llround(o.floaterShare * nOutliers));
  Rng rng = itemRng(o.seed, kSaltOutliers);
  std::size_t k = nSurface;
  while (k < nSurface + nFloat) {
    const std::uint32_t anchor = hairKept[rng() % hairKept.size()];
    const std::size_t size = std::min<std::size_t>(nSurface + nFloat - k, 8 + rng() % 33);
    const Eigen::Vector3f centre = samples[kept[anchor]].position + outward[anchor] * uniform(rng, 1.f, o.floaterOffsetMm);
    const Eigen::Vector3f dir = randomUnit(rng);
    for (std::size_t j = 0; j < size; ++j, ++k) {
      cloud.positions[k] = centre + Eigen::Vector3f(gaussian(rng, o.floaterSpreadMm), gaussian(rng, o.floaterSpreadMm),
                                                    gaussian(rng, o.floaterSpreadMm));
      const Eigen::Vector3f d = perturbDirection(dir, 0.5f, rng);
      cloud.orientations[k] = uniform01(rng) < 0.5f ? d : Eigen::Vector3f(-d);
      cloud.normals[k] = randomUnit(rng);
      cloud.confidence[k] = uniform(rng, 0.05f, 0.7f);
      cloud.labels[k] = 2;
    }
  }
  for (; k < total; ++k) {
    cloud.positions[k] = Eigen::Vector3f(uniform(rng, blo.x(), bhi.x()), uniform(rng, blo.y(), bhi.y()),
                                         uniform(rng, blo.z(), bhi.z()));
    cloud.orientations[k] = randomUnit(rng);
    cloud.normals[k] = randomUnit(rng);
    cloud.confidence[k] = uniform(rng, 0.05f, 0.7f);
    cloud.labels[k] = 2;
  }
}

}  // namespace

VirtualScan synthesizeScan(const Hairstyle& truth, const HeadModel& head, const VirtualScanOptions& o,
                           Progress& progress) {
  validate(o);
  checkFinite(truth.points(), "hairstyle");
  const TriangleMesh mesh = head.worldMesh();
  checkFinite(mesh.vertices, "head mesh");
  mesh.checkInvariants();
  progress.report(0.0, "placing cameras");
  VirtualScan scan;
  if (!placeCameras(truth, mesh, o, scan)) return scan;
  std::vector<std::vector<float>> zbuf = cameraDepths(scan.cameras, mesh, truth, o, progress);

  // ---- samples and their visibility
  progress.checkCancelled();
  progress.report(0.4, "testing visibility");
  std::vector<Sample> samples = sampleStrands(truth, o.truthSampleStepMm);
  const std::size_t hairSamples = samples.size();
  if (o.bodyPoints) {
    std::vector<Sample> skin = sampleSkin(mesh, o.truthSampleStepMm, o.seed);
    samples.insert(samples.end(), skin.begin(), skin.end());
  }
  const std::vector<Seen> seen = sampleVisibility(samples, scan.cameras, zbuf, o);
  zbuf.clear();
  std::vector<std::uint32_t> visible;   // sample indices seen by >= minViews cameras
  for (std::size_t i = 0; i < samples.size(); ++i)
    if (seen[i].views >= o.minViews) visible.push_back(static_cast<std::uint32_t>(i));
  std::vector<std::int32_t> truthIdOfSample(samples.size(), -1);
  for (std::uint32_t i : visible) {
    if (i >= hairSamples) break;
    truthIdOfSample[i] = static_cast<std::int32_t>(scan.visibleTruth.positions.size());
    scan.visibleTruth.positions.push_back(samples[i].position);
    scan.visibleTruth.orientations.push_back(samples[i].direction);
  }

  progress.checkCancelled();
  progress.report(0.6, "thinning to the point spacing");
  std::vector<std::uint32_t> kept = thinToSpacing(samples, visible, o);
  progress.report(0.7, "cutting holes");
  cutHoles(samples, kept, o);

  // ---- noisy surface points, then outliers
  progress.checkCancelled();
  progress.report(0.8, "adding noise and outliers");
  const std::size_t nSurface = kept.size();
  const std::size_t nOutliers =
      o.outlierFraction > 0 && nSurface > 0
          ? static_cast<std::size_t>(std::llround(o.outlierFraction * nSurface / (1.0 - o.outlierFraction)))
          : 0;
  const std::size_t total = nSurface + nOutliers;
  PointCloud cloud;
  cloud.positions.resize(total);
  cloud.orientations.resize(total);
  cloud.normals.resize(total);
  cloud.confidence.resize(total);
  cloud.labels.resize(total);
  std::vector<std::int32_t> truthIndex(total, -1);
  std::vector<Eigen::Vector3f> outward;   // noise-free outward normal (floater placement)
  noisySurfacePoints(samples, seen, kept, truthIdOfSample, o, cloud, truthIndex, outward);
  if (nOutliers > 0) addOutliers(samples, kept, outward, nOutliers, o, cloud);

  // ---- seeded shuffle so that labels cannot be read off the order
  progress.report(0.95, "assembling the cloud");
  std::vector<std::size_t> order(total);
  std::iota(order.begin(), order.end(), std::size_t(0));
  {
    Rng rng = itemRng(o.seed, kSaltShuffle);
    for (std::size_t i = total; i > 1; --i) std::swap(order[i - 1], order[rng() % i]);
  }
  scan.cloud = cloud.subset(order);
  scan.truthIndex.resize(total);
  for (std::size_t i = 0; i < total; ++i) scan.truthIndex[i] = truthIndex[order[i]];
  progress.report(1.0, "scan done");
  return scan;
}

}  // namespace hairdig
