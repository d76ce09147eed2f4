#include "algorithms/singleview/HairMask.h"

#include "model/Error.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace hairdig {

namespace {

std::string maskName(const Photo& m) { return m.path.empty() ? std::string("hair mask") : m.path; }

}  // namespace

double maskCoverage(const Photo& mask) {
  if (mask.empty()) return 0;
  std::size_t n = 0;
  for (int y = 0; y < mask.height; ++y)
    for (int x = 0; x < mask.width; ++x) n += mask.row(y)[x * mask.channels] != 0;
  return double(n) / (double(mask.width) * mask.height);
}

Photo normalizeHairMask(const Photo& mask, int width, int height) {
  const std::string name = maskName(mask);
  if (mask.empty()) throwInputError(name, "the hair mask is empty");
  if (mask.width != width || mask.height != height)
    throwInputError(name, "the mask is " + std::to_string(mask.width) + "x" + std::to_string(mask.height) +
                              " but the photo is " + std::to_string(width) + "x" + std::to_string(height));
  Photo out = Photo::blank(width, height, 1, 0);
  out.path = mask.path;
  std::size_t on = 0;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const bool hair = mask.row(y)[x * mask.channels] > 127;
      out.row(y)[x] = hair ? 255 : 0;
      on += hair;
    }
  if (on == 0) throwInputError(name, "the hair mask is empty (no pixel marked as hair)");
  return out;
}

Photo refineHairMask(const Photo& photo, const Photo& rough, const HairMaskOptions& o) {
  Photo m = normalizeHairMask(rough, photo.width, photo.height);
  if (photo.channels != 3 && photo.channels != 4 && photo.channels != 1)
    throw InputError("photo: unsupported channel count for GrabCut");
  cv::Mat img(photo.height, photo.width, photo.channels == 1 ? CV_8UC1 : (photo.channels == 3 ? CV_8UC3 : CV_8UC4),
              const_cast<std::uint8_t*>(photo.pixels.data()));
  cv::Mat bgr;
  if (photo.channels == 1) cv::cvtColor(img, bgr, cv::COLOR_GRAY2BGR);
  else if (photo.channels == 4) cv::cvtColor(img, bgr, cv::COLOR_RGBA2BGR);
  else cv::cvtColor(img, bgr, cv::COLOR_RGB2BGR);
  cv::Mat roughMat(m.height, m.width, CV_8UC1, m.pixels.data());
  const int band = std::max(1, o.bandPx);
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * band + 1, 2 * band + 1));
  cv::Mat inner, outer;
  cv::erode(roughMat, inner, kernel);
  cv::dilate(roughMat, outer, kernel);
  cv::Mat gc(m.height, m.width, CV_8UC1, cv::Scalar(cv::GC_BGD));
  gc.setTo(cv::GC_PR_BGD, outer);
  gc.setTo(cv::GC_PR_FGD, roughMat);
  gc.setTo(cv::GC_FGD, inner);
  cv::Mat bgModel, fgModel;
  cv::theRNG().state = 0x12345678;
  cv::grabCut(bgr, gc, cv::Rect(), bgModel, fgModel, std::max(1, o.iterations), cv::GC_INIT_WITH_MASK);
  Photo out = Photo::blank(photo.width, photo.height, 1, 0);
  std::size_t on = 0;
  for (int y = 0; y < photo.height; ++y)
    for (int x = 0; x < photo.width; ++x) {
      const int v = gc.at<std::uint8_t>(y, x);
      const bool hair = v == cv::GC_FGD || v == cv::GC_PR_FGD;
      out.row(y)[x] = hair ? 255 : 0;
      on += hair;
    }
  if (on == 0) throwInputError(maskName(rough), "GrabCut found no hair inside the rough mask");
  return out;
}

}  // namespace hairdig
