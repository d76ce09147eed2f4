// MaskCoverage: an example covers the mask it renders to without spilling; a wider copy of it
// spills outside the mask, a shortened copy leaves the lower hair uncovered; strands hidden behind
// the head do not spill (front view); and retrieval with the coverage term prefers, of two
// examples that explain the strokes equally, the one that fits the mask.
#include "SingleViewFixture.h"

#include "algorithms/singleview/MaskCoverage.h"
#include "algorithms/singleview/StandardHead.h"
#include "algorithms/singleview/StrokeRetrieval.h"
#include "model/Error.h"

#include <gtest/gtest.h>

using namespace hairdig;

namespace {

// `h` with x (across the head) scaled by `sx` about the head's mid-plane.
Hairstyle widened(const Hairstyle& h, float sx) {
  Hairstyle out;
  for (std::size_t s = 0; s < h.strandCount(); ++s) {
    std::vector<Vec3f> pts(h.strand(s).begin(), h.strand(s).end());
    for (auto& p : pts) p.x() *= sx;
    out.addStrand(pts);
  }
  return out;
}

// `h` with every strand cut to its first `keep` share of samples.
Hairstyle shortened(const Hairstyle& h, float keep) {
  Hairstyle out;
  for (std::size_t s = 0; s < h.strandCount(); ++s) {
    const auto st = h.strand(s);
    const std::size_t n = std::max<std::size_t>(2, std::size_t(float(st.size()) * keep));
    out.addStrand(std::vector<Vec3f>(st.begin(), st.begin() + std::ptrdiff_t(n)));
  }
  return out;
}

}  // namespace

TEST(MaskCoverage, CoverageAndSpillTellAFittingExampleFromWiderAndShorterOnes) {
  const Hairstyle style = test::tinyStyle("straight-long", 21, 1500);
  HairstyleDatabase db;
  db.examples.push_back({"fits", false, style});
  db.examples.push_back({"wider", false, widened(style, 1.6f)});
  db.examples.push_back({"shorter", false, shortened(style, 0.4f)});
  for (const std::string view : {"back", "front"}) {
    const Camera cam = viewCamera(view, 512, 512);
    const MaskCells cells = maskCells(test::silhouette(style, cam), 8);
    ASSERT_GT(cells.hairCells, 200u);
    const ProjectedDatabase pd = projectDatabase(db, cam);
    const HeadDepthMap depth = renderHeadDepth(defaultHead(), cam);
    const std::vector<int> ids = {0, 1, 2};
    const std::vector<MaskCoverage> c = examplesMaskCoverage(pd, ids, cells, &depth);
    EXPECT_GT(c[0].coverage, 0.95) << view;
    EXPECT_LT(c[0].spill, 0.08) << view;
    EXPECT_GT(c[1].spill, c[0].spill + 0.15) << view;
    EXPECT_LT(c[2].coverage, c[0].coverage - 0.2) << view;
    if (view == "front") {
      // Without the head's depth, the strands behind the head land on the face: spill.
      const std::vector<MaskCoverage> blind = examplesMaskCoverage(pd, ids, cells, nullptr);
      EXPECT_GT(blind[0].spill, c[0].spill + 0.1);
    }
  }
  EXPECT_THROW(maskCells(Photo{}, 8), InputError);
  EXPECT_THROW(maskCells(Photo::blank(8, 8, 1, 255), 0), InputError);
}

TEST(MaskCoverage, RetrievalWithTheCoverageTermPicksTheExampleThatFitsTheMask) {
  // Strokes traced on the upper halves of a style's strands. "wide" holds those strands exactly,
  // 1.6 x wider below; "fits" is the style moved 0.25 mm sideways (its strokes cost a little
  // more) and renders the mask. The strokes alone choose "wide", the coverage term "fits".
  const Hairstyle style = test::tinyStyle("straight-long", 22, 1500);
  Hairstyle wide, fits;
  for (std::size_t s = 0; s < style.strandCount(); ++s) {
    std::vector<Vec3f> pts(style.strand(s).begin(), style.strand(s).end());
    std::vector<Vec3f> moved = pts;
    for (auto& p : moved) p.x() += 0.25f;
    fits.addStrand(moved);
    for (std::size_t k = pts.size() / 2; k < pts.size(); ++k) pts[k].x() *= 1.6f;
    wide.addStrand(pts);
  }
  HairstyleDatabase db;
  db.examples.push_back({"wide", false, wide});
  db.examples.push_back({"fits", false, fits});
  const Camera cam = viewCamera("back", 512, 512);
  const MaskCells cells = maskCells(test::silhouette(fits, cam), 8);
  const ProjectedDatabase pd = projectDatabase(db, cam);
  const HeadDepthMap depth = renderHeadDepth(defaultHead(), cam);
  std::vector<Stroke2D> strokes;
  for (std::size_t s : {style.strandCount() / 5, style.strandCount() / 2, (style.strandCount() * 4) / 5}) {
    Stroke2D k;
    const auto st = style.strand(s);
    for (std::size_t i = 0; i < st.size() / 2; ++i) {
      Eigen::Vector2d px;
      cam.project(st[i].cast<double>(), px);
      k.points.push_back(px.cast<float>());
    }
    strokes.push_back(k);
  }
  StrokeRetrievalOptions o;
  o.reverseWeight = 0.f;   // the strokes' own half only (Eq. 5.1)
  o.coverageWeight = 0.f;
  const std::vector<RetrievalMatch> without = retrieveExamples(pd, strokes, o, &cells, &depth);
  o.coverageWeight = 3.f;
  const std::vector<RetrievalMatch> with = retrieveExamples(pd, strokes, o, &cells, &depth);
  for (std::size_t k = 0; k < strokes.size(); ++k) {
    EXPECT_EQ(without[k].example, 0) << "stroke " << k;
    EXPECT_EQ(with[k].example, 1) << "stroke " << k;
  }
}
