// StrandPly: strands stored as a PLY point list, the way the research peers write them (read only):
//   - GaussianHaircut (export_strands.py: vertex x y z nx ny nz, 100 points per strand) and HAAR
//     (trimesh point cloud: x y z + colours, 100 points per strand) store strand after strand with
//     a fixed count and nothing in the file saying so: the caller passes pointsPerStrand;
//   - files with a per-vertex strand index property (any of kStrandIndexProperties, an integer
//     value >= 0): points are grouped by index, in file order within a strand, strands by
//     ascending index; the indices need not be sorted or contiguous;
//   - HairGS's polylines (scripts/convert_output.py --edges: vertex x y z + an edge element
//     vertex1 vertex2): every chain of edges is a strand, from its end with the lower vertex index;
//     vertices without edges are not strands.
// An explicit pointsPerStrand wins over what the file holds. A PLY with none of the three is a
// point cloud, and one with faces a mesh: both are refused with a message saying what to pass.
// Positions are taken as stored (a "hairdig units=XX" comment records units; else the preset mm).
// Every problem is an InputError "file: what is wrong (line N | byte offset N)".
#pragma once

#include "io/StrandFile.h"

#include <array>
#include <cstddef>
#include <string>
#include <string_view>

namespace hairdig {

// Vertex property names read as the strand index, in order of preference.
inline constexpr std::array<const char*, 8> kStrandIndexProperties = {
    "strand_id", "strand_index", "strand_idx", "strand", "hair_id", "hair_index", "curve_id", "curve_index"};

struct StrandPlyOptions {
  std::size_t pointsPerStrand = 0;  // > 0: consecutive runs of this many vertices are strands; 0: from the file
};

// How a PLY's header lays out strands (no body is read).
enum class PlyStrandLayout { IndexProperty, Edges, None };
PlyStrandLayout plyStrandLayout(std::string_view bytes, const std::string& nameForErrors);

StrandFile parseStrandPly(std::string_view bytes, const std::string& nameForErrors, const StrandPlyOptions& options = {});
StrandFile readStrandPly(const std::string& path, const StrandPlyOptions& options = {});

}  // namespace hairdig
