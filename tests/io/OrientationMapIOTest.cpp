#include "io/OrientationMapIO.h"

#include "io/ImageIO.h"

#include "model/Error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace hairdig;
namespace fs = std::filesystem;

TEST(OrientationMapIO, RoundTripKeepsAnglesToSixteenBits) {
  OrientationMap m(37, 23);
  for (int y = 0; y < m.height; ++y)
    for (int x = 0; x < m.width; ++x) {
      const std::size_t i = m.index(x, y);
      m.angle[i] = std::fmod(0.013f * float(i), 3.1415926f);
      m.confidence[i] = (x + y) % 3 == 0 ? 0.f : 0.25f + 0.01f * float(y);
    }
  const fs::path p = fs::temp_directory_path() / ("orient-" + std::to_string(::getpid()) + ".png");
  writeOrientationMap(p.string(), m);
  const OrientationMap r = readOrientationMap(p.string());
  fs::remove(p);
  ASSERT_EQ(r.width, 37);
  ASSERT_EQ(r.height, 23);
  for (std::size_t i = 0; i < m.angle.size(); ++i) {
    EXPECT_LT(orientationAngleDifference(r.angle[i], m.angle[i]), 3.1416f / 65535.f) << i;
    EXPECT_NEAR(r.confidence[i], m.confidence[i], 1.0f / 65535.f) << i;
    EXPECT_GE(r.angle[i], 0.f);
    EXPECT_LT(r.angle[i], 3.14159266f);
  }
}

TEST(OrientationMapIO, RejectsOrdinaryImagesAndGarbage) {
  const fs::path p = fs::temp_directory_path() / ("orient-bad-" + std::to_string(::getpid()) + ".png");
  { std::ofstream(p, std::ios::binary) << "not a png"; }
  try {
    readOrientationMap(p.string());
    FAIL() << "garbage accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos);
  }
  writePhoto(p.string(), Photo::blank(8, 8, 3, 128));   // an 8-bit photo is not an orientation map
  EXPECT_THROW(readOrientationMap(p.string()), InputError);
  fs::remove(p);
  EXPECT_THROW(readOrientationMap("/nonexistent/dir/o.png"), InputError);
}
