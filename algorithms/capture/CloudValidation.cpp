#include "algorithms/capture/CloudValidation.h"

#include "model/Error.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace hairdig {

namespace {

std::string mm(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.4g mm", v);
  return buf;
}

// Value at fraction q of the sorted values (nearest rank).
float quantile(std::vector<float>& v, double q) {
  const std::size_t k = std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

}  // namespace

CloudCheck validateCaptureCloud(const PointCloud& cloud, const std::string& source,
                                const CloudValidationOptions& o) {
  CloudCheck check;
  const std::size_t n = cloud.size();
  if (n == 0)
    throwInputError(source, "the point cloud is empty (likely cause: a failed reconstruction or a file "
                            "without vertices)");
  try {
    cloud.checkInvariants();
  } catch (const std::logic_error&) {
    throwInputError(source, "per-point attributes (normals, orientations, colours, confidence, labels) do "
                            "not have one entry per point (likely cause: a hand-edited or truncated file)");
  }
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(cloud.positions[i].squaredNorm()))
      throwInputError(source, "point " + std::to_string(i) +
                                  " has a non-finite position (NaN or Inf; likely cause: a failed "
                                  "triangulation exported unfiltered)");
  if (n < o.minPoints)
    throwInputError(source, "only " + std::to_string(n) + " points; a head capture needs at least " +
                                std::to_string(o.minPoints) + " (likely cause: the wrong file or a failed "
                                "reconstruction)");

  // Robust extent: per-axis 2nd..98th percentiles, so uniform outliers do not hide the scale.
  Eigen::Vector3f lo, hi;
  {
    std::vector<float> axis(n);
    for (int a = 0; a < 3; ++a) {
      for (std::size_t i = 0; i < n; ++i) axis[i] = cloud.positions[i][a];
      lo[a] = quantile(axis, 0.02);
      hi[a] = quantile(axis, 0.98);
    }
  }
  const float diag = (hi - lo).norm();
  check.robustDiagonalMm = diag;
  if (!(diag > 0)) {
    bool same = true;
    for (std::size_t i = 1; i < n && same; ++i) same = cloud.positions[i] == cloud.positions[0];
    if (same)
      throwInputError(source, "all " + std::to_string(n) + " points coincide (likely cause: a broken export)");
  }
  if (diag < o.centimetresBelowMm) {
    const bool metres = diag < o.metresBelowMm;
    check.unitsScaleHint = metres ? 1000.f : 10.f;
    const std::string reason = "the cloud spans only " + mm(diag) +
                               " (robust bounding-box diagonal), too small for a head in millimetres: it looks "
                               "like " + (metres ? "metres; pass --units m" : "centimetres; pass --units cm");
    if (o.throwOnWrongUnits) throwInputError(source, reason);
    check.warnings.push_back(formatInputError(source, reason));
  }
  if (diag > o.tooLargeAboveMm)
    check.warnings.push_back(formatInputError(
        source, "the cloud spans " + mm(diag) + ", larger than any head capture (likely cause: a whole-scene "
                "scan or units smaller than mm); the head fit may fail"));

  if (!cloud.hasOrientations()) {
    check.warnings.push_back(formatInputError(source, "the cloud has no orientations; they will be estimated"));
  } else {
    for (const auto& d : cloud.orientations) {
      const float s = d.squaredNorm();
      if (std::isfinite(s) && s >= 0.25f) ++check.usableOrientations;
    }
    check.orientationsUsable =
        static_cast<double>(check.usableOrientations) >= o.minUsableOrientations * static_cast<double>(n);
    if (!check.orientationsUsable)
      check.warnings.push_back(formatInputError(
          source, "only " + std::to_string(check.usableOrientations) + " of " + std::to_string(n) +
                      " orientations are finite and non-zero (likely cause: the reconstruction did not "
                      "export them); they will be estimated"));
  }
  if (cloud.hasNormals()) {
    std::size_t bad = 0;
    for (const auto& v : cloud.normals)
      if (!std::isfinite(v.squaredNorm()) || v.squaredNorm() < 0.25f) ++bad;
    if (bad > 0)
      check.warnings.push_back(formatInputError(
          source, std::to_string(bad) + " normals are non-finite or zero; they will be re-estimated there"));
  }
  if (cloud.hasConfidence()) {
    std::size_t bad = 0;
    for (float c : cloud.confidence)
      if (!std::isfinite(c) || c < 0) ++bad;
    if (bad > 0)
      check.warnings.push_back(formatInputError(
          source, std::to_string(bad) + " confidences are negative or non-finite; they count as 0"));
  }
  return check;
}

}  // namespace hairdig
