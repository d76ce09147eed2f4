#include "gui/StrokeListEdits.h"

#include <algorithm>

namespace hairdig {

namespace {

void setPoints(Stroke2D& s, const QPolygonF& points) {
  s.points.clear();
  for (const QPointF& q : points) s.points.emplace_back(float(q.x()), float(q.y()));
}

}  // namespace

int documentStrokeIndex(const std::vector<Stroke2D>& all, int photoIndex, int shown) {
  int k = 0;
  for (std::size_t i = 0; i < all.size(); ++i)
    if (all[i].photoIndex == photoIndex && all[i].kind != StrokeKind::Cut && k++ == shown) return int(i);
  return -1;
}

std::vector<Stroke2D> withDrawnStroke(const std::vector<Stroke2D>& all, int photoIndex, const QPolygonF& points, bool example) {
  Stroke2D s;
  s.kind = example ? StrokeKind::Example : StrokeKind::Guide;
  s.photoIndex = photoIndex;
  setPoints(s, points);
  std::vector<Stroke2D> out = all;
  out.push_back(std::move(s));
  return out;
}

std::vector<Stroke2D> withMovedStroke(const std::vector<Stroke2D>& all, int index, const QPolygonF& points) {
  std::vector<Stroke2D> out = all;
  setPoints(out[std::size_t(index)], points);
  return out;
}

std::vector<Stroke2D> withoutStrokes(const std::vector<Stroke2D>& all, const std::vector<int>& indices) {
  std::vector<Stroke2D> out;
  for (std::size_t i = 0; i < all.size(); ++i)
    if (std::find(indices.begin(), indices.end(), int(i)) == indices.end()) out.push_back(all[i]);
  return out;
}

std::vector<Stroke2D> withReversedStroke(const std::vector<Stroke2D>& all, int index) {
  std::vector<Stroke2D> out = all;
  out[std::size_t(index)].reverse();
  return out;
}

std::vector<Stroke2D> withoutPhotoStrokes(const std::vector<Stroke2D>& all, int photoIndex) {
  std::vector<Stroke2D> keep;
  for (const Stroke2D& s : all)
    if (s.photoIndex != photoIndex || s.kind == StrokeKind::Cut) keep.push_back(s);
  return keep;
}

}  // namespace hairdig
