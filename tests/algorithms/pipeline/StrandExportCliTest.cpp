// The strand --out of the commands (issue 28): --out-units / --out-up written and recorded, the
// groom attributes an .abc gets (groom_root_uv from a --head with UVs, capture's wisp guides), and
// writer refusals (exit 1) that name the stage and the file, one per writer family.
#include "algorithms/pipeline/RunReport.h"
#include "algorithms/pipeline/StrandExport.h"
#include "io/AlembicCurves.h"
#include "io/MeshIO.h"
#include "io/PointCloudPly.h"
#include "io/StrandIO.h"
#include "io/WriteCheck.h"

#include "CliTestUtil.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>

using namespace hairdig;

namespace {

class StrandExportCli : public test::CliFixture {
 protected:
  StrandExportCli() : CliFixture("hairdig-export") {}

  // A flat 200 x 200 mm "head" in the plane y = 100 (x, z in [-100, 100], 10 x 10 quads, facing
  // +y) with the planar UVs u = (x + 100) / 200, v = (z + 100) / 200 written as `vt`.
  void writePlaneHead(const std::string& name) {
    std::ofstream o(path(name));
    for (int j = 0; j <= 10; ++j)
      for (int i = 0; i <= 10; ++i) o << "v " << (-100 + 20 * i) << " 100 " << (-100 + 20 * j) << "\n";
    for (int j = 0; j <= 10; ++j)
      for (int i = 0; i <= 10; ++i) o << "vt " << (0.1 * i) << " " << (0.1 * j) << "\n";
    auto id = [](int i, int j) { return std::to_string(j * 11 + i + 1); };
    auto c = [&](int i, int j) { return id(i, j) + "/" + id(i, j); };
    for (int j = 0; j < 10; ++j)
      for (int i = 0; i < 10; ++i) {
        o << "f " << c(i, j) << " " << c(i, j + 1) << " " << c(i + 1, j) << "\n";
        o << "f " << c(i + 1, j) << " " << c(i, j + 1) << " " << c(i + 1, j + 1) << "\n";
      }
  }
};

}  // namespace

TEST_F(StrandExportCli, OutUnitsAndUpAreWrittenAndReadBack) {
  synthHairstyle("truth.hair", "straight-long", 60);
  const Hairstyle truth = loadHairstyle(path("truth.hair").string());
  // --units keeps meaning the input's units; --out-units the written file's.
  test::CliResult r = run("convert truth.hair cm.abc --out-units cm");
  ASSERT_EQ(r.code, 0) << r.err;
  r = run("convert truth.hair mz.abc --out-units m --out-up z");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"cm.abc", "mz.abc"}) {
    const StrandFile raw = readStrandFile(path(f).string());
    EXPECT_EQ(raw.units, std::string(f) == "cm.abc" ? LengthUnit::Centimetre : LengthUnit::Metre);
    // Read back in mm without any option: the frame is recorded.
    const Hairstyle back = loadHairstyle(path(f).string());
    ASSERT_EQ(back.offsets(), truth.offsets()) << f;
    float worst = 0;
    for (std::size_t i = 0; i < truth.pointCount(); ++i)
      worst = std::max(worst, (back.points()[i] - truth.points()[i]).norm());
    EXPECT_LT(worst, 1e-3f) << f;
  }
  // The z-up archive stores the head's up (+y in hairdig) as +z.
  const StrandFile mz = readStrandFile(path("mz.abc").string());
  EXPECT_EQ(mz.up, UpAxis::Z);
  EXPECT_NEAR(mz.hairstyle.points()[0].z(), truth.points()[0].y() / 1000.f, 1e-6f);
  // A cm archive converted back with --out-units mm is the strands again.
  r = run("convert cm.abc back.hair --out-units mm");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(readStrandFile(path("back.hair").string()).units, LengthUnit::Millimetre);
  // Formats that cannot record z up refuse it (bad input: exit 2, naming the file).
  r = run("convert truth.hair z.hair --out-up z");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("z.hair: cannot record a z up axis"), std::string::npos) << r.err;
  r = run("resample --in truth.hair --out r.abc --points 10 --out-units cm");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(readStrandFile(path("r.abc").string()).units, LengthUnit::Centimetre);
}

TEST_F(StrandExportCli, RootUvFromAHeadWithTexcoords) {
  writePlaneHead("plane.obj");
  // Strands standing on the plane at hand-picked roots; root uv = ((x + 100) / 200, (z + 100) / 200).
  Hairstyle h;
  const std::vector<Vec3f> roots{{0, 100, 0}, {-55, 100, 30}, {73, 100, -91}, {12.5f, 100, 64}};
  for (const Vec3f& p : roots) h.addStrand(std::vector<Vec3f>{p, p + Vec3f(0, 30, 5), p + Vec3f(0, 60, 12)});
  saveHairstyle(path("s.hair").string(), h);
  const test::CliResult c = run("convert s.hair s.abc --head plane.obj");
  ASSERT_EQ(c.code, 0) << c.err;
  const AlembicCurvesFile f = parseAlembicCurves(test::slurp(path("s.abc")), "s.abc");
  ASSERT_EQ(f.groom.rootUV.size(), roots.size());
  for (std::size_t i = 0; i < roots.size(); ++i) {
    EXPECT_NEAR(f.groom.rootUV[i].x(), (roots[i].x() + 100.f) / 200.f, 1e-5f) << i;
    EXPECT_NEAR(f.groom.rootUV[i].y(), (roots[i].z() + 100.f) / 200.f, 1e-5f) << i;
  }
  EXPECT_TRUE(f.groom.guide.empty());  // convert has no guides
  // Without a head (or a head without UVs) no groom_root_uv is written.
  ASSERT_EQ(run("convert s.hair n.abc").code, 0);
  EXPECT_TRUE(parseAlembicCurves(test::slurp(path("n.abc")), "n.abc").groom.rootUV.empty());
}

