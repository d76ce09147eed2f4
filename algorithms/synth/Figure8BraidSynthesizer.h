// Figure8BraidSynthesizer: a second, independent generator of braided captures (`synth braid
// --model figure8`), so that chapter 4's fitting can be checked on braids it was not built from. It shares no geometry code with BraidSynthesizer / BraidModel.
//
// Braid (world mm, default-head frame, y up, face +z): three strands on the classic figure-eight
// about a curved axis. The axis hangs from an anchor behind the head and bends backwards (away
// from the body, about the world x axis) by `bend` radians over its arc length L:
//   T(u) = (0, -cos th(u), -sin th(u)),  th(u) = bend * u / L,  B = (1, 0, 0),  N = B x T
// (N points away from the body, toward the scanner behind). The pattern phase advances with a
// period that changes linearly from periodMm at the top to periodEndMm at the end (a braid
// loosens or tightens along its length), phi(u) = 2 pi int_0^u du' / P(u'), and strand i sits at
//   c_i(u) = A(u) + w(u) [ a sin(s_i) B + b (sin(2 s_i) + skew cos(s_i)) N ],  s_i = phi(u) + 2 pi i / 3,
// w(u) = 1 - taper u / L. (The skew term tilts the figure-eight: strands that cross off-centre.)
// Fibres: `fibresPerStrand` per strand at a fixed offset in its tube (radius tubeRadiusMm x w):
// offset = r rho (cos theta e1 + aspect sin theta e2), e1 the width direction B made
// perpendicular to the strand's tangent, e2 = tangent x e1, rho = sqrt(U) (uniform in the
// ellipse; aspect < 1 flattens the strands in depth). Tubes of neighbouring strands may overlap
// at the crossings of a tight braid (the fibres mix there, as in real braids).
// Loose fibres: looseFibres chords draped over the braid's outside (N side), 0.5-2 mm above an
// elliptical dome over its cross-section (semi-axes (a + r) w, (b + r) w), 20-60 mm long, at
// +-35 deg to the axis; they are clutter, not truth.
// Scan: one orthographic depth camera behind the braid looking along +z (a one-sided scan):
// fibre samples every 0.25 mm are splatted into a pixelMm grid over (x, y); each pixel keeps its
// nearest sample (the visible layer). Pixels inside the occluder (a band across the braid of
// arc length occlusionMm starting at occlusionAt x L, e.g. a hand or a hair tie) are dropped.
// Each point gets Gaussian noise (noiseMm per axis), its fibre tangent with orientationNoiseDeg
// of angular noise and a random sign, a normal toward the camera (perpendicular to the tangent).
// Outliers (outlierFraction of the final cloud) are uniform in the points' inflated bounding box.
// Scale lines (as a user would draw them on the visible surface, at L/3): width across the
// braid's silhouette (2 (a + r) w), one period along the front, thickness 2 (b + r) w along N at
// the silhouette, both ends 1.5 mm toward the camera (the visible rim); with visibleThicknessLine
// only from the front to the silhouette's depth, (b + r) w.
// Output: a BraidSynthResult; hairCloud = the whole scan (fibre points and outliers, labels 0 and
// 2): this generator's scans are uncleaned. strandTube = -1 for loose fibres.
#pragma once

#include "algorithms/synth/BraidSynthesizer.h"

#include <cstdint>

namespace hairdig {

struct Figure8BraidOptions {
  float lengthMm = 180.f;        // axis arc length (mm)
  float periodMm = 52.f;         // pattern period at the top of the braid (mm)
  float periodEndMm = 52.f;      // ... at its end (mm); linear in arc length between
  float halfWidthMm = 13.f;      // a: centerline half-width amplitude (mm)
  float depthMm = 5.5f;          // b: centerline depth amplitude of the figure-eight (mm)
  float skew = 0.f;              // tilt of the figure-eight (dimensionless, see the header)
  float tubeRadiusMm = 4.5f;     // fibres lie inside tubes of this radius (mm)
  float fibreAspect = 1.f;       // strand cross-section: depth / width of the fibre ellipse, (0, 1]
  float bend = 0.6f;             // backward bend of the axis over its length (rad)
  float taper = 0.2f;            // width, depth and tube radius shrink to (1 - taper) at the end, [0, 0.8]
  int fibresPerStrand = 400;
  int looseFibres = 0;           // chords over the braid (clutter)
  float occlusionMm = 0.f;       // arc length of the occluding band (0 = none)
  float occlusionAt = 0.55f;     // its start, as a fraction of the length
  float pixelMm = 1.f;           // depth-camera pixel (~ point spacing, mm)
  float noiseMm = 0.4f;          // Gaussian position noise per axis (mm)
  float orientationNoiseDeg = 8.f;
  float outlierFraction = 0.03f; // of the final cloud, in [0, 0.5]
  // The thickness line as a user draws it on a one-sided scan: from the front to the depth of the
  // silhouette only ((b + r) w, half the true thickness); false = the true thickness.
  bool visibleThicknessLine = false;
  std::uint64_t seed = 1;
};

// Throws InputError on bad options. Deterministic for a seed (any thread count).
BraidSynthResult synthesizeFigure8Braid(const HeadModel& head, const Figure8BraidOptions& options, Progress& progress);

}  // namespace hairdig
