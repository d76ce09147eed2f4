#include "algorithms/singleview/VisibleSilhouette.h"

#include "algorithms/singleview/StandardHead.h"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstring>

namespace hairdig {

void forEachVisibleSegment(const Hairstyle& hair, const Camera& camera, const HeadDepthMap* depth,
                           const std::function<void(const Eigen::Vector2d& a, const Eigen::Vector2d& b)>& segment) {
  for (std::size_t s = 0; s < hair.strandCount(); ++s) {
    const auto pts = hair.strand(s);
    Eigen::Vector2d prev;
    bool prevOk = false;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      Eigen::Vector2d px;
      const bool ok = camera.project(pts[i].cast<double>(), px) && std::abs(px.x()) < 1e6 && std::abs(px.y()) < 1e6 &&
                      !(depth && depth->occluded(camera, pts[i], 2.f));
      if (ok && prevOk) segment(prev, px);
      prev = px;
      prevOk = ok;
    }
  }
}

Photo visibleSilhouette(const Hairstyle& hair, const Camera& camera, const HeadDepthMap* depth, int lineWidthPx) {
  cv::Mat m(camera.height, camera.width, CV_8UC1, cv::Scalar(0));
  const int width = std::max(1, lineWidthPx);
  forEachVisibleSegment(hair, camera, depth, [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    cv::line(m, cv::Point(int(std::lround(a.x())), int(std::lround(a.y()))),
             cv::Point(int(std::lround(b.x())), int(std::lround(b.y()))), cv::Scalar(255), width);
  });
  const cv::Mat k = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(3, 3));
  cv::morphologyEx(m, m, cv::MORPH_CLOSE, k);
  Photo out = Photo::blank(camera.width, camera.height, 1, 0);
  std::memcpy(out.pixels.data(), m.data, out.pixels.size());
  return out;
}

}  // namespace hairdig
