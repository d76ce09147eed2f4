// resources/samples/ (made by resources/samples/generate.sh): the strokes read as strokes of the
// demo's 1024 px photo, guide strokes inside it; the braid scale lines as a scale-lines document
// of three 3-D segments.
#include "TestPaths.h"
#include "io/AtomicFile.h"
#include "io/json/JsonSchema.h"
#include "io/json/StrokesJson.h"

#include <gtest/gtest.h>

#include <string>

using namespace hairdig;

namespace {
std::string samplePath(const std::string& file) {
  return std::string(HAIRDIG_TEST_DATA_DIR) + "/../../resources/samples/" + file;
}
}  // namespace

TEST(SampleResources, DemoPhotoStrokesAreGuideStrokesInsideThePhoto) {
  const StrokesDocument doc = readStrokesDocument(samplePath("demo_photo_strokes.json"));
  ASSERT_TRUE(doc.imageWidth && doc.imageHeight);
  EXPECT_EQ(*doc.imageWidth, 1024);
  EXPECT_EQ(*doc.imageHeight, 1024);
  ASSERT_EQ(doc.strokes.size(), 5u);
  for (const auto& s : doc.strokes) {
    EXPECT_EQ(s.kind, StrokeKind::Guide);
    EXPECT_GE(s.points.size(), 2u);
    for (const auto& p : s.points) {
      EXPECT_GE(p.x(), 0);
      EXPECT_GE(p.y(), 0);
      EXPECT_LT(p.x(), 1024);
      EXPECT_LT(p.y(), 1024);
    }
  }
}

TEST(SampleResources, DemoBraidLinesAreThreeSegments) {
  const std::string path = samplePath("demo_braid_lines.json");
  const nlohmann::json doc = readJsonFile(path);
  const JsonCursor root(doc, path);
  root.requireFormat("hairdig-braid-scale-lines", 1);
  for (const char* axis : {"x", "y", "z"}) {
    const JsonCursor line = root[axis];
    line.requireSize(2);
    for (std::size_t e = 0; e < 2; ++e) {
      line[e].requireSize(3);
      for (std::size_t c = 0; c < 3; ++c) line[e][c].number();
    }
  }
}
