#include "io/HairFile.h"

#include "IoTestUtil.h"
#include "model/Error.h"

#include <chrono>
#include <cmath>
#include <limits>

using namespace hairdig;
using namespace hairdig::test;

namespace {

std::string messageOf(const std::string& bytes) {
  try {
    parseHairFile(bytes, "t.hair");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(HairFile, RoundTripIsBitwiseExactWithAttributesAndUnits) {
  const auto dir = tempDir();
  const Hairstyle hs = makeStyle(20, true, true);
  writeHairFile((dir / "a.hair").string(), hs, LengthUnit::Centimetre);
  const StrandFile f = readHairFile((dir / "a.hair").string());
  expectSameStyle(hs, f.hairstyle);
  EXPECT_TRUE(f.unitsKnown);
  EXPECT_EQ(f.units, LengthUnit::Centimetre);
  EXPECT_TRUE(noTemporaries(dir));
}

TEST(HairFile, LayoutFollowsYuksel) {
  Hairstyle hs;
  std::vector<Vec3f> a = {{1, 2, 3}, {4, 5, 6}, {7, 8, 9}};
  hs.addStrand(a);
  const std::string b = serializeHairFile(hs, LengthUnit::Metre, "x");
  ASSERT_EQ(b.size(), 128u + 2 + 3 * 12);
  EXPECT_EQ(b.substr(0, 4), "HAIR");
  std::uint32_t strands, points, flags;
  std::memcpy(&strands, b.data() + 4, 4);
  std::memcpy(&points, b.data() + 8, 4);
  std::memcpy(&flags, b.data() + 12, 4);
  EXPECT_EQ(strands, 1u);
  EXPECT_EQ(points, 3u);
  EXPECT_EQ(flags, 3u);  // segments + points
  std::uint16_t seg;
  std::memcpy(&seg, b.data() + 128, 2);
  EXPECT_EQ(seg, 2u);  // segments = points - 1
  float y;
  std::memcpy(&y, b.data() + 130 + 4, 4);
  EXPECT_EQ(y, 2.f);
  EXPECT_EQ(std::string(b.data() + 40), "hairdig units=m");
}

TEST(HairFile, WithoutSegmentsArrayUsesDefaultSegments) {
  // 2 strands of default-segments 2 (+1 = 3 points), points only, no info marker.
  std::string b(128, '\0');
  std::memcpy(b.data(), "HAIR", 4);
  putLE<std::uint32_t>(b, 4, 2);
  putLE<std::uint32_t>(b, 8, 6);
  putLE<std::uint32_t>(b, 12, 2);
  putLE<std::uint32_t>(b, 16, 2);
  for (int i = 0; i < 18; ++i) {
    b.resize(b.size() + 4);
    putLE<float>(b, b.size() - 4, float(i));
  }
  const StrandFile f = parseHairFile(b, "t.hair");
  ASSERT_EQ(f.hairstyle.strandCount(), 2u);
  EXPECT_EQ(f.hairstyle.strandSize(0), 3u);
  EXPECT_EQ(f.hairstyle.root(1), Vec3f(9, 10, 11));
  EXPECT_FALSE(f.unitsKnown);
  EXPECT_EQ(f.units, LengthUnit::Millimetre);
  EXPECT_FALSE(f.hairstyle.hasThickness());
  // The same header with a point count that does not match strands * (default + 1).
  putLE<std::uint32_t>(b, 8, 5);
  b.resize(b.size() - 12);
  EXPECT_NE(messageOf(b).find("default-segments"), std::string::npos);
}

TEST(HairFile, TransparencyIsValidatedAndSkipped) {
  Hairstyle hs = makeStyle(3, false, true);
  std::string b = serializeHairFile(hs, LengthUnit::Millimetre, "x");
  // Insert a transparency array (flag 8) between points and colours.
  const std::size_t colorsAt = 128 + 2 * hs.strandCount() + 12 * hs.pointCount();
  b.insert(colorsAt, std::string(4 * hs.pointCount(), '\0'));
  std::uint32_t flags;
  std::memcpy(&flags, b.data() + 12, 4);
  putLE<std::uint32_t>(b, 12, flags | 8);
  const StrandFile f = parseHairFile(b, "t.hair");
  expectSameStyle(hs, f.hairstyle);
  putLE<float>(b, colorsAt + 4, std::numeric_limits<float>::infinity());
  EXPECT_NE(messageOf(b).find("transparency is not a finite number (byte offset " + std::to_string(colorsAt + 4) + ")"),
            std::string::npos);
}

TEST(HairFile, EveryTruncatedPrefixIsAnInputError) {
  const std::string b = serializeHairFile(makeStyle(4, true, true, 100.f, 4), LengthUnit::Millimetre, "x");
  for (std::size_t n = 0; n < b.size(); ++n)
    EXPECT_THROW(parseHairFile(std::string_view(b.data(), n), "t.hair"), InputError) << "prefix " << n;
  EXPECT_THROW(parseHairFile(b + "x", "t.hair"), InputError);  // trailing garbage
}

TEST(HairFile, HugeHeaderCountsAreRejectedWithoutAllocating) {
  std::string b = serializeHairFile(makeStyle(2, false, false), LengthUnit::Millimetre, "x");
  putLE<std::uint32_t>(b, 4, 1u << 31);
  putLE<std::uint32_t>(b, 8, 0xffffffffu);
  const auto t0 = std::chrono::steady_clock::now();
  resetLargestAllocation();
  const std::string msg = messageOf(b);
  const std::size_t largest = largestAllocation();
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::milliseconds(50));
  EXPECT_NE(msg.find("truncated"), std::string::npos) << msg;
  EXPECT_NE(msg.find("2147483648 strands"), std::string::npos) << msg;
  EXPECT_LT(largest, 1u << 16);

  // Without a segments array the strand count is bounded only through the point count.
  std::string ns(128, '\0');
  std::memcpy(ns.data(), "HAIR", 4);
  putLE<std::uint32_t>(ns, 4, 0x20000103u);
  putLE<std::uint32_t>(ns, 12, 2);
  putLE<std::uint32_t>(ns, 16, 31);
  resetLargestAllocation();
  EXPECT_NE(messageOf(ns).find("default-segments"), std::string::npos);
  EXPECT_LT(largestAllocation(), 1u << 16);
}

TEST(HairFile, NaNIsRejectedWithItsByteOffset) {
  Hairstyle hs = makeStyle(3, true, false);
  std::string b = serializeHairFile(hs, LengthUnit::Millimetre, "x");
  const std::size_t at = 128 + 2 * 3 + 12 * 2 + 4;  // point 2, y
  putLE<float>(b, at, std::numeric_limits<float>::quiet_NaN());
  EXPECT_EQ(messageOf(b), "t.hair: point coordinate is not a finite number (byte offset " + std::to_string(at) + ")");
  b = serializeHairFile(hs, LengthUnit::Millimetre, "x");
  const std::size_t th = 128 + 2 * 3 + 12 * hs.pointCount();
  putLE<float>(b, th, -1.f);
  EXPECT_EQ(messageOf(b), "t.hair: negative thickness (byte offset " + std::to_string(th) + ")");
}

TEST(HairFile, StructuralErrorsAreReported) {
  std::string b = serializeHairFile(makeStyle(3, false, false), LengthUnit::Millimetre, "x");
  std::string bad = b;
  bad[0] = 'X';
  EXPECT_NE(messageOf(bad).find("not a .hair file"), std::string::npos);
  bad = b;
  putLE<std::uint32_t>(bad, 12, 1);  // segments without points
  EXPECT_NE(messageOf(bad).find("points array is missing"), std::string::npos);
  bad = b;
  putLE<std::uint32_t>(bad, 12, 3 | 64);
  EXPECT_NE(messageOf(bad).find("unknown flag bits"), std::string::npos);
  bad = b;
  putLE<std::uint16_t>(bad, 128, 60000);  // segments exceed the declared points
  EXPECT_NE(messageOf(bad).find("segment counts"), std::string::npos);
}

TEST(HairFile, StrandLengthLimit) {
  const auto dir = tempDir();
  Hairstyle ok, tooLong;
  std::vector<Vec3f> p(65536, Vec3f(1, 2, 3));
  ok.addStrand(p);
  writeHairFile((dir / "ok.hair").string(), ok, LengthUnit::Millimetre);
  EXPECT_EQ(readHairFile((dir / "ok.hair").string()).hairstyle.strandSize(0), 65536u);
  p.push_back(Vec3f::Zero());
  tooLong.addStrand(p);
  try {
    writeHairFile((dir / "long.hair").string(), tooLong, LengthUnit::Millimetre);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("65537 points"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "long.hair"));
  EXPECT_TRUE(noTemporaries(dir));
}

TEST(HairFile, MissingFileIsAnInputError) {
  EXPECT_THROW(readHairFile("/nonexistent/dir/x.hair"), InputError);
}
