#include "gui/PhotoProjection.h"

#include "algorithms/singleview/StandardHead.h"
#include "gui/PhotoImages.h"

#include <algorithm>

namespace hairdig {

ProjectedHead projectHeadWireframe(const HeadWireframe& wireframe, const Camera& cam) {
  ProjectedHead out;
  const Eigen::Vector3d centre = cam.center();
  for (std::size_t i = 0; i < wireframe.from.size(); ++i) {
    const Eigen::Vector3d a = wireframe.from[i].cast<double>(), b = wireframe.to[i].cast<double>();
    if (wireframe.normal[i].cast<double>().dot(0.5 * (a + b) - centre) >= 0) continue;   // back-facing
    Eigen::Vector2d pa, pb;
    if (!cam.project(a, pa) || !cam.project(b, pb)) continue;
    (wireframe.hairline[i] ? out.hairline : out.contours).push_back(QLineF(pa.x(), pa.y(), pb.x(), pb.y()));
  }
  return out;
}

ProjectedStrands projectStrands(const Hairstyle& hair, const Camera& cam, const HeadDepthMap* depth, std::size_t maxStrands) {
  ProjectedStrands out;
  const std::size_t n = hair.strandCount();
  const std::size_t step = std::max<std::size_t>(1, n / std::max<std::size_t>(1, maxStrands));
  for (std::size_t s = 0; s < n; s += step) {
    const auto pts = hair.strand(s);
    const QColor color = hair.hasColors() ? toQColor(hair.colors()[hair.strandBegin(s) + pts.size() / 2]) : QColor(225, 200, 170);
    QPolygonF poly;
    auto flush = [&] {
      if (poly.size() >= 2) {
        out.paths.push_back(poly);
        out.colors.push_back(color);
      }
      poly.clear();
    };
    for (std::size_t i = 0; i < pts.size(); i += 2) {
      Eigen::Vector2d px;
      if (!cam.project(pts[i].cast<double>(), px) || (depth && depth->occluded(cam, pts[i], 2.f))) {
        flush();
        continue;
      }
      poly << QPointF(px.x(), px.y());
    }
    flush();
  }
  return out;
}

}  // namespace hairdig
