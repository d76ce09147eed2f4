// Point clouds as PLY (http://paulbourke.net/dataformats/ply/): ascii, binary_little_endian and
// binary_big_endian, every scalar type (char/int8 .. double/float64). The vertex element carries
// x y z (required), optional nx ny nz (normal), ox oy oz (orientation), red green blue (uchar
// 0-255, ushort 0-65535 or float 0-1; diffuse_red/... accepted too), confidence (float) and
// label (integer); other properties and elements (faces) are skipped but still checked for
// completeness. Positions are taken as stored (hairdig: millimetres, y up).
// The parser is our own: OpenMesh's PLY reader builds meshes and reads non-standard properties
// only through its "Custom" option (documented as ascii-only), without byte offsets in its errors
// or size checks before allocating, and it cannot be built into the libFuzzer harnesses.
#pragma once

#include "model/PointCloud.h"

#include <string>
#include <string_view>

namespace hairdig {

enum class PlyEncoding { Ascii, BinaryLittleEndian };
// How colours are stored: uchar 0-255 (what most tools expect) or float 0-1 (exact round trip).
enum class PlyColors { UChar, Float };

// Parses a whole PLY file held in memory; nameForErrors prefixes every InputError, which names
// the header line, the body line (ascii) or the byte offset (binary) of the problem.
PointCloud parsePointCloudPly(std::string_view bytes, const std::string& nameForErrors);
PointCloud readPointCloudPly(const std::string& path);

// The bytes of a PLY file for the cloud. Floats are written as float32 (ascii: shortest exact
// decimal), colours as uchar (clamped to [0,1], rounded) or as float, labels as int32.
std::string serializePointCloudPly(const PointCloud& cloud, PlyEncoding encoding = PlyEncoding::BinaryLittleEndian,
                                   PlyColors colors = PlyColors::UChar);
// Writes atomically (temporary file + rename).
void writePointCloudPly(const std::string& path, const PointCloud& cloud,
                        PlyEncoding encoding = PlyEncoding::BinaryLittleEndian, PlyColors colors = PlyColors::UChar);

}  // namespace hairdig
