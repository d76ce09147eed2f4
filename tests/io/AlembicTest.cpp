#include "TestPaths.h"
#include "io/AlembicCurves.h"

#include "IoTestUtil.h"
#include "io/HairFile.h"
#include "io/Ogawa.h"
#include "io/StrandIO.h"
#include "model/Error.h"
#include "model/Log.h"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <iostream>
#include <random>

using namespace hairdig;
using namespace hairdig::test;

namespace {

const std::string kData = std::string(HAIRDIG_TEST_DATA_DIR) + "/alembic/";

std::string referenceFile(const std::string& name) { return readBytes(kData + name); }

// Quiets the reader's warnings (cubic curves read as control points) during bulk tests.
struct QuietLog {
  LogLevel before = logLevel();
  QuietLog() { setLogLevel(LogLevel::Error); }
  ~QuietLog() { setLogLevel(before); }
};

std::uint64_t u64At(const std::string& b, std::size_t at) {
  std::uint64_t v;
  std::memcpy(&v, b.data() + at, 8);
  return v;
}

// Appends an Ogawa group to a finished archive and returns its offset (for hand-built variants).
std::uint64_t appendGroup(std::string& b, const std::vector<std::uint64_t>& children) {
  const std::uint64_t at = b.size();
  b.append(8 * (children.size() + 1), '\0');
  putLE<std::uint64_t>(b, at, children.size());
  for (std::size_t i = 0; i < children.size(); ++i) putLE<std::uint64_t>(b, at + 8 + 8 * i, children[i]);
  return at;
}
std::uint64_t appendData(std::string& b, const std::string& payload) {
  const std::uint64_t at = b.size();
  b.append(8, '\0');
  putLE<std::uint64_t>(b, at, payload.size());
  b += payload;
  return at | ogawa::kDataBit;
}
// Object headers with inline metadata plus the 32 hash bytes.
std::string objectHeaders(const std::vector<std::pair<std::string, std::string>>& children) {
  std::string out;
  for (const auto& [name, meta] : children) {
    std::string n(4, '\0');
    putLE<std::uint32_t>(n, 0, std::uint32_t(name.size()));
    out += n + name;
    out.push_back(char(0xff));
    std::string m(4, '\0');
    putLE<std::uint32_t>(m, 0, std::uint32_t(meta.size()));
    out += m + meta;
  }
  return out + std::string(32, '\0');
}
const std::string kCurveMeta =
    "schema=AbcGeom_Curve_v2;schemaBaseType=AbcGeom_GeomBase_v1;schemaObjTitle=AbcGeom_Curve_v2:.geom";
const std::string kXformMeta = "schema=AbcGeom_Xform_v3;schemaObjTitle=AbcGeom_Xform_v3:.xform";

std::vector<std::uint64_t> groupAt(const std::string& b, std::uint64_t at) {
  std::vector<std::uint64_t> c(u64At(b, at));
  for (std::size_t i = 0; i < c.size(); ++i) c[i] = u64At(b, at + 8 + 8 * i);
  return c;
}

}  // namespace

TEST(Alembic, HairToAbcToHairIsBitwiseExact) {
  const auto dir = tempDir();
  for (bool attributes : {true, false}) {
    const Hairstyle hs = makeStyle(60, attributes, attributes, 12.f);  // cm-scale, one single-point strand
    const std::string h = (dir / "a.hair").string(), a = (dir / "b.abc").string(), back = (dir / "c.hair").string();
    writeHairFile(h, hs, LengthUnit::Centimetre);
    convertStrands(h, a, {});
    const StrandFile mid = readStrandFile(a);
    EXPECT_TRUE(mid.unitsKnown);
    EXPECT_EQ(mid.units, LengthUnit::Centimetre);
    expectSameStyle(hs, mid.hairstyle);
    convertStrands(a, back, {});
    EXPECT_EQ(readBytes(h), readBytes(back)) << "attributes " << attributes;
    EXPECT_TRUE(noTemporaries(dir));
  }
}

