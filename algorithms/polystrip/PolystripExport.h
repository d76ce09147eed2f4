// PolystripExport: the polystrip mesh for game engines and DCC tools (6.3.6): triangles with UVs in
// a 3 x 3 texture atlas of size categories ("the polystrip textures are grouped into nine
// categories of sizes in a single map"): the column is the strip's width category, the row its
// length category; inside its cell u runs across the strip (left -> right) and v along it (root
// v = 0 -> tip v = 1 of the cell). Written as Wavefront .obj (v / vt / f v/vt, one group per
// strip) and a JSON side file with every strip's width, length, categories, atlas cell and faces.
#pragma once

#include "algorithms/polystrip/Polystrips.h"
#include "model/TriangleMesh.h"

#include <nlohmann/json_fwd.hpp>

#include <array>
#include <string>
#include <vector>

namespace hairdig {

struct PolystripAtlasOptions {
  std::array<float, 2> widthBinsMm{6.f, 12.f};      // width categories: < 6, < 12, >= 12 mm
  std::array<float, 2> lengthBinsMm{100.f, 250.f};  // length categories: < 100, < 250, >= 250 mm
  float cellPadding = 0.01f;                        // UV margin inside each atlas cell
};

struct PolystripCategory {
  int width = 0, length = 0;  // 0..2 each; atlas cell (column = width, row = length)
};

PolystripCategory polystripCategory(const Polystrip& s, const PolystripAtlasOptions& options);

// Triangle mesh: 3 vertices per strip row (left, centre, right), 4 triangles per row pair,
// texcoords per vertex (atlas UVs), normals = the hair-surface normals. Strips keep their order.
TriangleMesh polystripMesh(const std::vector<Polystrip>& strips, const PolystripAtlasOptions& options);

// {"version": 1, "units": "mm", "atlas": {...}, "triangles": N, "strips": [{"index", "width_mm",
//  "length_mm", "width_category", "length_category", "atlas_cell": [col, row], "patch",
//  "strands", "first_triangle", "triangles"}]}
nlohmann::ordered_json polystripAtlasJson(const std::vector<Polystrip>& strips, const PolystripAtlasOptions& options);

// Atomic writes; throw std::runtime_error on failure.
void writePolystripObj(const std::string& path, const std::vector<Polystrip>& strips,
                       const PolystripAtlasOptions& options);

}  // namespace hairdig
