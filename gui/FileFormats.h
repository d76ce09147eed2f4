// FileFormats: what File > Import / Export and drag-and-drop do with a path, by extension (see
// DESIGN.md "Formats"). Plain functions without Qt widgets, run on a worker thread by MainWindow.
//   strands  .hair .data .obj(polylines)      -> Hairstyle layer (loadHairstyle: mm, y up)
//   strands  .ply with a strand index or edges, or any .ply with options.pointsPerStrand -> Hairstyle
//   clouds   other .ply without faces         -> PointCloud layer
//   meshes   .obj/.ply with faces, .off .stl  -> Mesh layer
//   photos   .png .jpg .jpeg .bmp .tif .tiff  -> Photo layer
//   volumes  .vdb (hairdig volume)             -> occupancy ScalarGrid + flow VectorGrid layers
//   .json    "hairdig-strokes" -> strokes; "hairdig-cameras" -> cameras for the photo layers
//   .hairdig a project (opened, not imported)
#pragma once

#include "io/StrandIO.h"
#include "model/Document.h"

#include <optional>
#include <string>
#include <vector>

namespace hairdig {

enum class ImportKind { Layer, Strokes, Cameras, Project };

struct ImportedFile {
  ImportKind kind = ImportKind::Layer;
  Layer layer;                      // kind Layer (name = file name, sourcePath = path)
  std::vector<Layer> moreLayers;    // kind Layer: the file's further layers (a volume's flow grid)
  std::vector<Stroke2D> strokes;    // kind Strokes
  std::vector<Camera> cameras;      // kind Cameras
};

// Reads a file for import; throws InputError (file: what is wrong) for unreadable or unknown files.
ImportedFile importFile(const std::string& path, const ImportOptions& options = {});

// The two layers of an OpenVDB hair volume ("<file> occupancy", "<file> flow"), role Input.
std::vector<Layer> readVolumeLayers(const std::string& path);

// File dialog filters: all importable files, then one entry per family.
std::string importFilter();
// Export formats of a layer kind as a dialog filter ("Cem Yuksel hair (*.hair);;...") and the
// default extension; empty for kinds that cannot be exported.
std::string exportFilter(LayerKind kind);
std::string defaultExportExtension(LayerKind kind);
// Writes a layer's data to path by extension (atomic writers); a head is written as its world-space
// mesh plus "<path>.scalp.txt" with its scalp vertices; a photo with a camera also writes
// "<path>.camera.json". Throws InputError for an extension the kind cannot take.
void exportLayer(const Layer& layer, const std::string& path);

// The extension of path in lower case with the dot (".hair"), or "".
std::string lowerExtension(const std::string& path);

}  // namespace hairdig
