#include "io/StrandIO.h"

#include "IoTestUtil.h"
#include "io/DataFile.h"
#include "io/HairFile.h"
#include "model/Error.h"

#include <Eigen/Geometry>

#include <algorithm>

using namespace hairdig;
using namespace hairdig::test;

TEST(StrandIO, DataToHairToDataIsBitwiseExact) {
  const auto dir = tempDir();
  // Metre-scale coordinates: the m -> mm -> m float round trip would change some of them.
  const Hairstyle hs = makeStyle(200, false, false, 0.12f);
  const std::string a = (dir / "a.data").string(), h = (dir / "b.hair").string(), c = (dir / "c.data").string();
  writeDataFile(a, hs);
  convertStrands(a, h, {});
  const StrandFile mid = readHairFile(h);
  EXPECT_TRUE(mid.unitsKnown);
  EXPECT_EQ(mid.units, LengthUnit::Metre);
  expectSameStyle(hs, mid.hairstyle);
  convertStrands(h, c, {});
  EXPECT_EQ(readBytes(a), readBytes(c));
  // Through .obj polylines as well (units recorded in a comment, shortest exact decimals).
  const std::string o = (dir / "d.obj").string(), e = (dir / "e.data").string();
  convertStrands(a, o, {});
  convertStrands(o, e, {});
  EXPECT_EQ(readBytes(a), readBytes(e));
  // Scaling m -> mm -> m in float is not exact for every value, which is why convert avoids it.
  Hairstyle back = hs;
  for (auto& p : back.points()) p = (p * 1000.f) / 1000.f;
  EXPECT_FALSE(bitwiseEqual(back.points(), hs.points()));
}

TEST(StrandIO, LoadAppliesUnitsFromOptionsFileOrPreset) {
  const auto dir = tempDir();
  Hairstyle hs;
  hs.addStrand(std::vector<Vec3f>{{0.1f, 0.2f, 0.3f}, {0.5f, -0.25f, 1.f}}, std::vector<float>{0.0001f, 0.0002f});
  const std::string d = (dir / "a.data").string(), h = (dir / "a.hair").string(), o = (dir / "a.obj").string();
  writeDataFile(d, hs);
  const Hairstyle mm = loadHairstyle(d);  // .data preset: metres
  EXPECT_FLOAT_EQ(mm.points()[1].x(), 500.f);
  EXPECT_FLOAT_EQ(mm.points()[1].y(), -250.f);
  EXPECT_EQ(mm.points()[0].x(), float(1000.0 * double(0.1f)));
  ImportOptions cm;
  cm.units = LengthUnit::Centimetre;
  EXPECT_FLOAT_EQ(loadHairstyle(d, cm).points()[1].z(), 10.f);

  writeHairFile(h, hs, LengthUnit::Centimetre);  // recorded units win over the mm preset
  const Hairstyle fromHair = loadHairstyle(h);
  EXPECT_FLOAT_EQ(fromHair.points()[1].x(), 5.f);
  EXPECT_FLOAT_EQ(fromHair.thickness()[1], 0.002f);
  writeStrandFile(o, hs, LengthUnit::Metre);
  EXPECT_FLOAT_EQ(loadHairstyle(o).points()[1].z(), 1000.f);
  ImportOptions mmOpt;
  mmOpt.units = LengthUnit::Millimetre;
  EXPECT_FLOAT_EQ(loadHairstyle(o, mmOpt).points()[1].z(), 1.f);
}

