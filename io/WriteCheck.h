// WriteCheck: what every strand, point-cloud and mesh writer checks before it writes a byte: every
// coordinate is finite and within kMaxCoordinateMm of the origin on each axis, and every other
// float it stores (normals, thickness, colours, texture coordinates) is finite. A violation is a
// bug of the stage that produced the data, not bad user input, so it throws WriteRefused (a
// std::runtime_error: the CLI exits 1 "internal error") naming the file, the element and its
// value; nothing is written (the writers are atomic). DCC tools frame the whole scene on import,
// so one stray vertex at 10^36 m makes the rest of a file unusable.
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
[[noreturn]] inline void refuse(const std::string& path, const char* what, std::size_t i, const float* v, int n,
                                const std::string& why) {
  std::string s = path + ": refusing to write " + what + " " + std::to_string(i) + " (";
  for (int k = 0; k < n; ++k) s += (k ? ", " : "") + std::to_string(v[k]);
  throw WriteRefused(s + "): " + why);
}
}  // namespace writecheck_detail

// Positions in file units of `mmPerUnit` millimetres (1 for mm, 1000 for metres).
inline void checkWritableCoordinates(const std::string& path, std::span<const Vec3f> pts, double mmPerUnit = 1.0,
                                     const char* what = "point") {
  const double limit = kMaxCoordinateMm / mmPerUnit;
  for (std::size_t i = 0; i < pts.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      const float c = pts[i][k];
      if (!std::isfinite(c)) writecheck_detail::refuse(path, what, i, pts[i].data(), 3, "not a finite number");
      if (std::abs(double(c)) > limit)
        writecheck_detail::refuse(path, what, i, pts[i].data(), 3,
                                  "more than 10 km (kMaxCoordinateMm) from the origin; a stage went wrong");
    }
}

// Any other per-element floats (n per element): finite.
inline void checkWritableFinite(const std::string& path, const float* v, std::size_t elements, int n, const char* what) {
  for (std::size_t i = 0; i < elements; ++i)
    for (int k = 0; k < n; ++k)
      if (!std::isfinite(v[i * std::size_t(n) + std::size_t(k)]))
        writecheck_detail::refuse(path, what, i, v + i * std::size_t(n), n, "not a finite number");
}

// A hairstyle's points (in file units), thickness and colours.
inline void checkWritableHairstyle(const std::string& path, const Hairstyle& hs, double mmPerUnit) {
  checkWritableCoordinates(path, hs.points(), mmPerUnit);
  checkWritableFinite(path, hs.thickness().data(), hs.thickness().size(), 1, "thickness");
  checkWritableFinite(path, hs.colors().empty() ? nullptr : hs.colors()[0].data(), hs.colors().size(), 3, "colour");
}

}  // namespace hairdig
