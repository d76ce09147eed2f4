#include "gui/PhotoImages.h"

#include "model/OrientationMap.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace hairdig {

QImage photoToImage(const Photo& p) {
  if (p.empty()) return {};
  QImage::Format f = p.channels == 1 ? QImage::Format_Grayscale8
                     : p.channels == 4 ? QImage::Format_RGBA8888
                                       : QImage::Format_RGB888;
  QImage view(p.pixels.data(), p.width, p.height, p.width * p.channels, f);
  return view.copy();
}

Photo maskFromImage(const QImage& image) {
  const QImage g = image.convertToFormat(QImage::Format_Grayscale8);
  Photo m = Photo::blank(g.width(), g.height(), 1);
  for (int y = 0; y < g.height(); ++y) {
    const uchar* src = g.constScanLine(y);
    std::uint8_t* dst = m.row(y);
    for (int x = 0; x < g.width(); ++x) dst[x] = src[x] > 127 ? 255 : 0;
  }
  return m;
}

QImage orientationToImage(const OrientationMap& m) {
  QImage img(m.width, m.height, QImage::Format_ARGB32_Premultiplied);
  img.fill(0);
  std::vector<float> conf;
  for (float c : m.confidence)
    if (c > 0) conf.push_back(c);
  if (conf.empty()) return img;
  const std::size_t k = std::min(conf.size() - 1, std::size_t(0.95 * double(conf.size())));
  std::nth_element(conf.begin(), conf.begin() + std::ptrdiff_t(k), conf.end());
  const float ref = std::max(conf[k], 1e-6f);
  for (int y = 0; y < m.height; ++y) {
    auto* row = reinterpret_cast<QRgb*>(img.scanLine(y));
    for (int x = 0; x < m.width; ++x) {
      const std::size_t i = m.index(x, y);
      const float c = std::min(1.f, m.confidence[i] / ref);
      if (c <= 0) continue;
      const float hue = std::fmod(m.angle[i] * float(360.0 / M_PI), 360.f);
      QColor col = QColor::fromHsvF(hue / 360.f, 0.85f, 1.f);
      const int a = int(std::lround(40 + 215 * c));
      row[x] = qPremultiply(qRgba(col.red(), col.green(), col.blue(), a));
    }
  }
  return img;
}

QColor toQColor(const Eigen::Vector3f& c, int alpha) {
  return QColor::fromRgbF(std::clamp(c.x(), 0.f, 1.f), std::clamp(c.y(), 0.f, 1.f), std::clamp(c.z(), 0.f, 1.f),
                          alpha / 255.f);
}

}  // namespace hairdig
