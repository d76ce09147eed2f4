#include "algorithms/braid/BraidCurves.h"

#include "algorithms/braid/BraidTubes.h"
#include "io/AtomicFile.h"
#include "io/json/JsonSchema.h"
#include "io/json/JsonVector.h"

#include <stdexcept>

namespace hairdig {

namespace {
constexpr const char* kFormat = "hairdig-braid-centerlines";
constexpr int kVersion = 1;
constexpr double kMaxCoord = 1e6;
}  // namespace

std::size_t BraidCurveSet::centerlineCount() const {
  std::size_t n = 0;
  for (const auto& b : braids) n += b.centerlines.size();
  return n;
}

TriangleMesh braidTubeMesh(const BraidCurveSet& set, int sides, std::vector<int>* tubeOfVertex) {
  TriangleMesh out;
  if (tubeOfVertex) tubeOfVertex->clear();
  int global = 0;
  for (const auto& b : set.braids)
    for (std::size_t i = 0; i < b.centerlines.size(); ++i, ++global) {
      if (b.centerlines[i].size() < 2) continue;
      const Tube t = buildTube(b.centerlines[i], b.radius[i], sides);
      const int base = int(out.vertices.size());
      out.vertices.insert(out.vertices.end(), t.mesh.vertices.begin(), t.mesh.vertices.end());
      out.normals.insert(out.normals.end(), t.mesh.normals.begin(), t.mesh.normals.end());
      for (const auto& f : t.mesh.faces) out.faces.push_back(f + Eigen::Vector3i::Constant(base));
      if (tubeOfVertex) tubeOfVertex->insert(tubeOfVertex->end(), t.mesh.vertices.size(), global);
    }
  return out;
}

BraidCurveSet parseBraidCurvesJson(const std::string& text, const std::string& path) {
  const nlohmann::json doc = parseJsonText(text, path);
  const JsonCursor root(doc, path);
  root.allowOnly({"format", "version", "type", "braids"});
  root.requireFormat(kFormat, kVersion);
  BraidCurveSet set;
  set.type = root["type"].string();
  const JsonCursor braids = root["braids"];
  for (std::size_t b = 0; b < braids.size(); ++b) {
    const JsonCursor jb = braids[b];
    jb.allowOnly({"centerlines", "radius"});
    const JsonCursor lines = jb["centerlines"], radii = jb["radius"];
    if (radii.size() != lines.size()) radii.fail("needs one radius list per centerline");
    BraidCurves curves;
    for (std::size_t i = 0; i < lines.size(); ++i) {
      const JsonCursor line = lines[i], rad = radii[i];
      if (line.size() < 2) line.fail("a centerline needs at least 2 points");
      if (rad.size() != line.size()) rad.fail("needs one radius per centerline point");
      Centerline c;
      std::vector<float> r;
      for (std::size_t k = 0; k < line.size(); ++k) {
        const JsonCursor p = line[k];
        const Eigen::Vector3f q = readVector3f(p, -kMaxCoord, kMaxCoord);
        if (!c.empty() && (q - c.back()).squaredNorm() <= 0.f) p.fail("repeats the previous point");
        c.push_back(q);
        const float rv = float(rad[k].number(0.0, 1e4));
        if (!(rv > 0.f)) rad[k].fail("radius must be positive");
        r.push_back(rv);
      }
      curves.centerlines.push_back(std::move(c));
      curves.radius.push_back(std::move(r));
    }
    set.braids.push_back(std::move(curves));
  }
  return set;
}

BraidCurveSet readBraidCurvesJson(const std::string& path) { return parseBraidCurvesJson(readWholeFile(path), path); }

void writeBraidCurvesJson(const std::string& path, const BraidCurveSet& set) {
  nlohmann::ordered_json doc;
  doc["format"] = kFormat;
  doc["version"] = kVersion;
  doc["type"] = set.type;
  nlohmann::ordered_json braids = nlohmann::ordered_json::array();
  for (const auto& b : set.braids) {
    if (b.radius.size() != b.centerlines.size()) throw std::invalid_argument(path + ": one radius list per centerline");
    nlohmann::ordered_json lines = nlohmann::ordered_json::array(), radii = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < b.centerlines.size(); ++i) {
      nlohmann::ordered_json pts = nlohmann::ordered_json::array();
      for (const auto& p : b.centerlines[i]) pts.push_back({p.x(), p.y(), p.z()});
      lines.push_back(std::move(pts));
      radii.push_back(b.radius[i]);
    }
    nlohmann::ordered_json jb;
    jb["centerlines"] = std::move(lines);
    jb["radius"] = std::move(radii);
    braids.push_back(std::move(jb));
  }
  doc["braids"] = std::move(braids);
  writeJsonFile(path, doc);
}

}  // namespace hairdig