TEST(Alembic, GroomAttributesRoundTrip) {
  const Hairstyle hs = makeStyle(5, true, false);
  GroomAttributes g;
  g.groupId = {0, 0, 1, 1, 2};
  g.guide = {1, 0, 0, 1, 0};
  for (int i = 0; i < 5; ++i) g.rootUV.emplace_back(0.1f * float(i), 0.5f);
  const AlembicCurvesFile f = parseAlembicCurves(serializeAlembicCurves(hs, LengthUnit::Metre, "x", g), "x.abc");
  EXPECT_EQ(f.groom.groupId, g.groupId);
  EXPECT_EQ(f.groom.guide, g.guide);
  ASSERT_EQ(f.groom.rootUV.size(), 5u);
  EXPECT_EQ(f.groom.rootUV[3], g.rootUV[3]);
  EXPECT_EQ(f.strands.units, LengthUnit::Metre);
  ASSERT_EQ(f.objects.size(), 1u);
  EXPECT_EQ(f.objects[0].path, "/hair");
  EXPECT_EQ(f.objects[0].type, 1);  // linear
  EXPECT_EQ(f.objects[0].wrap, 0);  // non-periodic
  EXPECT_EQ(f.objects[0].widthScope, "vtx");
  Vec3f lo, hi;
  ASSERT_TRUE(hs.bounds(lo, hi));
  EXPECT_EQ(f.objects[0].selfBounds[0], double(lo.x()));
  EXPECT_EQ(f.objects[0].selfBounds[5], double(hi.z()));
  GroomAttributes wrong;
  wrong.guide = {1};
  EXPECT_THROW(serializeAlembicCurves(hs, LengthUnit::Metre, "x", wrong), std::invalid_argument);
}

TEST(Alembic, LayoutFollowsAbcCoreOgawa) {
  Hairstyle hs;
  hs.addStrand(std::vector<Vec3f>{{1, 2, 3}, {4, 5, 6}, {7, 8, 9}}, std::vector<float>{0.1f, 0.2f, 0.3f});
  const std::string b = serializeAlembicCurves(hs, LengthUnit::Centimetre, "x");
  EXPECT_EQ(b.substr(0, 8), std::string("Ogawa\xff\x00\x01", 8));
  const auto root = groupAt(b, u64At(b, 8));
  ASSERT_EQ(root.size(), 6u);
  std::int32_t version, library;
  std::memcpy(&version, b.data() + (root[0] & ~ogawa::kDataBit) + 8, 4);
  std::memcpy(&library, b.data() + (root[1] & ~ogawa::kDataBit) + 8, 4);
  EXPECT_EQ(version, 0);
  EXPECT_EQ(library, 10801);
  const AlembicCurvesFile f = parseAlembicCurves(b, "x.abc");
  EXPECT_NE(f.archiveMetadata.find("_ai_AlembicVersion="), std::string::npos);
  EXPECT_NE(f.archiveMetadata.find("_ai_Application=hairdig"), std::string::npos);
  EXPECT_NE(f.archiveMetadata.find("hairdig_units=cm"), std::string::npos);
  EXPECT_NE(f.archiveMetadata.find("hairdig_up=y"), std::string::npos);
  // Every sample carries its MurmurHash3 key: the P data node is key + the 36 bytes of positions.
  const std::string pts(reinterpret_cast<const char*>(hs.points().data()), 36);
  const std::size_t at = b.find(pts);
  ASSERT_NE(at, std::string::npos);
  const auto key = alembicSampleKey(pts);
  EXPECT_EQ(u64At(b, at - 16), key[0]);
  EXPECT_EQ(u64At(b, at - 8), key[1]);
  EXPECT_EQ(u64At(b, at - 24), 52u);
  // The schema strings the official library matches objects and properties with.
  EXPECT_NE(b.find(kCurveMeta), std::string::npos);
  EXPECT_NE(b.find("arrayExtent=1;geoScope=vtx;isGeomParam=true;podExtent=1;podName=float32_t"), std::string::npos);
  for (const char* name : {"groom_version_major", "groom_version_minor", "groom_width", "groom_group_id", ".selfBnds",
                           "nVertices", "curveBasisAndType", ".arbGeomParams"})
    EXPECT_NE(b.find(name), std::string::npos) << name;
  // Deterministic: the same strands give the same bytes.
  EXPECT_EQ(b, serializeAlembicCurves(hs, LengthUnit::Centimetre, "x"));
}

