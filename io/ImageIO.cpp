#include "io/ImageIO.h"

#include "io/AtomicFile.h"
#include "model/Error.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cstring>
#include <stdexcept>

namespace hairdig {

namespace {

Photo decode(const std::string& path, bool forceRgb) {
  const std::string bytes = readWholeFile(path);
  if (bytes.empty()) throwInputError(path, "file is empty, not an image");
  cv::Mat img;
  try {
    const cv::Mat buf(1, static_cast<int>(bytes.size()), CV_8U, const_cast<char*>(bytes.data()));
    img = cv::imdecode(buf, forceRgb ? cv::IMREAD_COLOR : cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    throwInputError(path, std::string("not a decodable image (") + e.what() + ")");
  }
  if (img.empty()) throwInputError(path, "not a decodable image (png, jpg, bmp and tiff are supported)");
  if (img.depth() != CV_8U) {
    cv::Mat conv;
    const double scale = img.depth() == CV_16U ? 1.0 / 257.0 : (img.depth() == CV_32F || img.depth() == CV_64F) ? 255.0 : 1.0;
    img.convertTo(conv, CV_8U, scale);
    img = conv;
  }
  cv::Mat rgb;
  switch (img.channels()) {
    case 1:
      if (forceRgb) cv::cvtColor(img, rgb, cv::COLOR_GRAY2RGB);
      else rgb = img;
      break;
    case 3: cv::cvtColor(img, rgb, cv::COLOR_BGR2RGB); break;
    case 4: cv::cvtColor(img, rgb, forceRgb ? cv::COLOR_BGRA2RGB : cv::COLOR_BGRA2RGBA); break;
    default: throwInputError(path, "unsupported channel count " + std::to_string(img.channels()));
  }
  Photo p;
  p.width = rgb.cols;
  p.height = rgb.rows;
  p.channels = rgb.channels();
  p.path = path;
  p.pixels.resize(static_cast<std::size_t>(p.width) * p.height * p.channels);
  const std::size_t rowBytes = static_cast<std::size_t>(p.width) * p.channels;
  for (int y = 0; y < p.height; ++y) std::memcpy(p.row(y), rgb.ptr(y), rowBytes);
  return p;
}

}  // namespace

Photo readPhoto(const std::string& path) { return decode(path, true); }
Photo readImageAnyChannels(const std::string& path) { return decode(path, false); }

void writePhoto(const std::string& path, const Photo& photo) {
  if (photo.channels != 1 && photo.channels != 3 && photo.channels != 4)
    throw std::invalid_argument("writePhoto: channels must be 1, 3 or 4");
  if (photo.width <= 0 || photo.height <= 0 ||
      photo.pixels.size() != static_cast<std::size_t>(photo.width) * photo.height * photo.channels)
    throw std::invalid_argument("writePhoto: pixel buffer does not match width * height * channels");
  const cv::Mat src(photo.height, photo.width, CV_8UC(photo.channels), const_cast<std::uint8_t*>(photo.pixels.data()));
  cv::Mat bgr;
  if (photo.channels == 3) cv::cvtColor(src, bgr, cv::COLOR_RGB2BGR);
  else if (photo.channels == 4) cv::cvtColor(src, bgr, cv::COLOR_RGBA2BGRA);
  else bgr = src;
  std::vector<unsigned char> buf;
  if (!cv::imencode(".png", bgr, buf)) throw std::runtime_error(path + ": PNG encoding failed");
  writeFileAtomically(path, std::string(buf.begin(), buf.end()));
}

}  // namespace hairdig
