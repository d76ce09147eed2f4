#include "algorithms/braid/BraidPatchJson.h"

#include "algorithms/braid/BraidTubes.h"
#include "io/AtomicFile.h"
#include "io/json/JsonSchema.h"
#include "io/json/JsonVector.h"

#include <cmath>
#include <stdexcept>

namespace hairdig {

namespace {
constexpr const char* kFormat = "hairdig-braid-patch";
constexpr int kVersion = 1;
constexpr double kMaxCoord = 1e6;

Centerline subdivide(const Centerline& c, float maxSegment) {
  Centerline out;
  out.push_back(c.front());
  for (std::size_t k = 1; k < c.size(); ++k) {
    const float len = (c[k] - c[k - 1]).norm();
    const int pieces = std::max(1, int(std::ceil(len / maxSegment)));
    for (int q = 1; q <= pieces; ++q) out.push_back(c[k - 1] + (c[k] - c[k - 1]) * (float(q) / float(pieces)));
  }
  return out;
}
}  // namespace

SketchedBraid parseSketchedBraidJson(const std::string& text, const std::string& path, float maxSegment) {
  if (!(maxSegment > 0.f)) throw std::invalid_argument("sketched braid: maxSegment must be positive");
  const nlohmann::json doc = parseJsonText(text, path);
  const JsonCursor root(doc, path);
  root.allowOnly({"format", "version", "name", "centerlines"});
  root.requireFormat(kFormat, kVersion);
  SketchedBraid out;
  const JsonCursor name = root["name"];
  out.name = name.string();
  if (out.name.empty()) name.fail("name must not be empty");
  const JsonCursor lines = root["centerlines"];
  const std::size_t n = lines.size();
  if (n < 2) lines.fail("a braid patch needs at least 2 centerlines");
  for (std::size_t i = 0; i < n; ++i) {
    const JsonCursor line = lines[i];
    const std::size_t m = line.size();
    if (m < 2) line.fail("a centerline needs at least 2 points");
    Centerline c;
    c.reserve(m);
    for (std::size_t k = 0; k < m; ++k) {
      const JsonCursor p = line[k];
      const Eigen::Vector3f q = readVector3f(p, -kMaxCoord, kMaxCoord);
      if (!c.empty() && (q - c.back()).squaredNorm() <= 0.f) p.fail("repeats the previous point");
      c.push_back(q);
    }
    out.centerlines.push_back(subdivide(c, maxSegment));
  }
  int a = -1, b = -1;
  const float d = minCenterlineDistance(out.centerlines, &a, &b);
  if (!(d > 1e-4f))
    lines.fail("centerlines " + std::to_string(a) + " and " + std::to_string(b) + " touch (distance " +
               std::to_string(d) + " mm)");
  return out;
}

SketchedBraid readSketchedBraidJson(const std::string& path, float maxSegment) {
  return parseSketchedBraidJson(readWholeFile(path), path, maxSegment);
}

void writeSketchedBraidJson(const std::string& path, const SketchedBraid& braid) {
  if (braid.name.empty() || braid.centerlines.size() < 2)
    throw std::invalid_argument(path + ": a sketched braid needs a name and at least 2 centerlines");
  nlohmann::ordered_json doc;
  doc["format"] = kFormat;
  doc["version"] = kVersion;
  doc["name"] = braid.name;
  nlohmann::ordered_json lines = nlohmann::ordered_json::array();
  for (const auto& c : braid.centerlines) {
    if (c.size() < 2) throw std::invalid_argument(path + ": a centerline needs at least 2 points");
    nlohmann::ordered_json pts = nlohmann::ordered_json::array();
    for (const auto& p : c) {
      if (!p.allFinite()) throw std::invalid_argument(path + ": non-finite centerline point");
      pts.push_back({p.x(), p.y(), p.z()});
    }
    lines.push_back(std::move(pts));
  }
  doc["centerlines"] = std::move(lines);
  writeJsonFile(path, doc);
}

}  // namespace hairdig
