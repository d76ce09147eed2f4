// The shared head loading (HeadArgs + HeadIO): heads in any frame (--head-units, --head-up,
// --forward, --forward auto) and the scalp derived when no mask is given.
#include "TestPaths.h"
#include "algorithms/capture/DerivedScalp.h"
#include "algorithms/common/MeshDistance.h"
#include "algorithms/pipeline/HeadArgs.h"
#include "algorithms/scene/DefaultHead.h"
#include "io/DataFile.h"
#include "io/HeadIO.h"
#include "io/MeshIO.h"
#include "io/StrandIO.h"
#include "model/Error.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <unistd.h>

namespace hairdig {
namespace {

namespace fs = std::filesystem;

const std::string kSintelHead = std::string(HAIRDIG_TEST_DATA_DIR) + "/heads/sintel_head.obj";
const std::string kSintelHair = std::string(HAIRDIG_TEST_DATA_DIR) + "/heads/sintel.data";

fs::path tempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("hairdig-headargs-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// hairdig's frame -> a file frame facing `f` (the inverse of convertHeadFrame's turn).
Eigen::Vector3f faceToward(const Eigen::Vector3f& p, Forward f) {
  switch (f) {
    case Forward::MinusZ: return {-p.x(), p.y(), -p.z()};
    case Forward::PlusX: return {p.z(), p.y(), -p.x()};
    case Forward::MinusX: return {-p.z(), p.y(), p.x()};
    default: return p;
  }
}

TriangleMesh turned(const TriangleMesh& m, Forward f, bool zUp, float unitsPerMm) {
  TriangleMesh out;
  out.faces = m.faces;
  for (const auto& v : m.vertices) {
    Eigen::Vector3f p = faceToward(v, f);
    if (zUp) p = Eigen::Vector3f(p.x(), -p.z(), p.y());   // y up -> z up
    out.vertices.push_back(p * unitsPerMm);
  }
  return out;
}

float maxVertexError(const TriangleMesh& a, const TriangleMesh& b) {
  EXPECT_EQ(a.vertices.size(), b.vertices.size());
  float e = 0;
  for (std::size_t i = 0; i < std::min(a.vertices.size(), b.vertices.size()); ++i)
    e = std::max(e, (a.vertices[i] - b.vertices[i]).norm());
  return e;
}

HeadArgs args(const std::string& mesh, const std::string& forward, const std::string& up = "y",
              const std::string& units = "mm") {
  HeadArgs a;
  a.mesh = mesh;
  a.forward = forward;
  a.up = up;
  a.units = units;
  return a;
}

// The default head turned to face +x (and the other axes), written and read back with --forward
// (and --forward auto) is the default head again within 1e-3 mm.
TEST(HeadArgs, ForwardRoundTripsARotatedDefaultHead) {
  const fs::path dir = tempDir("forward");
  const TriangleMesh& original = defaultHead().mesh;
  const std::pair<Forward, const char*> cases[] = {{Forward::PlusX, "+x"}, {Forward::MinusX, "-x"}, {Forward::MinusZ, "-z"},
                                                   {Forward::PlusZ, "+z"}};
  for (const auto& [f, name] : cases) {
    const std::string path = (dir / (std::string("head") + (name[0] == '+' ? "p" : "m") + name[1] + ".obj")).string();
    writeMesh(path, turned(original, f, false, 1.f));
    for (const std::string& forward : {std::string(name), std::string("auto")}) {
      const auto head = resolveHead(args(path, forward));
      EXPECT_LT(maxVertexError(head->mesh, original), 1e-3f) << name << " read with --forward " << forward;
      EXPECT_TRUE(head->hasScalp());   // derived (a hairline): the file had no mask
    }
  }
  // z up and metres at once: the file faces +x, z up, in metres.
  const std::string path = (dir / "zup_m.obj").string();
  writeMesh(path, turned(original, Forward::PlusX, true, 1e-3f));
  EXPECT_LT(maxVertexError(resolveHead(args(path, "+x", "z", "m"))->mesh, original), 1e-3f);
  EXPECT_LT(maxVertexError(resolveHead(args(path, "auto", "z", "m"))->mesh, original), 1e-3f);
  // The wrong --forward does not round-trip (the comparison can fail).
  EXPECT_GT(maxVertexError(resolveHead(args(path, "-x", "z", "m"))->mesh, original), 50.f);
  fs::remove_all(dir);
}

// Real artist-made busts (not centred, not normalised) in every orientation: auto finds the face.
TEST(HeadArgs, AutoForwardFindsTheFaceOfRealHeads) {
  for (const std::string& path : {kSintelHead, std::string(HAIRDIG_TEST_DATA_DIR) + "/heads/tressfx_ponytail_head_small.obj"}) {
    const TriangleMesh mesh = readMesh(path);
    for (Forward f : {Forward::PlusZ, Forward::PlusX, Forward::MinusX, Forward::MinusZ}) {
      EXPECT_EQ(findForward(turned(mesh, f, false, 1.f), path), f) << path << " facing " << forwardName(f);
      // The same in centimetres and z up: converted back to the file's own frame.
      TriangleMesh file = turned(mesh, f, true, 0.1f);
      EXPECT_EQ(convertHeadFrame(file, {LengthUnit::Centimetre, UpAxis::Z, Forward::Auto}, path), f);
      EXPECT_LT(maxVertexError(file, mesh), 1e-3f) << path << " facing " << forwardName(f);
    }
  }
}

TEST(HeadArgs, BadFrameOptionsAreInputErrorsNamingTheFile) {
  try {
    resolveHead(args(kSintelHead, "+y"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sintel_head.obj"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--forward"), std::string::npos) << e.what();
  }
  EXPECT_THROW(resolveHead(args(kSintelHead, "+z", "x")), InputError);
  EXPECT_THROW(resolveHead(args(kSintelHead, "+z", "y", "inch")), InputError);
}

// Sintel's head has no scalp mask: one derived from her strand roots covers the roots and not the
// face, is written where asked, and reads back as the same mask.
TEST(HeadArgs, DerivesAScalpFromStrandRootsAndWritesItOut) {
  const fs::path dir = tempDir("scalp");
  ImportOptions io;
  const Hairstyle hair = loadHairstyle(kSintelHair, io);   // .data: metres -> mm
  ASSERT_GT(hair.strandCount(), 200u);
  HeadEvidence ev;
  ev.strands = &hair;
  ev.scalpOut = scalpPathBeside((dir / "scan.ply").string());
  EXPECT_EQ(fs::path(ev.scalpOut).filename(), "scan.scalp.txt");
  const auto head = resolveHead(args(kSintelHead, "+z"), ev);
  ASSERT_TRUE(head->hasScalp());
  ASSERT_TRUE(fs::exists(ev.scalpOut));
  const HeadModel back = readHeadModel(kSintelHead, ev.scalpOut);
  EXPECT_EQ(back.scalpWeight, head->scalpWeight);
  // Every root has a scalp vertex within 15 mm; the nose tip (front-most vertex of the head
  // region) and the lowest vertices (the bust) are skin.
  std::size_t near = 0, roots = 0;
  for (std::size_t s = 0; s < hair.strandCount(); ++s) {
    if (hair.strandSize(s) < 2) continue;
    ++roots;
    float best = 1e9f;
    for (std::size_t v = 0; v < head->mesh.vertices.size(); ++v)
      if (head->isScalpVertex(int(v))) best = std::min(best, (head->mesh.vertices[v] - hair.strand(s).front()).norm());
    near += best < 15.f;
  }
  EXPECT_GT(double(near), 0.95 * double(roots));
  // Every root on the head (within 5 mm of it) lies within 5 mm of a scalp face (all three
  // vertices scalp), however coarse the mesh.
  TriangleMesh scalpFaces;
  scalpFaces.vertices = head->mesh.vertices;
  for (std::size_t f = 0; f < head->mesh.faces.size(); ++f)
    if (head->isScalpFace(int(f))) scalpFaces.faces.push_back(head->mesh.faces[f]);
  const MeshDistance toHead(head->mesh), toScalp(scalpFaces);
  std::size_t onHead = 0, onScalp = 0;
  for (std::size_t s = 0; s < hair.strandCount(); ++s) {
    if (hair.strandSize(s) < 2 || toHead.unsignedDistance(hair.strand(s).front()) > 5.f) continue;
    ++onHead;
    onScalp += toScalp.unsignedDistance(hair.strand(s).front()) <= 5.f;
  }
  EXPECT_GT(onHead, 200u);
  EXPECT_EQ(onScalp, onHead);
  float top = -1e9f, bottom = 1e9f;
  for (const auto& v : head->mesh.vertices) top = std::max(top, v.y()), bottom = std::min(bottom, v.y());
  int nose = -1;
  for (std::size_t v = 0; v < head->mesh.vertices.size(); ++v)
    if (head->mesh.vertices[v].y() > top - 180.f && (nose < 0 || head->mesh.vertices[v].z() > head->mesh.vertices[std::size_t(nose)].z()))
      nose = int(v);
  EXPECT_FALSE(head->isScalpVertex(nose));
  std::size_t scalp = 0, low = 0;
  for (std::size_t v = 0; v < head->mesh.vertices.size(); ++v) {
    scalp += head->isScalpVertex(int(v));
    low += head->isScalpVertex(int(v)) && head->mesh.vertices[v].y() < bottom + 100.f;
  }
  EXPECT_GT(scalp, 100u);
  EXPECT_EQ(low, 0u);
  // Without any evidence: the height hairline keeps the top and leaves the nose.
  const DerivedScalp line = scalpFromHairline(*head);
  int crown = 0;
  for (std::size_t v = 0; v < head->mesh.vertices.size(); ++v)
    if (head->mesh.vertices[v].y() > head->mesh.vertices[std::size_t(crown)].y()) crown = int(v);
  EXPECT_EQ(line.scalpWeight[std::size_t(crown)], 1.f);
  EXPECT_EQ(line.scalpWeight[std::size_t(nose)], 0.f);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hairdig