TEST(StrandIO, UpZRotatesToYUp) {
  const auto dir = tempDir();
  Hairstyle hs;
  // A z-up strand growing upward from (1, 2, 3) mm, face toward -y as z-up tools have it.
  hs.addStrand(std::vector<Vec3f>{{1, 2, 3}, {1, 2, 13}});
  const std::string h = (dir / "z.hair").string();
  writeHairFile(h, hs, LengthUnit::Millimetre);
  ImportOptions z;
  z.up = UpAxis::Z;
  const Hairstyle y = loadHairstyle(h, z);
  EXPECT_EQ(y.points()[0], Vec3f(1, 3, -2));
  EXPECT_EQ(y.points()[1], Vec3f(1, 13, -2));
  const Vec3f up = y.points()[1] - y.points()[0];
  EXPECT_GT(up.y(), 0.f);  // grows along +y now
  // Right-handed: the rotation keeps x cross y = z.
  Hairstyle unit;
  unit.addStrand(std::vector<Vec3f>{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}});
  const Hairstyle axes = convertUnits(unit, LengthUnit::Millimetre, LengthUnit::Millimetre, UpAxis::Z);
  EXPECT_EQ(axes.points()[0], Vec3f(1, 0, 0));
  EXPECT_EQ(axes.points()[0].cross(axes.points()[1]), axes.points()[2]);
  EXPECT_EQ(axes.points()[1], Vec3f(0, 0, -1));  // z-up front (-y) faces +z
  // convert with --up z: written in mm y-up.
  const std::string out = (dir / "y.hair").string();
  convertStrands(h, out, z);
  expectSameStyle(readHairFile(out).hairstyle, y);
}

TEST(StrandIO, ConvertToFixedUnitDataScalesInDouble) {
  const auto dir = tempDir();
  const Hairstyle hs = makeStyle(10, false, false, 150.f);
  const std::string h = (dir / "mm.hair").string(), d = (dir / "m.data").string();
  writeHairFile(h, hs, LengthUnit::Millimetre);
  convertStrands(h, d, {});
  const Hairstyle m = readDataFile(d).hairstyle;
  ASSERT_EQ(m.offsets(), hs.offsets());
  for (std::size_t i = 0; i < hs.pointCount(); ++i)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(m.points()[i][k], float(double(hs.points()[i][k]) / 1000.0));
}

TEST(StrandIO, SaveWritesNativeUnits) {
  const auto dir = tempDir();
  const Hairstyle mm = makeStyle(5, true, false, 120.f);
  for (const char* ext : {".hair", ".data", ".obj"}) {
    const std::string p = (dir / (std::string("s") + ext)).string();
    saveHairstyle(p, mm);
    const Hairstyle back = loadHairstyle(p);
    ASSERT_EQ(back.offsets(), mm.offsets()) << ext;
    for (std::size_t i = 0; i < mm.pointCount(); ++i) EXPECT_TRUE(back.points()[i].isApprox(mm.points()[i], 1e-6f)) << ext;
  }
  const StrandFile d = readStrandFile((dir / "s.data").string());
  EXPECT_NEAR(d.hairstyle.points()[0].x(), mm.points()[0].x() / 1000.f, 1e-6f);
  saveHairstyle((dir / "s.usda").string(), mm);
  EXPECT_NE(readBytes(dir / "s.usda").find("metersPerUnit = 0.001"), std::string::npos);
  EXPECT_TRUE(noTemporaries(dir));
}

TEST(StrandIO, FormatsAndErrors) {
  EXPECT_TRUE(isStrandFormat("a/b.HAIR"));
  EXPECT_TRUE(isStrandFormat("x.usda"));
  EXPECT_FALSE(isStrandFormat("x.ply"));
  const std::vector<std::string> readable = strandReadExtensions();
  EXPECT_NE(std::find(readable.begin(), readable.end(), ".ply"), readable.end());
  EXPECT_NE(std::find(readable.begin(), readable.end(), ".abc"), readable.end());
  EXPECT_EQ(strandWriteExtensions().size(), 5u);
  EXPECT_THROW(readStrandFile("x.usda"), InputError);
  EXPECT_THROW(readStrandFile("x.fbx"), InputError);
  EXPECT_THROW(writeStrandFile("x.fbx", Hairstyle{}, LengthUnit::Millimetre), InputError);
  LengthUnit u;
  EXPECT_TRUE(parseLengthUnit("cm", u));
  EXPECT_EQ(u, LengthUnit::Centimetre);
  EXPECT_FALSE(parseLengthUnit("inch", u));
  EXPECT_EQ(millimetresPer(LengthUnit::Metre), 1000.0);
  UpAxis a;
  EXPECT_TRUE(parseUpAxis("z", a));
  EXPECT_EQ(a, UpAxis::Z);
  EXPECT_FALSE(parseUpAxis("x", a));
}

