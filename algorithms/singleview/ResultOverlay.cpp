#include "algorithms/singleview/ResultOverlay.h"

#include "algorithms/singleview/StandardHead.h"
#include "algorithms/singleview/VisibleSilhouette.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace hairdig {

namespace {

cv::Mat photoToBgr(const Photo& p) {
  cv::Mat m(p.height, p.width, CV_8UC3);
  for (int y = 0; y < p.height; ++y)
    for (int x = 0; x < p.width; ++x) {
      const std::uint8_t* s = p.row(y) + std::size_t(x) * std::size_t(p.channels);
      cv::Vec3b& d = m.at<cv::Vec3b>(y, x);
      if (p.channels >= 3) d = cv::Vec3b(s[2], s[1], s[0]);
      else d = cv::Vec3b(s[0], s[0], s[0]);
    }
  return m;
}

// The strands that show, light blue, blended over the image.
void drawStrands(cv::Mat& img, const Hairstyle& hair, const Camera& camera, const HeadDepthMap* depth, float opacity) {
  cv::Mat layer = img.clone();
  forEachVisibleSegment(hair, camera, depth, [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    cv::line(layer, cv::Point(int(std::lround(a.x())), int(std::lround(a.y()))),
             cv::Point(int(std::lround(b.x())), int(std::lround(b.y()))), cv::Scalar(255, 215, 120), 1, cv::LINE_AA);
  });
  cv::addWeighted(layer, opacity, img, 1.0 - opacity, 0.0, img);
}

}  // namespace

Photo renderResultOverlay(const Photo& photo, const Hairstyle& strands, const Camera& camera, const HeadDepthMap* headDepth,
                          const Photo& hairMask, std::span<const Stroke2D> strokes, std::span<const StrokeCheck> checks,
                          const ResultOverlayOptions& o) {
  if (photo.empty() || photo.width != camera.width || photo.height != camera.height)
    throw std::invalid_argument("renderResultOverlay: the photo and the camera differ in size");
  cv::Mat img = photoToBgr(photo);
  img.convertTo(img, -1, std::clamp(double(o.photoDim), 0.0, 1.0), 0.0);
  drawStrands(img, strands, camera, headDepth, std::clamp(o.strandOpacity, 0.f, 1.f));
  const int w = o.strokeWidthPx > 0 ? o.strokeWidthPx : std::max(2, std::max(photo.width, photo.height) / 300);
  if (!hairMask.empty() && hairMask.width == photo.width && hairMask.height == photo.height && hairMask.channels == 1) {
    cv::Mat m(hairMask.height, hairMask.width, CV_8UC1, const_cast<std::uint8_t*>(hairMask.pixels.data()));
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(m.clone(), contours, cv::RETR_LIST, cv::CHAIN_APPROX_SIMPLE);
    cv::drawContours(img, contours, -1, cv::Scalar(40, 220, 255), std::max(1, w / 2), cv::LINE_AA);
  }
  for (std::size_t k = 0; k < strokes.size(); ++k) {
    const auto& pts = strokes[k].points;
    if (pts.size() < 2) continue;
    const bool followed = k >= checks.size() || checks[k].followed;
    const cv::Scalar colour = followed ? cv::Scalar(90, 220, 60) : cv::Scalar(60, 60, 240);
    std::vector<cv::Point> line;
    for (const auto& p : pts) line.emplace_back(int(std::lround(p.x())), int(std::lround(p.y())));
    cv::polylines(img, line, false, colour, w, cv::LINE_AA);
    cv::circle(img, line.front(), 2 * w, colour, cv::FILLED, cv::LINE_AA);
  }
  Photo out = Photo::blank(photo.width, photo.height, 3, 0);
  for (int y = 0; y < photo.height; ++y)
    for (int x = 0; x < photo.width; ++x) {
      const cv::Vec3b& s = img.at<cv::Vec3b>(y, x);
      std::uint8_t* d = out.row(y) + std::size_t(x) * 3;
      d[0] = s[2];
      d[1] = s[1];
      d[2] = s[0];
    }
  return out;
}

}  // namespace hairdig
