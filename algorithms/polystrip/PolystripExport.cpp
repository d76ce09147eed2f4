#include "algorithms/polystrip/PolystripExport.h"

#include "io/AtomicFile.h"
#include "io/WriteCheck.h"

#include <nlohmann/json.hpp>

#include <cstdio>

namespace hairdig {

PolystripCategory polystripCategory(const Polystrip& s, const PolystripAtlasOptions& o) {
  auto bin = [](float v, const std::array<float, 2>& b) { return v < b[0] ? 0 : (v < b[1] ? 1 : 2); };
  return {bin(s.widthMm(), o.widthBinsMm), bin(s.lengthMm(), o.lengthBinsMm)};
}

TriangleMesh polystripMesh(const std::vector<Polystrip>& strips, const PolystripAtlasOptions& o) {
  TriangleMesh m;
  const float cell = 1.f / 3.f, pad = o.cellPadding, inner = cell - 2 * pad;
  for (const Polystrip& s : strips) {
    const PolystripCategory c = polystripCategory(s, o);
    const int base = int(m.vertices.size());
    const int rows = int(s.center.size());
    for (int i = 0; i < rows; ++i)
      for (int j = 0; j < 3; ++j) {
        m.vertices.push_back(s.vertex(std::size_t(i), j));
        m.normals.push_back(s.normal[std::size_t(i)]);
        const float u = float(j) / 2.f, v = rows > 1 ? float(i) / float(rows - 1) : 0.f;
        m.texcoords.emplace_back(c.width * cell + pad + u * inner, c.length * cell + pad + v * inner);
      }
    for (int i = 0; i + 1 < rows; ++i)
      for (int j = 0; j < 2; ++j) {
        const int a = base + 3 * i + j, b = a + 1, cc = a + 3, d = a + 4;
        m.faces.emplace_back(a, b, d);
        m.faces.emplace_back(a, d, cc);
      }
  }
  return m;
}

nlohmann::ordered_json polystripAtlasJson(const std::vector<Polystrip>& strips, const PolystripAtlasOptions& o) {
  nlohmann::ordered_json j;
  j["version"] = 1;
  j["units"] = "mm";
  j["atlas"] = {{"columns", 3},
                {"rows", 3},
                {"column", "width category"},
                {"row", "length category"},
                {"width_bins_mm", {o.widthBinsMm[0], o.widthBinsMm[1]}},
                {"length_bins_mm", {o.lengthBinsMm[0], o.lengthBinsMm[1]}}};
  nlohmann::ordered_json arr = nlohmann::ordered_json::array();
  std::size_t first = 0;
  for (std::size_t i = 0; i < strips.size(); ++i) {
    const Polystrip& s = strips[i];
    const PolystripCategory c = polystripCategory(s, o);
    const std::size_t tris = s.center.size() > 1 ? 4 * (s.center.size() - 1) : 0;
    arr.push_back({{"index", i},
                   {"width_mm", s.widthMm()},
                   {"length_mm", s.lengthMm()},
                   {"width_category", c.width},
                   {"length_category", c.length},
                   {"atlas_cell", {c.width, c.length}},
                   {"patch", s.patch},
                   {"strands", s.strands},
                   {"first_triangle", first},
                   {"triangles", tris}});
    first += tris;
  }
  j["triangles"] = first;
  j["strips"] = std::move(arr);
  return j;
}

void writePolystripObj(const std::string& path, const std::vector<Polystrip>& strips,
                       const PolystripAtlasOptions& o) {
  const TriangleMesh m = polystripMesh(strips, o);
  checkWritableCoordinates(path, m.vertices, 1.0, "vertex");
  checkWritableFinite(path, m.normals.empty() ? nullptr : m.normals[0].data(), m.normals.size(), 3, "normal");
  checkWritableFinite(path, m.texcoords.empty() ? nullptr : m.texcoords[0].data(), m.texcoords.size(), 2,
                      "texture coordinate");
  AtomicFile f(path, false);
  auto& out = f.stream();
  out << "# hairdig polystrips (thesis 6.3), units mm, y up; UVs in a 3x3 size-category atlas\n";
  char buf[128];
  for (std::size_t i = 0; i < m.vertices.size(); ++i) {
    std::snprintf(buf, sizeof buf, "v %.4f %.4f %.4f\n", m.vertices[i].x(), m.vertices[i].y(), m.vertices[i].z());
    out << buf;
  }
  for (const auto& t : m.texcoords) {
    std::snprintf(buf, sizeof buf, "vt %.5f %.5f\n", t.x(), t.y());
    out << buf;
  }
  for (const auto& n : m.normals) {
    std::snprintf(buf, sizeof buf, "vn %.4f %.4f %.4f\n", n.x(), n.y(), n.z());
    out << buf;
  }
  std::size_t face = 0;
  for (std::size_t s = 0; s < strips.size(); ++s) {
    out << "g strip_" << s << (strips[s].patch ? "_patch" : "") << "\n";
    const std::size_t tris = strips[s].center.size() > 1 ? 4 * (strips[s].center.size() - 1) : 0;
    for (std::size_t t = 0; t < tris; ++t, ++face) {
      const auto& F = m.faces[face];
      out << "f";
      for (int k = 0; k < 3; ++k) out << ' ' << F[k] + 1 << '/' << F[k] + 1 << '/' << F[k] + 1;
      out << '\n';
    }
  }
  f.commit();
}

}  // namespace hairdig
