// The shared argument structs of `hairdig capture` and `hairdig braid` (CaptureRunArgs,
// BraidRunArgs): the option mapping the CLI and the desktop application share, the steps they
// record (every argument, names checked against the command table), and --head-pose round trips.
#include "algorithms/pipeline/BraidRunArgs.h"
#include "algorithms/pipeline/CaptureRunArgs.h"
#include "algorithms/pipeline/HeadPoseArgs.h"
#include "algorithms/pipeline/PipelineStepBuilder.h"
#include "model/Error.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>

using namespace hairdig;

namespace {

std::string after(const PipelineStep& s, const std::string& flag) {
  const auto it = std::find(s.args.begin(), s.args.end(), "--" + flag);
  return it != s.args.end() && it + 1 != s.args.end() ? *(it + 1) : std::string("<missing>");
}

bool has(const PipelineStep& s, const std::string& flag) {
  return std::find(s.args.begin(), s.args.end(), "--" + flag) != s.args.end();
}

SimilarityTransform oddPose() {
  SimilarityTransform t;
  t.scale = 1.0371234f;
  t.rotation = Eigen::Quaternionf(Eigen::AngleAxisf(0.1234567f, Eigen::Vector3f(0.3f, 0.9f, -0.1f).normalized()));
  t.translation = Eigen::Vector3f(1.f / 3.f, -2.718281f, 1e-7f);
  return t;
}

}  // namespace

TEST(HeadPose, RoundTripsBitForBit) {
  const SimilarityTransform t = oddPose();
  const SimilarityTransform back = parseHeadPose(headPoseArgument(t));
  EXPECT_EQ(std::memcmp(&back.scale, &t.scale, sizeof(float)), 0);
  EXPECT_TRUE(back.rotation.coeffs() == t.rotation.coeffs());
  EXPECT_TRUE(back.translation == t.translation);
}

TEST(HeadPose, RejectsWhatIsNotAPose) {
  EXPECT_THROW(parseHeadPose("1,1,0,0,0,0,0"), InputError);        // seven numbers
  EXPECT_THROW(parseHeadPose("1,1,0,0,0,0,0,0,0"), InputError);    // nine
  EXPECT_THROW(parseHeadPose("1,2,0,0,0,0,0,0"), InputError);      // not a unit quaternion
  EXPECT_THROW(parseHeadPose("0,1,0,0,0,0,0,0"), InputError);      // scale 0
  EXPECT_THROW(parseHeadPose("1,1,0,0,0,x,0,0"), InputError);
}

TEST(CaptureRunArgs, OptionsFollowTheArguments) {
  CaptureRunArgs a;
  a.seed = 9;
  a.strands = 1234;
  a.errorThreshold = 7.5f;
  a.wispMaxWidth = 1.f;   // below the default minimum width: the minimum follows
  a.db = "3,c0.01_k1.0";
  a.sketchJoins = true;
  const CaptureOptions o = captureOptionsFrom(a);
  EXPECT_EQ(o.seed, 9u);
  EXPECT_EQ(o.voting.seed, 9u);
  EXPECT_EQ(o.synthesis.seed, 9u);
  EXPECT_EQ(o.synthesis.strandCount, 1234u);
  EXPECT_EQ(o.voting.errorThreshold, 7.5f);
  EXPECT_EQ(o.synthesis.maxWidthMm, 1.f);
  EXPECT_EQ(o.synthesis.minWidthMm, 1.f);
  EXPECT_FALSE(o.sketchReplaces);
  EXPECT_EQ(o.databaseMode, DatabaseMode::List);
  EXPECT_EQ(o.databaseList, (std::vector<int>{3, 0}));
  a.db = "c9_k9";
  EXPECT_THROW(captureOptionsFrom(a), InputError);
  // The command's --tune adjusts the options before --db is read: its error comes first.
  try {
    captureOptionsFrom(a, nullptr, [](CaptureOptions& o) {
      EXPECT_EQ(o.seed, 9u);
      throw InputError("--tune: bad key");
    });
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "--tune: bad key");
  }
}

