// VolumeVdb: OpenVDB files of the volumetric hair representation (7.2): a float grid
// "occupancy" (fog volume, 0..1, inactive background 0) and a vec3s grid "flow" (unit growth
// directions, inactive background 0), both with the same linear transform in millimetres: voxel
// size = the cell size, index (i, j, k) = cell (i, j, k) whose centre is origin + voxel * (i, j, k).
// Houdini and Blender read such files directly (the scene units are mm; file metadata records
// "units" = "mm", "voxel_size_mm" and the dense "hairdig_resolution"). OpenVDB headers stay in the
// .cpp.
#pragma once

#include "algorithms/common/HairVolume.h"

#include <cstddef>
#include <string>

namespace hairdig {

// Writes atomically (temporary file + rename). Throws std::runtime_error when the file cannot be
// written, std::invalid_argument when the two grids differ in geometry.
void writeHairVolumeVdb(const std::string& path, const HairVolume& volume);

struct VdbReadOptions {
  std::size_t maxCells = std::size_t(1) << 26;  // refuse dense grids larger than this many cells
};

// Reads both grids back into dense grids. Files without "hairdig_resolution" (written by other
// tools) get the union of the grids' active bounding boxes; the flow is renormalised to unit
// length. Throws InputError "path: reason" for a missing, truncated or non-VDB file, a missing or
// mistyped grid, a non-axis-aligned or non-uniform transform, grids that disagree on the
// transform, NaN/Inf values, occupancy outside [0, 1] or an absurd size.
HairVolume readHairVolumeVdb(const std::string& path, const VdbReadOptions& options = {});

}  // namespace hairdig
