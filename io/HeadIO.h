// A user head: a triangle mesh (readMesh) plus a scalp mask, either a vertex list (.txt: one
// 0-based vertex index per line, '#' comments; .json: {"scalp_vertices": [i, ...]}) or a texture
// (.png/.jpg/.bmp/.tif: white = scalp, bilinearly sampled at each vertex's texcoord (u, v up),
// scalpWeight = grey level / 255). A texture mask needs a mesh with texcoords.
//
// Frames: a head file may come in any frame. HeadFrame says which (units, up axis, and the axis
// the face looks along once the up axis is y); readHeadModel converts the vertices and normals to
// hairdig's frame (mm, y up, face toward +z) without moving the origin, so a head stays where the
// strands or the scan of the same file set put it. Forward::Auto finds the face's axis from the
// mesh (findForward).
#pragma once

#include "io/StrandFile.h"
#include "model/HeadModel.h"

#include <string>

namespace hairdig {

enum class Forward { PlusZ, MinusZ, PlusX, MinusX, Auto };
// Accepts "+z" (or "z"), "-z", "+x" (or "x"), "-x", "auto"; returns false (out untouched) otherwise.
bool parseForward(const std::string& s, Forward& out);
const char* forwardName(Forward f);   // "+z", "-z", "+x", "-x", "auto"

struct HeadFrame {
  LengthUnit units = LengthUnit::Millimetre;
  UpAxis up = UpAxis::Y;          // z: (x, y, z) -> (x, z, -y), as the strand importers do
  Forward forward = Forward::PlusZ;   // in the y-up frame (after `up`)
};

struct ForwardOptions {
  float headDepthMm = 180.f;   // the head region: vertices this far below the top (crown to below the nose)
  float voxelMm = 4.f;         // occupancy voxel of the left-right mirror test (mm)
  float profileBandMm = 10.f;  // height bands of the front and back profiles (mm)
  float profileReachMm = 30.f; // a band's extreme is compared with the bands this far above and below (about a nose's height)
};

// The axis a head (mm, y up) looks along: of x and z, the one across the mirror plane of the
// head region is left-right (a face is mirror symmetric), the other front-back; its sign is the
// side whose profile has the larger local protrusion (the nose stands out of the face by ~10 mm
// against the bridge above and the lip below; the back of the skull is a smooth dome).
// Returns one of PlusZ, MinusZ, PlusX, MinusX. Throws InputError (named `what`) for an empty mesh.
Forward findForward(const TriangleMesh& mesh, const std::string& what, const ForwardOptions& options = {});
// Converts mesh (vertices, normals) from `frame` to hairdig's; returns the forward axis used
// (findForward's answer for Auto).
Forward convertHeadFrame(TriangleMesh& mesh, const HeadFrame& frame, const std::string& what);

// scalpMaskPath may be empty: the head then has no scalp. The mesh is converted from `frame`;
// forwardUsed (optional) receives the forward axis applied (what Auto found).
HeadModel readHeadModel(const std::string& meshPath, const std::string& scalpMaskPath, const HeadFrame& frame = {},
                        Forward* forwardUsed = nullptr);
// The scalp vertex list of a head (.json writes {"scalp_vertices": [...]}, anything else one index
// per line); vertices with scalpWeight >= 0.5. Atomic.
void writeScalpVertexList(const std::string& path, const HeadModel& head);

}  // namespace hairdig
