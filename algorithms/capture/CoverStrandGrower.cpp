#include "algorithms/capture/CoverStrandGrower.h"

#include "algorithms/common/KdTree.h"
#include "algorithms/common/OrientationField.h"
#include "algorithms/common/StrandGrower.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

namespace hairdig {

namespace {

// The point-based fine field (see the header, step 1) over the box of the splatted field `coarse`: every
// point adds its Gaussian-weighted orientation to the cells within 2.5 sigma, its sign aligned with the
// splatted field at the cell (with the sum so far where that vanishes); points in their fixed order.
// Cells no point reaches take the splatted field's direction (growth bridges small gaps as before).
OrientationField pointField(const OrientationField& coarse, const std::vector<Vec3f>& pos,
                            const std::vector<Vec3f>& dir, const std::vector<float>& weight, const CoverStrandOptions& o) {
  const ScalarGrid& ref = coarse.density;
  const float v = o.pointFieldVoxelMm, sigma = std::max(o.pointFieldSigmaMm, 1e-3f), reach = 2.5f * sigma;
  const Eigen::Vector3f ext = ref.voxelSize() * Eigen::Vector3f(float(ref.nx() - 1), float(ref.ny() - 1), float(ref.nz() - 1));
  const int nx = std::max(1, int(std::ceil(ext.x() / v)) + 1), ny = std::max(1, int(std::ceil(ext.y() / v)) + 1),
            nz = std::max(1, int(std::ceil(ext.z() / v)) + 1);
  OrientationField f;
  f.directed = false;
  f.direction = VectorGrid(nx, ny, nz, ref.origin(), v, Vec3f::Zero());
  f.density = ScalarGrid(nx, ny, nz, ref.origin(), v, 0.f);
  const float inv2s2 = 1.f / (2 * sigma * sigma), reach2 = reach * reach;
  const int cells = static_cast<int>(std::ceil(reach / v));
  for (std::size_t i = 0; i < pos.size(); ++i) {
    const Eigen::Vector3f g = f.direction.toGrid(pos[i]);
    const int cx = static_cast<int>(std::lround(g.x())), cy = static_cast<int>(std::lround(g.y())),
              cz = static_cast<int>(std::lround(g.z()));
    for (int z = cz - cells; z <= cz + cells; ++z)
      for (int y = cy - cells; y <= cy + cells; ++y)
        for (int x = cx - cells; x <= cx + cells; ++x) {
          if (!f.direction.inside(x, y, z)) continue;
          const Vec3f c = f.direction.cellCenter(x, y, z);
          const float d2 = (c - pos[i]).squaredNorm();
          if (d2 > reach2) continue;
          const float w = weight[i] * std::exp(-d2 * inv2s2);
          Vec3f& acc = f.direction.at(x, y, z);
          Vec3f r = coarse.direction.sample(c);
          if (r.squaredNorm() < 1e-12f) r = acc;
          acc += dir[i].dot(r) < 0.f ? Vec3f(-w * dir[i]) : Vec3f(w * dir[i]);
          f.density.at(x, y, z) += w;
        }
  }
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) {
        Vec3f& d = f.direction.at(x, y, z);
        const float n = d.norm();
        if (n > 1e-9f) d /= n;
        else d = coarse.direction.sample(f.direction.cellCenter(x, y, z)).normalized();
        if (!d.allFinite()) d = Vec3f::Zero();
      }
  return f;
}

}  // namespace

