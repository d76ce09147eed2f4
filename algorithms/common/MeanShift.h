// MeanShift: weighted mean-shift mode seeking with the Epanechnikov kernel (thesis Sec. 3.4,
// Eq. 3.5-3.6, after Comaniciu & Meer 2002). The density of a point x is
//   rho(x) = sum_i w_i K(|x - x_i| / sigma),  K(u) = 1 - u^2 for 0 <= u < 1, else 0,
// where w_i is the scale C of vote i (Eq. 3.5 scales the density by the number of example samples
// matched; we attach that count to each vote). The shadow of the Epanechnikov kernel is the flat
// kernel, so one mean-shift step moves x to the w-weighted mean of the points within sigma.
// Points can be deactivated (vote removal during iterative mode extraction). Brute force over the
// points of one set: the caller splits votes by example index (their index coordinate differs by
// >= 100 > sigma, so different examples never share a kernel).
#pragma once

#include <cstdint>
#include <vector>

namespace hairdig {

struct MeanShiftOptions {
  float bandwidth = 5.f;     // sigma, in the units of the points
  int maxIterations = 100;   // mean-shift steps per seed
  float tolerance = 1e-3f;   // stop when a step moves less than this
};

class MeanShift {
 public:
  // points: n x dim row-major; weights: n values > 0 (empty = all 1).
  MeanShift(int dim, std::vector<float> points, std::vector<float> weights, MeanShiftOptions options = {});

  int dim() const { return dim_; }
  int size() const { return static_cast<int>(weights_.size()); }
  const float* point(int i) const { return points_.data() + static_cast<std::size_t>(i) * dim_; }
  bool active(int i) const { return active_[static_cast<std::size_t>(i)] != 0; }
  void setActive(int i, bool a) { active_[static_cast<std::size_t>(i)] = a ? 1 : 0; }
  int activeCount() const;

  // rho(x) over the active points.
  double density(const float* x) const;
  // Moves x (dim values) to the mode of its basin; returns rho at the result (0 when no active
  // point lies within sigma of the start).
  double seek(float* x) const;
  // Indices of the active points within sigma of x.
  std::vector<int> within(const float* x) const;

 private:
  int dim_;
  std::vector<float> points_, weights_;
  std::vector<std::uint8_t> active_;
  MeanShiftOptions options_;
};

}  // namespace hairdig
