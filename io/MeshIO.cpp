#include "io/MeshIO.h"

#include "io/FileExtension.h"
#include "io/WriteCheck.h"
#include "model/Error.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <stdexcept>
#include <unistd.h>

namespace hairdig {

namespace {

using OMesh = OpenMesh::TriMesh_ArrayKernelT<>;

// OpenMesh reports problems on its own streams; we turn failures into exceptions instead, so the
// streams are muted while it works (one OpenMesh call at a time, as its streams are global).
class QuietOpenMesh {
 public:
  QuietOpenMesh() : lock_(mutex()) {
    for (auto* s : {&omerr(), &omout(), &omlog()}) {
      was_.push_back(s->is_enabled());
      s->disable();
    }
  }
  ~QuietOpenMesh() {
    auto it = was_.begin();
    for (auto* s : {&omerr(), &omout(), &omlog()})
      if (*it++) s->enable();
  }

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  std::lock_guard<std::mutex> lock_;
  std::vector<bool> was_;
};

}  // namespace

std::vector<std::string> meshExtensions() { return {".obj", ".ply", ".off", ".stl"}; }

bool isMeshFormat(const std::string& path) {
  const auto v = meshExtensions();
  return std::find(v.begin(), v.end(), lowercaseExtension(path)) != v.end();
}

TriangleMesh readMesh(const std::string& path) {
  if (!isMeshFormat(path))
    throwInputError(path, "unknown mesh format \"" + lowercaseExtension(path) + "\" (readable: .obj, .ply, .off, .stl)");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throwInputError(path, "cannot open file (no such file)");
  if (!std::ifstream(path, std::ios::binary)) throwInputError(path, "cannot open file");
  if (std::filesystem::file_size(path, ec) == 0) throwInputError(path, "file is empty");

  OMesh m;
  m.request_vertex_normals();
  m.request_vertex_texcoords2D();
  OpenMesh::IO::Options opt = OpenMesh::IO::Options::VertexNormal | OpenMesh::IO::Options::VertexTexCoord;
  bool ok = false;
  {
    QuietOpenMesh quiet;
    try {
      ok = OpenMesh::IO::read_mesh(m, path, opt);
    } catch (const std::exception& e) {
      throwInputError(path, std::string("cannot read mesh: ") + e.what());
    }
  }
  if (!ok) throwInputError(path, "cannot read mesh (malformed file or unsupported variant)");
  if (m.n_faces() == 0) throwInputError(path, "mesh has no faces");

  TriangleMesh out;
  out.vertices.reserve(m.n_vertices());
  for (const auto vh : m.vertices()) {
    const auto& p = m.point(vh);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      throwInputError(path, "vertex " + std::to_string(vh.idx()) + " has a non-finite coordinate");
    out.vertices.emplace_back(p[0], p[1], p[2]);
  }
  out.faces.reserve(m.n_faces());
  for (const auto fh : m.faces()) {
    std::vector<int> idx;
    for (const auto vh : m.fv_range(fh)) idx.push_back(vh.idx());
    for (std::size_t k = 1; k + 1 < idx.size(); ++k) out.faces.emplace_back(idx[0], idx[k], idx[k + 1]);
  }
  if (opt.check(OpenMesh::IO::Options::VertexNormal)) {
    out.normals.reserve(m.n_vertices());
    bool finite = true;
    for (const auto vh : m.vertices()) {
      const auto& n = m.normal(vh);
      finite = finite && std::isfinite(n[0]) && std::isfinite(n[1]) && std::isfinite(n[2]);
      out.normals.emplace_back(n[0], n[1], n[2]);
    }
    if (!finite) out.computeVertexNormals();
  }
  if (opt.check(OpenMesh::IO::Options::VertexTexCoord)) {
    out.texcoords.reserve(m.n_vertices());
    for (const auto vh : m.vertices()) {
      const auto& t = m.texcoord2D(vh);
      if (!std::isfinite(t[0]) || !std::isfinite(t[1]))
        throwInputError(path, "vertex " + std::to_string(vh.idx()) + " has a non-finite texture coordinate");
      out.texcoords.emplace_back(t[0], t[1]);
    }
  }
  out.checkInvariants();
  return out;
}

void writeMesh(const std::string& path, const TriangleMesh& mesh) {
  const std::string ext = lowercaseExtension(path);
  if (!isMeshFormat(path))
    throwInputError(path, "unknown mesh format \"" + ext + "\" (writable: .obj, .ply, .off, .stl)");
  mesh.checkInvariants();
  if (!mesh.texcoords.empty() && mesh.texcoords.size() != mesh.vertices.size())
    throw std::logic_error("writeMesh: texcoords size differs from the vertex count");
  checkWritableCoordinates(path, mesh.vertices, 1.0, "vertex");
  checkWritableFinite(path, mesh.normals.empty() ? nullptr : mesh.normals[0].data(), mesh.normals.size(), 3, "normal");
  checkWritableFinite(path, mesh.texcoords.empty() ? nullptr : mesh.texcoords[0].data(), mesh.texcoords.size(), 2,
                      "texture coordinate");

  OMesh m;
  using Opt = OpenMesh::IO::Options;
  Opt opt = Opt::Default;
  const bool normals = !mesh.normals.empty() && ext != ".stl";
  const bool texcoords = !mesh.texcoords.empty() && ext != ".stl";
  if (normals) {
    m.request_vertex_normals();
    opt += Opt::VertexNormal;
  }
  if (texcoords) {
    m.request_vertex_texcoords2D();
    opt += Opt::VertexTexCoord;
  }
  if (ext == ".ply" || ext == ".stl") opt += Opt::Binary;
  auto addVertex = [&](std::size_t i) {
    const auto& p = mesh.vertices[i];
    const auto h = m.add_vertex(OMesh::Point(p.x(), p.y(), p.z()));
    if (normals) m.set_normal(h, OMesh::Normal(mesh.normals[i].x(), mesh.normals[i].y(), mesh.normals[i].z()));
    if (texcoords) m.set_texcoord2D(h, OMesh::TexCoord2D(mesh.texcoords[i].x(), mesh.texcoords[i].y()));
    return h;
  };
  std::vector<OMesh::VertexHandle> vh;
  vh.reserve(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) vh.push_back(addVertex(i));

  const std::string tmp = path + ".tmp-" + std::to_string(::getpid()) + ext;
  bool ok = false;
  {
    QuietOpenMesh quiet;
    for (const auto& f : mesh.faces) {
      // A face OpenMesh's half-edge structure rejects (non-manifold) gets its own vertex copies.
      if (!m.add_face(vh[f[0]], vh[f[1]], vh[f[2]]).is_valid())
        m.add_face(addVertex(std::size_t(f[0])), addVertex(std::size_t(f[1])), addVertex(std::size_t(f[2])));
    }
    ok = OpenMesh::IO::write_mesh(m, tmp, opt, 9);
  }
  std::error_code ec;
  if (!ok) {
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error(path + ": cannot write mesh");
  }
  if (m.n_faces() != mesh.faces.size()) {
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error(path + ": " + std::to_string(mesh.faces.size() - m.n_faces()) +
                             " faces cannot be written through OpenMesh");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error(path + ": cannot move the written mesh into place");
  }
}

}  // namespace hairdig