Hairstyle growCoverStrands(const CoverStrandInputs& in, const CoverStrandOptions& o, Progress& progress) {
  if (!in.cloud) return {};
  const PointCloud& cloud = *in.cloud;
  const std::vector<Eigen::Vector3f>& orient = in.orientations ? *in.orientations : cloud.orientations;
  std::vector<Vec3f> pos, dir;
  std::vector<float> weight;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (in.isHair && (i >= in.isHair->size() || !(*in.isHair)[i])) continue;
    if (i >= orient.size()) break;
    const Vec3f& d = orient[i];
    const float dn = d.norm();
    if (!std::isfinite(dn) || dn < 0.5f || !cloud.positions[i].allFinite()) continue;
    const float w = in.confidence && i < in.confidence->size() ? (*in.confidence)[i] : 1.f;
    if (!(w > 0) || !std::isfinite(w)) continue;
    pos.push_back(cloud.positions[i]);
    dir.push_back(d / dn);
    weight.push_back(w);
  }
  if (pos.size() < 10) return {};
  progress.report(0.0, "cover strands: orientation field");

  // 1. Undirected field of the hair points (splatted; replaced by the point-based one below).
  OrientationFieldOptions fo;
  fo.voxelMm = o.fieldVoxelMm;
  fo.directed = false;
  fo.diffuse = o.diffuseField && !(o.pointFieldVoxelMm > 0.f);
  fo.paddingMm = o.occupancyRadiusMm + 2 * o.fieldVoxelMm;
  NullProgress quiet;
  OrientationField field = buildOrientationField(pos, dir, weight, Eigen::AlignedBox3f(), fo, quiet);
  progress.checkCancelled();

  // 2. Occupancy: cells within occupancyRadiusMm of a hair point (each point marks its ball).
  const ScalarGrid& ref = field.density;
  ScalarGrid occupancy(ref.nx(), ref.ny(), ref.nz(), ref.origin(), ref.voxelSize(), 0.f);
  {
    const float r = o.occupancyRadiusMm, r2 = r * r, v = ref.voxelSize();
    const int reach = static_cast<int>(std::ceil(r / v));
    for (const auto& p : pos) {
      const Eigen::Vector3f g = ref.toGrid(p);
      const int cx = static_cast<int>(std::lround(g.x())), cy = static_cast<int>(std::lround(g.y())),
                cz = static_cast<int>(std::lround(g.z()));
      for (int z = cz - reach; z <= cz + reach; ++z)
        for (int y = cy - reach; y <= cy + reach; ++y)
          for (int x = cx - reach; x <= cx + reach; ++x)
            if (occupancy.inside(x, y, z) && (ref.cellCenter(x, y, z) - p).squaredNorm() <= r2)
              occupancy.at(x, y, z) = 1.f;
    }
  }
  const KdTree3 tree(pos, 32);
  progress.checkCancelled();
  if (o.pointFieldVoxelMm > 0.f) field = pointField(field, pos, dir, weight, o);  // the head distance uses the occupancy cells
  progress.checkCancelled();

  // Head signed distance on the field's cells within headBandMm of the head (nearest head vertex,
  // distance along its normal); cells farther away count as outside (+headBandMm): growth that
  // heads into the head crosses the band first.
  ScalarGrid headSd;
  if (in.head && !in.head->mesh.empty()) {
    progress.report(0.2, "cover strands: head distance");
    const TriangleMesh m = in.head->worldMesh();
    std::vector<Eigen::Vector3f> vn(m.vertices.size(), Eigen::Vector3f::Zero());
    for (const auto& f : m.faces) {
      const Eigen::Vector3f a = m.vertices[static_cast<std::size_t>(f[0])],
                            b = m.vertices[static_cast<std::size_t>(f[1])],
                            c = m.vertices[static_cast<std::size_t>(f[2])];
      const Eigen::Vector3f fn = (b - a).cross(c - a);
      for (int k = 0; k < 3; ++k) vn[static_cast<std::size_t>(f[k])] += fn;
    }
    for (auto& x : vn) x = x.norm() > 0 ? Eigen::Vector3f(x.normalized()) : Eigen::Vector3f::UnitY();
    const KdTree3 headTree(m.vertices, 16);
    headSd = ScalarGrid(occupancy.nx(), occupancy.ny(), occupancy.nz(), occupancy.origin(), occupancy.voxelSize(), o.headBandMm);
    const float band2 = o.headBandMm * o.headBandMm;
    tbb::parallel_for(0, occupancy.nz(), [&](int z) {
      for (int y = 0; y < occupancy.ny(); ++y)
        for (int x = 0; x < occupancy.nx(); ++x) {
          const Eigen::Vector3f c = occupancy.cellCenter(x, y, z);
          int best = -1;
          float bd = band2;
          headTree.visitRadius(c, o.headBandMm, [&](int j, float d2) {
            if (d2 < bd || (d2 == bd && j < best)) bd = d2, best = j;
            return bd;
          });
          if (best >= 0)
            headSd.at(x, y, z) = std::clamp((c - headTree.point(best)).dot(vn[static_cast<std::size_t>(best)]),
                                            -o.headBandMm, o.headBandMm);
        }
    });
  }
  progress.checkCancelled();

  // 3. Seeds: the most confident point per seed cube (ties: lower index), in cube order.
  std::map<std::tuple<int, int, int>, std::size_t> best;
  for (std::size_t i = 0; i < pos.size(); ++i) {
    const auto key = std::make_tuple(static_cast<int>(std::floor(pos[i].x() / o.seedSpacingMm)),
                                     static_cast<int>(std::floor(pos[i].y() / o.seedSpacingMm)),
                                     static_cast<int>(std::floor(pos[i].z() / o.seedSpacingMm)));
    auto it = best.find(key);
    if (it == best.end()) best.emplace(key, i);
    else if (weight[i] > weight[it->second]) it->second = i;
  }
  std::vector<GrowSeed> seeds;
  seeds.reserve(best.size());
  for (const auto& [key, i] : best) seeds.push_back({pos[i], dir[i]});

  // 4. Bidirectional growth.
  progress.report(0.3, "cover strands: growing");
  StrandGrowerOptions go;
  go.bidirectional = true;
  go.maxLengthMm = o.maxLengthMm;
  go.minLengthMm = o.minLengthMm;
  go.maxTurnDeg = o.maxTurnDeg;
  go.stepMm = o.stepMm;
  go.resampleTo = o.resampleTo;
  go.occupancyThreshold = 0.5f;
  go.headClearanceMm = o.headClearanceMm;
  GrowInputs gi;
  gi.field = &field;
  gi.occupancy = &occupancy;
  gi.headSignedDistance = headSd.size() ? &headSd : nullptr;
  SubProgress sp(progress, 0.3, 0.9, "cover strands: growing");
  const Hairstyle grown = growStrands(gi, seeds, go, sp);

  // 5. Drop strands that drifted away from the points.
  std::vector<std::uint8_t> keep(grown.strandCount(), 0);
  tbb::parallel_for(std::size_t(0), grown.strandCount(), [&](std::size_t s) {
    const auto pts = grown.strand(s);
    double sum = 0;
    for (const auto& p : pts) {
      float d = 0;
      tree.nearest(p, &d);
      sum += d;
    }
    keep[s] = !pts.empty() && sum / static_cast<double>(pts.size()) <= o.maxMeanDistanceMm;
  });
  Hairstyle out;
  for (std::size_t s = 0; s < grown.strandCount(); ++s)
    if (keep[s]) out.addStrand(grown.strand(s));
  progress.report(1.0, "cover strands done");
  return out;
}

}  // namespace hairdig