TEST(Alembic, SampleKeyMatchesTheOfficialLibrary) {
  // curves1.abc stores nVertices [8, 4] after the key the official writer computed.
  const std::string b = referenceFile("curves1.abc");
  std::string counts(8, '\0');
  putLE<std::int32_t>(counts, 0, 8);
  putLE<std::int32_t>(counts, 4, 4);
  const std::size_t at = b.find(counts);
  ASSERT_NE(at, std::string::npos);
  const auto key = alembicSampleKey(counts);
  EXPECT_EQ(u64At(b, at - 16), key[0]);
  EXPECT_EQ(u64At(b, at - 8), key[1]);
}

TEST(Alembic, Curves1HasTheFactsItsLibraryWrote) {
  const std::string b = referenceFile("curves1.abc");
  const AlembicCurvesFile f = parseAlembicCurves(b, "curves1.abc");
  const Hairstyle& hs = f.strands.hairstyle;
  ASSERT_EQ(hs.strandCount(), 2u);
  EXPECT_EQ(hs.offsets(), (std::vector<std::uint32_t>{0, 8, 12}));
  EXPECT_EQ(hs.thickness(), (std::vector<float>{0.2f, 0.4f, 0.6f, 0.8f, 1.0f, 1.2f, 1.4f, 1.6f, 0.25f, 0.5f, 0.75f, 1.0f}));
  ASSERT_EQ(f.objects.size(), 1u);
  EXPECT_EQ(f.objects[0].path, "/really_long_curves_name");
  EXPECT_EQ(f.objects[0].type, 0);   // cubic: read as its control points
  EXPECT_EQ(f.objects[0].wrap, 0);   // non-periodic
  EXPECT_EQ(f.objects[0].basis, 1);  // Bezier
  EXPECT_EQ(f.objects[0].widthScope, "vtx");
  EXPECT_FALSE(f.strands.unitsKnown);
  EXPECT_EQ(f.strands.units, LengthUnit::Centimetre);
  // The file's first P sample (data node at byte 40: size, 16-byte key, 12 x 3 float32) and its
  // first .selfBnds sample (data node at byte 268). The PyBind test that wrote the file stored
  // uninitialised bytes for P in all five samples instead of the cube corners its script
  // (curvesData.py) lists, and bounds of those bytes; it wrote no uv property. Its own read test
  // checks only the counts ("no imath support for pybind11"). The widths are as intended.
  ASSERT_EQ(u64At(b, 40), 160u);
  for (std::size_t i = 0; i < 12; ++i)
    for (int k = 0; k < 3; ++k) {
      float v;
      std::memcpy(&v, b.data() + 64 + 12 * i + 4 * k, 4);
      EXPECT_EQ(std::memcmp(&v, &hs.points()[i][k], 4), 0) << i << " " << k;
    }
  EXPECT_NE(hs.points()[0], Vec3f(-1, -1, -1));
  ASSERT_EQ(u64At(b, 268), 64u);
  ASSERT_TRUE(f.objects[0].hasSelfBounds);
  for (int k = 0; k < 6; ++k) {
    double v;
    std::memcpy(&v, b.data() + 292 + 8 * k, 8);
    EXPECT_EQ(f.objects[0].selfBounds[k], v);
  }
}

