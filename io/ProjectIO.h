// ProjectIO: a whole Document saved as a project: "<name>.hairdig" (JSON) plus a folder
// "<name>.hairdig.d/" of binary side files next to it, one or two per layer:
//   hairstyle   layer-<id>.hair          Cem Yuksel .hair, mm (points, thickness, colours exact)
//   point cloud layer-<id>.ply           binary little-endian PLY, all attributes float32/int32
//   mesh        layer-<id>.ply           binary PLY through OpenMesh (normals, texcoords)
//   head        layer-<id>.ply + layer-<id>.scalp   mesh + scalp weights ("HDSCALP1", uint64 n,
//                                                   n float32); name and transform in the JSON
//   photo       layer-<id>.png (+ layer-<id>.camera.json, CameraJson)
//   grids       layer-<id>.grid          "HDGRID01", uint32 type (1 scalar float32, 2 vector
//                                        3 x float32, 3 label int32), int32 nx ny nz, float32
//                                        origin[3], float32 voxel, then the values x fastest
// The JSON:
//   {"format": "hairdig-project", "version": 1, "title": "...",
//    "layers": [{"id": 1, "name": "...", "kind": "hairstyle", "role": "input" | "intermediate" |
//                "result", "display": {"visible": true, "opacity": 1, "color_mode": "orientation",
//                "solid_color": [r, g, b]}, "source_path": "...", "file": "layer-1.hair",
//                "data": {kind-specific counts and settings, checked against the side file}}],
//    "strokes": [StrokesJson stroke objects], "pipeline": [PipelineJson step objects]}
// "data" holds: hairstyle {"strands", "points"}; point-cloud {"points"}; mesh {"vertices",
// "faces"}; head {"name", "vertices", "faces", "scale", "rotation": [w, x, y, z],
// "translation": [x, y, z], "scalp_file" (absent without a scalp)}; photo {"path", "width",
// "height", "channels", "camera_file" (absent without a camera)}; fields {"dims": [nx, ny, nz]}.
//
// Saving is atomic: every side file goes into a temporary folder (meshes are read back and
// compared, so what loads is what was saved), which then replaces the old folder by rename, and
// the JSON is written last through a temporary file + rename. Loading reads and validates the
// JSON and every side file before touching the document; on any error (InputError naming the
// file and what is wrong) the document is unchanged.
#pragma once

#include "model/Document.h"

#include <string>

namespace hairdig {

// The side-file folder of a project path ("<path>.d").
std::string projectDataFolder(const std::string& projectPath);

// Throws std::invalid_argument for a layer without data and std::runtime_error / InputError when
// writing fails; the previous project on disk is then left as it was.
void saveProject(const std::string& path, const Document& doc);

// Replaces out's layers (keeping their ids), strokes, pipeline and title. Observers see one
// Reset followed by the usual per-layer notifications.
void loadProject(const std::string& path, Document& out);

}  // namespace hairdig
