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
#include <cstdint>
#include <filesystem>
#include <limits>
#include <unordered_set>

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

// Points spread over the faces whose centroid lies above minY, about `spacing` apart (a
// barycentric grid per face; deterministic).
std::vector<Eigen::Vector3f> surfacePoints(const TriangleMesh& mesh, float minY, float spacing) {
  std::vector<Eigen::Vector3f> out;
  for (const auto& f : mesh.faces) {
    const Eigen::Vector3f a = mesh.vertices[f[0]], b = mesh.vertices[f[1]], c = mesh.vertices[f[2]];
    if ((a.y() + b.y() + c.y()) / 3.f < minY) continue;
    const float longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    const int k = std::clamp(static_cast<int>(std::ceil(longest / spacing)), 1, 64);
    for (int i = 0; i < k; ++i)
      for (int j = 0; i + j < k; ++j) {
        const float u = (float(i) + 1.f / 3.f) / float(k), v = (float(j) + 1.f / 3.f) / float(k);
        out.push_back(a + u * (b - a) + v * (c - a));
      }
  }
  return out;
}

struct VoxelKey {
  std::int64_t operator()(const Eigen::Vector3f& p, float voxel) const {
    const auto q = [voxel](float x) { return static_cast<std::int64_t>(std::floor(x / voxel)) + (1 << 20); };
    return (q(p.x()) << 42) | (q(p.y()) << 21) | q(p.z());
  }
};

// Share of the points whose mirror image across the plane {p[axis] = centre} lands in (or next
// to) an occupied voxel.
float mirrorShare(const std::vector<Eigen::Vector3f>& pts, int axis, float centre, float voxel) {
  const VoxelKey key;
  std::unordered_set<std::int64_t> occupied;
  for (const auto& p : pts) occupied.insert(key(p, voxel));
  std::size_t hits = 0;
  for (const auto& p : pts) {
    Eigen::Vector3f m = p;
    m[axis] = 2.f * centre - p[axis];
    bool hit = false;
    for (int dx = -1; dx <= 1 && !hit; ++dx)
      for (int dy = -1; dy <= 1 && !hit; ++dy)
        for (int dz = -1; dz <= 1 && !hit; ++dz)
          hit = occupied.count(key(m + voxel * Eigen::Vector3f(float(dx), float(dy), float(dz)), voxel)) > 0;
    hits += hit;
  }
  return pts.empty() ? 0.f : float(hits) / float(pts.size());
}

}  // namespace

bool parseForward(const std::string& s, Forward& out) {
  if (s == "+z" || s == "z") out = Forward::PlusZ;
  else if (s == "-z") out = Forward::MinusZ;
  else if (s == "+x" || s == "x") out = Forward::PlusX;
  else if (s == "-x") out = Forward::MinusX;
  else if (s == "auto") out = Forward::Auto;
  else return false;
  return true;
}

const char* forwardName(Forward f) {
  switch (f) {
    case Forward::PlusZ: return "+z";
    case Forward::MinusZ: return "-z";
    case Forward::PlusX: return "+x";
    case Forward::MinusX: return "-x";
    case Forward::Auto: return "auto";
  }
  return "+z";
}

Forward findForward(const TriangleMesh& mesh, const std::string& what, const ForwardOptions& o) {
  if (mesh.empty()) throwInputError(what, "the head mesh has no faces");
  float top = -std::numeric_limits<float>::infinity();
  for (const auto& v : mesh.vertices) top = std::max(top, v.y());
  const std::vector<Eigen::Vector3f> pts = surfacePoints(mesh, top - o.headDepthMm, 0.5f * o.voxelMm);
  if (pts.size() < 100) throwInputError(what, "too few faces in the head region to find the face's axis (pass --forward)");
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();
  for (const auto& p : pts) centre += p;
  centre /= float(pts.size());
  // Left-right is the axis of the better mirror symmetry; forward is the other horizontal axis.
  const float sx = mirrorShare(pts, 0, centre.x(), o.voxelMm), sz = mirrorShare(pts, 2, centre.z(), o.voxelMm);
  const int axis = sx >= sz ? 2 : 0;
  // The nose is the extreme point of the front: in the profile along the axis (the extreme per
  // height band), it stands out from the profile profileReachMm above and below it, while the
  // back of the skull is a smooth dome.
  const int bands = static_cast<int>(std::ceil(o.headDepthMm / o.profileBandMm)) + 1;
  const int reach = std::max(1, static_cast<int>(std::lround(o.profileReachMm / o.profileBandMm)));
  const float none = -std::numeric_limits<float>::infinity();
  std::vector<float> front(std::size_t(bands), none), back(std::size_t(bands), none);
  for (const auto& p : pts) {
    const auto b = static_cast<std::size_t>(std::clamp(static_cast<int>((top - p.y()) / o.profileBandMm), 0, bands - 1));
    front[b] = std::max(front[b], p[axis]);
    back[b] = std::max(back[b], -p[axis]);
  }
  auto protrusion = [&](const std::vector<float>& ext) {
    float best = none;
    for (int b = reach; b + reach < bands; ++b) {
      const float around = std::max(ext[std::size_t(b - reach)], ext[std::size_t(b + reach)]);
      if (ext[std::size_t(b)] > none && around > none) best = std::max(best, ext[std::size_t(b)] - around);
    }
    return best;
  };
  const bool plus = protrusion(front) >= protrusion(back);
  if (axis == 2) return plus ? Forward::PlusZ : Forward::MinusZ;
  return plus ? Forward::PlusX : Forward::MinusX;
}

Forward convertHeadFrame(TriangleMesh& mesh, const HeadFrame& frame, const std::string& what) {
  const float s = static_cast<float>(millimetresPer(frame.units));
  auto up = [&](Eigen::Vector3f& p) {
    if (frame.up == UpAxis::Z) p = Eigen::Vector3f(p.x(), p.z(), -p.y());
  };
  for (auto& v : mesh.vertices) v *= s, up(v);
  for (auto& n : mesh.normals) up(n);
  const Forward f = frame.forward == Forward::Auto ? findForward(mesh, what) : frame.forward;
  // The rotation about y that turns f into +z.
  auto turn = [f](Eigen::Vector3f& p) {
    if (f == Forward::MinusZ) p = Eigen::Vector3f(-p.x(), p.y(), -p.z());
    else if (f == Forward::PlusX) p = Eigen::Vector3f(-p.z(), p.y(), p.x());
    else if (f == Forward::MinusX) p = Eigen::Vector3f(p.z(), p.y(), -p.x());
  };
  for (auto& v : mesh.vertices) turn(v);
  for (auto& n : mesh.normals) turn(n);
  return f;
}

HeadModel readHeadModel(const std::string& meshPath, const std::string& scalpMaskPath, const HeadFrame& frame,
                        Forward* forwardUsed) {
  HeadModel head;
  head.name = std::filesystem::path(meshPath).stem().string();
  head.mesh = readMesh(meshPath);
  const Forward f = convertHeadFrame(head.mesh, frame, meshPath);
  if (forwardUsed) *forwardUsed = f;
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