TEST(Alembic, OtherSchemasAreRefusedNamingWhatTheFileHolds) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"polyMesh1.abc", "no curves object (found AbcGeom_PolyMesh_v1 at /meshy)"},
      {"cube.abc", "no curves object (found AbcGeom_PolyMesh_v1 at /cube1/cube1Shape, AbcGeom_Xform_v3 at /cube1)"},
      {"particlesOut2.abc", "no curves object (found AbcGeom_Points_v1 at /somePoints)"},
      {"xform1.abc", "no curves object (found AbcGeom_Xform_v3 at /a and 6 more)"},
      {"nurbs1.abc", "no curves object (found AbcGeom_NuPatch_v2 at /nurbs_surface)"},
  };
  for (const auto& [file, expected] : cases) {
    const std::string msg = inputErrorOf([&] { readStrandFile(kData + file); });
    EXPECT_EQ(msg.rfind(kData + file + ": ", 0), 0u) << msg;
    EXPECT_NE(msg.find(expected), std::string::npos) << msg;
  }
}

TEST(Alembic, CurvesUnderXformsAreFoundAndConcatenated) {
  const Hairstyle hs = makeStyle(7, true, false);
  std::string b = serializeAlembicCurves(hs, LengthUnit::Millimetre, "x");
  // Re-hang the curves object twice under a new Xform "/groom", as DCC exports nest them.
  const auto root = groupAt(b, u64At(b, 8));
  const auto top = groupAt(b, root[2]);
  const std::uint64_t curves = top[1];
  const std::uint64_t xform = appendGroup(
      b, {ogawa::kEmptyGroup, curves, curves, appendData(b, objectHeaders({{"left", kCurveMeta}, {"right", kCurveMeta}}))});
  const std::uint64_t newTop = appendGroup(b, {ogawa::kEmptyGroup, xform, appendData(b, objectHeaders({{"groom", kXformMeta}}))});
  auto newRoot = root;
  newRoot[2] = newTop;
  putLE<std::uint64_t>(b, 8, appendGroup(b, newRoot));
  const AlembicCurvesFile f = parseAlembicCurves(b, "nested.abc");
  ASSERT_EQ(f.objects.size(), 2u);
  EXPECT_EQ(f.objects[0].path, "/groom/left");
  EXPECT_EQ(f.objects[1].path, "/groom/right");
  const Hairstyle& two = f.strands.hairstyle;
  ASSERT_EQ(two.strandCount(), 14u);
  ASSERT_EQ(two.pointCount(), 2 * hs.pointCount());
  EXPECT_EQ(two.points()[hs.pointCount() + 3], hs.points()[3]);
  EXPECT_EQ(two.strandSize(7 + 2), hs.strandSize(2));
  EXPECT_EQ(two.thickness().size(), two.pointCount());
}

TEST(Alembic, EveryTruncatedPrefixIsAnInputError) {
  QuietLog quiet;
  const std::string mine = serializeAlembicCurves(makeStyle(3, true, true, 10.f, 4), LengthUnit::Centimetre, "x");
  for (const std::string& b : {mine, referenceFile("curves1.abc")})
    for (std::size_t n = 0; n < b.size(); ++n) {
      const std::string msg = inputErrorOf([&] { parseAlembicCurves(std::string_view(b.data(), n), "t.abc"); });
      EXPECT_EQ(msg.rfind("t.abc: ", 0), 0u) << "prefix " << n << ": " << msg;
    }
}

