#include "io/MeshIO.h"

#include "IoTestUtil.h"
#include "model/Error.h"

#include <algorithm>
#include <set>

using namespace hairdig;
using namespace hairdig::test;

namespace {

TriangleMesh tetra() {
  TriangleMesh m;
  m.vertices = {{0.1f, 0.2f, 0.3f}, {10.5f, 0, 0}, {0, 10.25f, 0}, {0, 0, 10.125f}};
  m.faces = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return m;
}

// Faces as sets of corner positions (independent of vertex order and duplication).
std::multiset<std::vector<float>> cornerSet(const TriangleMesh& m) {
  std::multiset<std::vector<float>> s;
  for (const auto& f : m.faces) {
    std::vector<std::vector<float>> c;
    for (int k = 0; k < 3; ++k) c.push_back({m.vertices[f[k]].x(), m.vertices[f[k]].y(), m.vertices[f[k]].z()});
    std::rotate(c.begin(), std::min_element(c.begin(), c.end()), c.end());  // keeps orientation
    std::vector<float> flat;
    for (const auto& v : c) flat.insert(flat.end(), v.begin(), v.end());
    s.insert(flat);
  }
  return s;
}

std::string messageOf(const std::string& path) {
  try {
    readMesh(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(MeshIO, RoundTripEveryFormat) {
  const auto dir = tempDir();
  const TriangleMesh m = tetra();
  for (const char* ext : {".obj", ".ply", ".off", ".stl"}) {
    const std::string p = (dir / (std::string("t") + ext)).string();
    writeMesh(p, m);
    const TriangleMesh r = readMesh(p);
    EXPECT_EQ(r.faces.size(), 4u) << ext;
    EXPECT_EQ(cornerSet(r), cornerSet(m)) << ext;
    EXPECT_NEAR(r.volume(), m.volume(), 1e-4f) << ext;
    EXPECT_GT(r.volume(), 0.f) << ext;
  }
  EXPECT_TRUE(noTemporaries(dir));
}

TEST(MeshIO, NormalsAndTexcoordsAreCarried) {
  const auto dir = tempDir();
  TriangleMesh m = tetra();
  m.computeVertexNormals();
  m.texcoords = {{0, 0}, {1, 0}, {0, 1}, {0.5f, 0.25f}};
  for (const char* ext : {".obj", ".ply", ".off"}) {
    const std::string p = (dir / (std::string("t") + ext)).string();
    writeMesh(p, m);
    const TriangleMesh r = readMesh(p);
    ASSERT_EQ(r.vertices.size(), 4u) << ext;
    ASSERT_EQ(r.normals.size(), 4u) << ext;
    ASSERT_EQ(r.texcoords.size(), 4u) << ext;
    for (std::size_t i = 0; i < 4; ++i) {
      EXPECT_EQ(r.vertices[i], m.vertices[i]) << ext;
      EXPECT_TRUE(r.normals[i].isApprox(m.normals[i], 1e-5f)) << ext;
      EXPECT_TRUE(r.texcoords[i].isApprox(m.texcoords[i], 1e-6f)) << ext;
    }
  }
}

TEST(MeshIO, PolygonsAreTriangulated) {
  const auto dir = tempDir();
  writeBytes(dir / "q.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\nf 1 2 3 4\nf 2 5 6 3\n");
  const TriangleMesh r = readMesh((dir / "q.obj").string());
  EXPECT_EQ(r.faces.size(), 4u);
  EXPECT_NEAR(r.area(), 2.f, 1e-6f);
}

TEST(MeshIO, BadFilesAreInputErrorsNamingTheFile) {
  const auto dir = tempDir();
  const std::string missing = (dir / "none.obj").string();
  EXPECT_EQ(messageOf(missing).rfind(missing + ": ", 0), 0u);
  writeBytes(dir / "verts.obj", "v 0 0 0\nv 1 0 0\n");
  EXPECT_NE(messageOf((dir / "verts.obj").string()).find("no faces"), std::string::npos);
  writeBytes(dir / "nan.obj", "v 0 0 0\nv 1 0 0\nv 0 nan 0\nf 1 2 3\n");
  EXPECT_THROW(readMesh((dir / "nan.obj").string()), InputError);
  writeBytes(dir / "junk.ply", "this is not a ply file\n\x01\x02");
  EXPECT_EQ(messageOf((dir / "junk.ply").string()).rfind((dir / "junk.ply").string() + ": ", 0), 0u);
  writeBytes(dir / "trunc.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n");
  EXPECT_THROW(readMesh((dir / "trunc.off").string()), InputError);
  writeBytes(dir / "empty.stl", "");
  EXPECT_THROW(readMesh((dir / "empty.stl").string()), InputError);
  EXPECT_THROW(readMesh((dir / "x.abc").string()), InputError);
  EXPECT_THROW(writeMesh((dir / "x.abc").string(), tetra()), InputError);
}
