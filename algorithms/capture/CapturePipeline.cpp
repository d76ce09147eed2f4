#include "algorithms/capture/CapturePipeline.h"

#include "algorithms/capture/CloudValidation.h"
#include "algorithms/common/KdTree.h"
#include "algorithms/common/OrientationField.h"
#include "algorithms/common/StrandGrower.h"
#include "model/Error.h"

#include <tbb/parallel_for.h>

#include <chrono>
#include <cmath>
#include <sstream>
#include <unordered_set>

namespace hairdig {

namespace {

class StageTimer {
 public:
  StageTimer(CaptureResult& r, std::string name) : r_(r), name_(std::move(name)), t0_(std::chrono::steady_clock::now()) {}
  void done(std::size_t count) {
    r_.stages.push_back({name_, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count(), count});
  }

 private:
  CaptureResult& r_;
  std::string name_;
  std::chrono::steady_clock::time_point t0_;
};

// Fallback hair segmentation (until HairSegmentation lands): points between hairMinDistanceMm and
// hairMaxDistanceMm outside the head (skin points lie on it) with at least hairMinNeighbours
// neighbours within hairNeighbourRadiusMm (uniform outliers are sparse).
std::vector<std::uint8_t> fallbackHairSegmentation(const PointCloud& cloud, const HeadProximity& head,
                                                   const CaptureOptions& o) {
  std::vector<std::uint8_t> isHair(cloud.size(), 0);
  const KdTree3 tree(cloud.positions, 32);
  const float r2 = o.hairNeighbourRadiusMm * o.hairNeighbourRadiusMm;
  tbb::parallel_for(std::size_t(0), cloud.size(), [&](std::size_t i) {
    const Vec3f& p = cloud.positions[i];
    const float sd = head.signedDistance(p);
    if (sd < o.hairMinDistanceMm || sd > o.hairMaxDistanceMm) return;
    int count = 0;
    tree.visitRadius(p, o.hairNeighbourRadiusMm, [&](int, float d2) {
      if (d2 <= r2) ++count;
      return count > o.hairMinNeighbours ? -1.f : r2;
    });
    isHair[i] = count > o.hairMinNeighbours ? 1 : 0;
  });
  return isHair;
}

// Fallback cover strands (until CoverStrandGrower lands): an undirected orientation field of the
// hair points (no diffusion: growth stops where there is no data), bidirectional growth from one
// hair point per coverSeedSpacingMm voxel.
Hairstyle fallbackCoverStrands(const PointCloud& cloud, const std::vector<std::uint8_t>& isHair,
                               const CaptureOptions& o, Progress& progress) {
  std::vector<Vec3f> pos, dir;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!isHair[i]) continue;
    const Vec3f& d = cloud.orientations[i];
    if (!d.allFinite() || d.norm() < 0.5f) continue;
    pos.push_back(cloud.positions[i]);
    dir.push_back(d.normalized());
  }
  if (pos.size() < 10) return {};
  OrientationFieldOptions fo;
  fo.voxelMm = o.coverFieldVoxelMm;
  fo.directed = false;
  fo.diffuse = false;
  fo.paddingMm = 4.f;
  NullProgress quiet;
  const OrientationField field = buildOrientationField(pos, dir, {}, Eigen::AlignedBox3f(), fo, quiet);
  std::vector<GrowSeed> seeds;
  std::unordered_set<std::int64_t> used;
  const float v = o.coverSeedSpacingMm;
  for (std::size_t i = 0; i < pos.size(); ++i) {
    const Vec3f& p = pos[i];
    const std::int64_t key = (static_cast<std::int64_t>(std::floor(p.x() / v)) & 0x1FFFFF) |
                             ((static_cast<std::int64_t>(std::floor(p.y() / v)) & 0x1FFFFF) << 21) |
                             ((static_cast<std::int64_t>(std::floor(p.z() / v)) & 0x1FFFFF) << 42);
    if (used.insert(key).second) seeds.push_back({p, dir[i]});
  }
  StrandGrowerOptions go;
  go.bidirectional = true;
  go.maxLengthMm = o.coverMaxLengthMm;
  go.minLengthMm = 10.f;
  go.maxTurnDeg = 30.f;
  go.stepMm = 1.f;
  go.resampleTo = 0;
  go.minFieldDensity = 0.05f;
  GrowInputs in;
  in.field = &field;
  return growStrands(in, seeds, go, progress);
}

}  // namespace

