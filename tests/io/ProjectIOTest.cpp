#include "io/ProjectIO.h"
#include "io/json/JsonSchema.h"
#include "model/Error.h"

#include "IoTestUtil.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <random>

using namespace hairdig;
using hairdig::test::bitwiseEqual;
using hairdig::test::tempDir;
namespace fs = std::filesystem;

namespace {

// Removes a test's temporary folder when the test ends.
struct RemoveAll {
  std::filesystem::path dir;
  ~RemoveAll() {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
};

// A closed octahedron with normals and texcoords (manifold, so OpenMesh keeps it as is).
TriangleMesh octahedron(float r) {
  TriangleMesh m;
  m.vertices = {{r, 0, 0}, {-r, 0, 0}, {0, r, 0}, {0, -r, 0}, {0, 0, r}, {0, 0, -r}};
  m.faces = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  m.computeVertexNormals();
  for (const auto& v : m.vertices) m.texcoords.emplace_back(0.5f + v.x() / (3 * r), 0.5f + v.y() / (3 * r));
  return m;
}

template <typename T>
std::shared_ptr<const Grid3<T>> grid(T a, T b) {
  auto g = std::make_shared<Grid3<T>>(3, 4, 5, Eigen::Vector3f(-1.5f, 2.25f, 0.1f), 0.7f, a);
  for (std::size_t i = 0; i < g->size(); i += 3) g->data()[i] = b;
  return g;
}

Layer layer(const std::string& name, LayerData data, LayerRole role = LayerRole::Input) {
  Layer l;
  l.name = name;
  l.data = std::move(data);
  l.role = role;
  return l;
}

// One layer of every kind, with every optional attribute set, plus strokes and a pipeline.
Document fullDocument() {
  Document doc;
  doc.title = "round trip \xc3\xa9";
  doc.insertLayer(layer("style", std::make_shared<const Hairstyle>(test::makeStyle(30, true, true))));
  PointCloud cloud;
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1, 1);
  for (int i = 0; i < 50; ++i) {
    cloud.positions.emplace_back(100 * u(rng), 100 * u(rng), 100 * u(rng));
    cloud.normals.push_back(Eigen::Vector3f(u(rng), u(rng), u(rng)).normalized());
    cloud.orientations.push_back(Eigen::Vector3f(u(rng), u(rng), u(rng)).normalized());
    cloud.colors.emplace_back(std::abs(u(rng)), 0.123456f, 1.f / 3.f);
    cloud.confidence.push_back(std::abs(u(rng)) * 7);
    cloud.labels.push_back(i % 5 - 2);
  }
  doc.insertLayer(layer("scan", std::make_shared<const PointCloud>(cloud)));
  HeadModel head;
  head.name = "octa head";
  head.mesh = octahedron(90.f);
  head.scalpWeight = {0.f, 0.25f, 1.f, 0.f, 0.5f, 0.75f};
  head.transform.scale = 1.05f;
  head.transform.rotation = Eigen::Quaternionf(Eigen::AngleAxisf(0.3f, Eigen::Vector3f(0, 1, 0)));
  head.transform.translation = Eigen::Vector3f(1.5f, -2.f, 3.25f);
  doc.insertLayer(layer("head", std::make_shared<const HeadModel>(head)));
  Photo front = Photo::blank(7, 5, 3);
  for (std::size_t i = 0; i < front.pixels.size(); ++i) front.pixels[i] = std::uint8_t(i * 37);
  front.path = "/captures/front.png";
  auto photo = std::make_shared<CameraPhoto>(std::move(front));
  photo->camera = Camera::lookAt(Eigen::Vector3d(10, 20, 600), Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 1, 0),
                                 30, 7, 5);
  doc.insertLayer(layer("photo", std::shared_ptr<const CameraPhoto>(photo)));
  auto grey = std::make_shared<CameraPhoto>(Photo::blank(4, 3, 1, 200));
  doc.insertLayer(layer("mask", std::shared_ptr<const CameraPhoto>(grey)));
  doc.insertLayer(layer("mesh", std::make_shared<const TriangleMesh>(octahedron(12.5f)), LayerRole::Result));
  doc.insertLayer(layer("flow", grid<Eigen::Vector3f>(Eigen::Vector3f(0, 1, 0), Eigen::Vector3f(0.6f, 0, -0.8f)),
                        LayerRole::Intermediate));
  doc.insertLayer(layer("occupancy", grid<float>(0.f, 0.75f)));
  doc.insertLayer(layer("labels", grid<std::int32_t>(-1, 42)));
  // Non-default display settings and source path on one layer.
  LayerDisplay d;
  d.visible = false;
  d.opacity = 0.35f;
  d.colorMode = "solid";
  d.solidColor = Eigen::Vector3f(0.1f, 0.2f, 0.3f);
  doc.setLayerDisplay(doc.layers()[0].id, d);
  Stroke2D s;
  s.kind = StrokeKind::Cut;
  s.photoIndex = 1;
  s.points = {Eigen::Vector2f(1.25f, 2.5f), Eigen::Vector2f(3.f, 4.75f)};
  doc.setStrokes({s});
  doc.setPipeline({{"synth", {"hairstyle", "--preset", "wavy"}}, {"capture", {"--cloud", "scan.ply"}}});
  return doc;
}

