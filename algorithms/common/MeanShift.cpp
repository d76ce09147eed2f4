#include "algorithms/common/MeanShift.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hairdig {

MeanShift::MeanShift(int dim, std::vector<float> points, std::vector<float> weights, MeanShiftOptions options)
    : dim_(dim), points_(std::move(points)), weights_(std::move(weights)), options_(options) {
  if (dim_ < 1 || points_.size() % static_cast<std::size_t>(dim_) != 0)
    throw std::invalid_argument("MeanShift: point array is not a multiple of the dimension");
  const std::size_t n = points_.size() / static_cast<std::size_t>(dim_);
  if (weights_.empty()) weights_.assign(n, 1.f);
  if (weights_.size() != n) throw std::invalid_argument("MeanShift: one weight per point");
  active_.assign(n, 1);
}

int MeanShift::activeCount() const {
  int c = 0;
  for (auto a : active_) c += a;
  return c;
}

double MeanShift::density(const float* x) const {
  const double s2 = double(options_.bandwidth) * options_.bandwidth;
  double rho = 0;
  for (int i = 0; i < size(); ++i) {
    if (!active_[static_cast<std::size_t>(i)]) continue;
    const float* p = point(i);
    double d2 = 0;
    for (int k = 0; k < dim_ && d2 < s2; ++k) d2 += double(p[k] - x[k]) * (p[k] - x[k]);
    if (d2 < s2) rho += weights_[static_cast<std::size_t>(i)] * (1.0 - d2 / s2);
  }
  return rho;
}

std::vector<int> MeanShift::within(const float* x) const {
  const double s2 = double(options_.bandwidth) * options_.bandwidth;
  std::vector<int> out;
  for (int i = 0; i < size(); ++i) {
    if (!active_[static_cast<std::size_t>(i)]) continue;
    const float* p = point(i);
    double d2 = 0;
    for (int k = 0; k < dim_ && d2 < s2; ++k) d2 += double(p[k] - x[k]) * (p[k] - x[k]);
    if (d2 < s2) out.push_back(i);
  }
  return out;
}

double MeanShift::seek(float* x) const {
  const double s2 = double(options_.bandwidth) * options_.bandwidth;
  std::vector<double> m(static_cast<std::size_t>(dim_));
  for (int it = 0; it < options_.maxIterations; ++it) {
    std::fill(m.begin(), m.end(), 0.0);
    double ws = 0;
    for (int i = 0; i < size(); ++i) {
      if (!active_[static_cast<std::size_t>(i)]) continue;
      const float* p = point(i);
      double d2 = 0;
      for (int k = 0; k < dim_ && d2 < s2; ++k) d2 += double(p[k] - x[k]) * (p[k] - x[k]);
      if (d2 >= s2) continue;
      const double w = weights_[static_cast<std::size_t>(i)];
      ws += w;
      for (int k = 0; k < dim_; ++k) m[static_cast<std::size_t>(k)] += w * p[k];
    }
    if (ws <= 0) return 0.0;
    double move2 = 0;
    for (int k = 0; k < dim_; ++k) {
      const double nx = m[static_cast<std::size_t>(k)] / ws;
      move2 += (nx - x[k]) * (nx - x[k]);
      x[k] = static_cast<float>(nx);
    }
    if (move2 < double(options_.tolerance) * options_.tolerance) break;
  }
  return density(x);
}

}  // namespace hairdig