TEST(StrandExport, GuidesAreAppendedWithGroomGuide) {
  const auto dir = std::filesystem::temp_directory_path() / ("hairdig-guides-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  Hairstyle strands, guides;
  for (int i = 0; i < 5; ++i) strands.addStrand(std::vector<Vec3f>{{float(i), 100, 0}, {float(i), 150, 0}});
  for (int i = 0; i < 2; ++i) guides.addStrand(std::vector<Vec3f>{{float(i), 100, 1}, {float(i), 140, 1}, {float(i), 180, 1}});
  const std::string abc = (dir / "g.abc").string(), hair = (dir / "g.hair").string();
  writeStrandsOut(abc, strands, ExportArgs{}, nullptr, &guides);
  const AlembicCurvesFile f = parseAlembicCurves(test::slurp(abc), abc);
  ASSERT_EQ(f.strands.hairstyle.strandCount(), 7u);
  EXPECT_EQ(f.groom.guide, (std::vector<std::int32_t>{0, 0, 0, 0, 0, 1, 1}));
  EXPECT_EQ(f.strands.hairstyle.strandSize(6), 3u);
  // Formats without groom attributes get the strands only.
  writeStrandsOut(hair, strands, ExportArgs{}, nullptr, &guides);
  EXPECT_EQ(loadHairstyle(hair).strandCount(), 5u);
  std::filesystem::remove_all(dir);
}

// Writer refusals from the command line: exit 1, the command, the stage and the file.
TEST_F(StrandExportCli, WriterRefusalNamesStageAndFile) {
  // A .data point 20 km away (written by hand: hairdig's writer refuses it too): read fine,
  // refused by every strand writer.
  std::string bytes;
  auto put = [&bytes](auto v) { bytes.append(reinterpret_cast<const char*>(&v), sizeof v); };
  put(std::int32_t(2));
  put(std::int32_t(2));
  for (float f : {0.f, 0.1f, 0.f, 0.f, 0.2f, 0.f}) put(f);
  put(std::int32_t(3));
  for (float f : {0.f, 0.1f, 0.f, 2e4f, 0.2f, 0.f, 0.f, 0.3f, 0.f}) put(f);
  std::ofstream(path("far.data"), std::ios::binary) << bytes;
  for (const char* out : {"o.hair", "o.data", "o.obj", "o.usda", "o.abc"}) {
    const test::CliResult r = run(std::string("convert far.data ") + out);
    EXPECT_EQ(r.code, 1) << out << r.err;
    const std::string want = std::string("hairdig convert: internal error in stage 'convert': writing ") + out +
                             ": strand 1 point 1 (";
    EXPECT_NE(r.err.find(want), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("more than 10 km"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(path(out))) << out;
  }
}

// The other writer families (point cloud, mesh) inside a run: the report names the stage that
// was writing and the one before it, which the CLI prints with the refusal.
TEST(StrandExport, RefusalsRecordTheStage) {
  const auto dir = std::filesystem::temp_directory_path() / ("hairdig-stage-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const float inf = std::numeric_limits<float>::infinity();
  PointCloud cloud;
  cloud.positions = {Vec3f(0, 0, 0), Vec3f(inf, 0, 0)};
  TriangleMesh mesh;
  mesh.vertices = {Vec3f(0, 0, 0), Vec3f(1, 0, 0), Vec3f(0, std::nanf(""), 0)};
  mesh.faces = {Eigen::Vector3i(0, 1, 2)};
  const std::string ply = (dir / "c.ply").string(), obj = (dir / "m.obj").string();
  struct Case {
    std::function<void()> write;
    std::string message;
  };
  for (const Case& c : {Case{[&] { writePointCloudPly(ply, cloud); }, "writing " + ply + ": point 1 (inf, "},
                        Case{[&] { writeMesh(obj, mesh); }, "writing " + obj + ": vertex 2 (0.000000, nan, "}}) {
    RunReport report("test");
    try {
      { RunReport::Stage s(report, "scan"); }
      RunReport::Stage s(report, "write");
      c.write();
      ADD_FAILURE() << "no refusal";
    } catch (const WriteRefused& e) {
      EXPECT_EQ(std::string(e.what()).rfind(c.message, 0), 0u) << e.what();
    }
    EXPECT_EQ(report.failedStage(), "stage 'write' (after 'scan')");
  }
  RunReport ok("test");
  { RunReport::Stage s(ok, "fine"); }
  EXPECT_TRUE(ok.failedStage().empty());
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  std::filesystem::remove_all(dir);
}
