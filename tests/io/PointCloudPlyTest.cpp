#include "io/PointCloudPly.h"

#include "IoTestUtil.h"
#include "model/Error.h"

#include <chrono>
#include <limits>

using namespace hairdig;
using namespace hairdig::test;

namespace {

PointCloud makeCloud(std::size_t n, bool all = true) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1.f, 1.f);
  std::uniform_int_distribution<int> byte(0, 255);
  PointCloud c;
  for (std::size_t i = 0; i < n; ++i) {
    c.positions.emplace_back(u(rng) * 100, u(rng) * 100, u(rng) * 100);
    if (!all) continue;
    c.normals.push_back(Eigen::Vector3f(u(rng), u(rng), u(rng)).normalized());
    c.orientations.push_back(Eigen::Vector3f(u(rng), u(rng), u(rng)).normalized());
    c.colors.emplace_back(byte(rng) / 255.f, byte(rng) / 255.f, byte(rng) / 255.f);
    c.confidence.push_back(std::abs(u(rng)));
    c.labels.push_back(int(i % 7) - 3);
  }
  return c;
}

void expectSameCloud(const PointCloud& a, const PointCloud& b) {
  EXPECT_TRUE(bitwiseEqual(a.positions, b.positions));
  EXPECT_TRUE(bitwiseEqual(a.normals, b.normals));
  EXPECT_TRUE(bitwiseEqual(a.orientations, b.orientations));
  EXPECT_TRUE(bitwiseEqual(a.colors, b.colors));
  EXPECT_TRUE(bitwiseEqual(a.confidence, b.confidence));
  EXPECT_EQ(a.labels, b.labels);
}

std::string messageOf(const std::string& bytes) {
  try {
    parsePointCloudPly(bytes, "t.ply");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

template <class T>
void appendBE(std::string& s, T v) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  for (std::size_t i = sizeof(T); i-- > 0;) s.push_back(static_cast<char>(b[i]));
}

}  // namespace

TEST(PointCloudPly, BinaryRoundTripIsExactWithEveryAttribute) {
  const auto dir = tempDir();
  const PointCloud c = makeCloud(200);
  writePointCloudPly((dir / "c.ply").string(), c);
  expectSameCloud(c, readPointCloudPly((dir / "c.ply").string()));
  EXPECT_TRUE(noTemporaries(dir));
}

TEST(PointCloudPly, AsciiRoundTrip) {
  const auto dir = tempDir();
  const PointCloud c = makeCloud(50);
  writePointCloudPly((dir / "c.ply").string(), c, PlyEncoding::Ascii);
  const std::string text = readBytes(dir / "c.ply");
  EXPECT_NE(text.find("format ascii 1.0"), std::string::npos);
  const PointCloud r = readPointCloudPly((dir / "c.ply").string());
  ASSERT_EQ(r.size(), c.size());
  for (std::size_t i = 0; i < c.size(); ++i) {
    EXPECT_TRUE(r.positions[i].isApprox(c.positions[i], 1e-6f));
    EXPECT_TRUE(r.normals[i].isApprox(c.normals[i], 1e-6f));
    EXPECT_TRUE(r.orientations[i].isApprox(c.orientations[i], 1e-6f));
    EXPECT_TRUE(r.colors[i].isApprox(c.colors[i], 1e-6f));
    EXPECT_NEAR(r.confidence[i], c.confidence[i], 1e-6f);
    EXPECT_EQ(r.labels[i], c.labels[i]);
  }
}

TEST(PointCloudPly, PositionsOnlyAndEmptyClouds) {
  const PointCloud c = makeCloud(10, false);
  const PointCloud r = parsePointCloudPly(serializePointCloudPly(c), "t.ply");
  expectSameCloud(c, r);
  EXPECT_FALSE(r.hasNormals());
  EXPECT_TRUE(parsePointCloudPly(serializePointCloudPly(PointCloud{}), "t.ply").empty());
}

