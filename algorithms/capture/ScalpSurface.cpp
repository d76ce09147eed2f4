#include "algorithms/capture/ScalpSurface.h"

#include "algorithms/common/ScalpSampler.h"

namespace hairdig {

ScalpSurface::ScalpSurface(const HeadModel& head, const ScalpSurfaceOptions& options) {
  const std::vector<ScalpSample> s = sampleScalp(head, std::max<std::size_t>(options.samples, 16), options.seed);
  positions_.reserve(s.size());
  normals_.reserve(s.size());
  for (const auto& x : s) {
    positions_.push_back(x.position);
    normals_.push_back(x.normal);
  }
  tree_ = std::make_unique<KdTree3>(positions_, 16);
  headCentre_ = head.transform.apply(Eigen::Vector3f::Zero());
  up_ = head.transform.applyToDirection(Eigen::Vector3f::UnitY()).normalized();
  top_ = positions_.front();
  for (const auto& p : positions_)
    if ((p - top_).dot(up_) > 0) top_ = p;
}

}  // namespace hairdig
