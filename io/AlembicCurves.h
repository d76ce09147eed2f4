// Alembic (.abc) strands: the AbcCoreOgawa object/property layer over the Ogawa container
// (io/Ogawa.h) and the AbcGeom Curve_v2 schema, written and read without the Alembic library
// (Debian 12 has none). Written from the format as the official alembic/alembic implementation
// lays it out (lib/Alembic/AbcCoreOgawa: AwImpl, OwData, CpwData, SpwImpl/ApwImpl, WriteUtil,
// ReadUtil, MetaDataMap; lib/Alembic/AbcGeom OCurves), cross-read with Algebraic-UG/alembic_rust
// and ssoj13/alembic-rs (MIT), and checked against files the official library wrote.
//
// Archive layout: the root group holds the AbcCoreOgawa file version (int32 0), the library
// version (int32, 10801 as for Alembic 1.8.1 whose layout this follows), the top object, the
// archive metadata string, the time samplings and the indexed metadata table. An object group is
// [its properties compound, its child objects..., the child object headers + 32 hash bytes]; a
// compound group is [its properties..., their packed headers]; an array property sample is [data
// = 16-byte MurmurHash3_x64_128 key + values, dimensions (empty for rank 1)], a scalar sample
// [data]. Identical samples are stored once and referenced, as the official writer does.
//
// Writer: one object "hair" (AbcGeom_Curve_v2) under the top object, one sample at the identity
// time sampling: .selfBnds (float64 box), P (float32 x3, the raw coordinates), nVertices (int32),
// curveBasisAndType (linear, non-periodic, no basis), width (float32: per vertex, geoScope vtx,
// from the thickness; else one constant width) and .arbGeomParams with the attributes Unreal's
// groom importer reads ("Alembic for Grooms" specification 1.5): groom_version_major = 1,
// groom_version_minor = 5 (int32, constant), groom_width (the widths again), groom_group_id
// (int32, constant 0 or one per curve), groom_guide and groom_root_uv (per curve, when given),
// groom_color (float32 x3 per vertex, when the style has colours). The length units and the up
// axis are recorded in the archive metadata as "hairdig_units=mm|cm|m" and "hairdig_up=y|z"
// (next to _ai_AlembicVersion, _ai_Application and _ai_UserDescription); there is no standard
// Alembic key for units: Unreal assumes cm, Maya its scene units (cm by default), so a foreign
// archive without hairdig_units is read as cm (here and in the Blender add-on). No _ai_DateWritten, so the
// same strands give the same bytes. The 32 object hierarchy hash bytes are written as zeros
// (readers only report them; the official library does not check them). Written atomically.
//
// Reader: walks the whole object hierarchy (curves under Xforms, as Maya/XGen and Houdini export
// them; Xform values are not applied, with a warning when an ancestor Xform stores any) and
// concatenates every AbcGeom_Curve_v2 object's first sample: P -> points, nVertices -> strand
// sizes, width (vtx/var per vertex, uni per curve, indexed or not) -> thickness, groom_color (per
// vertex) -> colours; a constant width leaves the thickness empty (that is how the writer stores
// "no thickness"). The recorded up axis is returned in StrandFile::up (loadHairstyle applies it
// unless --up is given).
// Cubic/variable-order curves are read as their control points (no basis evaluation); periodic
// curves lose their closing segment. Files without a curves object are refused naming what they
// hold ("no curves object (found AbcGeom_PolyMesh_v1 at /meshy)"). Every size is validated
// against the file size, recursion is bounded, and errors are InputError "file: what (byte
// offset N)".
#pragma once

#include "io/StrandFile.h"

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace hairdig {

// Optional per-strand groom attributes for Unreal (empty = not written; else one per strand).
struct GroomAttributes {
  std::vector<std::int32_t> groupId;  // groom_group_id (written as constant 0 when empty)
  std::vector<std::int32_t> guide;    // groom_guide: 1 for simulation guides, 0 for render strands
  std::vector<Vec2f> rootUV;          // groom_root_uv: the root's UV on the head mesh
};

// What the reader found besides the strands (for tests, logs and tools).
struct AlembicCurveObject {
  std::string path;                      // e.g. "/hair" or "/cube1/curvesShape"
  std::size_t curves = 0, vertices = 0;  // nVertices entries and their sum
  std::uint8_t type = 1;                 // curveBasisAndType[0]: 0 cubic, 1 linear, 2 variable order
  std::uint8_t wrap = 0;                 // 0 non-periodic, 1 periodic
  std::uint8_t basis = 0;                // 0 none, 1 Bezier, 2 B-spline, 3 Catmull-Rom, 4 Hermite, 5 power
  bool hasSelfBounds = false;
  std::array<double, 6> selfBounds{};    // min xyz, max xyz as stored
  std::string widthScope;                // "vtx", "var", "uni", "con" or "" (no widths)
};

struct AlembicCurvesFile {
  StrandFile strands;                    // units: hairdig_units (or a "hairdig units=XX" marker in a
                                         // metadata value) when recorded, else cm (the preset)
  GroomAttributes groom;                 // per strand, filled when every curve object has it
  std::vector<AlembicCurveObject> objects;
  std::string archiveMetadata;           // the archive's serialized metadata string
};

// The bytes of an .abc archive for hs (raw coordinates recorded as `units` and `up`). Throws
// std::runtime_error (prefixed by nameForErrors) for non-finite coordinates or thickness,
// std::invalid_argument for groom attributes that are not one per strand, InputError for more
// strands or points than int32 counts hold.
std::string serializeAlembicCurves(const Hairstyle& hs, LengthUnit units, const std::string& nameForErrors,
                                   const GroomAttributes& groom = {}, UpAxis up = UpAxis::Y);
void writeAlembicCurves(const std::string& path, const Hairstyle& hs, LengthUnit units,
                        const GroomAttributes& groom = {}, UpAxis up = UpAxis::Y);

// Parses a whole .abc file held in memory; nameForErrors prefixes every InputError.
AlembicCurvesFile parseAlembicCurves(std::string_view bytes, const std::string& nameForErrors);
StrandFile readAlembicCurves(const std::string& path);

// MurmurHash3_x64_128 with seed 0, the key AbcCoreOgawa stores before every sample (little-endian
// h1, h2). Exposed for tests.
std::array<std::uint64_t, 2> alembicSampleKey(std::string_view bytes);

}  // namespace hairdig
