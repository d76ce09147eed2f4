#include "io/DataFile.h"

#include "IoTestUtil.h"
#include "model/Error.h"

#include <chrono>
#include <limits>

using namespace hairdig;
using namespace hairdig::test;

namespace {

std::string messageOf(const std::string& bytes) {
  try {
    parseDataFile(bytes, "t.data");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(DataFile, RoundTripIsBitwiseExactAndKeepsSinglePointStrands) {
  const auto dir = tempDir();
  Hairstyle hs = makeStyle(30, false, false, 0.1f);
  hs.addStrand(std::vector<Vec3f>{});  // an empty strand survives too
  writeDataFile((dir / "a.data").string(), hs);
  const StrandFile f = readDataFile((dir / "a.data").string());
  expectSameStyle(hs, f.hairstyle);
  EXPECT_EQ(f.hairstyle.strandSize(1), 1u);
  EXPECT_EQ(f.units, LengthUnit::Metre);
  EXPECT_FALSE(f.unitsKnown);
  EXPECT_TRUE(noTemporaries(dir));
}

TEST(DataFile, Layout) {
  Hairstyle hs;
  hs.addStrand(std::vector<Vec3f>{{1, 2, 3}, {4, 5, 6}});
  hs.addStrand(std::vector<Vec3f>{{7, 8, 9}});
  const std::string b = serializeDataFile(hs);
  ASSERT_EQ(b.size(), 4u + 4 + 24 + 4 + 12);
  std::int32_t count, n0, n1;
  float z1;
  std::memcpy(&count, b.data(), 4);
  std::memcpy(&n0, b.data() + 4, 4);
  std::memcpy(&z1, b.data() + 8 + 20, 4);
  std::memcpy(&n1, b.data() + 32, 4);
  EXPECT_EQ(count, 2);
  EXPECT_EQ(n0, 2);
  EXPECT_EQ(z1, 6.f);
  EXPECT_EQ(n1, 1);
}

TEST(DataFile, EveryTruncatedPrefixIsAnInputError) {
  const std::string b = serializeDataFile(makeStyle(5, false, false, 0.1f, 4));
  for (std::size_t n = 0; n < b.size(); ++n)
    EXPECT_THROW(parseDataFile(std::string_view(b.data(), n), "t.data"), InputError) << "prefix " << n;
  EXPECT_THROW(parseDataFile(b + std::string(4, '\0'), "t.data"), InputError);  // trailing bytes
}

TEST(DataFile, AbsurdCountsAreRejectedQuicklyWithoutAllocating) {
  std::string b = serializeDataFile(makeStyle(2, false, false, 0.1f));
  for (std::int32_t count : {std::numeric_limits<std::int32_t>::max(), std::int32_t(1) << 30}) {
    putLE<std::int32_t>(b, 0, count);
    const auto t0 = std::chrono::steady_clock::now();
    resetLargestAllocation();
    const std::string msg = messageOf(b);
    EXPECT_LT(largestAllocation(), 1u << 16);
    EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::milliseconds(50));
    EXPECT_NE(msg.find("cannot fit"), std::string::npos) << msg;
    EXPECT_NE(msg.find("(byte offset 0)"), std::string::npos) << msg;
  }
  putLE<std::int32_t>(b, 0, std::numeric_limits<std::int32_t>::min());  // 2^31 as int32
  EXPECT_NE(messageOf(b).find("negative strand count"), std::string::npos);

  b = serializeDataFile(makeStyle(2, false, false, 0.1f));
  putLE<std::int32_t>(b, 4, -5);
  EXPECT_EQ(messageOf(b), "t.data: strand 0 has a negative point count -5 (byte offset 4)");
  putLE<std::int32_t>(b, 4, std::numeric_limits<std::int32_t>::max());
  resetLargestAllocation();
  EXPECT_NE(messageOf(b).find("strand 0 declares 2147483647 points"), std::string::npos);
  EXPECT_LT(largestAllocation(), 1u << 16);
}

TEST(DataFile, NaNIsRejectedWithItsByteOffset) {
  std::string b = serializeDataFile(makeStyle(2, false, false, 0.1f));
  const std::size_t at = 8 + 12 + 8;  // strand 0, point 1, z
  putLE<float>(b, at, -std::numeric_limits<float>::infinity());
  EXPECT_EQ(messageOf(b), "t.data: point coordinate is not a finite number (byte offset " + std::to_string(at) + ")");
}
