#include "io/UsdaWriter.h"

#include "IoTestUtil.h"

#include <regex>

using namespace hairdig;
using namespace hairdig::test;

namespace {

// The numbers inside "name = [ ... ]".
std::vector<float> arrayOf(const std::string& text, const std::string& decl) {
  const auto b = text.find(decl + " = [");
  EXPECT_NE(b, std::string::npos) << decl;
  if (b == std::string::npos) return {};
  const auto e = text.find(']', b + decl.size() + 4);
  const std::string body = text.substr(b + decl.size() + 4, e - b - decl.size() - 4);
  std::vector<float> v;
  static const std::regex num(R"([-+0-9.eE]+)");
  for (auto it = std::sregex_iterator(body.begin(), body.end(), num); it != std::sregex_iterator(); ++it)
    v.push_back(std::stof(it->str()));
  return v;
}

}  // namespace

TEST(UsdaWriter, LinearBasisCurvesWithConstantWidth) {
  const auto dir = tempDir();
  const Hairstyle hs = makeStyle(6, false, false);  // strand 1 has a single point
  writeUsdaCurves((dir / "h.usda").string(), hs);
  const std::string t = readBytes(dir / "h.usda");
  EXPECT_EQ(t.rfind("#usda 1.0\n", 0), 0u);
  EXPECT_NE(t.find("metersPerUnit = 0.001\n"), std::string::npos);
  EXPECT_NE(t.find("upAxis = \"Y\"\n"), std::string::npos);
  EXPECT_NE(t.find("defaultPrim = \"hair\""), std::string::npos);
  EXPECT_NE(t.find("def BasisCurves \"hair\"\n{"), std::string::npos);
  EXPECT_NE(t.find("uniform token type = \"linear\"\n"), std::string::npos);
  const auto counts = arrayOf(t, "int[] curveVertexCounts");
  ASSERT_EQ(counts.size(), hs.strandCount() - 1);  // the single-point strand is left out
  float total = 0;
  for (float c : counts) total += c;
  const auto pts = arrayOf(t, "point3f[] points");
  ASSERT_EQ(pts.size(), std::size_t(3 * total));
  EXPECT_EQ(pts[0], hs.points()[0].x());
  EXPECT_EQ(pts.back(), hs.points().back().z());
  EXPECT_EQ(arrayOf(t, "float[] widths"), std::vector<float>{0.07f});
  EXPECT_NE(t.find("interpolation = \"constant\""), std::string::npos);
  EXPECT_EQ(arrayOf(t, "float3[] extent").size(), 6u);
  EXPECT_EQ(std::count(t.begin(), t.end(), '{'), std::count(t.begin(), t.end(), '}'));
  EXPECT_EQ(std::count(t.begin(), t.end(), '('), std::count(t.begin(), t.end(), ')'));
}

TEST(UsdaWriter, ThicknessBecomesVertexWidthsAndColoursDisplayColor) {
  const auto dir = tempDir();
  Hairstyle hs = makeStyle(4, true, true);
  writeUsdaCurves((dir / "h.usda").string(), hs, LengthUnit::Metre, 7e-5f);
  const std::string t = readBytes(dir / "h.usda");
  EXPECT_NE(t.find("metersPerUnit = 1\n"), std::string::npos);
  const std::size_t kept = hs.pointCount() - 1;
  EXPECT_EQ(arrayOf(t, "float[] widths").size(), kept);
  EXPECT_EQ(arrayOf(t, "color3f[] primvars:displayColor").size(), 3 * kept);
  EXPECT_NE(t.find("interpolation = \"vertex\""), std::string::npos);
  EXPECT_EQ(t.find("interpolation = \"constant\""), std::string::npos);
}
