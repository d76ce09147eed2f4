#include "gui/FileFormats.h"

#include "algorithms/volume/VolumeVdb.h"

#include "io/AtomicFile.h"
#include "io/HeadIO.h"
#include "io/ImageIO.h"
#include "io/MeshIO.h"
#include "io/PointCloudPly.h"
#include "io/StrandPly.h"
#include "io/json/CameraJson.h"
#include "io/json/StrokesJson.h"
#include "model/Error.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>

namespace hairdig {

namespace {

const std::vector<std::string> kPhotoExt = {".png", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff"};

bool contains(const std::vector<std::string>& v, const std::string& s) { return std::find(v.begin(), v.end(), s) != v.end(); }

std::string fileName(const std::string& path) { return std::filesystem::path(path).filename().string(); }

// The first `limit` bytes of a file (format sniffing).
std::string head(const std::string& path, std::size_t limit) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file");
  std::string s(limit, '\0');
  in.read(s.data(), std::streamsize(limit));
  s.resize(std::size_t(in.gcount()));
  return s;
}

// A PLY whose header declares a face element with at least one face.
bool plyHasFaces(const std::string& path) {
  const std::string h = head(path, 4096);
  const std::size_t end = h.find("end_header");
  const std::string header = h.substr(0, end);
  const std::size_t f = header.find("element face");
  if (f == std::string::npos) return false;
  return std::atoll(header.c_str() + f + 12) > 0;
}

// An OBJ with at least one face line ("f ...").
bool objHasFaces(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open file");
  std::string line;
  while (std::getline(in, line)) {
    std::size_t i = line.find_first_not_of(" \t");
    if (i != std::string::npos && line[i] == 'f' && i + 1 < line.size() && (line[i + 1] == ' ' || line[i + 1] == '\t'))
      return true;
  }
  return false;
}

template <typename T>
Layer makeLayer(const std::string& path, T value) {
  Layer l;
  l.name = fileName(path);
  l.sourcePath = path;
  l.data = std::make_shared<const T>(std::move(value));
  return l;
}

}  // namespace

std::string lowerExtension(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return e;
}

std::vector<Layer> readVolumeLayers(const std::string& path) {
  HairVolume v = readHairVolumeVdb(path);
  std::vector<Layer> layers;
  layers.push_back(hairdig::makeLayer(fileName(path) + " occupancy", std::move(v.occupancy), LayerRole::Input));
  layers.push_back(hairdig::makeLayer(fileName(path) + " flow", std::move(v.flow), LayerRole::Input));
  for (Layer& l : layers) l.sourcePath = path;
  return layers;
}

ImportedFile importFile(const std::string& path, const ImportOptions& options) {
  const std::string ext = lowerExtension(path);
  ImportedFile out;
  if (ext == ".hairdig") {
    out.kind = ImportKind::Project;
    return out;
  }
  if (ext == ".hair" || ext == ".data" || ext == ".abc" || (ext == ".obj" && !objHasFaces(path))) {
    out.layer = makeLayer(path, loadHairstyle(path, options));
  } else if (ext == ".ply" && !plyHasFaces(path) &&
             (options.pointsPerStrand > 0 || plyStrandLayout(head(path, 1 << 20), path) != PlyStrandLayout::None)) {
    out.layer = makeLayer(path, loadHairstyle(path, options));  // peers' strands (io/StrandPly.h)
  } else if (ext == ".ply" && !plyHasFaces(path)) {
    PointCloud c = readPointCloudPly(path);
    out.layer = makeLayer(path, std::move(c));
  } else if (isMeshFormat(path)) {
    out.layer = makeLayer(path, readMesh(path));
  } else if (contains(kPhotoExt, ext)) {
    Photo photo = readPhoto(path);
    photo.path = path;
    out.layer = makeLayer(path, CameraPhoto(std::move(photo)));
  } else if (ext == ".vdb") {
    std::vector<Layer> layers = readVolumeLayers(path);
    out.layer = std::move(layers.front());
    out.moreLayers.assign(std::make_move_iterator(layers.begin() + 1), std::make_move_iterator(layers.end()));
  } else if (ext == ".json") {
    const std::string h = head(path, 4096);
    if (h.find("hairdig-strokes") != std::string::npos) {
      out.kind = ImportKind::Strokes;
      out.strokes = readStrokesJson(path);
    } else if (h.find("hairdig-cameras") != std::string::npos) {
      out.kind = ImportKind::Cameras;
      out.cameras = readCamerasJson(path);
    } else {
      throw InputError(path + ": not a hairdig strokes or cameras document (\"format\" must be hairdig-strokes or hairdig-cameras)");
    }
  } else {
    throw InputError(path + ": unknown file type '" + ext + "' (see File > Import for the supported formats)");
  }
  return out;
}

std::string importFilter() {
  return "All supported files (*.hairdig *.hair *.data *.abc *.obj *.ply *.off *.stl *.png *.jpg *.jpeg *.bmp *.tif *.tiff *.vdb *.json);;"
         "Strands (*.hair *.data *.abc *.obj *.ply);;Point clouds (*.ply);;Meshes (*.obj *.ply *.off *.stl);;"
         "Photos (*.png *.jpg *.jpeg *.bmp *.tif *.tiff);;Hair volumes (*.vdb);;Strokes / cameras (*.json);;"
         "hairdig projects (*.hairdig);;"
         "All files (*)";
}

std::string exportFilter(LayerKind kind) {
  switch (kind) {
    case LayerKind::Hairstyle:
      return "Cem Yuksel hair (*.hair);;USC-HairSalon data (*.data);;OBJ polylines (*.obj);;USD BasisCurves (*.usda);;"
             "Alembic curves, Unreal groom (*.abc)";
    case LayerKind::PointCloud: return "Point cloud PLY (*.ply)";
    case LayerKind::Mesh:
    case LayerKind::Head: return "Wavefront OBJ (*.obj);;PLY mesh (*.ply);;OFF (*.off);;STL (*.stl)";
    case LayerKind::Photo: return "PNG image (*.png)";
    default: return {};
  }
}

std::string defaultExportExtension(LayerKind kind) {
  switch (kind) {
    case LayerKind::Hairstyle: return ".hair";
    case LayerKind::PointCloud: return ".ply";
    case LayerKind::Mesh:
    case LayerKind::Head: return ".obj";
    case LayerKind::Photo: return ".png";
    default: return {};
  }
}

void exportLayer(const Layer& layer, const std::string& path) {
  const std::string ext = lowerExtension(path);
  auto refuse = [&] {
    throw InputError(path + ": a " + layerKindName(layer.kind()) + " layer cannot be written as '" + ext + "'");
  };
  if (auto h = layer.get<Hairstyle>()) {
    if (!contains(strandWriteExtensions(), ext)) refuse();
    saveHairstyle(path, *h);
  } else if (auto c = layer.get<PointCloud>()) {
    if (ext != ".ply") refuse();
    writePointCloudPly(path, *c);
  } else if (auto m = layer.get<TriangleMesh>()) {
    if (!isMeshFormat(path)) refuse();
    writeMesh(path, *m);
  } else if (auto hd = layer.get<HeadModel>()) {
    if (!isMeshFormat(path)) refuse();
    writeMesh(path, hd->worldMesh());
    if (hd->hasScalp()) writeScalpVertexList(path + ".scalp.txt", *hd);
  } else if (auto p = layer.get<CameraPhoto>()) {
    if (ext != ".png") refuse();
    writePhoto(path, p->photo());
    if (p->camera) writeCameraJson(path + ".camera.json", *p->camera);
  } else {
    refuse();
  }
}

}  // namespace hairdig
