#include "io/HeadIO.h"

#include "io/FileExtension.h"
#include "io/AtomicFile.h"
#include "io/ImageIO.h"
#include "io/MeshIO.h"
#include "model/Error.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>

namespace hairdig {

namespace {

std::vector<float> maskFromList(const std::string& path, std::size_t vertexCount) {
  std::vector<float> w(vertexCount, 0.f);
  const std::string text = readWholeFile(path);
  auto mark = [&](long long idx, long long line) {
    if (idx < 0 || idx >= static_cast<long long>(vertexCount))
      throwInputError(path, "vertex index " + std::to_string(idx) + " is out of range (the mesh has " +
                                std::to_string(vertexCount) + " vertices)", -1, line);
    w[static_cast<std::size_t>(idx)] = 1.f;
  };
  if (lowercaseExtension(path) == ".json") {
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
      throwInputError(path, std::string("invalid JSON: ") + e.what(), static_cast<long long>(e.byte));
    }
    if (!j.is_object() || !j.contains("scalp_vertices") || !j["scalp_vertices"].is_array())
      throwInputError(path, "expected an object with an array \"scalp_vertices\"");
    for (const auto& v : j["scalp_vertices"]) {
      if (!v.is_number_integer()) throwInputError(path, "scalp_vertices must hold integer vertex indices");
      mark(v.get<long long>(), -1);
    }
    return w;
  }
  std::size_t pos = 0;
  long long line = 0;
  while (pos < text.size()) {
    std::size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) nl = text.size();
    std::string_view ln(text.data() + pos, nl - pos);
    pos = nl + 1;
    ++line;
    if (const auto hash = ln.find('#'); hash != std::string_view::npos) ln = ln.substr(0, hash);
    while (!ln.empty() && std::isspace(static_cast<unsigned char>(ln.front()))) ln.remove_prefix(1);
    while (!ln.empty() && std::isspace(static_cast<unsigned char>(ln.back()))) ln.remove_suffix(1);
    if (ln.empty()) continue;
    long long idx = 0;
    const auto r = std::from_chars(ln.data(), ln.data() + ln.size(), idx);
    if (r.ec != std::errc() || r.ptr != ln.data() + ln.size())
      throwInputError(path, "\"" + std::string(ln) + "\" is not a vertex index", -1, line);
    mark(idx, line);
  }
  return w;
}

std::vector<float> maskFromTexture(const std::string& path, const std::string& meshPath, const TriangleMesh& mesh) {
  if (mesh.texcoords.size() != mesh.vertices.size())
    throwInputError(meshPath, "has no texture coordinates, so the texture scalp mask " + path + " cannot be applied");
  const Photo img = readPhoto(path);
  std::vector<float> w(mesh.vertices.size());
  auto grey = [&](int x, int y) {
    const std::uint8_t* p = img.row(y) + static_cast<std::size_t>(x) * img.channels;
    return (0.299f * p[0] + 0.587f * p[1] + 0.114f * p[2]) / 255.f;
  };
  for (std::size_t i = 0; i < w.size(); ++i) {
    const float u = std::clamp(mesh.texcoords[i].x(), 0.f, 1.f), v = std::clamp(mesh.texcoords[i].y(), 0.f, 1.f);
    const float fx = u * float(img.width - 1), fy = (1.f - v) * float(img.height - 1);
    const int x0 = static_cast<int>(std::floor(fx)), y0 = static_cast<int>(std::floor(fy));
    const int x1 = std::min(x0 + 1, img.width - 1), y1 = std::min(y0 + 1, img.height - 1);
    const float ax = fx - float(x0), ay = fy - float(y0);
    const float top = (1 - ax) * grey(x0, y0) + ax * grey(x1, y0);
    const float bottom = (1 - ax) * grey(x0, y1) + ax * grey(x1, y1);
    w[i] = std::clamp((1 - ay) * top + ay * bottom, 0.f, 1.f);
  }
  return w;
}

}  // namespace

HeadModel readHeadModel(const std::string& meshPath, const std::string& scalpMaskPath) {
  HeadModel head;
  head.name = std::filesystem::path(meshPath).stem().string();
  head.mesh = readMesh(meshPath);
  if (!scalpMaskPath.empty()) {
    const std::string ext = lowercaseExtension(scalpMaskPath);
    if (ext == ".txt" || ext == ".json")
      head.scalpWeight = maskFromList(scalpMaskPath, head.mesh.vertices.size());
    else if (ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".bmp" || ext == ".tif" || ext == ".tiff")
      head.scalpWeight = maskFromTexture(scalpMaskPath, meshPath, head.mesh);
    else
      throwInputError(scalpMaskPath, "unknown scalp mask format \"" + ext + "\" (.txt, .json or an image)");
  }
  head.checkInvariants();
  return head;
}

void writeScalpVertexList(const std::string& path, const HeadModel& head) {
  std::vector<int> idx;
  for (std::size_t v = 0; v < head.scalpWeight.size(); ++v)
    if (head.scalpWeight[v] >= 0.5f) idx.push_back(static_cast<int>(v));
  std::string out;
  if (lowercaseExtension(path) == ".json") {
    out = nlohmann::json{{"scalp_vertices", idx}}.dump() + "\n";
  } else {
    out = "# scalp vertices of " + head.name + ", one 0-based index per line\n";
    for (int v : idx) out += std::to_string(v) + "\n";
  }
  writeFileAtomically(path, out);
}

}  // namespace hairdig
