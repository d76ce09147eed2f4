#include "io/ObjPolylines.h"

#include "IoTestUtil.h"
#include "model/Error.h"

using namespace hairdig;
using namespace hairdig::test;

namespace {
std::string messageOf(const std::string& text) {
  try {
    parseObjPolylines(text, "t.obj");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(ObjPolylines, RoundTripIsExactWithOneLinePerStrand) {
  const auto dir = tempDir();
  const Hairstyle hs = makeStyle(15, false, false, 123.f);
  writeObjPolylines((dir / "a.obj").string(), hs, LengthUnit::Centimetre);
  const std::string text = readBytes(dir / "a.obj");
  std::size_t lines = 0;
  for (std::size_t p = text.find("\nl "); p != std::string::npos; p = text.find("\nl ", p + 1)) ++lines;
  EXPECT_EQ(lines, hs.strandCount());
  const StrandFile f = readObjPolylines((dir / "a.obj").string());
  expectSameStyle(hs, f.hairstyle);
  EXPECT_TRUE(f.unitsKnown);
  EXPECT_EQ(f.units, LengthUnit::Centimetre);
}

TEST(ObjPolylines, NegativeIndicesTexturePairsAndChainedSegments) {
  const std::string text =
      "# exported\nv 0 0 0\nv 1 0 0\nv 2 0 0 1.0\nvt 0 0\nl 1/1 2/1\nl 2 3\n"
      "v 0 5 0\nv 0 6 0\nl -2 -1\nf 1 2 3\n";
  const StrandFile f = parseObjPolylines(text, "t.obj");
  ASSERT_EQ(f.hairstyle.strandCount(), 2u);  // "l 1 2" + "l 2 3" join into one strand
  EXPECT_EQ(f.hairstyle.strandSize(0), 3u);
  EXPECT_EQ(f.hairstyle.tip(0), Vec3f(2, 0, 0));
  EXPECT_EQ(f.hairstyle.root(1), Vec3f(0, 5, 0));
  EXPECT_FALSE(f.unitsKnown);
}

TEST(ObjPolylines, ErrorsNameTheLine) {
  EXPECT_EQ(messageOf("v 0 0 0\nv 1 1 1\n\nl 1 3\n"), "t.obj: vertex index 3 is out of range (2 vertices) (line 4)");
  EXPECT_EQ(messageOf("v 0 0 0\nl -2 1\n"), "t.obj: relative vertex index -2 points before the first vertex (line 2)");
  EXPECT_EQ(messageOf("v 0 nan 0\n"), "t.obj: vertex coordinate is not a finite number (line 1)");
  EXPECT_EQ(messageOf("v 0 0\n"), "t.obj: vertex needs three coordinates (line 1)");
  EXPECT_NE(messageOf("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").find("no polyline"), std::string::npos);
  EXPECT_NE(messageOf("v 0 0 0\nl 1 x\n").find("bad vertex index"), std::string::npos);
  EXPECT_EQ(parseObjPolylines("", "t.obj").hairstyle.strandCount(), 0u);
}