void expectSameLayerData(const Layer& a, const Layer& b) {
  ASSERT_EQ(a.kind(), b.kind()) << a.name;
  switch (a.kind()) {
    case LayerKind::Hairstyle: test::expectSameStyle(*a.get<Hairstyle>(), *b.get<Hairstyle>()); break;
    case LayerKind::PointCloud: {
      const auto &x = *a.get<PointCloud>(), &y = *b.get<PointCloud>();
      EXPECT_TRUE(bitwiseEqual(x.positions, y.positions));
      EXPECT_TRUE(bitwiseEqual(x.normals, y.normals));
      EXPECT_TRUE(bitwiseEqual(x.orientations, y.orientations));
      EXPECT_TRUE(bitwiseEqual(x.colors, y.colors));
      EXPECT_TRUE(bitwiseEqual(x.confidence, y.confidence));
      EXPECT_EQ(x.labels, y.labels);
      break;
    }
    case LayerKind::Head: {
      const auto &x = *a.get<HeadModel>(), &y = *b.get<HeadModel>();
      EXPECT_EQ(x.name, y.name);
      EXPECT_EQ(x.mesh.vertices, y.mesh.vertices);
      EXPECT_EQ(x.mesh.faces, y.mesh.faces);
      EXPECT_EQ(x.mesh.normals, y.mesh.normals);
      EXPECT_EQ(x.mesh.texcoords, y.mesh.texcoords);
      EXPECT_EQ(x.scalpWeight, y.scalpWeight);
      EXPECT_EQ(x.transform.scale, y.transform.scale);
      EXPECT_EQ(x.transform.rotation.coeffs(), y.transform.rotation.coeffs());
      EXPECT_EQ(x.transform.translation, y.transform.translation);
      break;
    }
    case LayerKind::Photo: {
      const auto &x = *a.get<CameraPhoto>(), &y = *b.get<CameraPhoto>();
      EXPECT_EQ(x.photo().width, y.photo().width);
      EXPECT_EQ(x.photo().height, y.photo().height);
      EXPECT_EQ(x.photo().channels, y.photo().channels);
      EXPECT_EQ(x.photo().pixels, y.photo().pixels);
      EXPECT_EQ(x.photo().path, y.photo().path);
      ASSERT_EQ(x.camera.has_value(), y.camera.has_value());
      if (x.camera) {
        EXPECT_EQ(x.camera->R, y.camera->R);
        EXPECT_EQ(x.camera->t, y.camera->t);
        EXPECT_EQ(x.camera->fx, y.camera->fx);
        EXPECT_EQ(x.camera->cy, y.camera->cy);
        EXPECT_EQ(x.camera->width, y.camera->width);
      }
      break;
    }
    case LayerKind::Mesh: {
      const auto &x = *a.get<TriangleMesh>(), &y = *b.get<TriangleMesh>();
      EXPECT_EQ(x.vertices, y.vertices);
      EXPECT_EQ(x.faces, y.faces);
      EXPECT_EQ(x.normals, y.normals);
      EXPECT_EQ(x.texcoords, y.texcoords);
      break;
    }
    case LayerKind::VectorField: {
      const auto &x = *a.get<VectorGrid>(), &y = *b.get<VectorGrid>();
      EXPECT_EQ(x.nx(), y.nx());
      EXPECT_EQ(x.nz(), y.nz());
      EXPECT_EQ(x.origin(), y.origin());
      EXPECT_EQ(x.voxelSize(), y.voxelSize());
      EXPECT_EQ(x.data(), y.data());
      break;
    }
    case LayerKind::ScalarField: {
      const auto &x = *a.get<ScalarGrid>(), &y = *b.get<ScalarGrid>();
      EXPECT_EQ(x.ny(), y.ny());
      EXPECT_EQ(x.origin(), y.origin());
      EXPECT_EQ(x.data(), y.data());
      break;
    }
    case LayerKind::LabelField: {
      const auto &x = *a.get<LabelGrid>(), &y = *b.get<LabelGrid>();
      EXPECT_EQ(x.nx(), y.nx());
      EXPECT_EQ(x.voxelSize(), y.voxelSize());
      EXPECT_EQ(x.data(), y.data());
      break;
    }
  }
}