TEST(PointCloudPly, BigEndianAnyTypesUnknownPropertiesAndFacesAreHandled) {
  std::string b =
      "ply\r\nformat binary_big_endian 1.0\r\ncomment from another tool\r\n"
      "element face 1\r\nproperty list uchar int vertex_indices\r\n"
      "element vertex 2\r\nproperty double x\r\nproperty short extra\r\nproperty double y\r\n"
      "property double z\r\nproperty uchar red\r\nproperty uchar green\r\nproperty uchar blue\r\n"
      "property list uint8 float junk\r\nproperty ushort label\r\nproperty double confidence\r\n"
      "end_header\r\n";
  b.push_back(3);
  for (int k : {0, 1, 1}) appendBE<std::int32_t>(b, k);
  for (int i = 0; i < 2; ++i) {
    appendBE<double>(b, 1.5 + i);
    appendBE<std::int16_t>(b, -7);
    appendBE<double>(b, -2.25);
    appendBE<double>(b, 1e3);
    b.push_back(char(255));
    b.push_back(0);
    b.push_back(char(51));
    b.push_back(2);
    appendBE<float>(b, 9.f);
    appendBE<float>(b, 9.f);
    appendBE<std::uint16_t>(b, std::uint16_t(40000 + i));
    appendBE<double>(b, 0.5);
  }
  const PointCloud c = parsePointCloudPly(b, "t.ply");
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.positions[1], Eigen::Vector3f(2.5f, -2.25f, 1000.f));
  EXPECT_EQ(c.colors[0], Eigen::Vector3f(1.f, 0.f, 0.2f));
  EXPECT_EQ(c.labels[1], 40001);
  EXPECT_EQ(c.confidence[0], 0.5f);
  EXPECT_FALSE(c.hasNormals());
}

TEST(PointCloudPly, AsciiFloatAndUshortColours) {
  const std::string a =
      "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\n"
      "property float red\nproperty float green\nproperty float blue\nproperty float nx\nproperty float ny\n"
      "property float nz\nend_header\n1 2 3 0.25 0.5 1 0 1 0\n\n+4 5e1 -6 0 0 0 1 0 0\n";
  const PointCloud c = parsePointCloudPly(a, "t.ply");
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.colors[0], Eigen::Vector3f(0.25f, 0.5f, 1.f));
  EXPECT_EQ(c.positions[1], Eigen::Vector3f(4, 50, -6));
  EXPECT_EQ(c.normals[1], Eigen::Vector3f(1, 0, 0));
  const std::string u =
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
      "property ushort red\nproperty ushort green\nproperty ushort blue\nend_header\n0 0 0 65535 0 0\n";
  EXPECT_EQ(parsePointCloudPly(u, "t.ply").colors[0], Eigen::Vector3f(1, 0, 0));
}

TEST(PointCloudPly, ExtremeFloatsRoundTripThroughAscii) {
  // Found by fuzzing: the shortest decimal of FLT_MAX is above FLT_MAX as a double.
  PointCloud c;
  c.positions.emplace_back(std::numeric_limits<float>::max(), -std::numeric_limits<float>::max(),
                           std::numeric_limits<float>::denorm_min());
  const PointCloud r = parsePointCloudPly(serializePointCloudPly(c, PlyEncoding::Ascii), "t.ply");
  EXPECT_TRUE(bitwiseEqual(r.positions, c.positions));
  EXPECT_NE(messageOf("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                      "property float z\nend_header\n0 0 3.5e38\n")
                .find("z is out of float range"),
            std::string::npos);
}

TEST(PointCloudPly, EveryTruncatedPrefixOfABinaryFileIsAnInputError) {
  const std::string b = serializePointCloudPly(makeCloud(3));
  for (std::size_t n = 0; n < b.size(); ++n)
    EXPECT_THROW(parsePointCloudPly(std::string_view(b.data(), n), "t.ply"), InputError) << "prefix " << n;
}

TEST(PointCloudPly, TruncatedAsciiBodyIsAnInputError) {
  const std::string a = serializePointCloudPly(makeCloud(3), PlyEncoding::Ascii);
  // Any prefix that cuts the body before the last value of the last row lacks values or rows.
  const std::size_t lastValue = a.rfind(' ');
  for (std::size_t n = 0; n <= lastValue; ++n)
    EXPECT_THROW(parsePointCloudPly(std::string_view(a.data(), n), "t.ply"), InputError) << "prefix " << n;
}

TEST(PointCloudPly, HugeVertexCountIsRejectedWithoutAllocating) {
  std::string b = serializePointCloudPly(makeCloud(2));
  const std::size_t at = b.find("element vertex 2");
  b.replace(at, 16, "element vertex 2147483648");
  resetLargestAllocation();
  const auto t0 = std::chrono::steady_clock::now();
  const std::string msg = messageOf(b);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::milliseconds(50));
  EXPECT_LT(largestAllocation(), 1u << 16);
  EXPECT_NE(msg.find("cannot fit"), std::string::npos) << msg;

  std::string a = serializePointCloudPly(makeCloud(2), PlyEncoding::Ascii);
  a.replace(a.find("element vertex 2"), 16, "element vertex 99999999999");
  resetLargestAllocation();
  EXPECT_NE(messageOf(a).find("cannot fit"), std::string::npos);
  EXPECT_LT(largestAllocation(), 1u << 16);
  std::string neg = serializePointCloudPly(makeCloud(1));
  neg.replace(neg.find("element vertex 1"), 16, "element vertex -1");
  EXPECT_NE(messageOf(neg).find("negative element count"), std::string::npos);
}