void parseDatabaseSpec(const std::string& spec, const std::vector<ExampleDatabaseParams>& params, CaptureOptions& o,
                       std::vector<std::string>& sketchFiles) {
  o.databaseList.clear();
  if (spec.empty() || spec == "auto") {
    o.databaseMode = DatabaseMode::Auto;
    return;
  }
  bool any = false, auto_ = false, all = false, none = false;
  std::stringstream ss(spec);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item.empty()) continue;
    if (item.rfind("sketch:", 0) == 0) {
      if (item.size() == 7) throw InputError("--db: 'sketch:' needs a strokes file (sketch:strokes.json)");
      sketchFiles.push_back(item.substr(7));
      continue;
    }
    if (item == "auto") { auto_ = true; continue; }
    if (item == "all") { all = true; continue; }
    if (item == "none") { none = true; continue; }
    int found = -1;
    for (std::size_t d = 0; d < params.size(); ++d)
      if (exampleDatabaseName(params[d]) == item) found = static_cast<int>(d);
    if (found < 0) {
      char* end = nullptr;
      const long v = std::strtol(item.c_str(), &end, 10);
      if (end && *end == '\0' && v >= 0 && v < static_cast<long>(params.size())) found = static_cast<int>(v);
    }
    if (found < 0) {
      std::string names;
      for (const auto& p : params) names += (names.empty() ? "" : ", ") + exampleDatabaseName(p);
      throw InputError("--db: unknown database '" + item + "' (use auto, all, none, sketch:FILE, an index 0-" +
                       std::to_string(params.size() - 1) + " or a name: " + names + ")");
    }
    o.databaseList.push_back(found);
    any = true;
  }
  if (any) o.databaseMode = DatabaseMode::List;
  else if (all) o.databaseMode = DatabaseMode::All;
  else if (none) o.databaseMode = DatabaseMode::None;
  else if (auto_ || sketchFiles.empty()) o.databaseMode = DatabaseMode::Auto;
  else o.databaseMode = o.sketchReplaces ? DatabaseMode::None : DatabaseMode::Auto;
}

