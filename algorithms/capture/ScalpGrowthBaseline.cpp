#include "algorithms/capture/ScalpGrowthBaseline.h"

#include "algorithms/common/OrientationField.h"
#include "algorithms/common/ScalpSampler.h"
#include "algorithms/common/StrandGrower.h"
#include "algorithms/scene/HeadDistanceField.h"
#include "model/Error.h"

namespace hairdig {

Hairstyle growBaselineFromScalp(const PointCloud& cloud, const std::vector<std::uint8_t>& isHair,
                                const HeadModel& head, const ScalpBaselineOptions& o, Progress& progress) {
  std::vector<Vec3f> pos, dir;
  for (std::size_t i = 0; i < cloud.size() && i < isHair.size(); ++i) {
    if (!isHair[i] || !cloud.hasOrientations()) continue;
    const Vec3f& d = cloud.orientations[i];
    if (!d.allFinite() || d.norm() < 0.5f) continue;
    pos.push_back(cloud.positions[i]);
    dir.push_back(d.normalized());
  }
  if (pos.empty()) throw InputError("scalp growth baseline: no hair point with an orientation");

  const std::vector<ScalpSample> roots = sampleScalp(head, o.strands, o.seed);
  Eigen::AlignedBox3f box;
  for (const Vec3f& p : pos) box.extend(p);
  for (const ScalpSample& r : roots) box.extend(r.position);
  box.min().array() -= 15.f;
  box.max().array() += 15.f;

  SubProgress fieldProgress(progress, 0.0, 0.3, "baseline orientation field");
  OrientationFieldOptions fo;
  fo.voxelMm = o.fieldVoxelMm;
  fo.directed = false;
  const OrientationField field = buildOrientationField(pos, dir, {}, box, fo, fieldProgress);

  SubProgress headProgress(progress, 0.3, 0.6, "baseline head distance");
  const ScalarGrid headSdf = headDistanceGrid(head, box, o.headVoxelMm, HeadDistanceSource::Mesh, headProgress);

  std::vector<GrowSeed> seeds;
  seeds.reserve(roots.size());
  for (const ScalpSample& r : roots) {
    const Vec3f start = r.position + o.rootLiftMm * r.normal;
    // Hair leaves the scalp outward and falls: pick the field's sign that agrees with that.
    const Vec3f away = (r.normal + Vec3f(0.f, -1.f, 0.f)).normalized();
    Vec3f d = field.sample(start, away);
    if (d.squaredNorm() == 0.f) d = away;
    seeds.push_back({start, d});
  }
  GrowInputs in;
  in.field = &field;
  in.headSignedDistance = &headSdf;
  StrandGrowerOptions go;
  go.stepMm = o.stepMm;
  go.maxLengthMm = o.maxLengthMm;
  go.maxTurnDeg = 60.f;
  SubProgress growProgress(progress, 0.6, 1.0, "baseline growth");
  return growStrands(in, seeds, go, growProgress);
}

}  // namespace hairdig
