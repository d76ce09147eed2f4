// WispConnection: deformation of the unmatched segments of an example strand (thesis Sec. 3.5,
// Eq. 3.7). Given the example positions p~(s_i) and, for some samples, fixed target positions (the
// resampled ribbons), the free samples minimise
//   E = sum_i |(p_i - p_{i+1}) - (p~_i - p~_{i+1})|^2        (pairs of free samples of a segment)
//     + alpha sum_i |p_{i-1} - 2 p_i + p_{i+1}|^2             (free p_i; neighbours free or fixed)
// where the fixed neighbours p(s_0), p(s_N+1) of a segment enter the second term when they exist.
// The positional variant (Sec. 3.6, sketched examples) adds beta sum_i |p_i - p~_i|^2 over all
// samples (then nothing needs to be fixed). Solved as one sparse linear least-squares system per
// coordinate (normal equations, Eigen SimplicialLDLT).
#pragma once

#include "model/Hairstyle.h"

#include <cstdint>
#include <span>
#include <vector>

namespace hairdig {

struct WispConnectionOptions {
  float alpha = 5.f;          // smoothness weight of Eq. 3.7 (thesis: 5)
  float positionWeight = 0.f; // beta of the positional term (0 = plain Eq. 3.7)
};

// example: p~ (n samples); fixed[i] != 0 marks samples whose position is target[i]. Returns n
// positions (fixed ones copied). A segment without any fixed sample and without a positional term
// keeps the example positions (Eq. 3.7 alone does not determine its translation).
std::vector<Vec3f> connectWisp(std::span<const Vec3f> example, std::span<const Vec3f> target,
                               std::span<const std::uint8_t> fixed, const WispConnectionOptions& options);

}  // namespace hairdig
