// PhotoProjection: the 3-D state of the photo workflow drawn into the photo, for the canvas: the
// standard head's wireframe seen through the alignment camera (front-facing sections and the
// hairline apart), and a hairstyle's strands as image polylines, broken where a point is behind
// the head (HeadDepthMap) or outside the camera, in the strands' colours.
#pragma once

#include "gui/PhotoModeling.h"
#include "model/Camera.h"
#include "model/Hairstyle.h"

#include <QColor>
#include <QLineF>
#include <QPolygonF>
#include <QVector>

namespace hairdig {

struct HeadDepthMap;

struct ProjectedHead {
  QVector<QLineF> contours, hairline;
};
ProjectedHead projectHeadWireframe(const HeadWireframe& wireframe, const Camera& camera);

struct ProjectedStrands {
  QVector<QPolygonF> paths;
  QVector<QColor> colors;
};
// At most about maxStrands strands (every k-th), every second point; depth = nullptr: nothing hidden.
ProjectedStrands projectStrands(const Hairstyle& hair, const Camera& camera, const HeadDepthMap* depth, std::size_t maxStrands);

}  // namespace hairdig
