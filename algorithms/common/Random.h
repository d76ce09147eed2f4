// Deterministic random numbers. Every parallel item derives its own generator from
// (seed, item index) with splitmix64, so results never depend on the thread count.
#pragma once

#include <cstdint>
#include <random>

namespace hairdig {

inline std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

using Rng = std::mt19937_64;

// A generator for item `index` of a job seeded with `seed` (streams are independent).
inline Rng itemRng(std::uint64_t seed, std::uint64_t index) {
  return Rng(splitmix64(seed ^ splitmix64(index + 0x632BE59BD9B4E019ull)));
}

inline float uniform01(Rng& r) { return std::uniform_real_distribution<float>(0.f, 1.f)(r); }
inline float uniform(Rng& r, float a, float b) { return std::uniform_real_distribution<float>(a, b)(r); }
inline float gaussian(Rng& r, float sigma = 1.f) { return std::normal_distribution<float>(0.f, sigma)(r); }

}  // namespace hairdig
