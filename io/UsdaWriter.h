// Strands as a USD ASCII layer (.usda) with one UsdGeomBasisCurves prim "hair": uniform token
// type = "linear", int[] curveVertexCounts, point3f[] points, float[] widths (interpolation
// "vertex" from the per-point thickness when present, else one "constant" width), float3[] extent,
// and color3f[] primvars:displayColor ("vertex") when the style has colours. Stage metadata
// metersPerUnit and upAxis ("Y", or "Z" for strands already rotated to z up). Opens in usdview, Blender and Houdini. USD linear curves need
// at least two vertices, so strands with fewer points are left out.
#pragma once

#include "io/StrandFile.h"

#include <string>

namespace hairdig {

// hs in millimetres, y up; written with metersPerUnit = 0.001. widthMm: the constant width used
// when the style has no thickness.
void writeUsdaCurves(const std::string& path, const Hairstyle& mm, float widthMm = 0.07f);

// The same for raw coordinates in the given units (metersPerUnit 0.001, 0.01 or 1); width in
// those units; `up` is the axis the coordinates have up (recorded as upAxis).
std::string serializeUsdaCurves(const Hairstyle& hs, LengthUnit units, float width, UpAxis up = UpAxis::Y);
void writeUsdaCurves(const std::string& path, const Hairstyle& hs, LengthUnit units, float width,
                     UpAxis up = UpAxis::Y);

}  // namespace hairdig