void expectSameDocument(const Document& a, const Document& b) {
  EXPECT_EQ(a.title, b.title);
  ASSERT_EQ(a.layers().size(), b.layers().size());
  for (std::size_t i = 0; i < a.layers().size(); ++i) {
    const Layer &x = a.layers()[i], &y = b.layers()[i];
    EXPECT_EQ(x.id, y.id);
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.role, y.role);
    EXPECT_EQ(x.sourcePath, y.sourcePath);
    EXPECT_EQ(x.display.visible, y.display.visible);
    EXPECT_EQ(x.display.opacity, y.display.opacity);
    EXPECT_EQ(x.display.colorMode, y.display.colorMode);
    EXPECT_EQ(x.display.solidColor, y.display.solidColor);
    expectSameLayerData(x, y);
  }
  ASSERT_EQ(a.strokes().size(), b.strokes().size());
  for (std::size_t i = 0; i < a.strokes().size(); ++i) {
    EXPECT_EQ(a.strokes()[i].points, b.strokes()[i].points);
    EXPECT_EQ(a.strokes()[i].kind, b.strokes()[i].kind);
    EXPECT_EQ(a.strokes()[i].photoIndex, b.strokes()[i].photoIndex);
  }
  ASSERT_EQ(a.pipeline().size(), b.pipeline().size());
  for (std::size_t i = 0; i < a.pipeline().size(); ++i) {
    EXPECT_EQ(a.pipeline()[i].command, b.pipeline()[i].command);
    EXPECT_EQ(a.pipeline()[i].args, b.pipeline()[i].args);
  }
}

std::string loadError(const std::string& path, Document& doc) {
  try {
    loadProject(path, doc);
  } catch (const InputError& e) {
    return e.what();
  }
  return "<no error>";
}

// Replaces the first occurrence of `from` in a file.
void editFile(const std::string& path, const std::string& from, const std::string& to) {
  std::string s = test::readBytes(path);
  const auto at = s.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  s.replace(at, from.size(), to);
  test::writeBytes(path, s);
}

}  // namespace

TEST(ProjectIO, RoundTripsEveryLayerKindExactly) {
  const auto dir = tempDir();
  const RemoveAll cleanup{dir};
  const std::string path = (dir / "scene.hairdig").string();
  Document doc = fullDocument();
  Layer withSource = doc.takeLayer(doc.layers()[1].id);
  withSource.sourcePath = "/data/scan.ply";
  doc.insertLayer(std::move(withSource), 1);
  ASSERT_EQ(doc.layers().size(), 9u);
  saveProject(path, doc);
  EXPECT_TRUE(fs::is_directory(dir / "scene.hairdig.d"));
  EXPECT_TRUE(fs::exists(dir / "scene.hairdig.d" / "layer-1.hair"));
  EXPECT_TRUE(fs::exists(dir / "scene.hairdig.d" / "layer-3.scalp"));
  EXPECT_TRUE(fs::exists(dir / "scene.hairdig.d" / "layer-4.camera.json"));
  EXPECT_FALSE(fs::exists(dir / "scene.hairdig.d" / "layer-5.camera.json"));   // the mask has no camera

  Document loaded;
  loaded.title = "something else";
  loaded.insertLayer(layer("old", std::make_shared<const Hairstyle>()));
  int resets = 0;
  loaded.addObserver([&](const DocumentChange& c) { resets += c.kind == ChangeKind::Reset; });
  loadProject(path, loaded);
  EXPECT_EQ(resets, 1);
  expectSameDocument(doc, loaded);
  // Ids are kept, so new layers do not collide with them.
  const LayerId next = loaded.insertLayer(layer("new", std::make_shared<const Hairstyle>()));
  EXPECT_GT(next, doc.layers().back().id);

  // The JSON has the documented shape.
  const nlohmann::json j = readJsonFile(path);
  EXPECT_EQ(j["format"], "hairdig-project");
  EXPECT_EQ(j["version"], 1);
  EXPECT_EQ(j["layers"][0]["kind"], "hairstyle");
  EXPECT_EQ(j["layers"][0]["file"], "layer-1.hair");
  EXPECT_EQ(j["layers"][0]["display"]["color_mode"], "solid");
  EXPECT_EQ(j["layers"][1]["source_path"], "/data/scan.ply");
  EXPECT_EQ(j["layers"][6]["role"], "intermediate");
  EXPECT_EQ(j["strokes"][0]["kind"], "cut");
  EXPECT_EQ(j["pipeline"][1]["command"], "capture");
}

