// StrandMetrics: point-wise precision / recall / F1 of a reconstructed hairstyle against a ground
// truth, plus plausibility measures. The thesis evaluates its results visually (e.g. ch. 3.7,
// 5.5.3); for scripted regression on synthetic ground truth we use the quantitative strand metric
// of later strand-reconstruction work (e.g. Neural Haircut, ICCV 2023): a point is correct when a
// point of the other style lies within a distance threshold and their strand directions differ by
// less than an angle threshold, at (2 mm, 20 deg), (3 mm, 30 deg), (4 mm, 40 deg).
//
// Definitions (all distances in mm, angles in degrees; strands with < 2 points are ignored):
// - tangent of a strand point: central difference along its strand (one-sided at the ends),
//   normalised; orientations are compared sign-agnostically: angle(a, b) = acos(|a . b|).
// - precision(d, a): fraction of predicted points with a truth point within distance <= d whose
//   tangent differs by an angle < a. recall(d, a): fraction of truth points with such a predicted
//   point. f1 = 2PR / (P + R), 0 when both are 0.
// - recall_visible: recall over EvalOptions::visible (the truth points the capture could see);
//   its orientations are used when present, else the tangent of the nearest truth strand point.
// - rooted_fraction: fraction of predicted strands whose root lies within rootDistanceMm of the
//   truth's scalp: the scalp faces of `head` (world coordinates) when given (and
//   rootedAgainstHeadScalp), else the surface
//   sampled by the truth roots (distance to the nearest truth root, or, when the root projects
//   inside the footprint of its rootPlaneNeighbours nearest truth roots, the smaller distance to
//   their least-squares plane, so sparse roots do not count as far).
// - inside_head_fraction: fraction of predicted points inside the head mesh deeper than
//   insideToleranceMm (a root lying on the scalp is not a penetration); 0 with
//   insideHeadKnown = false without a head.
// - length_histogram_distance: total variation distance 0.5 * sum |p_i - q_i| between the
//   normalised histograms of strand lengths (bins of lengthBinMm starting at 0); 0 = same
//   distribution, 1 = disjoint.
// Parallel (oneTBB); every count is an integer reduction, so results do not depend on the
// thread count.
#pragma once

#include "model/Hairstyle.h"
#include "model/HeadModel.h"
#include "model/PointCloud.h"
#include "model/Progress.h"

#include <nlohmann/json_fwd.hpp>

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

namespace hairdig {

struct EvalThreshold {
  float distanceMm = 2.f;   // mm, > 0
  float angleDeg = 20.f;    // degrees, in (0, 180]; sign-agnostic angles are <= 90
};

struct EvalOptions {
  // The (distance, angle) pairs scored; at most 64.
  std::vector<EvalThreshold> thresholds = {{2.f, 20.f}, {3.f, 30.f}, {4.f, 40.f}};
  // Truth points the capture could see (positions, optional orientations); nullptr = no
  // recall_visible.
  const PointCloud* visible = nullptr;
  // Head in the truth's frame (its transform applied); nullptr = rooted against truth roots and
  // no inside-head test.
  const HeadModel* head = nullptr;
  // Rooted against the head's scalp (true) or against the truth roots (false). The CLI passes
  // the default head for inside_head_fraction when there is no --head and sets this false then,
  // so that any head works for rooted_fraction (DESIGN: "else the surface sampled by the roots").
  bool rootedAgainstHeadScalp = true;
  float rootDistanceMm = 5.f;     // mm, a root within this of the scalp counts as rooted
  float lengthBinMm = 10.f;       // mm, width of the strand-length histogram bins
  int rootPlaneNeighbours = 8;    // truth roots used for the local scalp plane (no head)
  float insideToleranceMm = 0.5f; // mm, points less deep than this inside the head count as on it
};

struct ThresholdScores {
  EvalThreshold t;
  double precision = 0, recall = 0, f1 = 0;
  std::optional<double> recallVisible;
};

struct EvalResult {
  std::vector<ThresholdScores> thresholds;
  double rootedFraction = 0;
  double insideHeadFraction = 0;
  double lengthHistogramDistance = 0;
  std::size_t strands = 0;   // strands of the prediction (all, including 1-point strands)
  std::size_t points = 0;    // points of the prediction (all)
  bool insideHeadKnown = false;
};

// Throws InputError on invalid options (non-positive distance, angle outside (0, 180], ...);
// CancelledError when progress is cancelled.
EvalResult evaluateStrands(const Hairstyle& pred, const Hairstyle& truth, const EvalOptions& options,
                           Progress& progress);

// {"thresholds": [{"distance_mm", "angle_deg", "precision", "recall", "recall_visible" (null
// without a visible cloud), "f1"}, ...], "rooted_fraction", "inside_head_fraction",
// "length_histogram_distance", "strands", "points"}, keys in exactly this order.
nlohmann::ordered_json evalResultToJson(const EvalResult& r);

// Unit tangent of every point (central differences along its strand, one-sided at the ends);
// zero for points of 1-point strands and for degenerate (repeated) points.
std::vector<Eigen::Vector3f> strandTangents(const Hairstyle& style);

// Total variation distance between the normalised strand-length histograms (bins of binMm mm);
// strands with < 2 points are ignored. 0 when both are empty, 1 when exactly one is.
double lengthHistogramDistance(const Hairstyle& a, const Hairstyle& b, float binMm);

}  // namespace hairdig
