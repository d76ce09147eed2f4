#include "gui/ViewFocus.h"

#include <algorithm>
#include <limits>

namespace hairdig {

namespace {

// Height (mm, from the crown down) of the part of a head that camera framing aims at: head and
// neck, so a bust's torso does not shrink the hair in view.
constexpr float kHeadFocusHeight = 280.f;
// At most this many points of one layer enter the framing sample.
constexpr std::size_t kFocusSamplesPerLayer = 20000;

}  // namespace

std::vector<Eigen::Vector3f> cameraFocusPoints(const Document& doc) {
  std::vector<Eigen::Vector3f> focus;
  auto sample = [&focus](const std::vector<Eigen::Vector3f>& pts, auto&& transform, auto&& keep) {
    const std::size_t step = std::max<std::size_t>(1, pts.size() / kFocusSamplesPerLayer);
    for (std::size_t i = 0; i < pts.size(); i += step) {
      const Eigen::Vector3f p = transform(pts[i]);
      if (keep(p)) focus.push_back(p);
    }
  };
  const auto identity = [](const Eigen::Vector3f& p) { return p; };
  const auto all = [](const Eigen::Vector3f&) { return true; };
  float floor = -std::numeric_limits<float>::max();
  for (const Layer& l : doc.layers()) {
    auto head = l.get<HeadModel>();
    if (!head || !l.display.visible) continue;
    float top = -std::numeric_limits<float>::max();
    for (const auto& v : head->mesh.vertices) top = std::max(top, head->transform.apply(v).y());
    floor = std::max(floor, top - kHeadFocusHeight * head->transform.scale);
  }
  const auto aboveShoulders = [floor](const Eigen::Vector3f& p) { return p.y() >= floor; };
  for (const Layer& l : doc.layers()) {
    if (!l.display.visible) continue;
    if (auto h = l.get<Hairstyle>()) {
      sample(h->points(), identity, all);
    } else if (auto c = l.get<PointCloud>()) {
      // A scan's body points reach down to the torso: frame the part above the shoulders.
      sample(c->positions, identity, aboveShoulders);
    } else if (auto head = l.get<HeadModel>()) {
      sample(head->mesh.vertices, [&](const Eigen::Vector3f& v) { return head->transform.apply(v); }, aboveShoulders);
    }
  }
  return focus;
}

}  // namespace hairdig
