#include "algorithms/common/StrandResample.h"

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace hairdig {

namespace {

// Appends strand i of `in` resampled to n points (with its attributes) to the flat arrays.
void resampleOne(const Hairstyle& in, std::size_t i, std::size_t n, std::vector<double>& cum, std::vector<Vec3f>& pts,
                 std::vector<float>& th, std::vector<Vec3f>& col) {
  const std::size_t b = in.strandBegin(i), m = in.strandSize(i);
  const auto& P = in.points();
  cum.assign(m, 0.0);
  for (std::size_t k = 1; k < m; ++k) cum[k] = cum[k - 1] + (P[b + k] - P[b + k - 1]).cast<double>().norm();
  const double total = cum.back();
  std::size_t seg = 1;
  for (std::size_t j = 0; j < n; ++j) {
    std::size_t k0 = 0, k1 = 0;  // interpolate between input points k0 and k1 at fraction t
    double t = 0.0;
    if (j == n - 1) {
      k0 = k1 = m - 1;
    } else if (j > 0 && total > 0) {
      const double s = total * double(j) / double(n - 1);
      while (seg + 1 < m && cum[seg] < s) ++seg;
      k0 = seg - 1;
      k1 = seg;
      const double len = cum[k1] - cum[k0];
      t = len > 0 ? std::clamp((s - cum[k0]) / len, 0.0, 1.0) : 0.0;
    }
    auto lerp3 = [&](const Vec3f& a, const Vec3f& c) {
      return t == 0.0 ? a : Vec3f(((1.0 - t) * a.cast<double>() + t * c.cast<double>()).cast<float>());
    };
    pts.push_back(lerp3(P[b + k0], P[b + k1]));
    if (in.hasThickness())
      th.push_back(float((1.0 - t) * in.thickness()[b + k0] + t * in.thickness()[b + k1]));
    if (in.hasColors()) col.push_back(lerp3(in.colors()[b + k0], in.colors()[b + k1]));
  }
}

}  // namespace

Hairstyle resampleStrands(const Hairstyle& in, std::size_t n) {
  if (n < 2) throw std::invalid_argument("resampleStrands: need at least 2 points per strand");
  std::vector<Vec3f> pts, col;
  std::vector<float> th;
  std::vector<std::uint32_t> offsets{0};
  std::size_t total = 0;
  for (std::size_t i = 0; i < in.strandCount(); ++i) total += in.strandSize(i) < 2 ? in.strandSize(i) : n;
  pts.reserve(total);
  if (in.hasThickness()) th.reserve(total);
  if (in.hasColors()) col.reserve(total);
  std::vector<double> cum;
  for (std::size_t i = 0; i < in.strandCount(); ++i) {
    if (in.strandSize(i) < 2) {
      for (std::size_t k = in.strandBegin(i); k < in.strandEnd(i); ++k) {
        pts.push_back(in.points()[k]);
        if (in.hasThickness()) th.push_back(in.thickness()[k]);
        if (in.hasColors()) col.push_back(in.colors()[k]);
      }
    } else {
      resampleOne(in, i, n, cum, pts, th, col);
    }
    offsets.push_back(std::uint32_t(pts.size()));
  }
  Hairstyle out;
  out.assign(std::move(pts), std::move(offsets));
  out.thickness() = std::move(th);
  out.colors() = std::move(col);
  out.checkInvariants();
  return out;
}

}  // namespace hairdig
