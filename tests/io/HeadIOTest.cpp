#include "io/HeadIO.h"

#include "IoTestUtil.h"
#include "io/ImageIO.h"
#include "io/MeshIO.h"
#include "model/Error.h"

using namespace hairdig;
using namespace hairdig::test;

namespace {

// A 2x1 strip of quads: 6 vertices with u = x / 2, v = y.
void writeStrip(const std::filesystem::path& p, bool texcoords) {
  std::string s = "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nv 1 1 0\nv 2 1 0\n";
  if (texcoords) {
    s += "vt 0 0\nvt 0.5 0\nvt 1 0\nvt 0 1\nvt 0.5 1\nvt 1 1\n";
    s += "f 1/1 2/2 5/5\nf 1/1 5/5 4/4\nf 2/2 3/3 6/6\nf 2/2 6/6 5/5\n";
  } else {
    s += "f 1 2 5\nf 1 5 4\nf 2 3 6\nf 2 6 5\n";
  }
  writeBytes(p, s);
}

}  // namespace

TEST(HeadIO, VertexListMasks) {
  const auto dir = tempDir();
  writeStrip(dir / "h.obj", false);
  writeBytes(dir / "m.txt", "# scalp\n0\n 4 \n\n5 # crown\n");
  const HeadModel h = readHeadModel((dir / "h.obj").string(), (dir / "m.txt").string());
  EXPECT_EQ(h.name, "h");
  EXPECT_EQ(h.scalpWeight, (std::vector<float>{1, 0, 0, 0, 1, 1}));
  writeBytes(dir / "m.json", R"({"scalp_vertices": [1, 2]})");
  EXPECT_EQ(readHeadModel((dir / "h.obj").string(), (dir / "m.json").string()).scalpWeight,
            (std::vector<float>{0, 1, 1, 0, 0, 0}));
  EXPECT_FALSE(readHeadModel((dir / "h.obj").string(), "").hasScalp());

  writeScalpVertexList((dir / "out.txt").string(), h);
  EXPECT_EQ(readHeadModel((dir / "h.obj").string(), (dir / "out.txt").string()).scalpWeight, h.scalpWeight);
  writeScalpVertexList((dir / "out.json").string(), h);
  EXPECT_EQ(readHeadModel((dir / "h.obj").string(), (dir / "out.json").string()).scalpWeight, h.scalpWeight);
}

TEST(HeadIO, BadVertexListsAreInputErrors) {
  const auto dir = tempDir();
  writeStrip(dir / "h.obj", false);
  const std::string mesh = (dir / "h.obj").string();
  writeBytes(dir / "a.txt", "1\n6\n");
  try {
    readHeadModel(mesh, (dir / "a.txt").string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), (dir / "a.txt").string() +
                                         ": vertex index 6 is out of range (the mesh has 6 vertices) (line 2)");
  }
  writeBytes(dir / "b.txt", "1\nx\n");
  EXPECT_THROW(readHeadModel(mesh, (dir / "b.txt").string()), InputError);
  writeBytes(dir / "c.json", R"({"scalp": [1]})");
  EXPECT_THROW(readHeadModel(mesh, (dir / "c.json").string()), InputError);
  writeBytes(dir / "d.json", R"({"scalp_vertices": [1.5]})");
  EXPECT_THROW(readHeadModel(mesh, (dir / "d.json").string()), InputError);
  writeBytes(dir / "e.json", "{");
  EXPECT_THROW(readHeadModel(mesh, (dir / "e.json").string()), InputError);
  EXPECT_THROW(readHeadModel(mesh, (dir / "f.xyz").string()), InputError);
}

TEST(HeadIO, TextureMaskSampledAtTexcoords) {
  const auto dir = tempDir();
  writeStrip(dir / "h.obj", true);
  // Left half white (scalp), right half black; v = 1 is the top row of the image.
  Photo mask = Photo::blank(64, 32, 3, 0);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 24; ++x)
      for (int c = 0; c < 3; ++c) mask.row(y)[3 * x + c] = 255;
  writePhoto((dir / "m.png").string(), mask);
  const HeadModel h = readHeadModel((dir / "h.obj").string(), (dir / "m.png").string());
  ASSERT_EQ(h.scalpWeight.size(), 6u);
  for (std::size_t v = 0; v < 6; ++v) {
    const float u = h.mesh.texcoords[v].x();
    EXPECT_EQ(h.isScalpVertex(int(v)), u < 0.25f) << "vertex " << v << " u " << u;
  }
  writeStrip(dir / "plain.obj", false);
  try {
    readHeadModel((dir / "plain.obj").string(), (dir / "m.png").string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no texture coordinates"), std::string::npos);
  }
}
