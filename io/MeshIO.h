// Triangle meshes (.obj .ply .off .stl) through OpenMesh. Reading triangulates polygons and keeps
// per-vertex normals and texture coordinates when the file has them; a file OpenMesh cannot read,
// an empty mesh or a non-finite vertex is an InputError naming the file. Writing goes to a
// temporary "<path>.tmp-<pid>.<ext>" renamed into place; .ply and .stl are written binary, .obj and
// .off as text with 9 significant digits (exact float round trip).
#pragma once

#include "model/TriangleMesh.h"

#include <string>
#include <vector>

namespace hairdig {

TriangleMesh readMesh(const std::string& path);
void writeMesh(const std::string& path, const TriangleMesh& mesh);

bool isMeshFormat(const std::string& path);
std::vector<std::string> meshExtensions();  // ".obj", ".ply", ".off", ".stl"

}  // namespace hairdig