// --out-units / --out-up (ExportOptions): a cm or m-z-up .abc records its frame and reads back to
// the same millimetre y-up strands without any import option; formats that cannot record an up
// axis refuse z, .data refuses anything but metres.
TEST(StrandIO, ExportUnitsAndUpAreRecordedAndReadBack) {
  const auto dir = tempDir();
  RemoveAll cleanup{dir};
  const Hairstyle mm = makeStyle(7, true, false, 150.f);
  struct Case {
    LengthUnit units;
    UpAxis up;
    const char* file;
  };
  for (const Case c : {Case{LengthUnit::Centimetre, UpAxis::Y, "cm.abc"}, Case{LengthUnit::Metre, UpAxis::Z, "mz.abc"},
                       Case{LengthUnit::Millimetre, UpAxis::Z, "mmz.usda"}}) {
    const std::string path = (dir / c.file).string();
    ExportOptions o;
    o.units = c.units;
    o.up = c.up;
    saveHairstyle(path, mm, o);
    if (std::string(c.file).ends_with(".usda")) {
      EXPECT_NE(readBytes(path).find("upAxis = \"Z\""), std::string::npos);
      continue;
    }
    const StrandFile raw = readStrandFile(path);
    EXPECT_EQ(raw.units, c.units) << c.file;
    EXPECT_TRUE(raw.unitsKnown && raw.upKnown) << c.file;
    EXPECT_EQ(raw.up, c.up) << c.file;
    // The stored coordinates are in the asked frame: y up (x, y, z) mm is z up (x, -z, y).
    const double s = 1.0 / millimetresPer(c.units);
    const Vec3f p = mm.points()[3], q = raw.hairstyle.points()[3];
    const Vec3f want = c.up == UpAxis::Z ? Vec3f(float(s * p.x()), float(-s * p.z()), float(s * p.y()))
                                         : Vec3f(float(s * p.x()), float(s * p.y()), float(s * p.z()));
    EXPECT_EQ(q, want) << c.file;
    const Hairstyle back = loadHairstyle(path);
    ASSERT_EQ(back.offsets(), mm.offsets());
    for (std::size_t i = 0; i < mm.pointCount(); ++i)
      EXPECT_LT((back.points()[i] - mm.points()[i]).norm(), 1e-4f) << c.file << " point " << i;
    ASSERT_EQ(back.thickness().size(), mm.thickness().size());
    for (std::size_t i = 0; i < mm.thickness().size(); ++i) EXPECT_NEAR(back.thickness()[i], mm.thickness()[i], 1e-6f);
  }
  // The default .abc units stay cm (what Unreal and Maya expect); convert passes raw mm through.
  saveHairstyle((dir / "default.abc").string(), mm);
  EXPECT_EQ(readStrandFile((dir / "default.abc").string()).units, LengthUnit::Centimetre);
  const std::string hair = (dir / "in.hair").string();
  saveHairstyle(hair, mm);
  ExportOptions cm;
  cm.units = LengthUnit::Centimetre;
  convertStrands(hair, (dir / "conv.abc").string(), {}, cm);
  EXPECT_EQ(readStrandFile((dir / "conv.abc").string()).units, LengthUnit::Centimetre);
  convertStrands(hair, (dir / "raw.abc").string(), {});
  EXPECT_EQ(readStrandFile((dir / "raw.abc").string()).units, LengthUnit::Millimetre);
  ExportOptions z;
  z.up = UpAxis::Z;
  for (const char* f : {"z.hair", "z.obj", "z.data"})
    EXPECT_NE(inputErrorOf([&] { saveHairstyle((dir / f).string(), mm, z); }).find("z up"), std::string::npos) << f;
  EXPECT_NE(inputErrorOf([&] { saveHairstyle((dir / "cm.data").string(), mm, cm); }).find("metres by definition"),
            std::string::npos);
  EXPECT_TRUE(noTemporaries(dir));
}
