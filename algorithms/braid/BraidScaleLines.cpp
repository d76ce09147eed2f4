#include "algorithms/braid/BraidScaleLines.h"

#include "algorithms/common/KdTree.h"
#include "io/AtomicFile.h"
#include "io/json/JsonSchema.h"
#include "io/json/JsonVector.h"
#include "model/Error.h"

#include <cmath>
#include <cstdio>

namespace hairdig {

namespace {
constexpr const char* kFormat = "hairdig-braid-scale-lines";
constexpr int kVersion = 1;

ScaleSegment readSegment(const JsonCursor& c) {
  c.requireSize(2);
  ScaleSegment s;
  Eigen::Vector3f* ends[2] = {&s.a, &s.b};
  for (std::size_t e = 0; e < 2; ++e) {
    *ends[e] = readVector3f(c[e], -1e6, 1e6);
  }
  return s;
}

std::string fmt(float v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", double(v));
  return buf;
}
}  // namespace

BraidScaleLines parseScaleLinesJson(const std::string& text, const std::string& path) {
  const nlohmann::json doc = parseJsonText(text, path);
  const JsonCursor root(doc, path);
  root.allowOnly({"format", "version", "x", "y", "z"});
  root.requireFormat(kFormat, kVersion);
  BraidScaleLines l;
  l.x = readSegment(root["x"]);
  l.y = readSegment(root["y"]);
  l.z = readSegment(root["z"]);
  return l;
}

BraidScaleLines readScaleLinesJson(const std::string& path) { return parseScaleLinesJson(readWholeFile(path), path); }

void writeScaleLinesJson(const std::string& path, const BraidScaleLines& lines) {
  nlohmann::ordered_json doc;
  doc["format"] = kFormat;
  doc["version"] = kVersion;
  const auto seg = [](const ScaleSegment& s) {
    return nlohmann::ordered_json::array({{s.a.x(), s.a.y(), s.a.z()}, {s.b.x(), s.b.y(), s.b.z()}});
  };
  doc["x"] = seg(lines.x);
  doc["y"] = seg(lines.y);
  doc["z"] = seg(lines.z);
  writeJsonFile(path, doc);
}

Eigen::Vector3f measureBraidScale(const BraidScaleLines& lines, const KdTree3& scan, const std::string& name,
                                  const ScaleLineCheckOptions& o) {
  const ScaleSegment* seg[3] = {&lines.x, &lines.y, &lines.z};
  const char* axis[3] = {"x", "y", "z"};
  if (scan.empty()) throwInputError(name, "the scan has no points to check the scale lines against");
  Eigen::Vector3f measured;
  for (int i = 0; i < 3; ++i) {
    const ScaleSegment& s = *seg[i];
    if (!s.a.allFinite() || !s.b.allFinite()) throwInputError(name, std::string("line ") + axis[i] + ": non-finite endpoint");
    const float len = s.length();
    if (!(len >= o.minLengthMm))
      throwInputError(name, std::string("line ") + axis[i] + ": zero length (" + fmt(len) + " mm, needs >= " +
                                fmt(o.minLengthMm) + " mm)");
    for (const Eigen::Vector3f* e : {&s.a, &s.b}) {
      float d = 0.f;
      scan.nearest(*e, &d);
      if (d > o.maxSurfaceDistanceMm)
        throwInputError(name, std::string("line ") + axis[i] + ": endpoint (" + fmt(e->x()) + ", " + fmt(e->y()) + ", " +
                                  fmt(e->z()) + ") is " + fmt(d) + " mm off the scanned surface (limit " +
                                  fmt(o.maxSurfaceDistanceMm) + " mm)");
    }
    measured[i] = len;
  }
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j) {
      const Eigen::Vector3f di = (seg[i]->b - seg[i]->a).normalized(), dj = (seg[j]->b - seg[j]->a).normalized();
      const float c = std::abs(di.dot(dj));
      if (c > o.maxAbsCos)
        throwInputError(name, std::string("lines ") + axis[i] + " and " + axis[j] + " are not roughly orthogonal (" +
                                  fmt(float(std::acos(std::min(c, 1.f)) * 180.0 / 3.14159265358979)) +
                                  " deg apart; they must be more than " +
                                  fmt(float(std::acos(o.maxAbsCos) * 180.0 / 3.14159265358979)) + " deg apart)");
    }
  return measured;
}

Eigen::Vector3f braidPatchScale(const BraidPatch& patch, const Eigen::Vector3f& measured) {
  const float py = patch.period > 0.f ? patch.period : patch.scale.y();
  return Eigen::Vector3f(measured.x() / std::max(patch.scale.x(), 1e-3f), measured.y() / std::max(py, 1e-3f),
                         measured.z() / std::max(patch.scale.z(), 1e-3f));
}

}  // namespace hairdig
