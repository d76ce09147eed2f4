// Every strand, point-cloud and mesh writer refuses non-finite or absurd (> 10 km) coordinates with
// WriteRefused naming the file and the element, and leaves no file (io/WriteCheck.h).
#include "IoTestUtil.h"

#include "io/MeshIO.h"
#include "io/PointCloudPly.h"
#include "io/StrandIO.h"
#include "io/WriteCheck.h"
#include "model/TriangleMesh.h"

#include <limits>

using namespace hairdig;
using namespace hairdig::test;

namespace {

// The WriteRefused message of f, or a marker for anything else.
template <typename F>
std::string refusalOf(F&& f) {
  try {
    f();
  } catch (const WriteRefused& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("<not WriteRefused> ") + e.what();
  }
  return "<no error>";
}

Hairstyle styleWith(const Vec3f& bad) {
  Hairstyle h = makeStyle(5, true, true);
  h.points()[7] = bad;
  return h;
}

}  // namespace

TEST(WriteCheck, StrandWritersRefuseInfNanAndFarPoints) {
  const auto dir = tempDir();
  RemoveAll cleanup{dir};
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  for (const char* ext : {".hair", ".data", ".obj", ".usda", ".abc"}) {
    const std::string path = (dir / (std::string("s") + ext)).string();
    // The point is named by strand and point, in the file's units (.data: metres, .abc: cm).
    const std::string e = ext;
    const std::string xyz = e == ".data"  ? "0.001000, inf, 0.002000"
                            : e == ".abc" ? "0.100000, inf, 0.200000"
                                          : "1.000000, inf, 2.000000";
    const Hairstyle ref = styleWith(Vec3f::Zero());
    std::size_t strand = 0;
    while (ref.strandEnd(strand) <= 7) ++strand;
    const std::string where = "strand " + std::to_string(strand) + " point " + std::to_string(7 - ref.strandBegin(strand));
    EXPECT_EQ(refusalOf([&] { saveHairstyle(path, styleWith(Vec3f(1, inf, 2))); }),
              "writing " + path + ": " + where + " (" + xyz + ") is not finite; nothing was written");
    EXPECT_NE(refusalOf([&] { saveHairstyle(path, styleWith(Vec3f(nan, 0, 0))); }).find(where + " (nan"),
              std::string::npos);
    // 20 km is refused, 9 km is written (the limit is 10 km whatever the file's units).
    EXPECT_NE(refusalOf([&] { saveHairstyle(path, styleWith(Vec3f(0, 0, -2e7f))); }).find("more than 10 km"),
              std::string::npos);
    EXPECT_FALSE(std::filesystem::exists(path)) << ext;
    EXPECT_EQ(refusalOf([&] { saveHairstyle(path, styleWith(Vec3f(9e6f, 0, 0))); }), "<no error>") << ext;
    EXPECT_TRUE(std::filesystem::exists(path));
  }
  // Non-finite thickness or colour is refused too.
  Hairstyle h = makeStyle(3, true, true);
  h.thickness()[2] = nan;
  EXPECT_NE(refusalOf([&] { saveHairstyle((dir / "t.hair").string(), h); }).find(" thickness (nan) is not finite"),
            std::string::npos);
  EXPECT_TRUE(noTemporaries(dir));
}

TEST(WriteCheck, CloudAndMeshWritersRefuse) {
  const auto dir = tempDir();
  RemoveAll cleanup{dir};
  PointCloud c;
  c.positions = {Vec3f(0, 0, 0), Vec3f(0, std::numeric_limits<float>::infinity(), 0)};
  const std::string ply = (dir / "c.ply").string();
  EXPECT_EQ(refusalOf([&] { writePointCloudPly(ply, c); }),
            "writing " + ply + ": point 1 (0.000000, inf, 0.000000) is not finite; nothing was written");
  TriangleMesh m;
  m.vertices = {Vec3f(0, 0, 0), Vec3f(1, 0, 0), Vec3f(0, 3e7f, 0)};
  m.faces = {Eigen::Vector3i(0, 1, 2)};
  for (const char* ext : {".obj", ".ply", ".off", ".stl"}) {
    const std::string path = (dir / (std::string("m") + ext)).string();
    EXPECT_NE(refusalOf([&] { writeMesh(path, m); }).find("writing " + path + ": vertex 2 (0.000000, 30000000.000000"),
              std::string::npos);
  }
  m.vertices[2] = Vec3f(0, 1, 0);
  m.normals.assign(3, Vec3f(0, 0, 1));
  m.normals[1].x() = std::numeric_limits<float>::quiet_NaN();
  EXPECT_NE(refusalOf([&] { writeMesh((dir / "m.obj").string(), m); }).find("normal 1"), std::string::npos);
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}
