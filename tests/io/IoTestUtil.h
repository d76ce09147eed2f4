// Helpers shared by the io tests: a per-test temporary directory, deterministic test styles and
// clouds, byte-exact comparisons, and an allocation probe (the largest single operator-new request
// since the last reset; see AllocationProbe.cpp).
#pragma once

#include "model/Error.h"
#include "model/Hairstyle.h"
#include "model/PointCloud.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <unistd.h>

namespace hairdig::test {

// Removes a test's temporary folder when the test ends.
struct RemoveAll {
  std::filesystem::path dir;
  ~RemoveAll() {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
};

// The message of the InputError f throws, or a marker saying it threw something else or nothing.
template <typename F>
std::string inputErrorOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("<not an InputError> ") + e.what();
  }
  return "<no error>";
}

void resetLargestAllocation();
std::size_t largestAllocation();

inline std::filesystem::path tempDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  auto dir = std::filesystem::temp_directory_path() /
             ("hairdig_io_" + std::to_string(::getpid()) + "_" + info->test_suite_name() + "_" + info->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// Strands of 1..maxPoints points (one single-point strand included), coordinates ~ scale.
inline Hairstyle makeStyle(std::size_t strands, bool thickness, bool colors, float scale = 100.f,
                           std::size_t maxPoints = 12, unsigned seed = 7) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.f, 1.f);
  std::uniform_int_distribution<std::size_t> len(2, maxPoints);
  Hairstyle hs;
  for (std::size_t i = 0; i < strands; ++i) {
    const std::size_t n = i == 1 ? 1 : len(rng);
    std::vector<Vec3f> p(n);
    std::vector<float> t;
    std::vector<Vec3f> c;
    for (auto& q : p) q = Vec3f(u(rng), u(rng), u(rng)) * scale;
    if (thickness)
      for (std::size_t k = 0; k < n; ++k) t.push_back(0.05f + 0.01f * std::abs(u(rng)));
    if (colors)
      for (std::size_t k = 0; k < n; ++k) c.emplace_back(std::abs(u(rng)), std::abs(u(rng)), std::abs(u(rng)));
    hs.addStrand(p, t, c);
  }
  return hs;
}

template <class T>
bool bitwiseEqual(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

inline void expectSameStyle(const Hairstyle& a, const Hairstyle& b) {
  EXPECT_EQ(a.offsets(), b.offsets());
  EXPECT_TRUE(bitwiseEqual(a.points(), b.points()));
  EXPECT_TRUE(bitwiseEqual(a.thickness(), b.thickness()));
  EXPECT_TRUE(bitwiseEqual(a.colors(), b.colors()));
}

inline std::string readBytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline void writeBytes(const std::filesystem::path& p, const std::string& s) {
  std::ofstream out(p, std::ios::binary);
  out.write(s.data(), std::streamsize(s.size()));
}

template <class T>
void putLE(std::string& s, std::size_t at, T v) {
  std::memcpy(s.data() + at, &v, sizeof(T));
}

// True when no file named like an AtomicFile temporary is left in dir.
inline bool noTemporaries(const std::filesystem::path& dir) {
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().filename().string().find(".tmp-") != std::string::npos) return false;
  return true;
}

}  // namespace hairdig::test
