#include "model/PointCloud.h"

#include <stdexcept>

namespace hairdig {

void PointCloud::checkInvariants() const {
  const std::size_t n = size();
  auto ok = [n](std::size_t m) { return m == 0 || m == n; };
  if (!ok(normals.size()) || !ok(orientations.size()) || !ok(colors.size()) || !ok(confidence.size()) ||
      !ok(labels.size()))
    throw std::logic_error("PointCloud: attribute size differs from point count");
}

PointCloud PointCloud::subset(const std::vector<std::size_t>& idx) const {
  PointCloud out;
  auto pick = [&idx](const auto& src, auto& dst) {
    if (src.empty()) return;
    dst.reserve(idx.size());
    for (std::size_t i : idx) dst.push_back(src.at(i));
  };
  pick(positions, out.positions);
  pick(normals, out.normals);
  pick(orientations, out.orientations);
  pick(colors, out.colors);
  pick(confidence, out.confidence);
  pick(labels, out.labels);
  return out;
}

void PointCloud::append(const PointCloud& o) {
  const std::size_t n0 = size(), n1 = o.size();
  auto merge = [n0, n1](auto& dst, const auto& src, auto zero) {
    if (dst.empty() && src.empty()) return;
    if (dst.empty()) dst.assign(n0, zero);
    if (src.empty()) dst.insert(dst.end(), n1, zero);
    else dst.insert(dst.end(), src.begin(), src.end());
  };
  merge(normals, o.normals, Eigen::Vector3f::Zero().eval());
  merge(orientations, o.orientations, Eigen::Vector3f::Zero().eval());
  merge(colors, o.colors, Eigen::Vector3f::Zero().eval());
  merge(confidence, o.confidence, 0.f);
  merge(labels, o.labels, std::int32_t{0});
  positions.insert(positions.end(), o.positions.begin(), o.positions.end());
}

void PointCloud::transform(float scale, const Eigen::Vector3f& t) {
  for (auto& p : positions) p = scale * p + t;
}

}  // namespace hairdig