TEST(Alembic, RandomByteFlipsGiveInputErrorsOnly) {
  QuietLog quiet;
  std::mt19937 rng(20261225);
  const std::vector<std::string> files = {
      serializeAlembicCurves(makeStyle(4, true, true, 10.f, 5), LengthUnit::Centimetre, "x"),
      referenceFile("curves1.abc"), referenceFile("cube.abc"), referenceFile("xform1.abc")};
  int parsed = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    std::string b = files[trial % files.size()];
    const int flips = 1 + int(rng() % 4);
    for (int k = 0; k < flips; ++k) b[rng() % b.size()] ^= char(1u << (rng() % 8));
    const std::string msg = inputErrorOf([&] { parseAlembicCurves(b, "f.abc"); });
    if (msg == "<no error>") ++parsed;
    else EXPECT_EQ(msg.rfind("f.abc: ", 0), 0u) << "trial " << trial << ": " << msg;
  }
  EXPECT_GT(parsed, 0);  // flips in values or hashes still parse
}

TEST(Alembic, CyclesAbsurdCountsAndOffsetsAreRejectedQuickly) {
  const std::string good = serializeAlembicCurves(makeStyle(3, true, false), LengthUnit::Centimetre, "x");
  const auto root = groupAt(good, u64At(good, 8));
  const std::uint64_t rootAt = u64At(good, 8), topAt = root[2];
  const auto check = [&](std::string b, const std::string& expected) {
    const auto t0 = std::chrono::steady_clock::now();
    resetLargestAllocation();
    const std::string msg = inputErrorOf([&] { parseAlembicCurves(b, "c.abc"); });
    EXPECT_LT(largestAllocation(), 1u << 20) << msg;
    EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::milliseconds(200)) << msg;
    EXPECT_NE(msg.find(expected), std::string::npos) << msg;
    EXPECT_NE(msg.find("(byte offset "), std::string::npos) << msg;
    if (std::getenv("HAIRDIG_SHOW_MESSAGES")) std::cerr << msg << "\n";
  };
  std::string b = good;
  putLE<std::uint64_t>(b, topAt + 16, topAt);  // the curves object is the top object
  check(b, "the curves object has no properties");
  // An Xform that is its own child: endless nesting.
  b = good;
  const std::uint64_t headers = appendData(b, objectHeaders({{"loop", kXformMeta}}));
  const std::uint64_t self = b.size();  // where the next group goes
  ASSERT_EQ(appendGroup(b, {ogawa::kEmptyGroup, self, headers}), self);
  auto loopRoot = root;
  loopRoot[2] = self;
  putLE<std::uint64_t>(b, 8, appendGroup(b, loopRoot));
  check(b, "deeper than 64 levels (cyclic?) at /loop/loop");
  b = good;
  putLE<std::uint64_t>(b, topAt + 16, rootAt);  // a child that is the root group
  check(b, "c.abc: ");
  b = good;
  putLE<std::uint64_t>(b, rootAt, std::uint64_t(1) << 60);  // absurd child count
  check(b, "cannot fit");
  b = good;
  putLE<std::uint64_t>(b, rootAt + 8 + 16, std::uint64_t(1) << 40);  // top object past the end
  check(b, "outside the file");
  b = good;
  putLE<std::uint64_t>(b, (root[3] & ~ogawa::kDataBit), std::uint64_t(-1) / 2);  // data size past the end
  check(b, "truncated");
  b = good;
  b[5] = 0;  // never finished
  check(b, "never finished");
  // Self-referencing groups everywhere: each group's every child is the group itself.
  std::string loop = good.substr(0, 16);
  const std::uint64_t g = appendGroup(loop, {16, 16, 16, 16, 16, 16});
  putLE<std::uint64_t>(loop, 8, g);
  check(loop, "c.abc: ");
}

TEST(Alembic, WriterRefusesNonFiniteAndLeavesNoFile) {
  const auto dir = tempDir();
  Hairstyle hs = makeStyle(3, false, false);
  hs.points()[2].y() = std::numeric_limits<float>::infinity();
  const std::string out = (dir / "bad.abc").string();
  // An internal failure (exit 1), not bad input.
  const std::string msg = inputErrorOf([&] { writeStrandFile(out, hs, LengthUnit::Millimetre); });
  std::size_t strand = 0;
  while (hs.strandEnd(strand) <= 2) ++strand;
  const std::string where = "strand " + std::to_string(strand) + " point " + std::to_string(2 - hs.strandBegin(strand));
  EXPECT_EQ(msg.rfind("<not an InputError> writing " + out + ": " + where + " (", 0), 0u) << msg;
  EXPECT_NE(msg.find("is not finite; nothing was written"), std::string::npos) << msg;
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_TRUE(noTemporaries(dir));
}