TEST(ProjectIO, ResaveReplacesFolderAndLeavesNoTemporaries) {
  const auto dir = tempDir();
  const RemoveAll cleanup{dir};
  const std::string path = (dir / "p.hairdig").string();
  Document doc = fullDocument();
  saveProject(path, doc);
  // Fewer layers the second time: stale side files disappear with the old folder.
  doc.takeLayer(doc.layers().back().id);
  saveProject(path, doc);
  EXPECT_FALSE(fs::exists(dir / "p.hairdig.d" / "layer-9.grid"));
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    EXPECT_TRUE(n == "p.hairdig" || n == "p.hairdig.d") << n;
  }
  Document back;
  loadProject(path, back);
  expectSameDocument(doc, back);
}

TEST(ProjectIO, FailedSaveKeepsThePreviousProject) {
  const auto dir = tempDir();
  const RemoveAll cleanup{dir};
  const std::string path = (dir / "p.hairdig").string();
  const Document doc = fullDocument();
  saveProject(path, doc);
  const std::string json = test::readBytes(path);
  Document bad = fullDocument();
  bad.insertLayer(layer("empty", std::shared_ptr<const Hairstyle>()));
  EXPECT_THROW(saveProject(path, bad), std::invalid_argument);
  Hairstyle tooLong;   // .hair cannot hold a strand of more than 65536 points: fails mid-write
  tooLong.addStrand(std::vector<Vec3f>(70000, Vec3f(1, 2, 3)));
  Document bad2 = fullDocument();
  bad2.insertLayer(layer("long", std::make_shared<const Hairstyle>(tooLong)));
  EXPECT_ANY_THROW(saveProject(path, bad2));
  EXPECT_EQ(test::readBytes(path), json);
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    EXPECT_TRUE(n == "p.hairdig" || n == "p.hairdig.d") << n;
  }
  Document back;
  loadProject(path, back);
  expectSameDocument(doc, back);
}

