// WriteCheck: what every strand, point-cloud and mesh writer checks before it writes a byte: every
// coordinate is finite and within kMaxCoordinateMm of the origin on each axis, and every other
// float it stores (normals, thickness, colours, texture coordinates) is finite. A violation is a
// bug of the stage that produced the data, not bad user input, so it throws WriteRefused (a
// std::runtime_error: the CLI exits 1 "internal error in stage 'S'", see RunReport) with
// "writing FILE: strand 12 point 3 (x, y, z) is not finite; nothing was written" (points of a
// cloud, vertices of a mesh likewise); nothing is written (the writers are atomic). DCC tools
// frame the whole scene on import, so one stray vertex at 10^36 m makes the rest of a file unusable.
#pragma once

#include "model/Hairstyle.h"

#include <cmath>
#include <span>
#include <stdexcept>
#include <string>

namespace hairdig {

// 10 km in millimetres: far beyond any head, hairstyle or set, so a larger coordinate means a stage
// diverged. A units mistake stays below it (a 2 m scene of millimetres read as metres is 2000 m).
inline constexpr double kMaxCoordinateMm = 1e7;

class WriteRefused : public std::runtime_error {
 public:
  explicit WriteRefused(const std::string& message) : std::runtime_error(message) {}
};

namespace writecheck_detail {
// "writing PATH: WHAT (v0, v1, v2) WHY; nothing was written".
[[noreturn]] inline void refuse(const std::string& path, const std::string& what, const float* v, int n,
                                const std::string& why) {
  std::string s = "writing " + path + ": " + what + " (";
  for (int k = 0; k < n; ++k) s += (k ? ", " : "") + std::to_string(v[k]);
  throw WriteRefused(s + ") " + why + "; nothing was written");
}
inline constexpr const char* kNotFinite = "is not finite";
inline constexpr const char* kTooFar = "is more than 10 km (kMaxCoordinateMm) from the origin: a stage went wrong";

// The reason a position cannot be written, or nullptr.
inline const char* badCoordinate(const Vec3f& p, double limit) {
  for (int k = 0; k < 3; ++k) {
    if (!std::isfinite(p[k])) return kNotFinite;
    if (std::abs(double(p[k])) > limit) return kTooFar;
  }
  return nullptr;
}
}  // namespace writecheck_detail

// Positions in file units of `mmPerUnit` millimetres (1 for mm, 1000 for metres).
inline void checkWritableCoordinates(const std::string& path, std::span<const Vec3f> pts, double mmPerUnit = 1.0,
                                     const char* what = "point") {
  const double limit = kMaxCoordinateMm / mmPerUnit;
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (const char* why = writecheck_detail::badCoordinate(pts[i], limit))
      writecheck_detail::refuse(path, std::string(what) + " " + std::to_string(i), pts[i].data(), 3, why);
}

// Any other per-element floats (n per element): finite.
inline void checkWritableFinite(const std::string& path, const float* v, std::size_t elements, int n, const char* what) {
  for (std::size_t i = 0; i < elements; ++i)
    for (int k = 0; k < n; ++k)
      if (!std::isfinite(v[i * std::size_t(n) + std::size_t(k)]))
        writecheck_detail::refuse(path, std::string(what) + " " + std::to_string(i), v + i * std::size_t(n), n,
                                  writecheck_detail::kNotFinite);
}

// A hairstyle's points (in file units), thickness and colours, named by strand and point within it.
inline void checkWritableHairstyle(const std::string& path, const Hairstyle& hs, double mmPerUnit) {
  const double limit = kMaxCoordinateMm / mmPerUnit;
  const bool t = hs.hasThickness(), c = hs.hasColors();
  auto where = [&](std::size_t s, std::size_t k, const char* suffix) {
    return "strand " + std::to_string(s) + " point " + std::to_string(k - hs.strandBegin(s)) + suffix;
  };
  for (std::size_t s = 0; s < hs.strandCount(); ++s)
    for (std::size_t k = hs.strandBegin(s); k < hs.strandEnd(s); ++k) {
      if (const char* why = writecheck_detail::badCoordinate(hs.points()[k], limit))
        writecheck_detail::refuse(path, where(s, k, ""), hs.points()[k].data(), 3, why);
      if (t && !std::isfinite(hs.thickness()[k]))
        writecheck_detail::refuse(path, where(s, k, " thickness"), &hs.thickness()[k], 1, writecheck_detail::kNotFinite);
      if (c && !hs.colors()[k].allFinite())
        writecheck_detail::refuse(path, where(s, k, " colour"), hs.colors()[k].data(), 3, writecheck_detail::kNotFinite);
    }
}

}  // namespace hairdig
