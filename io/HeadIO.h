// A user head: a triangle mesh (readMesh) plus a scalp mask, either a vertex list (.txt: one
// 0-based vertex index per line, '#' comments; .json: {"scalp_vertices": [i, ...]}) or a texture
// (.png/.jpg/.bmp/.tif: white = scalp, bilinearly sampled at each vertex's texcoord (u, v up),
// scalpWeight = grey level / 255). A texture mask needs a mesh with texcoords.
#pragma once

#include "model/HeadModel.h"

#include <string>

namespace hairdig {

// scalpMaskPath may be empty: the head then has no scalp.
HeadModel readHeadModel(const std::string& meshPath, const std::string& scalpMaskPath);
// The scalp vertex list of a head (.json writes {"scalp_vertices": [...]}, anything else one index
// per line); vertices with scalpWeight >= 0.5. Atomic.
void writeScalpVertexList(const std::string& path, const HeadModel& head);

}  // namespace hairdig
