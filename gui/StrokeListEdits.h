// StrokeListEdits: the photo canvas's stroke edits as new stroke lists for a StrokeEditCommand.
// The canvas numbers the strokes it shows (those of the current photo, cut strokes left out);
// the document keeps every photo's strokes in one list, so each edit maps the shown index to the
// document's first. Each function returns the whole new list (the document's is left alone).
#pragma once

#include "model/Stroke2D.h"

#include <QPolygonF>
#include <QVector>

#include <vector>

namespace hairdig {

// The document index of the shown stroke `shown` of photo `photoIndex`, or -1.
int documentStrokeIndex(const std::vector<Stroke2D>& all, int photoIndex, int shown);

std::vector<Stroke2D> withDrawnStroke(const std::vector<Stroke2D>& all, int photoIndex, const QPolygonF& points, bool example);
std::vector<Stroke2D> withMovedStroke(const std::vector<Stroke2D>& all, int index, const QPolygonF& points);
std::vector<Stroke2D> withoutStrokes(const std::vector<Stroke2D>& all, const std::vector<int>& indices);
std::vector<Stroke2D> withReversedStroke(const std::vector<Stroke2D>& all, int index);
// Every stroke of other photos and every cut stroke.
std::vector<Stroke2D> withoutPhotoStrokes(const std::vector<Stroke2D>& all, int photoIndex);

}  // namespace hairdig