TEST(Alembic, StrandIOReadsAndWritesAbc) {
  const auto dir = tempDir();
  const auto has = [](const std::vector<std::string>& v) { return std::find(v.begin(), v.end(), ".abc") != v.end(); };
  EXPECT_TRUE(has(strandReadExtensions()));
  EXPECT_TRUE(has(strandWriteExtensions()));
  EXPECT_TRUE(isStrandFormat("x.ABC"));
  // saveHairstyle writes centimetres (what Unreal and Maya expect), recorded; loading gives mm back.
  const Hairstyle mm = makeStyle(10, true, false, 150.f);
  const std::string a = (dir / "s.abc").string();
  saveHairstyle(a, mm);
  const StrandFile raw = readStrandFile(a);
  EXPECT_EQ(raw.units, LengthUnit::Centimetre);
  EXPECT_FLOAT_EQ(raw.hairstyle.points()[4].x(), mm.points()[4].x() / 10.f);
  const Hairstyle back = loadHairstyle(a);
  ASSERT_EQ(back.offsets(), mm.offsets());
  EXPECT_NEAR(back.points()[4].x(), mm.points()[4].x(), 1e-4f);
  EXPECT_NEAR(back.thickness()[4], mm.thickness()[4], 1e-7f);
  // A foreign file without hairdig_units reads with the cm preset.
  EXPECT_NEAR(loadHairstyle(kData + "curves1.abc").thickness()[0], 2.f, 1e-6f);
}

TEST(Alembic, CommandLineConvertWritesAbcAndExitsTwoOnMeshes) {
  const auto dir = tempDir();
  const std::string h = (dir / "x.hair").string(), a = (dir / "x.abc").string();
  writeHairFile(h, makeStyle(20, true, false, 100.f), LengthUnit::Millimetre);
  const std::string bin = HAIRDIG_BINARY;
  EXPECT_EQ(std::system((bin + " convert " + h + " " + a + " --units cm 2>/dev/null").c_str()), 0);
  const StrandFile f = readStrandFile(a);
  EXPECT_EQ(f.units, LengthUnit::Centimetre);
  EXPECT_EQ(f.hairstyle.strandCount(), 20u);
  const std::string mesh = kData + "polyMesh1.abc";
  const int rc = std::system((bin + " convert " + mesh + " " + (dir / "y.hair").string() + " 2>/dev/null").c_str());
  EXPECT_TRUE(WIFEXITED(rc) && WEXITSTATUS(rc) == 2) << rc;
}

TEST(Alembic, WidthsPerCurveExpandAndConstantWidthsMeanNoThickness) {
  Hairstyle hs;
  hs.addStrand(std::vector<Vec3f>{{1, 2, 3}, {4, 5, 6}, {7, 8, 9}});
  std::string b = serializeAlembicCurves(hs, LengthUnit::Centimetre, "x");
  AlembicCurvesFile f = parseAlembicCurves(b, "c.abc");
  EXPECT_FALSE(f.strands.hairstyle.hasThickness());  // one constant width: no per-point thickness
  EXPECT_EQ(f.objects[0].widthScope, "con");
  // The same single value declared per curve (geoScope uni) is expanded to the curve's vertices.
  const std::string con = "geoScope=con;isGeomParam=true;podExtent=1;podName=float32_t";
  const std::size_t at = b.find(con);
  ASSERT_NE(at, std::string::npos);
  b.replace(at, 12, "geoScope=uni");
  f = parseAlembicCurves(b, "u.abc");
  EXPECT_EQ(f.objects[0].widthScope, "uni");
  EXPECT_EQ(f.strands.hairstyle.thickness(), std::vector<float>(3, 0.007f));
}

