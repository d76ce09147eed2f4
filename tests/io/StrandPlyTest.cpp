// Strand .ply of the research peers (io/StrandPly.h): fixed counts, strand index properties (any
// order, gaps), HairGS edge chains; ascii and binary; what is refused and how it is reported.
#include "IoTestUtil.h"

#include "io/ByteCursor.h"
#include "io/PointCloudPly.h"
#include "io/StrandIO.h"
#include "io/StrandPly.h"

#include <cstring>
#include <limits>

using namespace hairdig;
using namespace hairdig::test;

namespace {

// Strand s, point k of a deterministic style: strands s = 0.. side by side, k up the strand.
Vec3f pointOf(std::size_t s, std::size_t k) { return Vec3f(float(s) * 3.f, 0.25f * float(k), -0.5f * float(s)); }

std::string header(const std::string& format, std::size_t vertices, const std::string& props,
                   const std::string& more = "") {
  return "ply\nformat " + format + " 1.0\ncomment made by a test\nelement vertex " + std::to_string(vertices) + "\n" +
         props + more + "end_header\n";
}

// GaussianHaircut's layout: x y z nx ny nz float32, strands * n vertices, strand after strand.
std::string gaussianHaircutPly(std::size_t strands, std::size_t n) {
  std::string s = header("binary_little_endian", strands * n,
                         "property float x\nproperty float y\nproperty float z\n"
                         "property float nx\nproperty float ny\nproperty float nz\n");
  for (std::size_t i = 0; i < strands; ++i)
    for (std::size_t k = 0; k < n; ++k) {
      const Vec3f p = pointOf(i, k);
      for (float f : {p.x(), p.y(), p.z(), 0.f, 0.f, 0.f}) appendLE<float>(s, f);
    }
  return s;
}

StrandFile parse(const std::string& bytes, std::size_t fixed = 0) { return parseStrandPly(bytes, "s.ply", {fixed}); }

}  // namespace

TEST(StrandPly, HundredPointsPerStrandReadsAsFiftyStrands) {
  const StrandFile f = parse(gaussianHaircutPly(50, 100), 100);
  ASSERT_EQ(f.hairstyle.strandCount(), 50u);
  EXPECT_EQ(f.hairstyle.pointCount(), 5000u);
  for (std::size_t i = 0; i < 50; ++i) {
    ASSERT_EQ(f.hairstyle.strandSize(i), 100u);
    EXPECT_EQ(f.hairstyle.root(i), pointOf(i, 0));
    EXPECT_EQ(f.hairstyle.tip(i), pointOf(i, 99));
  }
  EXPECT_FALSE(f.unitsKnown);
  // Other divisors split the same points differently, and the count is what was asked.
  EXPECT_EQ(parse(gaussianHaircutPly(50, 100), 50).hairstyle.strandCount(), 100u);
}

TEST(StrandPly, FixedCountThatDoesNotDivideIsRefused) {
  const std::string msg = inputErrorOf([&] { parse(gaussianHaircutPly(3, 10), 7); });
  EXPECT_EQ(msg, "s.ply: 30 vertices do not divide into strands of 7 points (2 left over); check "
                 "--points-per-strand (line 4)");
  EXPECT_NE(inputErrorOf([&] { parse(gaussianHaircutPly(3, 10), 1); }).find("at least 2"), std::string::npos);
}

TEST(StrandPly, PointsWithoutLayoutAreNotStrands) {
  const std::string msg = inputErrorOf([&] { parse(gaussianHaircutPly(2, 5)); });
  EXPECT_NE(msg.find("s.ply: a PLY of 10 points with neither a strand index property (strand_id"), std::string::npos) << msg;
  EXPECT_NE(msg.find("--points-per-strand"), std::string::npos);
  EXPECT_EQ(plyStrandLayout(gaussianHaircutPly(2, 5), "s.ply"), PlyStrandLayout::None);
  // The same bytes are a valid point cloud.
  EXPECT_EQ(parsePointCloudPly(gaussianHaircutPly(2, 5), "s.ply").size(), 10u);
  // A mesh is not strands either, even with a count given.
  const std::string mesh = header("ascii", 3, "property float x\nproperty float y\nproperty float z\n",
                                  "element face 1\nproperty list uchar int vertex_indices\n") +
                           "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  EXPECT_EQ(inputErrorOf([&] { parse(mesh, 3); }), "s.ply: the PLY has 1 faces: it is a mesh, not strands (line 8)");
}