TEST(PointCloudPly, NaNIsRejectedWithItsByteOffsetOrLine) {
  std::string b = serializePointCloudPly(makeCloud(3));
  const std::size_t body = b.find("end_header\n") + 11;
  const std::size_t rowSize = 4 * 3 * 3 + 3 + 4 + 4;
  const std::size_t at = body + rowSize + 4 * 4;  // row 1, ny
  putLE<float>(b, at, std::numeric_limits<float>::quiet_NaN());
  EXPECT_EQ(messageOf(b), "t.ply: property ny is not a finite number (byte offset " + std::to_string(at) + ")");

  const std::string a =
      "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\n"
      "end_header\n1 2 3\n1 nan 3\n";
  EXPECT_EQ(messageOf(a), "t.ply: property y is not a finite number (line 9)");
}

TEST(PointCloudPly, MalformedHeadersAndRows) {
  const std::string head = "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n";
  EXPECT_EQ(messageOf(head + "end_header\n1 2\n"),
            "t.ply: vertex element lacks the required property z (line 3)");
  EXPECT_NE(messageOf(head + "property float z\nproperty float nx\nend_header\n1 2 3 4\n").find("lacks ny"),
            std::string::npos);
  EXPECT_NE(messageOf(head + "property float z\nend_header\n1 2 3 4\n").find("(line 8)"), std::string::npos);
  EXPECT_NE(messageOf(head + "property float z\nend_header\n1 2 x\n").find("not a number"), std::string::npos);
  EXPECT_NE(messageOf(head + "property float z\nproperty float label\nend_header\n1 2 3 0.5\n")
                .find("label is not a 32-bit integer"),
            std::string::npos);
  EXPECT_NE(messageOf(head + "property float z\nproperty float label\nend_header\n1 2 3 1e12\n")
                .find("label is not a 32-bit integer"),
            std::string::npos);
  EXPECT_NE(messageOf("ply\nformat binary_little_endian 1.0\nelement face 1\nend_header\n").find("no vertex element"),
            std::string::npos);
  EXPECT_NE(messageOf("plyx\n").find("not a PLY file"), std::string::npos);
  EXPECT_NE(messageOf("ply\nformat ascii 2.0\nend_header\n").find("version"), std::string::npos);
  EXPECT_NE(messageOf(head + "property quaternion z\nend_header\n").find("unknown property type"),
            std::string::npos);
  EXPECT_NE(messageOf("ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty double x\nproperty double y\n"
                      "property double z\nend_header\n" + std::string(16, '\0') + std::string("\x00\x00\x00\x00\x00\x00\xf0\x7f", 8))
                .find("property z is not a finite number"),
            std::string::npos);
  EXPECT_NE(messageOf("ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty double x\nproperty double y\n"
                      "property double z\nend_header\n" + std::string(16, '\0') + std::string("\x00\x00\x00\x00\x00\x00\x00\x48", 8))
                .find("out of float range"),
            std::string::npos);
}
