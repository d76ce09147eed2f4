#include "io/json/StrokesJson.h"

#include "io/AtomicFile.h"
#include "io/json/JsonSchema.h"
#include "model/Error.h"

#include <cmath>
#include <stdexcept>

namespace hairdig {

namespace {
constexpr const char* kFormat = "hairdig-strokes";
constexpr int kVersion = 1;
constexpr long long kMaxImageSize = 1 << 16;
}  // namespace

nlohmann::ordered_json strokesToJson(const std::vector<Stroke2D>& strokes) {
  nlohmann::ordered_json arr = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < strokes.size(); ++i) {
    const Stroke2D& s = strokes[i];
    if (s.points.empty()) throw std::invalid_argument("stroke " + std::to_string(i) + " has no points");
    if (s.photoIndex < 0) throw std::invalid_argument("stroke " + std::to_string(i) + " has a negative photo index");
    nlohmann::ordered_json pts = nlohmann::ordered_json::array();
    for (const auto& p : s.points) {
      if (!p.allFinite()) throw std::invalid_argument("stroke " + std::to_string(i) + " has a non-finite point");
      pts.push_back({p.x(), p.y()});
    }
    nlohmann::ordered_json o;
    o["kind"] = strokeKindName(s.kind);
    o["photo"] = s.photoIndex;
    o["points"] = std::move(pts);
    arr.push_back(std::move(o));
  }
  return arr;
}

std::vector<Stroke2D> strokesFromJson(const JsonCursor& array) {
  std::vector<Stroke2D> out;
  const std::size_t n = array.size();
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const JsonCursor s = array[i];
    s.allowOnly({"kind", "photo", "points"});
    Stroke2D stroke;
    const JsonCursor kind = s["kind"];
    if (!parseStrokeKind(kind.string(), stroke.kind))
      kind.fail("unknown stroke kind \"" + kind.string() + "\" (expected guide, example or cut)");
    if (s.has("photo")) stroke.photoIndex = int(s["photo"].integer(0, 1 << 20));
    const JsonCursor pts = s["points"];
    const std::size_t m = pts.size();
    if (m == 0) pts.fail("a stroke needs at least one point");
    stroke.points.reserve(m);
    for (std::size_t j = 0; j < m; ++j) {
      const JsonCursor p = pts[j];
      p.requireSize(2);
      const double x = p[0].number(), y = p[1].number();
      if (std::abs(x) > 1e9 || std::abs(y) > 1e9) p.fail("coordinate out of range");
      stroke.points.emplace_back(float(x), float(y));
    }
    out.push_back(std::move(stroke));
  }
  return out;
}

StrokesDocument readStrokesDocument(const std::string& path) { return parseStrokesDocument(readWholeFile(path), path); }

StrokesDocument parseStrokesDocument(const std::string& text, const std::string& path) {
  const nlohmann::json doc = parseJsonText(text, path);
  const JsonCursor root(doc, path);
  root.allowOnly({"format", "version", "image_width", "image_height", "strokes"});
  root.requireFormat(kFormat, kVersion);
  StrokesDocument out;
  if (root.has("image_width") != root.has("image_height"))
    throw InputError(path + ": image_width and image_height must be given together");
  if (root.has("image_width")) {
    out.imageWidth = int(root["image_width"].integer(1, kMaxImageSize));
    out.imageHeight = int(root["image_height"].integer(1, kMaxImageSize));
  }
  out.strokes = strokesFromJson(root["strokes"]);
  return out;
}

std::vector<Stroke2D> readStrokesJson(const std::string& path) { return readStrokesDocument(path).strokes; }

void writeStrokesJson(const std::string& path, const std::vector<Stroke2D>& strokes, std::optional<int> imageWidth,
                      std::optional<int> imageHeight) {
  if (imageWidth.has_value() != imageHeight.has_value())
    throw std::invalid_argument(path + ": image width and height must be given together");
  if (imageWidth && (*imageWidth < 1 || *imageWidth > kMaxImageSize || *imageHeight < 1 || *imageHeight > kMaxImageSize))
    throw std::invalid_argument(path + ": image size out of range");
  nlohmann::ordered_json doc;
  doc["format"] = kFormat;
  doc["version"] = kVersion;
  if (imageWidth) {
    doc["image_width"] = *imageWidth;
    doc["image_height"] = *imageHeight;
  }
  try {
    doc["strokes"] = strokesToJson(strokes);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(path + ": " + e.what());
  }
  writeJsonFile(path, doc);
}

}  // namespace hairdig
