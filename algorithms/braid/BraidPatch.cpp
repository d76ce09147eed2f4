#include "algorithms/braid/BraidPatch.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace hairdig {

namespace {

// Linear taper of x and z about the patch axis (mean x, z of all points) by f(y).
struct Taper {
  float y0 = 0, y1 = 1, cx = 0, cz = 0, end = 0.5f;
  float factor(float y) const {
    const float u = y1 > y0 ? std::clamp((y - y0) / (y1 - y0), 0.f, 1.f) : 0.f;
    return 1.f - (1.f - end) * u;
  }
  Eigen::Vector3f apply(const Eigen::Vector3f& p) const {
    const float f = factor(p.y());
    return Eigen::Vector3f(cx + f * (p.x() - cx), p.y(), cz + f * (p.z() - cz));
  }
};

Taper makeTaper(const std::vector<Centerline>& lines, float end) {
  Taper t;
  t.end = end;
  t.y0 = std::numeric_limits<float>::infinity();
  t.y1 = -t.y0;
  double sx = 0, sz = 0;
  std::size_t cnt = 0;
  for (const auto& c : lines)
    for (const auto& p : c) {
      t.y0 = std::min(t.y0, p.y());
      t.y1 = std::max(t.y1, p.y());
      sx += p.x();
      sz += p.z();
      ++cnt;
    }
  t.cx = float(sx / double(std::max<std::size_t>(cnt, 1)));
  t.cz = float(sz / double(std::max<std::size_t>(cnt, 1)));
  return t;
}

}  // namespace

BraidPatch buildBraidPatch(std::vector<Centerline> centerlines, BraidType type, std::string name, bool tail,
                           const BraidPatchOptions& opt) {
  if (centerlines.size() < 2) throw std::invalid_argument("braid patch: needs at least 2 centerlines");
  for (const auto& c : centerlines) {
    if (c.size() < 2) throw std::invalid_argument("braid patch: a centerline needs at least 2 points");
    for (const auto& p : c)
      if (!p.allFinite()) throw std::invalid_argument("braid patch: non-finite centerline point");
  }
  if (!(opt.tailScale > 0.f && opt.tailScale <= 1.f) || !(opt.tube.radiusFraction > 0.f))
    throw std::invalid_argument("braid patch: tailScale in (0, 1], radiusFraction > 0");
  const float d = minCenterlineDistance(centerlines);
  if (!(d > 0.f)) throw std::invalid_argument("braid patch: centerlines touch (minimum distance 0)");
  const float r0 = 0.5f * d * opt.tube.radiusFraction;

  BraidPatch patch;
  patch.type = type;
  patch.name = std::move(name);
  patch.tail = tail;
  patch.tubeRadius = r0;
  Taper taper;
  if (tail) {
    taper = makeTaper(centerlines, opt.tailScale);
    for (auto& c : centerlines)
      for (auto& p : c) p = taper.apply(p);
  }
  std::vector<Tube> tubes(centerlines.size());
  tbb::parallel_for(std::size_t(0), centerlines.size(), [&](std::size_t i) {
    std::vector<float> radius(centerlines[i].size(), r0);
    if (tail)
      for (std::size_t k = 0; k < radius.size(); ++k) radius[k] = r0 * taper.factor(centerlines[i][k].y());
    tubes[i] = buildTube(centerlines[i], radius, opt.tube.sides);
  });
  for (std::size_t i = 0; i < tubes.size(); ++i) {
    const int base = int(patch.surface.vertices.size());
    const TriangleMesh& m = tubes[i].mesh;
    patch.surface.vertices.insert(patch.surface.vertices.end(), m.vertices.begin(), m.vertices.end());
    patch.surface.normals.insert(patch.surface.normals.end(), m.normals.begin(), m.normals.end());
    for (const auto& f : m.faces) patch.surface.faces.push_back(f + Eigen::Vector3i::Constant(base));
    patch.orientations.insert(patch.orientations.end(), tubes[i].orientations.begin(), tubes[i].orientations.end());
    patch.tubeOfVertex.insert(patch.tubeOfVertex.end(), m.vertices.size(), int(i));
  }
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::infinity()), hi = -lo;
  for (const auto& p : patch.surface.vertices) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  patch.scale = hi - lo;
  patch.centerlines = std::move(centerlines);
  return patch;
}

BraidPatch buildBraidPatch(const BraidModelOptions& model, bool tail, const BraidPatchOptions& opt) {
  std::string name = braidTypeName(model.type);
  if (tail) name += "-tail";
  BraidPatch p = buildBraidPatch(braidCenterlines(model), model.type, std::move(name), tail, opt);
  p.period = model.period;
  return p;
}

std::vector<BraidPatch> buildPatchDatabase(const PatchDatabaseOptions& opt) {
  const int variants = opt.withTails ? 2 : 1;
  const std::size_t sources = opt.models.size() + opt.user.size();
  std::vector<BraidPatch> out(sources * std::size_t(variants));
  tbb::parallel_for(std::size_t(0), out.size(), [&](std::size_t k) {
    const std::size_t s = k / std::size_t(variants);
    const bool tail = variants == 2 && k % 2 == 1;
    if (s < opt.models.size()) {
      out[k] = buildBraidPatch(opt.models[s], tail, opt.patch);
    } else {
      const auto& u = opt.user[s - opt.models.size()];
      out[k] = buildBraidPatch(u.centerlines, BraidType::Custom, tail ? u.name + "-tail" : u.name, tail, opt.patch);
    }
  });
  return out;
}

}  // namespace hairdig
