#include "io/ProjectIO.h"

#include "io/AtomicFile.h"
#include "io/HairFile.h"
#include "io/ImageIO.h"
#include "io/MeshIO.h"
#include "io/PointCloudPly.h"
#include "io/json/CameraJson.h"
#include "io/json/JsonSchema.h"
#include "io/json/JsonVector.h"
#include "io/json/PipelineJson.h"
#include "io/json/StrokesJson.h"
#include "model/Error.h"

#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <limits>
#include <set>
#include <stdexcept>
#include <unistd.h>

namespace hairdig {

namespace fs = std::filesystem;

namespace {

constexpr const char* kFormat = "hairdig-project";
constexpr int kVersion = 1;
constexpr char kGridMagic[9] = "HDGRID01";
constexpr char kScalpMagic[9] = "HDSCALP1";
constexpr std::size_t kGridHeader = 8 + 4 + 12 + 12 + 4;
constexpr long long kMaxCount = 1ll << 40;

// ---- little binary helpers ----------------------------------------------------------------

template <typename T>
void put(std::string& out, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  out.append(b, sizeof(T));
}

template <typename T>
T get(const std::string& in, std::size_t at) {
  T v;
  std::memcpy(&v, in.data() + at, sizeof(T));
  return v;
}

// ---- names ----------------------------------------------------------------------------------

const char* roleName(LayerRole r) {
  switch (r) {
    case LayerRole::Input: return "input";
    case LayerRole::Intermediate: return "intermediate";
    case LayerRole::Result: return "result";
  }
  return "input";
}

bool parseRole(const std::string& s, LayerRole& r) {
  for (LayerRole c : {LayerRole::Input, LayerRole::Intermediate, LayerRole::Result})
    if (s == roleName(c)) {
      r = c;
      return true;
    }
  return false;
}

bool parseKind(const std::string& s, LayerKind& k) {
  for (int i = 0; i <= int(LayerKind::LabelField); ++i)
    if (s == layerKindName(LayerKind(i))) {
      k = LayerKind(i);
      return true;
    }
  return false;
}

// A side-file name must be a plain file name inside the data folder.
bool safeFileName(const std::string& s) {
  if (s.empty() || s.size() > 200 || s[0] == '.') return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_')) return false;
  return true;
}

nlohmann::ordered_json vec3Json(const Eigen::Vector3f& v) { return {v.x(), v.y(), v.z()}; }

Eigen::Vector3f vec3From(const JsonCursor& c) {
  return readVector3f(c, -double(std::numeric_limits<float>::max()), double(std::numeric_limits<float>::max()));
}

// ---- grids ----------------------------------------------------------------------------------

template <typename T>
constexpr std::uint32_t gridType();
template <>
constexpr std::uint32_t gridType<float>() { return 1; }
template <>
constexpr std::uint32_t gridType<Eigen::Vector3f>() { return 2; }
template <>
constexpr std::uint32_t gridType<std::int32_t>() { return 3; }

template <typename T>
constexpr std::size_t gridElemSize() { return gridType<T>() == 2 ? 12 : 4; }

template <typename T>
bool finiteValue(const T& v) {
  if constexpr (std::is_same_v<T, float>) return std::isfinite(v);
  else if constexpr (std::is_same_v<T, Eigen::Vector3f>) return v.allFinite();
  else return true;
}

template <typename T>
std::string gridBytes(const Grid3<T>& g, const std::string& what) {
  if (!g.origin().allFinite() || !(g.voxelSize() > 0) || !std::isfinite(g.voxelSize()))
    throw std::invalid_argument(what + ": grid has a non-finite origin or voxel size");
  std::string out(kGridMagic, 8);
  put<std::uint32_t>(out, gridType<T>());
  put<std::int32_t>(out, g.nx());
  put<std::int32_t>(out, g.ny());
  put<std::int32_t>(out, g.nz());
  for (int k = 0; k < 3; ++k) put<float>(out, g.origin()[k]);
  put<float>(out, g.voxelSize());
  out.reserve(out.size() + g.size() * gridElemSize<T>());
  for (const T& v : g.data()) {
    if (!finiteValue(v)) throw std::invalid_argument(what + ": grid has a non-finite value");
    if constexpr (std::is_same_v<T, Eigen::Vector3f>) {
      for (int k = 0; k < 3; ++k) put<float>(out, v[k]);
    } else {
      put<T>(out, v);
    }
  }
  return out;
}

template <typename T>
std::shared_ptr<const Grid3<T>> readGrid(const std::string& path) {
  const std::string b = readWholeFile(path);
  if (b.size() < kGridHeader) throwInputError(path, "truncated grid header (" + std::to_string(b.size()) + " bytes)");
  if (std::memcmp(b.data(), kGridMagic, 8) != 0) throwInputError(path, "not a hairdig grid (bad magic)", 0);
  const auto type = get<std::uint32_t>(b, 8);
  if (type != gridType<T>())
    throwInputError(path, "grid value type " + std::to_string(type) + " does not match the layer (expected " +
                              std::to_string(gridType<T>()) + ")", 8);
  const int nx = get<std::int32_t>(b, 12), ny = get<std::int32_t>(b, 16), nz = get<std::int32_t>(b, 20);
  if (nx < 0 || ny < 0 || nz < 0) throwInputError(path, "negative grid dimension", 12);
  const Eigen::Vector3f origin(get<float>(b, 24), get<float>(b, 28), get<float>(b, 32));
  const float voxel = get<float>(b, 36);
  if (!origin.allFinite()) throwInputError(path, "non-finite grid origin", 24);
  if (!(voxel > 0) || !std::isfinite(voxel)) throwInputError(path, "voxel size must be positive and finite", 36);
  const unsigned __int128 cells = static_cast<unsigned __int128>(nx) * unsigned(ny) * unsigned(nz);
  const unsigned __int128 expect = kGridHeader + cells * gridElemSize<T>();
  if (expect != b.size())
    throwInputError(path, "size " + std::to_string(b.size()) + " bytes does not match a " + std::to_string(nx) + "x" +
                              std::to_string(ny) + "x" + std::to_string(nz) + " grid",
                    std::min<long long>(b.size(), kGridHeader));
  T zero{};
  if constexpr (std::is_same_v<T, Eigen::Vector3f>) zero = Eigen::Vector3f::Zero();
  auto g = std::make_shared<Grid3<T>>(nx, ny, nz, origin, voxel, zero);
  std::size_t at = kGridHeader;
  for (std::size_t i = 0; i < g->size(); ++i) {
    T v = zero;
    if constexpr (std::is_same_v<T, Eigen::Vector3f>) {
      v = Eigen::Vector3f(get<float>(b, at), get<float>(b, at + 4), get<float>(b, at + 8));
    } else {
      v = get<T>(b, at);
    }
    if (!finiteValue(v)) throwInputError(path, "non-finite grid value", static_cast<long long>(at));
    g->data()[i] = v;
    at += gridElemSize<T>();
  }
  return g;
}

// ---- scalp weights --------------------------------------------------------------------------

std::string scalpBytes(const std::vector<float>& w, const std::string& what) {
  std::string out(kScalpMagic, 8);
  put<std::uint64_t>(out, w.size());
  for (float v : w) {
    if (!(v >= 0 && v <= 1)) throw std::invalid_argument(what + ": scalp weight outside [0, 1]");
    put<float>(out, v);
  }
  return out;
}

std::vector<float> readScalp(const std::string& path, std::size_t vertices) {
  const std::string b = readWholeFile(path);
  if (b.size() < 16) throwInputError(path, "truncated scalp weights header");
  if (std::memcmp(b.data(), kScalpMagic, 8) != 0) throwInputError(path, "not a hairdig scalp-weight file (bad magic)", 0);
  const auto n = get<std::uint64_t>(b, 8);
  if (n != vertices)
    throwInputError(path, std::to_string(n) + " scalp weights for a mesh of " + std::to_string(vertices) + " vertices", 8);
  if (b.size() != 16 + n * 4) throwInputError(path, "size does not match " + std::to_string(n) + " weights", 16);
  std::vector<float> w(n);
  for (std::size_t i = 0; i < n; ++i) {
    w[i] = get<float>(b, 16 + 4 * i);
    if (!(w[i] >= 0 && w[i] <= 1)) throwInputError(path, "scalp weight outside [0, 1]", static_cast<long long>(16 + 4 * i));
  }
  return w;
}

// ---- meshes: written through OpenMesh and read back, so a mesh OpenMesh would alter fails now --

void writeMeshExact(const std::string& path, const TriangleMesh& m, const std::string& what) {
  writeMesh(path, m);
  TriangleMesh back;
  try {
    back = readMesh(path);
  } catch (const InputError& e) {
    throw std::runtime_error(what + ": the mesh does not read back (" + e.what() + ")");
  }
  if (back.vertices != m.vertices || back.faces != m.faces || back.normals != m.normals || back.texcoords != m.texcoords)
    throw std::runtime_error(what + ": the mesh cannot be stored exactly as PLY (non-manifold faces or an "
                                    "attribute OpenMesh does not keep)");
}

void checkMesh(const std::string& path, const TriangleMesh& m, const JsonCursor& data) {
  const auto v = std::size_t(data["vertices"].integer(0, kMaxCount));
  const auto f = std::size_t(data["faces"].integer(0, kMaxCount));
  if (m.vertices.size() != v || m.faces.size() != f)
    throwInputError(path, "has " + std::to_string(m.vertices.size()) + " vertices / " + std::to_string(m.faces.size()) +
                              " faces, the project expects " + std::to_string(v) + " / " + std::to_string(f));
}

// ---- one layer ------------------------------------------------------------------------------

struct SideFile {
  std::string name;
  std::string bytes;   // written as is, unless mesh is set
  const TriangleMesh* mesh = nullptr;
  std::function<void(const std::string&)> writer;   // writes to a path (photos, hair, cameras)
};

std::string layerWhat(const Layer& l) { return "layer " + std::to_string(l.id) + " (\"" + l.name + "\")"; }

// Fills the layer's JSON entry and the side files it needs.
nlohmann::ordered_json layerJson(const Layer& l, std::vector<SideFile>& files) {
  const std::string base = "layer-" + std::to_string(l.id);
  const std::string what = layerWhat(l);
  nlohmann::ordered_json j;
  j["id"] = l.id;
  j["name"] = l.name;
  j["kind"] = layerKindName(l.kind());
  j["role"] = roleName(l.role);
  if (!(l.display.opacity >= 0 && l.display.opacity <= 1) || !l.display.solidColor.allFinite())
    throw std::invalid_argument(what + ": display opacity must be in [0, 1] and the colour finite");
  nlohmann::ordered_json d;
  d["visible"] = l.display.visible;
  d["opacity"] = l.display.opacity;
  d["color_mode"] = l.display.colorMode;
  d["solid_color"] = vec3Json(l.display.solidColor);
  j["display"] = std::move(d);
  j["source_path"] = l.sourcePath;
  nlohmann::ordered_json data;
  std::string file;
  std::visit(
      [&](const auto& ptr) {
        using T = std::remove_const_t<typename std::decay_t<decltype(ptr)>::element_type>;
        if (!ptr) throw std::invalid_argument(what + " has no data");
        const T& x = *ptr;
        if constexpr (std::is_same_v<T, Hairstyle>) {
          x.checkInvariants();
          file = base + ".hair";
          data["strands"] = x.strandCount();
          data["points"] = x.pointCount();
          files.push_back({file, {}, nullptr, [p = ptr](const std::string& out) {
                             writeHairFile(out, *p, LengthUnit::Millimetre);
                           }});
        } else if constexpr (std::is_same_v<T, PointCloud>) {
          file = base + ".ply";
          data["points"] = x.size();
          files.push_back({file, serializePointCloudPly(x, PlyEncoding::BinaryLittleEndian, PlyColors::Float), nullptr, {}});
        } else if constexpr (std::is_same_v<T, TriangleMesh>) {
          file = base + ".ply";
          data["vertices"] = x.vertices.size();
          data["faces"] = x.faces.size();
          files.push_back({file, {}, &x, {}});
        } else if constexpr (std::is_same_v<T, HeadModel>) {
          x.checkInvariants();
          file = base + ".ply";
          data["name"] = x.name;
          data["vertices"] = x.mesh.vertices.size();
          data["faces"] = x.mesh.faces.size();
          data["scale"] = x.transform.scale;
          const auto& q = x.transform.rotation;
          data["rotation"] = {q.w(), q.x(), q.y(), q.z()};
          data["translation"] = vec3Json(x.transform.translation);
          files.push_back({file, {}, &x.mesh, {}});
          if (x.hasScalp()) {
            data["scalp_file"] = base + ".scalp";
            files.push_back({base + ".scalp", scalpBytes(x.scalpWeight, what), nullptr, {}});
          }
        } else if constexpr (std::is_same_v<T, CameraPhoto>) {
          file = base + ".png";
          data["path"] = x.photo().path;
          data["width"] = x.photo().width;
          data["height"] = x.photo().height;
          data["channels"] = x.photo().channels;
          files.push_back({file, {}, nullptr, [p = ptr](const std::string& out) { writePhoto(out, p->photo()); }});
          if (x.camera) {
            const std::string problem = cameraProblem(*x.camera);
            if (!problem.empty()) throw std::invalid_argument(what + ": camera: " + problem);
            data["camera_file"] = base + ".camera.json";
            files.push_back({base + ".camera.json", {}, nullptr,
                             [p = ptr](const std::string& out) { writeCameraJson(out, *p->camera); }});
          }
        } else {
          file = base + ".grid";
          data["dims"] = {x.nx(), x.ny(), x.nz()};
          files.push_back({file, gridBytes(x, what), nullptr, {}});
        }
      },
      l.data);
  j["file"] = file;
  j["data"] = std::move(data);
  return j;
}

template <typename T>
void checkDims(const std::string& path, const Grid3<T>& g, const JsonCursor& data) {
  const JsonCursor dims = data["dims"];
  dims.requireSize(3);
  const long long x = dims[0].integer(0, kMaxCount), y = dims[1].integer(0, kMaxCount), z = dims[2].integer(0, kMaxCount);
  if (g.nx() != x || g.ny() != y || g.nz() != z)
    throwInputError(path, "grid is " + std::to_string(g.nx()) + "x" + std::to_string(g.ny()) + "x" + std::to_string(g.nz()) +
                              ", the project expects " + std::to_string(x) + "x" + std::to_string(y) + "x" + std::to_string(z));
}

Layer readLayer(const JsonCursor& c, const fs::path& folder) {
  c.allowOnly({"id", "name", "kind", "role", "display", "source_path", "file", "data"});
  Layer l;
  l.id = LayerId(c["id"].integer(1, 1ll << 53));
  l.name = c["name"].string();
  LayerKind kind;
  if (!parseKind(c["kind"].string(), kind)) c["kind"].fail("unknown layer kind \"" + c["kind"].string() + "\"");
  if (!parseRole(c["role"].string(), l.role))
    c["role"].fail("unknown layer role \"" + c["role"].string() + "\" (expected input, intermediate or result)");
  const JsonCursor d = c["display"];
  d.allowOnly({"visible", "opacity", "color_mode", "solid_color"});
  l.display.visible = d["visible"].boolean();
  l.display.opacity = float(d["opacity"].number(0, 1));
  l.display.colorMode = d["color_mode"].string();
  l.display.solidColor = vec3From(d["solid_color"]);
  l.sourcePath = c["source_path"].string();
  auto sideFile = [&](const JsonCursor& f) {
    const std::string name = f.string();
    if (!safeFileName(name)) f.fail("\"" + name + "\" is not a plain file name inside the project folder");
    return (folder / name).string();
  };
  const std::string path = sideFile(c["file"]);
  const JsonCursor data = c["data"];
  switch (kind) {
    case LayerKind::Hairstyle: {
      data.allowOnly({"strands", "points"});
      StrandFile f = readHairFile(path);
      if (f.units != LengthUnit::Millimetre) throwInputError(path, "project hairstyles must be recorded in millimetres");
      const auto strands = std::size_t(data["strands"].integer(0, kMaxCount));
      const auto points = std::size_t(data["points"].integer(0, kMaxCount));
      if (f.hairstyle.strandCount() != strands || f.hairstyle.pointCount() != points)
        throwInputError(path, "has " + std::to_string(f.hairstyle.strandCount()) + " strands / " +
                                  std::to_string(f.hairstyle.pointCount()) + " points, the project expects " +
                                  std::to_string(strands) + " / " + std::to_string(points));
      l.data = std::make_shared<const Hairstyle>(std::move(f.hairstyle));
      break;
    }
    case LayerKind::PointCloud: {
      data.allowOnly({"points"});
      PointCloud cloud = readPointCloudPly(path);
      const auto points = std::size_t(data["points"].integer(0, kMaxCount));
      if (cloud.size() != points)
        throwInputError(path, "has " + std::to_string(cloud.size()) + " points, the project expects " + std::to_string(points));
      l.data = std::make_shared<const PointCloud>(std::move(cloud));
      break;
    }
    case LayerKind::Mesh: {
      data.allowOnly({"vertices", "faces"});
      TriangleMesh m = readMesh(path);
      checkMesh(path, m, data);
      l.data = std::make_shared<const TriangleMesh>(std::move(m));
      break;
    }
    case LayerKind::Head: {
      data.allowOnly({"name", "vertices", "faces", "scale", "rotation", "translation", "scalp_file"});
      auto head = std::make_shared<HeadModel>();
      head->name = data["name"].string();
      head->mesh = readMesh(path);
      checkMesh(path, head->mesh, data);
      head->transform.scale = float(data["scale"].number(1e-30, double(std::numeric_limits<float>::max())));
      const JsonCursor r = data["rotation"];
      r.requireSize(4);
      const Eigen::Quaternionf q(float(r[0].number(-1, 1)), float(r[1].number(-1, 1)), float(r[2].number(-1, 1)),
                                 float(r[3].number(-1, 1)));
      if (std::abs(q.norm() - 1.f) > 1e-3f) r.fail("rotation must be a unit quaternion [w, x, y, z]");
      head->transform.rotation = q;
      head->transform.translation = vec3From(data["translation"]);
      if (data.has("scalp_file")) head->scalpWeight = readScalp(sideFile(data["scalp_file"]), head->mesh.vertices.size());
      l.data = std::shared_ptr<const HeadModel>(std::move(head));
      break;
    }
    case LayerKind::Photo: {
      data.allowOnly({"path", "width", "height", "channels", "camera_file"});
      Photo image = readImageAnyChannels(path);
      const long long w = data["width"].integer(0, 1 << 20), h = data["height"].integer(0, 1 << 20),
                      ch = data["channels"].integer(1, 4);
      if (image.width != w || image.height != h || image.channels != ch)
        throwInputError(path, "is " + std::to_string(image.width) + "x" + std::to_string(image.height) + "x" +
                                  std::to_string(image.channels) + ", the project expects " + std::to_string(w) + "x" +
                                  std::to_string(h) + "x" + std::to_string(ch));
      image.path = data["path"].string();
      auto cp = std::make_shared<CameraPhoto>(std::move(image));
      if (data.has("camera_file")) cp->camera = readCameraJson(sideFile(data["camera_file"]));
      l.data = std::shared_ptr<const CameraPhoto>(std::move(cp));
      break;
    }
    case LayerKind::VectorField: {
      data.allowOnly({"dims"});
      auto g = readGrid<Eigen::Vector3f>(path);
      checkDims(path, *g, data);
      l.data = g;
      break;
    }
    case LayerKind::ScalarField: {
      data.allowOnly({"dims"});
      auto g = readGrid<float>(path);
      checkDims(path, *g, data);
      l.data = g;
      break;
    }
    case LayerKind::LabelField: {
      data.allowOnly({"dims"});
      auto g = readGrid<std::int32_t>(path);
      checkDims(path, *g, data);
      l.data = g;
      break;
    }
  }
  return l;
}

}  // namespace

std::string projectDataFolder(const std::string& projectPath) { return projectPath + ".d"; }

void saveProject(const std::string& path, const Document& doc) {
  // Build the JSON and the side-file list first: invalid data fails before anything is written.
  std::vector<SideFile> files;
  nlohmann::ordered_json root;
  root["format"] = kFormat;
  root["version"] = kVersion;
  root["title"] = doc.title;
  nlohmann::ordered_json layers = nlohmann::ordered_json::array();
  for (const Layer& l : doc.layers()) layers.push_back(layerJson(l, files));
  root["layers"] = std::move(layers);
  root["strokes"] = strokesToJson(doc.strokes());
  root["pipeline"] = pipelineToJson(doc.pipeline());

  const fs::path folder = projectDataFolder(path);
  const std::string pid = std::to_string(::getpid());
  const fs::path tmp = folder.string() + ".tmp-" + pid;
  const fs::path old = folder.string() + ".old-" + pid;
  std::error_code ec;
  if (fs::exists(folder, ec) && !fs::is_directory(folder, ec))
    throw std::runtime_error(folder.string() + ": exists and is not a folder");
  fs::remove_all(tmp, ec);
  if (!fs::create_directory(tmp, ec)) throw std::runtime_error(tmp.string() + ": cannot create folder (" + ec.message() + ")");
  try {
    for (const SideFile& f : files) {
      const std::string p = (tmp / f.name).string();
      if (f.mesh) writeMeshExact(p, *f.mesh, f.name);
      else if (f.writer) f.writer(p);
      else writeFileAtomically(p, f.bytes);
    }
  } catch (...) {
    fs::remove_all(tmp, ec);
    throw;
  }
  // Swap the folders, then write the JSON; on failure put the old folder back.
  const bool hadOld = fs::exists(folder, ec);
  fs::remove_all(old, ec);
  if (hadOld) {
    fs::rename(folder, old, ec);
    if (ec) {
      fs::remove_all(tmp, ec);
      throw std::runtime_error(folder.string() + ": cannot replace the project folder (" + ec.message() + ")");
    }
  }
  fs::rename(tmp, folder, ec);
  if (ec) {
    const std::string why = ec.message();
    if (hadOld) fs::rename(old, folder, ec);
    fs::remove_all(tmp, ec);
    throw std::runtime_error(folder.string() + ": cannot move the new project folder into place (" + why + ")");
  }
  try {
    writeJsonFile(path, root);
  } catch (...) {
    fs::remove_all(folder, ec);
    if (hadOld) fs::rename(old, folder, ec);
    throw;
  }
  if (hadOld) fs::remove_all(old, ec);
}

void loadProject(const std::string& path, Document& out) {
  const nlohmann::json doc = readJsonFile(path);
  const JsonCursor root(doc, path);
  root.allowOnly({"format", "version", "title", "layers", "strokes", "pipeline"});
  root.requireFormat(kFormat, kVersion);
  const std::string title = root["title"].string();
  const fs::path folder = projectDataFolder(path);
  std::vector<Layer> layers;
  std::set<LayerId> ids;
  const JsonCursor list = root["layers"];
  for (std::size_t i = 0, n = list.size(); i < n; ++i) {
    Layer l = readLayer(list[i], folder);
    if (!ids.insert(l.id).second) list[i]["id"].fail("duplicate layer id " + std::to_string(l.id));
    layers.push_back(std::move(l));
  }
  std::vector<Stroke2D> strokes = strokesFromJson(root["strokes"]);
  std::vector<PipelineStep> pipeline = pipelineFromJson(root["pipeline"]);

  out.clear();
  out.title = title;
  for (Layer& l : layers) out.insertLayer(std::move(l));
  out.setStrokes(std::move(strokes));
  out.setPipeline(std::move(pipeline));
}

}  // namespace hairdig
