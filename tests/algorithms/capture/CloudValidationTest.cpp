#include "algorithms/capture/CloudValidation.h"

#include "algorithms/common/Random.h"
#include "model/Error.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

namespace hairdig {
namespace {

// A head-sized cloud: points on a sphere of radius 110 mm, orientations tangent to it.
PointCloud sphereCloud(std::size_t n, float radius = 110.f, bool orientations = true) {
  PointCloud c;
  for (std::size_t i = 0; i < n; ++i) {
    Rng rng = itemRng(3, i);
    Eigen::Vector3f v(gaussian(rng), gaussian(rng), gaussian(rng));
    v.normalize();
    c.positions.push_back(radius * v);
    if (orientations) c.orientations.push_back(v.cross(Eigen::Vector3f::UnitY()).normalized());
  }
  return c;
}

std::string errorOf(const PointCloud& c, const CloudValidationOptions& o = {}) {
  try {
    validateCaptureCloud(c, "scan.ply", o);
  } catch (const InputError& e) {
    return e.what();
  }
  return {};
}

TEST(CloudValidation, AcceptsAHeadSizedCloudWithOrientations) {
  const PointCloud c = sphereCloud(2000);
  const CloudCheck k = validateCaptureCloud(c, "scan.ply");
  EXPECT_TRUE(k.orientationsUsable);
  EXPECT_EQ(k.usableOrientations, 2000u);
  EXPECT_FLOAT_EQ(k.unitsScaleHint, 1.f);
  EXPECT_NEAR(k.robustDiagonalMm, std::sqrt(3.f) * 2 * 110 * 0.97f, 40.f);
  EXPECT_TRUE(k.warnings.empty());
}

TEST(CloudValidation, RejectsEmptyTinyAndNonFiniteClouds) {
  EXPECT_NE(errorOf(PointCloud{}).find("scan.ply: the point cloud is empty"), std::string::npos);
  EXPECT_NE(errorOf(sphereCloud(50)).find("only 50 points"), std::string::npos);
  PointCloud nan = sphereCloud(1000);
  nan.positions[17].y() = std::numeric_limits<float>::quiet_NaN();
  EXPECT_NE(errorOf(nan).find("point 17 has a non-finite position"), std::string::npos);
  PointCloud inf = sphereCloud(1000);
  inf.positions[999].x() = std::numeric_limits<float>::infinity();
  EXPECT_NE(errorOf(inf).find("point 999"), std::string::npos);
  PointCloud same = sphereCloud(1000);
  for (auto& p : same.positions) p = Eigen::Vector3f(1, 2, 3);
  EXPECT_NE(errorOf(same).find("coincide"), std::string::npos);
  PointCloud bad = sphereCloud(1000);
  bad.normals.resize(10);
  EXPECT_NE(errorOf(bad).find("one entry per point"), std::string::npos);
}

TEST(CloudValidation, DetectsMetresAndCentimetresDespiteOutliers) {
  PointCloud m = sphereCloud(3000);
  m.transform(0.001f, Eigen::Vector3f::Zero());
  // 1% far outliers (already in "mm") must not hide the metre scale.
  for (std::size_t i = 0; i < 30; ++i) m.positions[i] = Eigen::Vector3f(500.f * float(i), 0, 0);
  const std::string e = errorOf(m);
  EXPECT_NE(e.find("looks like metres; pass --units m"), std::string::npos) << e;
  PointCloud cm = sphereCloud(3000);
  cm.transform(0.1f, Eigen::Vector3f::Zero());
  EXPECT_NE(errorOf(cm).find("--units cm"), std::string::npos);
  CloudValidationOptions soft;
  soft.throwOnWrongUnits = false;
  const CloudCheck k = validateCaptureCloud(m, "scan.ply", soft);
  EXPECT_FLOAT_EQ(k.unitsScaleHint, 1000.f);
  ASSERT_FALSE(k.warnings.empty());
  EXPECT_NE(k.warnings[0].find("--units m"), std::string::npos);
}

TEST(CloudValidation, UnusableOrientationsAreAWarningNotAnError) {
  const CloudCheck none = validateCaptureCloud(sphereCloud(1000, 110.f, false), "scan.ply");
  EXPECT_FALSE(none.orientationsUsable);
  ASSERT_EQ(none.warnings.size(), 1u);
  EXPECT_NE(none.warnings[0].find("estimated"), std::string::npos);

  PointCloud zero = sphereCloud(1000);
  for (std::size_t i = 0; i < 700; ++i)
    zero.orientations[i] = i % 2 ? Eigen::Vector3f::Zero()
                                 : Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN());
  const CloudCheck k = validateCaptureCloud(zero, "scan.ply");
  EXPECT_FALSE(k.orientationsUsable);
  EXPECT_EQ(k.usableOrientations, 300u);

  PointCloud few = sphereCloud(1000);
  for (std::size_t i = 0; i < 300; ++i) few.orientations[i] = Eigen::Vector3f::Zero();
  EXPECT_TRUE(validateCaptureCloud(few, "scan.ply").orientationsUsable);
}

TEST(CloudValidation, WarnsAboutBadNormalsAndConfidence) {
  PointCloud c = sphereCloud(1000);
  c.normals.assign(1000, Eigen::Vector3f::UnitY());
  c.normals[3] = Eigen::Vector3f::Zero();
  c.confidence.assign(1000, 0.5f);
  c.confidence[4] = -1.f;
  const CloudCheck k = validateCaptureCloud(c, "scan.ply");
  ASSERT_EQ(k.warnings.size(), 2u);
  EXPECT_NE(k.warnings[0].find("1 normals"), std::string::npos);
  EXPECT_NE(k.warnings[1].find("1 confidences"), std::string::npos);
}

}  // namespace
}  // namespace hairdig