TEST(Alembic, CurvesUnderATransformAreReadWithAWarning) {
  const Hairstyle hs = makeStyle(4, false, false);
  std::string b = serializeAlembicCurves(hs, LengthUnit::Centimetre, "x");
  const auto root = groupAt(b, u64At(b, 8));
  const std::uint64_t curves = groupAt(b, root[2])[1];
  // An Xform "/rig" whose .xform compound holds a .vals property (a float64 x16 matrix scalar).
  std::string valsHeader(4, '\0');
  putLE<std::uint32_t>(valsHeader, 0, 1u | (11u << 4) | 0x800u | 0x400u | (16u << 12));
  valsHeader += std::string("\x01\x05", 2) + ".vals";
  const std::uint64_t xformCompound = appendGroup(b, {ogawa::kEmptyGroup, appendData(b, valsHeader)});
  std::string xformHeader(4, '\0');
  putLE<std::uint32_t>(xformHeader, 0, 0xffu << 20);  // compound, inline metadata
  const std::string meta = "schema=AbcGeom_Xform_v3";
  xformHeader += std::string(1, '\x06') + ".xform" + std::string(1, char(meta.size())) + meta;
  const std::uint64_t props = appendGroup(b, {xformCompound, appendData(b, xformHeader)});
  const std::uint64_t rig = appendGroup(b, {props, curves, appendData(b, objectHeaders({{"hair", kCurveMeta}}))});
  const std::uint64_t top = appendGroup(b, {ogawa::kEmptyGroup, rig, appendData(b, objectHeaders({{"rig", kXformMeta}}))});
  auto newRoot = root;
  newRoot[2] = top;
  putLE<std::uint64_t>(b, 8, appendGroup(b, newRoot));
  std::vector<std::string> warnings;
  setLogSink([&](LogLevel level, std::string_view m) {
    if (level == LogLevel::Warning) warnings.emplace_back(m);
  });
  const AlembicCurvesFile f = parseAlembicCurves(b, "rig.abc");
  setLogSink({});
  ASSERT_EQ(f.objects.size(), 1u);
  EXPECT_EQ(f.objects[0].path, "/rig/hair");
  expectSameStyle(hs, f.strands.hairstyle);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("/rig/hair is read in its own frame; the transform of /rig is not applied"), std::string::npos)
      << warnings[0];
}

TEST(Alembic, UnitsFromAMarkerInTheArchiveMetadata) {
  std::string b = serializeAlembicCurves(makeStyle(2, false, false), LengthUnit::Centimetre, "x");
  auto root = groupAt(b, u64At(b, 8));
  root[3] = appendData(b, "_ai_Application=some tool;_ai_UserDescription=hairdig units=m");
  putLE<std::uint64_t>(b, 8, appendGroup(b, root));
  const AlembicCurvesFile f = parseAlembicCurves(b, "m.abc");
  EXPECT_TRUE(f.strands.unitsKnown);
  EXPECT_EQ(f.strands.units, LengthUnit::Metre);
  root[3] = appendData(b, "_ai_Application=some tool");
  putLE<std::uint64_t>(b, 8, appendGroup(b, root));
  // One policy for foreign archives without recorded units (the Blender add-on follows it too):
  // centimetres, y up, as Unreal and Maya assume.
  const AlembicCurvesFile n = parseAlembicCurves(b, "n.abc");
  EXPECT_FALSE(n.strands.unitsKnown);
  EXPECT_EQ(n.strands.units, LengthUnit::Centimetre);
  EXPECT_FALSE(n.strands.upKnown);
  EXPECT_EQ(n.strands.up, UpAxis::Y);
}
