#include "algorithms/synth/PhotoDegradation.h"

#include "algorithms/common/Random.h"
#include "model/Error.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

namespace hairdig {

namespace {

int cvType(int channels) { return CV_8UC(channels); }

}  // namespace

Photo degradePhoto(const Photo& photo, const PhotoDegradeOptions& o) {
  const std::string w = "photo degradation";
  if (photo.empty() || photo.width < 1 || photo.height < 1) throwInputError(w, "empty photo");
  if (photo.channels != 1 && photo.channels != 3 && photo.channels != 4) throwInputError(w, "expected 1, 3 or 4 channels");
  if (!(o.blurSigmaPx >= 0 && o.blurSigmaPx <= 20)) throwInputError(w, "blur sigma must be in [0, 20] px");
  if (!(o.noiseSigma >= 0 && o.noiseSigma <= 64)) throwInputError(w, "noise sigma must be in [0, 64] levels");
  if (o.jpegQuality < 0 || o.jpegQuality > 100) throwInputError(w, "JPEG quality must be in 1..100 (0 = none)");
  cv::Mat img = cv::Mat(photo.height, photo.width, cvType(photo.channels), const_cast<std::uint8_t*>(photo.pixels.data()))
                    .clone();
  if (o.blurSigmaPx > 0) cv::GaussianBlur(img, img, cv::Size(0, 0), o.blurSigmaPx, 0, cv::BORDER_REFLECT);
  if (o.noiseSigma > 0) {
    const int n = photo.width * photo.channels;
    tbb::parallel_for(0, photo.height, [&](int y) {
      Rng rng = itemRng(o.seed, std::uint64_t(y));
      std::uint8_t* row = img.ptr<std::uint8_t>(y);
      for (int i = 0; i < n; ++i)
        row[i] = static_cast<std::uint8_t>(std::clamp(std::lround(row[i] + gaussian(rng, o.noiseSigma)), 0L, 255L));
    });
  }
  if (o.jpegQuality > 0) {
    // OpenCV's codecs take BGR(A); the photo is RGB(A).
    if (photo.channels == 3) cv::cvtColor(img, img, cv::COLOR_RGB2BGR);
    if (photo.channels == 4) cv::cvtColor(img, img, cv::COLOR_RGBA2BGR);
    std::vector<std::uint8_t> buf;
    if (!cv::imencode(".jpg", img, buf, {cv::IMWRITE_JPEG_QUALITY, o.jpegQuality}))
      throw std::runtime_error("photo degradation: the JPEG encoder failed");
    cv::Mat dec = cv::imdecode(buf, photo.channels == 1 ? cv::IMREAD_GRAYSCALE : cv::IMREAD_COLOR);
    if (dec.empty()) throw std::runtime_error("photo degradation: the JPEG decoder failed");
    if (photo.channels == 3) cv::cvtColor(dec, img, cv::COLOR_BGR2RGB);
    else if (photo.channels == 4) cv::cvtColor(dec, img, cv::COLOR_BGR2RGBA);
    else img = dec;
    if (photo.channels == 4) {
      // JPEG has no alpha: keep the original's.
      for (int y = 0; y < photo.height; ++y)
        for (int x = 0; x < photo.width; ++x) img.ptr<std::uint8_t>(y)[4 * x + 3] = photo.row(y)[4 * x + 3];
    }
  }
  Photo out = Photo::blank(photo.width, photo.height, photo.channels);
  for (int y = 0; y < photo.height; ++y)
    std::memcpy(out.row(y), img.ptr<std::uint8_t>(y), std::size_t(photo.width) * photo.channels);
  out.path = photo.path;
  return out;
}

}  // namespace hairdig
