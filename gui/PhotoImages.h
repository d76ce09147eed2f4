// PhotoImages: conversions between hairdig's images and the QImages the photo canvas paints: a
// Photo (1, 3 or 4 channels, 8 bit) as a QImage, a painted mask back to a 0/255 Photo, the 2-D
// orientation map (thesis 5.4.1) colour-coded, and a colour of [0,1] RGB.
#pragma once

#include "model/Photo.h"

#include <Eigen/Core>
#include <QColor>
#include <QImage>

namespace hairdig {

struct OrientationMap;

// A deep copy (Grayscale8, RGB888 or RGBA8888 by channel count); null for an empty photo.
QImage photoToImage(const Photo& p);
// 1 channel, 255 where the image is brighter than mid-grey, else 0.
Photo maskFromImage(const QImage& image);
// Hue = 2 x angle (sign-free orientation), alpha = confidence relative to its 95th percentile.
QImage orientationToImage(const OrientationMap& m);
QColor toQColor(const Eigen::Vector3f& c, int alpha = 255);

}  // namespace hairdig
