// HairShading: the lighting helpers of the photo renderer.
// A hair density grid (mm of strand per mm^3 in a ScalarGrid) answers the two questions of an
// opacity-shadow-map approximation (Kim & Neumann 2001, "Opacity shadow maps"): how much light
// reaches a point through the hair (Beer-Lambert transmittance exp(-sigma * integral of density)
// along the ray to the light) and how buried a point is in the hair volume (density occlusion).
// hairKajiyaKay() evaluates Kajiya-Kay diffuse + two shifted Kajiya-Kay specular lobes for one light
// (the Marschner R and TRT lobes as approximated by Scheuermann, "Hair rendering and shading", 2004).
#pragma once

#include "model/Grid3.h"
#include "model/Hairstyle.h"

#include <Eigen/Core>

#include <span>

namespace hairdig {

// Splats every segment's length into voxels of voxelMm (enlarged so no axis exceeds maxCells),
// with a 3-voxel empty margin, and smooths once with a [1 2 1] kernel per axis. Empty grid for
// a style without segments.
ScalarGrid hairDensityGrid(const Hairstyle& hair, float voxelMm, int maxCells = 256);
// Separable box blur of the given radius (voxels), repeated `passes` times.
ScalarGrid boxBlurred(const ScalarGrid& grid, int radius, int passes);
// A typical density inside the hair: the 75th percentile of voxels above 2 % of the maximum.
float referenceDensity(const ScalarGrid& density);
// Integral of the density along p + s * dir for s in [startMm, maxMm] inside the grid (dir unit).
float opticalPath(const ScalarGrid& density, const Eigen::Vector3f& p, const Eigen::Vector3f& dir, float startMm,
                  float maxMm);
// Transmittance exp(-sigma * opticalPath) toward the light `dir`, precomputed on a grid coarser by
// `coarsen`; sampled trilinearly it is the key-light visibility through the hair at any point.
// When `needed` is not empty, only the cells around those points are computed (the rest stay 1).
ScalarGrid lightTransmittance(const ScalarGrid& density, const Eigen::Vector3f& dir, float sigma, float maxMm,
                              int coarsen = 2, std::span<const std::span<const Eigen::Vector3f>> needed = {});

// One light on a strand point. T: unit tangent (root -> tip); N: unit normal of the hair surface
// (perpendicular to T, outward); V: unit direction to the eye; L: unit direction to the light.
// diffuse: Kajiya-Kay sin(T, L), softened on the side of the hair facing away from the light;
// primary / secondary: Kajiya-Kay specular sin(T', H)^e with the tangent T' shifted by shift1 /
// shift2 along N (exponents e1 / e2), masked on the unlit side.
struct StrandLighting {
  float diffuse = 0, primary = 0, secondary = 0;
};
StrandLighting hairKajiyaKay(const Eigen::Vector3f& T, const Eigen::Vector3f& N, const Eigen::Vector3f& V,
                             const Eigen::Vector3f& L, float shift1, float e1, float shift2, float e2);

// sRGB <-> linear for one channel in [0,1].
float srgbToLinear(float c);
float linearToSrgb(float c);
// Per channel.
Eigen::Vector3f srgbToLinear(const Eigen::Vector3f& c);

}  // namespace hairdig