TEST(StrandPly, IndexPropertyUnorderedAndGappedAscii) {
  // Strands 7, 2 and 40 interleaved; within a strand the file order is root -> tip.
  const std::string s = header("ascii", 7,
                               "property float x\nproperty float y\nproperty float z\nproperty int strand_id\n") +
                        "0 0 0 7\n5 0 0 2\n0 1 0 7\n5 1 0 2\n9 9 9 40\n0 2 0 7\n5 2 0 2\n";
  EXPECT_EQ(plyStrandLayout(s, "s.ply"), PlyStrandLayout::IndexProperty);
  const Hairstyle h = parse(s).hairstyle;
  ASSERT_EQ(h.strandCount(), 3u);
  EXPECT_EQ(h.strandSize(0), 3u);  // index 2
  EXPECT_EQ(h.root(0), Vec3f(5, 0, 0));
  EXPECT_EQ(h.tip(0), Vec3f(5, 2, 0));
  EXPECT_EQ(h.strandSize(1), 3u);  // index 7
  EXPECT_EQ(h.strand(1)[1], Vec3f(0, 1, 0));
  EXPECT_EQ(h.strandSize(2), 1u);  // index 40, a single point
}

TEST(StrandPly, IndexPropertyBinaryBigEndianAnyIntegerType) {
  for (const char* name : {"strand_index", "strand", "curve_id"}) {
    std::string s = header("binary_big_endian", 4,
                           std::string("property double x\nproperty double y\nproperty double z\n") +
                               "property ushort " + name + "\nproperty uchar red\n");
    auto putBE = [&](auto v) {
      unsigned char b[sizeof(v)];
      std::memcpy(b, &v, sizeof(v));
      for (std::size_t i = sizeof(v); i-- > 0;) s.push_back(char(b[i]));
    };
    const double xs[4] = {1, 2, 3, 4};
    const std::uint16_t ids[4] = {1, 0, 1, 0};
    for (int i = 0; i < 4; ++i) {
      putBE(xs[i]);
      putBE(0.0);
      putBE(-xs[i]);
      putBE(ids[i]);
      s.push_back(char(200));
    }
    const Hairstyle h = parse(s).hairstyle;
    ASSERT_EQ(h.strandCount(), 2u) << name;
    EXPECT_EQ(h.root(0), Vec3f(2, 0, -2));
    EXPECT_EQ(h.tip(0), Vec3f(4, 0, -4));
    EXPECT_EQ(h.root(1), Vec3f(1, 0, -1));
  }
}

TEST(StrandPly, HairGsEdgeChains) {
  // Two polylines written edge by edge, one of them with its edges reversed and out of order, and
  // an isolated vertex (no strand).
  std::string s = header("binary_little_endian", 6, "property float x\nproperty float y\nproperty float z\n",
                         "element edge 3\nproperty int vertex1\nproperty int vertex2\n");
  for (int i = 0; i < 6; ++i)
    for (float f : {float(i), 0.f, 0.f}) appendLE<float>(s, f);
  for (const auto [a, b] : {std::pair{2, 1}, std::pair{0, 1}, std::pair{4, 5}}) {
    appendLE<std::int32_t>(s, a);
    appendLE<std::int32_t>(s, b);
  }
  EXPECT_EQ(plyStrandLayout(s, "s.ply"), PlyStrandLayout::Edges);
  const Hairstyle h = parse(s).hairstyle;
  ASSERT_EQ(h.strandCount(), 2u);
  EXPECT_EQ(h.strandSize(0), 3u);
  EXPECT_EQ(h.root(0), Vec3f(0, 0, 0));
  EXPECT_EQ(h.strand(0)[1], Vec3f(1, 0, 0));
  EXPECT_EQ(h.tip(0), Vec3f(2, 0, 0));
  EXPECT_EQ(h.root(1), Vec3f(4, 0, 0));
  EXPECT_EQ(h.tip(1), Vec3f(5, 0, 0));
}

TEST(StrandPly, BadEdgesAreRefused) {
  auto edges = [](const std::string& rows, std::size_t n) {
    std::string s = header("ascii", 4, "property float x\nproperty float y\nproperty float z\n",
                           "element edge " + std::to_string(n) + "\nproperty int vertex1\nproperty int vertex2\n") +
                    "0 0 0\n1 0 0\n2 0 0\n3 0 0\n" + rows;
    return inputErrorOf([&] { parseStrandPly(s, "e.ply"); });
  };
  EXPECT_EQ(edges("0 1\n1 4\n", 2), "e.ply: edge vertex2 = 4.000000 is not a vertex index below 4 (line 17)");
  EXPECT_EQ(edges("0 1\n0 2\n0 3\n", 3), "e.ply: vertex 0 has more than two edges (edge 2): the edges do not form polylines (line 18)");
  EXPECT_EQ(edges("0 1\n1 2\n2 0\n", 3), "e.ply: the edges through vertex 0 form a closed loop; strands are open polylines");
  EXPECT_EQ(edges("1 1\n", 1), "e.ply: edge 0 joins vertex 1 to itself (line 16)");
  EXPECT_EQ(edges("0 1\n1 0\n", 2), "e.ply: edge 1 repeats the edge 1-0 (line 17)");
}

