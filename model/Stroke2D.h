// Stroke2D: a 2-D polyline drawn on a photo, ordered root -> tip, in image pixels (x right, y down).
// kind says what the stroke is for: a guide stroke for example retrieval (chapter 5), a
// user-sketched example strand (chapter 3.6, e.g. a ponytail curve), or a cut outline.
#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

namespace hairdig {

enum class StrokeKind { Guide, Example, Cut };

struct Stroke2D {
  std::vector<Eigen::Vector2f> points;
  StrokeKind kind = StrokeKind::Guide;
  int photoIndex = 0;   // which photo of the document it was drawn on

  float length() const {
    float l = 0;
    for (std::size_t i = 1; i < points.size(); ++i) l += (points[i] - points[i - 1]).norm();
    return l;
  }
  void reverse();
};

const char* strokeKindName(StrokeKind k);
// Returns false for an unknown name.
bool parseStrokeKind(const std::string& name, StrokeKind& out);

}  // namespace hairdig