TEST(CaptureRunArgs, TheStepWritesEveryArgument) {
  CaptureRunArgs a;
  a.db = "2,5";
  a.seed = 4;
  a.strands = 777;
  a.noHeadFit = true;
  a.memberThreshold = 5.25f;
  a.tipExtension = 3;
  a.headPose = oddPose();
  const PipelineStep s = captureStep(a, "scan.ply", "out.hair");
  EXPECT_EQ(s.command, "capture");
  EXPECT_EQ(after(s, "cloud"), "scan.ply");
  EXPECT_EQ(after(s, "out"), "out.hair");
  EXPECT_EQ(after(s, "db"), "2,5");
  EXPECT_EQ(after(s, "db-set"), "thesis");
  EXPECT_EQ(after(s, "seed"), "4");
  EXPECT_EQ(after(s, "strands"), "777");
  EXPECT_EQ(after(s, "member-threshold"), "5.25");
  EXPECT_EQ(after(s, "tip-extension"), "3");
  EXPECT_EQ(after(s, "error-threshold"), "10");
  EXPECT_TRUE(has(s, "no-head-fit"));
  EXPECT_FALSE(has(s, "sketch-joins"));
  EXPECT_EQ(after(s, "head-pose"), headPoseArgument(oddPose()));
  a.headPose.reset();
  EXPECT_FALSE(has(captureStep(a, "scan.ply", "out.hair"), "head-pose"));
}

TEST(BraidRunArgs, TypesOptionsAndStep) {
  EXPECT_EQ(braidTypesArgument(parseBraidTypes("all")), "all");
  EXPECT_EQ(braidTypesArgument({}), "none");
  EXPECT_EQ(braidTypesArgument({BraidType::Fishtail, BraidType::ThreeStrand}), "fishtail,three-strand");
  EXPECT_EQ(parseBraidTypes("fishtail,three-strand"), (std::vector<BraidType>{BraidType::Fishtail, BraidType::ThreeStrand}));
  EXPECT_THROW(parseBraidTypes("plait"), InputError);
  BraidRunArgs a;
  a.types = "four-strand";
  a.seed = 3;
  a.starts = 12;
  a.strands = 50;
  a.noTails = true;
  a.scaleFactor = 0.9f;
  const BraidOptions o = braidOptionsFrom(a);
  EXPECT_EQ(o.types, std::vector<BraidType>{BraidType::FourStrand});
  EXPECT_EQ(o.seed, 3u);
  EXPECT_EQ(o.fit.starts, 12);
  EXPECT_EQ(o.strands.strands, 50u);
  EXPECT_FALSE(o.tailPatches);
  EXPECT_TRUE(o.synthesizeStrands);
  EXPECT_EQ(o.scaleFactor, 0.9f);
  a.headPose = oddPose();
  const PipelineStep s = braidStep(a, "scan.ply", "lines.json", "fit");
  EXPECT_EQ(s.command, "braid");
  EXPECT_EQ(after(s, "scan"), "scan.ply");
  EXPECT_EQ(after(s, "scale-lines"), "lines.json");
  EXPECT_EQ(after(s, "out"), "fit");
  EXPECT_EQ(after(s, "types"), "four-strand");
  EXPECT_EQ(after(s, "starts"), "12");
  EXPECT_EQ(after(s, "scale-factor"), "0.899999976");
  EXPECT_TRUE(has(s, "no-tails"));
  EXPECT_FALSE(has(s, "no-strands"));
  EXPECT_EQ(after(s, "head-pose"), headPoseArgument(oddPose()));
}

TEST(PipelineStepBuilder, TellsFlagsFromOptionsWithValues) {
  PipelineStepBuilder b("capture");
  EXPECT_THROW(b.flag("seed"), std::invalid_argument);            // takes a value
  EXPECT_THROW(b.set("no-head-fit", "1"), std::invalid_argument);  // a flag
  EXPECT_THROW(b.set("no-such-option", "1"), std::invalid_argument);
  b.flag("no-head-fit").flag("sketch-joins", false).set("seed", 2);
  EXPECT_EQ(b.step().args, (std::vector<std::string>{"--no-head-fit", "--seed", "2"}));
}
