#include "io/OrientationMapIO.h"

#include "io/AtomicFile.h"
#include "model/Error.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace hairdig {
namespace {
constexpr double kPi = 3.14159265358979323846;
}

void writeOrientationMap(const std::string& path, const OrientationMap& map) {
  if (map.width <= 0 || map.height <= 0 || map.angle.size() != std::size_t(map.width) * map.height ||
      map.confidence.size() != map.angle.size())
    throw std::invalid_argument(path + ": orientation map sizes are inconsistent");
  cv::Mat img(map.height, map.width, CV_16UC3);
  for (int y = 0; y < map.height; ++y) {
    auto* row = img.ptr<cv::Vec3w>(y);
    for (int x = 0; x < map.width; ++x) {
      const std::size_t i = map.index(x, y);
      double a = std::isfinite(map.angle[i]) ? std::fmod(double(map.angle[i]), kPi) : 0.0;
      if (a < 0) a += kPi;
      const double c = std::isfinite(map.confidence[i]) ? std::clamp(double(map.confidence[i]), 0.0, 1.0) : 0.0;
      const auto angle16 = static_cast<std::uint16_t>(std::min(65535.0, std::round(a / kPi * 65535.0)));
      const auto conf16 = static_cast<std::uint16_t>(std::round(c * 65535.0));
      row[x] = cv::Vec3w(0, conf16, angle16);   // OpenCV stores BGR
    }
  }
  std::vector<unsigned char> bytes;
  if (!cv::imencode(".png", img, bytes)) throw std::runtime_error(path + ": PNG encoding failed");
  writeFileAtomically(path, std::string(bytes.begin(), bytes.end()));
}

OrientationMap readOrientationMap(const std::string& path) {
  const std::string bytes = readWholeFile(path);
  if (bytes.empty()) throwInputError(path, "file is empty, not an orientation map");
  cv::Mat img;
  try {
    const cv::Mat buf(1, static_cast<int>(bytes.size()), CV_8U, const_cast<char*>(bytes.data()));
    img = cv::imdecode(buf, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    throwInputError(path, std::string("not a decodable image (") + e.what() + ")");
  }
  if (img.empty()) throwInputError(path, "not a decodable image");
  if (img.type() != CV_16UC3)
    throwInputError(path, "not an orientation map: expected a 16-bit RGB PNG (red = angle, green = confidence)");
  OrientationMap map(img.cols, img.rows);
  for (int y = 0; y < img.rows; ++y) {
    const auto* row = img.ptr<cv::Vec3w>(y);
    for (int x = 0; x < img.cols; ++x) {
      const std::size_t i = map.index(x, y);
      map.angle[i] = float(std::min(double(row[x][2]) / 65535.0 * kPi, std::nextafter(kPi, 0.0)));
      map.confidence[i] = float(row[x][1] / 65535.0);
    }
  }
  return map;
}

}  // namespace hairdig