TEST(StrandPly, BadFilesNameFileAndWhere) {
  const std::string props = "property float x\nproperty float y\nproperty float z\nproperty int strand_id\n";
  // Truncated binary: the byte offset of the missing value.
  std::string bin = header("binary_little_endian", 2, props);
  const std::size_t body = bin.size();
  for (float f : {0.f, 0.f, 0.f}) appendLE<float>(bin, f);
  appendLE<std::int32_t>(bin, 0);
  appendLE<float>(bin, 1.f);
  EXPECT_EQ(inputErrorOf([&] { parse(bin); }),
            "s.ply: element vertex count = 2 cannot fit into the " + std::to_string(bin.size() - body) +
                " bytes that remain (byte offset " + std::to_string(body) + ")");
  // Ascii with fewer rows than declared (count mismatch).
  EXPECT_EQ(inputErrorOf([&] { parse(header("ascii", 3, props) + "0.25 0.25 0.25 0\n1.25 1.25 1.25 0\n"); }),
            "s.ply: file is truncated: element vertex declares 3 rows but only 2 are present (line 11)");
  // NaN and Inf coordinates, binary and ascii.
  std::string nan = header("binary_little_endian", 1, props);
  const std::size_t at = nan.size() + 4;
  appendLE<float>(nan, 0.f);
  appendLE<float>(nan, std::numeric_limits<float>::quiet_NaN());
  appendLE<float>(nan, 0.f);
  appendLE<std::int32_t>(nan, 0);
  EXPECT_EQ(inputErrorOf([&] { parse(nan); }),
            "s.ply: vertex 0: property y is not a finite number (byte offset " + std::to_string(at) + ")");
  EXPECT_EQ(inputErrorOf([&] { parse(header("ascii", 1, props) + "0 0 inf 3\n"); }),
            "s.ply: vertex 0: property z is not a finite number (line 10)");
  // Negative or fractional strand indices.
  EXPECT_EQ(inputErrorOf([&] { parse(header("ascii", 1, props) + "0 0 0 -1\n"); }),
            "s.ply: strand index strand_id = -1.000000 is not a non-negative 32-bit integer (line 10)");
  // A header without z, and an empty file.
  EXPECT_EQ(inputErrorOf([&] { parse(header("ascii", 1, "property float x\nproperty float y\n") + "0 0\n", 2); }),
            "s.ply: vertex element lacks the required property z (line 4)");
  EXPECT_NE(inputErrorOf([&] { parse(""); }).find("s.ply: "), std::string::npos);
}

TEST(StrandPly, ReadThroughStrandIOWithUnitsAndUp) {
  const auto dir = tempDir();
  RemoveAll cleanup{dir};
  writeBytes(dir / "gh.ply", gaussianHaircutPly(4, 10));
  ImportOptions io;
  io.pointsPerStrand = 10;
  io.units = LengthUnit::Metre;
  io.up = UpAxis::Z;
  const Hairstyle mm = loadHairstyle((dir / "gh.ply").string(), io);
  ASSERT_EQ(mm.strandCount(), 4u);
  // (x, y, z) m, z up -> (1000 x, 1000 z, -1000 y) mm, y up.
  const Vec3f p = pointOf(3, 9);
  EXPECT_NEAR(mm.tip(3).x(), 1000.f * p.x(), 1e-3f);
  EXPECT_NEAR(mm.tip(3).y(), 1000.f * p.z(), 1e-3f);
  EXPECT_NEAR(mm.tip(3).z(), -1000.f * p.y(), 1e-3f);
  // A units comment is honoured; without --points-per-strand the file is refused.
  writeBytes(dir / "c.ply", "ply\nformat ascii 1.0\ncomment hairdig units=cm\nelement vertex 2\nproperty float x\n"
                            "property float y\nproperty float z\nproperty int strand_id\nend_header\n0 0 0 0\n0 1 0 0\n");
  const StrandFile c = readStrandFile((dir / "c.ply").string());
  EXPECT_TRUE(c.unitsKnown);
  EXPECT_EQ(c.units, LengthUnit::Centimetre);
  EXPECT_THROW(loadHairstyle((dir / "gh.ply").string()), InputError);
  // Convert to .hair keeps every point bit for bit.
  ImportOptions raw;
  raw.pointsPerStrand = 10;
  convertStrands((dir / "gh.ply").string(), (dir / "gh.hair").string(), raw);
  const StrandFile back = readStrandFile((dir / "gh.hair").string());
  EXPECT_TRUE(bitwiseEqual(back.hairstyle.points(), parse(gaussianHaircutPly(4, 10), 10).hairstyle.points()));
}
