// PiecewiseHelix: depth from a strand's 2-D projection (thesis sec. 5.4.2, after Cherin et al.
// 2014): a G1-continuous curve of `segments` helical pieces of equal arc length, piece k with
// constant curvature kappa_k and torsion tau_k (1/mm), starting at the strand's root with a
// rotated initial Frenet frame. A piece is integrated in closed form: with the Darboux vector
// W = tau T0 + kappa B0 and w = |W|, T(s) = rot(W, w s) T0 and
//   r(s) = r0 + f1 T0 + f2 (W x T0) + f3 W (W . T0),
//   f1 = sin(ws)/w, f2 = (1 - cos ws)/w^2, f3 = (ws - sin ws)/w^3   (Taylor series for small ws).
// Fitting (Ceres, automatic derivatives, Levenberg-Marquardt): the projections of the curve's
// samples (at the strand's own arc lengths) match the strand's projected 2-D samples, with a
// weak prior depthWeight keeping each sample's camera depth near the strand's (the 2-D data fix
// only two of three coordinates) and a small curvature/torsion regulariser. The fitted curve
// starts at the strand's root (the translation step of 5.4.2).
#pragma once

#include "model/Camera.h"
#include "model/Hairstyle.h"

#include <span>
#include <vector>

namespace hairdig {

struct PiecewiseHelixOptions {
  int segments = 4;             // helical pieces
  int maxIterations = 40;       // Levenberg-Marquardt iterations
  double depthWeight = 0.05;    // px per mm of depth deviation from the input strand
  double curvatureWeight = 20;  // px per (1/mm) of curvature / torsion (regulariser)
};

struct PiecewiseHelix {
  std::vector<Vec3f> points;      // the fitted curve at the input's arc lengths (world mm)
  std::vector<double> kappa, tau; // per piece (1/mm)
  double rmsPx = 0;               // RMS reprojection error of the fit (px)
};

// strand: >= 3 points (world mm). Returns the input unchanged (rmsPx = 0) when it is degenerate.
PiecewiseHelix fitPiecewiseHelix(std::span<const Vec3f> strand, const Camera& camera,
                                 const PiecewiseHelixOptions& options);

}  // namespace hairdig