TEST(ProjectIO, BadProjectsFailWithoutTouchingTheDocument) {
  const auto dir = tempDir();
  const RemoveAll cleanup{dir};
  const std::string path = (dir / "p.hairdig").string();
  const std::string folder = (dir / "p.hairdig.d").string();
  saveProject(path, fullDocument());
  const std::string json = test::readBytes(path);
  const std::string grid = test::readBytes(folder + "/layer-8.grid");

  Document doc;
  doc.title = "keep me";
  doc.insertLayer(layer("keep", std::make_shared<const Hairstyle>(test::makeStyle(3, false, false))));
  auto unchanged = [&] {
    EXPECT_EQ(doc.title, "keep me");
    ASSERT_EQ(doc.layers().size(), 1u);
    EXPECT_EQ(doc.layers()[0].name, "keep");
  };

  // Truncated grid side file: named in the error.
  test::writeBytes(folder + "/layer-8.grid", grid.substr(0, grid.size() - 3));
  std::string msg = loadError(path, doc);
  EXPECT_NE(msg.find(folder + "/layer-8.grid: size "), std::string::npos) << msg;
  unchanged();
  // A grid of the wrong value type.
  std::string wrongType = grid;
  wrongType[8] = 3;
  test::writeBytes(folder + "/layer-8.grid", wrongType);
  EXPECT_NE(loadError(path, doc).find("grid value type 3 does not match the layer (expected 1)"), std::string::npos);
  test::writeBytes(folder + "/layer-8.grid", grid);
  unchanged();

  // Unknown key, wrong type, bad side-file names, duplicate ids, mismatched counts.
  editFile(path, "\"source_path\"", "\"colour\": 1, \"source_path\"");
  EXPECT_EQ(loadError(path, doc), path + ": unknown key /layers/0/colour");
  test::writeBytes(path, json);
  editFile(path, "\"opacity\": 0.3499999940395355", "\"opacity\": \"high\"");
  EXPECT_EQ(loadError(path, doc), path + ": /layers/0/display/opacity: expected a number, got string");
  test::writeBytes(path, json);
  editFile(path, "\"layer-1.hair\"", "\"../layer-1.hair\"");
  EXPECT_NE(loadError(path, doc).find("/layers/0/file: \"../layer-1.hair\" is not a plain file name"), std::string::npos);
  test::writeBytes(path, json);
  editFile(path, "\"id\": 2", "\"id\": 1");
  EXPECT_EQ(loadError(path, doc), path + ": /layers/1/id: duplicate layer id 1");
  test::writeBytes(path, json);
  editFile(path, "\"strands\": 30", "\"strands\": 31");
  EXPECT_NE(loadError(path, doc).find("layer-1.hair: has 30 strands"), std::string::npos);
  test::writeBytes(path, json);
  editFile(path, "\"kind\": \"mesh\"", "\"kind\": \"point-cloud\"");
  EXPECT_NE(loadError(path, doc).find("/layers/5/data"), std::string::npos);
  test::writeBytes(path, json);
  editFile(path, "\"version\": 1", "\"version\": 7");
  EXPECT_NE(loadError(path, doc).find("unsupported version 7"), std::string::npos);
  test::writeBytes(path, json);
  // A broken camera side file and a missing photo.
  const std::string camera = test::readBytes(folder + "/layer-4.camera.json");
  editFile(folder + "/layer-4.camera.json", "\"R\": [", "\"R\": [2, ");
  EXPECT_NE(loadError(path, doc).find(folder + "/layer-4.camera.json: /cameras/0/R"), std::string::npos);
  test::writeBytes(folder + "/layer-4.camera.json", camera);
  fs::remove(folder + "/layer-5.png");
  EXPECT_NE(loadError(path, doc).find("layer-5.png"), std::string::npos);
  unchanged();
  EXPECT_NE(loadError((dir / "none.hairdig").string(), doc).find("none.hairdig: cannot open"), std::string::npos);
  unchanged();
}

TEST(ProjectIO, RandomCorruptionsOnlyEverRaiseInputError) {
  const auto dir = tempDir();
  const RemoveAll cleanup{dir};
  const std::string path = (dir / "p.hairdig").string();
  const std::string folder = projectDataFolder(path);
  saveProject(path, fullDocument());
  const std::string json = test::readBytes(path);
  const std::string grid = test::readBytes(folder + "/layer-7.grid");
  const std::string scalp = test::readBytes(folder + "/layer-3.scalp");
  std::mt19937 rng(5);
  Document doc;
  doc.title = "keep";
  int failures = 0;
  auto attempt = [&](const std::string& what) {
    try {
      loadProject(path, doc);
      doc.clear();
      doc.title = "keep";
    } catch (const InputError&) {
      ++failures;
      EXPECT_EQ(doc.title, "keep");
      EXPECT_TRUE(doc.layers().empty());
    } catch (const std::exception& e) {
      ADD_FAILURE() << what << ": not an InputError: " << e.what();
    }
  };
  for (int iter = 0; iter < 200; ++iter) {
    std::string s = json;
    const std::size_t at = rng() % s.size();
    if (rng() % 2) s[at] = "{}[]\",:0123456789-x"[rng() % 19];
    else s.erase(at, 1 + rng() % 4);
    test::writeBytes(path, s);
    attempt("project json");
  }
  test::writeBytes(path, json);
  for (const auto& [file, bytes] : {std::pair{folder + "/layer-7.grid", grid}, std::pair{folder + "/layer-3.scalp", scalp}}) {
    for (int iter = 0; iter < 90; ++iter) {
      std::string b = bytes;
      if (iter % 3 == 0) b.resize(rng() % b.size());
      else
        for (int k = 0; k < 4; ++k) b[rng() % std::min<std::size_t>(b.size(), 64)] = char(rng());
      test::writeBytes(file, b);
      attempt(file);
    }
    test::writeBytes(file, bytes);
  }
  EXPECT_GT(failures, 200);
  loadProject(path, doc);   // the restored project still loads
  EXPECT_EQ(doc.layers().size(), 9u);
}
