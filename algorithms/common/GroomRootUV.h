// GroomRootUV: the head-mesh UV under each strand's root, for Unreal's groom_root_uv attribute
// ("Alembic for Grooms" 1.5: per curve, float2, the root's position in the head's UV space, which
// the groom binding and root-UV-driven materials read). For a root r the closest point c of the
// head's world mesh (MeshDistance, CGAL AABB tree) lies on a triangle (a, b, d) with texcoords
// (ta, tb, td); its barycentric coordinates (wa, wb, wd), c = wa a + wb b + wd d, give
// uv = wa ta + wb tb + wd td. Inputs: strands in world mm, a head whose mesh has one texcoord per
// vertex (an .obj with `vt`); output: one UV per strand (a strand without points gets (0, 0)),
// empty when the mesh has no texcoords. Deterministic (each strand independent, in parallel).
#pragma once

#include "model/Hairstyle.h"
#include "model/HeadModel.h"

#include <vector>

namespace hairdig {

std::vector<Vec2f> groomRootUVs(const Hairstyle& strands, const HeadModel& head);

// Barycentric coordinates of p (on or near the triangle a b c) with respect to it; degenerate
// triangles fall back to the nearest vertex's weight 1.
Eigen::Vector3f barycentricCoordinates(const Vec3f& p, const Vec3f& a, const Vec3f& b, const Vec3f& c);

}  // namespace hairdig