CaptureResult runCapture(const CaptureInputs& in, const CaptureOptions& o, Progress& progress) {
  CaptureResult res;
  // Validation.
  {
    StageTimer st(res, "validation");
    const CloudCheck check = validateCaptureCloud(in.cloud, in.cloudName);
    res.warnings = check.warnings;
    if (!check.orientationsUsable && !in.coverStrands)
      throw InputError(in.cloudName + ": the cloud has no usable hair orientations (ox oy oz); estimate them from "
                                      "photos or the points' line structure first");
    st.done(in.cloud.size());
  }
  progress.checkCancelled();
  // Head.
  {
    StageTimer st(res, "head");
    if (in.head.mesh.empty()) throw InputError("capture: no head model (pass the default head or --head)");
    res.head = in.head;
    st.done(res.head.mesh.faces.size());
  }
  const ScalpSurface scalp(res.head);
  const HeadProximity headProx(res.head);
  // Hair points and cover strands.
  if (in.coverStrands) {
    res.coverStrands = *in.coverStrands;
    res.isHair.assign(in.cloud.size(), 1);
  } else {
    {
      StageTimer st(res, "hair segmentation");
      res.isHair = fallbackHairSegmentation(in.cloud, headProx, o);
      std::size_t n = 0;
      for (auto h : res.isHair) n += h;
      if (n < 50)
        throw InputError(in.cloudName + ": no hair found (" + std::to_string(n) +
                         " points lie 2-90 mm outside the head with enough neighbours); is the head placed on the "
                         "cloud (--head) and the cloud in millimetres?");
      st.done(n);
    }
    {
      StageTimer st(res, "cover strands");
      SubProgress sp(progress, 0.05, 0.15, "cover strands");
      res.coverStrands = fallbackCoverStrands(in.cloud, res.isHair, o, sp);
      if (res.coverStrands.empty())
        throw InputError(in.cloudName + ": no cover strands could be grown (the hair points carry no consistent "
                                        "orientations)");
      st.done(res.coverStrands.strandCount());
    }
  }
  progress.checkCancelled();
  // Examples: sketched and/or simulated.
  const float top = scalpTopLocalY(res.head);
  Hairstyle sketched;
  if (!in.sketchStrokes.empty()) {
    StageTimer st(res, "sketched examples");
    sketched = sketchedExampleStrands(in.sketchStrokes, in.cameras, in.cloud, res.isHair, o.sketch);
    if (sketched.empty())
      throw InputError("sketched strokes: none of the example strokes lies over the captured cloud (check --camera)");
    st.done(sketched.strandCount());
  }
  std::vector<int> chosen;
  const bool haveDbs = in.databases && !in.databases->empty();
  if (haveDbs && o.databaseMode != DatabaseMode::None) {
    StageTimer st(res, "database selection");
    const int nd = static_cast<int>(in.databases->size());
    if (o.databaseMode == DatabaseMode::All) {
      for (int d = 0; d < nd; ++d) chosen.push_back(d);
    } else if (o.databaseMode == DatabaseMode::List) {
      for (int d : o.databaseList) {
        if (d < 0 || d >= nd) throw InputError("--db: database index " + std::to_string(d) + " out of range");
        chosen.push_back(d);
      }
    } else {
      SubProgress sp(progress, 0.15, 0.3, "database selection");
      res.selection = selectDatabases(res.coverStrands, *in.databases, res.head, scalp, o.databaseOptions, o.voting,
                                      o.selection, sp);
      chosen = res.selection.selected;
    }
    res.selection.selected = chosen;
    placeExampleDatabases(res.examples, *in.databases, chosen, res.head, o.databaseOptions, top, o.voteExamples);
    st.done(chosen.size());
  } else {
    res.examples.pivot = canonicalExampleToWorld(res.head, o.databaseOptions, top)
                             .apply(o.databaseOptions.boundary.centre.cast<float>());
  }
  if (!sketched.empty()) appendWorldExamples(res.examples, sketched, "sketch", o.voteExamples.samples);
  res.exampleSources = res.examples.databaseNames;
  if (res.examples.size() == 0)
    throw InputError("no example strands: give simulated databases (--db auto|all|list) or sketched examples");
  // Voting.
  {
    StageTimer st(res, "voting");
    SubProgress sp(progress, 0.3, 0.8, "strand voting");
    const ExampleIndex index(res.examples);
    res.voting = voteAndCluster(res.coverStrands, index, scalp, o.voting, sp);
    st.done(res.voting.votes.size());
  }
  // Synthesis.
  {
    StageTimer st(res, "synthesis");
    SubProgress sp(progress, 0.8, 1.0, "strand synthesis");
    res.synthesis = synthesizeFromClusters(res.coverStrands, res.voting, scalp, headProx, o.synthesis, sp);
    st.done(res.synthesis.strands.strandCount());
  }
  if (res.synthesis.strands.empty())
    throw InputError(in.cloudName + ": no strand could be synthesised (" + std::to_string(res.voting.clusters.size()) +
                     " clusters); the examples do not fit the cover strands");
  progress.report(1.0, "capture done");
  return res;
}

}  // namespace hairdig
