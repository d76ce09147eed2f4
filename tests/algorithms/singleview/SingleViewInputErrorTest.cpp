// runSingleView / checkDatabase reject bad input with an InputError that names the input and says
// what is wrong, before any long stage: a photo without a face under automatic alignment, strokes
// outside the photo, an empty mask, a database built for another head or not aligned to it.
#include "algorithms/singleview/SingleViewPipeline.h"
#include "algorithms/scene/DefaultHead.h"
#include "model/Error.h"

#include "SingleViewFixture.h"

#include <gtest/gtest.h>

#include <chrono>
#include <functional>
#include <string>

using namespace hairdig;

namespace {

// Expects an InputError whose message contains every one of `parts`, thrown within `maxSeconds`.
void expectInputError(const std::function<void()>& f, std::initializer_list<const char*> parts, double maxSeconds = 5) {
  const auto t0 = std::chrono::steady_clock::now();
  try {
    f();
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    for (const char* p : parts) EXPECT_NE(what.find(p), std::string::npos) << "'" << p << "' not in: " << what;
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), maxSeconds)
      << "the error should come before the long stages";
}

SingleViewInputs validInputs() {
  SingleViewInputs in;
  in.photo = Photo::blank(256, 256, 3, 120);
  in.photo.path = "portrait.png";
  in.camera = viewCamera("front", 256, 256);
  in.database = &test::tinyDatabase();
  in.strokesName = "strokes.json";
  Stroke2D s;
  s.points = {{120, 40}, {110, 90}, {100, 140}};
  in.strokes = {s};
  return in;
}

}  // namespace

TEST(SingleViewInputErrors, PhotoWithoutAFaceUnderAutomaticAlignment) {
  SingleViewInputs in = validInputs();
  in.camera.reset();
  NullProgress np;
  expectInputError([&] { runSingleView(in, {}, np); }, {"portrait.png", "no frontal face", "--camera"});
}

TEST(SingleViewInputErrors, StrokesOutsideTheImage) {
  SingleViewInputs in = validInputs();
  in.strokes[0].points.push_back({300, 200});
  NullProgress np;
  expectInputError([&] { runSingleView(in, {}, np); }, {"strokes.json", "stroke 0", "outside"});
}

TEST(SingleViewInputErrors, EmptyMaskIsRejectedBeforeTheLongStages) {
  SingleViewInputs in = validInputs();
  in.mask = Photo::blank(256, 256, 1, 0);
  in.mask.path = "mask.png";
  NullProgress np;
  expectInputError([&] { runSingleView(in, {}, np); }, {"mask.png", "empty"});
  in.mask = Photo();
  in.roughMask = Photo::blank(256, 256, 1, 0);
  in.roughMask.path = "rough.png";
  expectInputError([&] { runSingleView(in, {}, np); }, {"rough.png", "empty"});
  in.roughMask = Photo::blank(128, 256, 1, 255);
  in.roughMask.path = "rough.png";
  expectInputError([&] { runSingleView(in, {}, np); }, {"rough.png", "128x256"});
}

TEST(SingleViewInputErrors, DatabaseOfAnotherHeadOrNotAlignedToIt) {
  const HairstyleDatabase& good = test::tinyDatabase();
  EXPECT_NO_THROW(checkDatabase(good, defaultHead(), "db.hdb"));

  HairstyleDatabase other = good;
  other.headFingerprint ^= 1u;
  expectInputError([&] { checkDatabase(other, defaultHead(), "db.hdb"); }, {"db.hdb", "different standard head"});
  SingleViewInputs in = validInputs();
  in.database = &other;
  NullProgress np;
  expectInputError([&] { runSingleView(in, {}, np); }, {"different standard head"});

  // Same head fingerprint, but one example's strands are in centimetres (10x too small) and
  // another's were shifted by 30 cm: neither is aligned to the head.
  for (int variant = 0; variant < 2; ++variant) {
    HairstyleDatabase bad = good;
    auto& ex = bad.examples[2];
    std::vector<Vec3f> pts;
    std::vector<std::uint32_t> offsets{0};
    for (std::size_t s = 0; s < ex.strands.strandCount(); ++s) {
      for (const auto& p : ex.strands.strand(s)) pts.push_back(variant == 0 ? Vec3f(p * 0.1f) : Vec3f(p + Vec3f(0, 300, 0)));
      offsets.push_back(std::uint32_t(pts.size()));
    }
    ex.strands.assign(std::move(pts), std::move(offsets));
    expectInputError([&] { checkDatabase(bad, defaultHead(), "db.hdb"); },
                     {"db.hdb", "example 2", "not aligned with the standard head", "--units"});
  }
  HairstyleDatabase empty;
  empty.headFingerprint = good.headFingerprint;
  expectInputError([&] { checkDatabase(empty, defaultHead(), "db.hdb"); }, {"db.hdb", "no example"});
}
