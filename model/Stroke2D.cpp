#include "model/Stroke2D.h"

#include <algorithm>

namespace hairdig {

void Stroke2D::reverse() { std::reverse(points.begin(), points.end()); }

const char* strokeKindName(StrokeKind k) {
  switch (k) {
    case StrokeKind::Guide: return "guide";
    case StrokeKind::Example: return "example";
    case StrokeKind::Cut: return "cut";
  }
  return "guide";
}

bool parseStrokeKind(const std::string& name, StrokeKind& out) {
  if (name == "guide") out = StrokeKind::Guide;
  else if (name == "example") out = StrokeKind::Example;
  else if (name == "cut") out = StrokeKind::Cut;
  else return false;
  return true;
}

}  // namespace hairdig
