#include "algorithms/pipeline/BraidRunArgs.h"

#include "algorithms/pipeline/HeadPoseArgs.h"
#include "algorithms/pipeline/PipelineStepBuilder.h"
#include "model/Error.h"

#include <algorithm>
#include <sstream>

namespace hairdig {

namespace {
const std::vector<BraidType> kAllTypes = {BraidType::ThreeStrand, BraidType::FourStrand, BraidType::DutchFiveStrand,
                                          BraidType::Fishtail};
}

std::vector<BraidType> parseBraidTypes(const std::string& spec) {
  std::vector<BraidType> out;
  if (spec == "all") return kAllTypes;
  if (spec == "none") return out;
  std::stringstream ss(spec);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item.empty()) continue;
    BraidType t;
    if (!parseBraidType(item, t) || t == BraidType::Custom)
      throw InputError("--types: unknown braid type '" + item +
                       "' (all, none, or a list of three-strand, four-strand, dutch-five-strand, fishtail)");
    if (std::find(out.begin(), out.end(), t) == out.end()) out.push_back(t);
  }
  if (out.empty()) throw InputError("--types: the patch database is empty (give at least one braid type, or 'none' with --patches)");
  return out;
}

std::string braidTypesArgument(const std::vector<BraidType>& types) {
  if (types == kAllTypes) return "all";
  if (types.empty()) return "none";
  std::string out;
  for (BraidType t : types) {
    if (!out.empty()) out += ',';
    out += braidTypeName(t);
  }
  return out;
}

BraidOptions braidOptionsFrom(const BraidRunArgs& a) {
  BraidOptions opt;
  opt.types = parseBraidTypes(a.types);
  opt.seed = a.seed;
  opt.fit.starts = a.starts;
  opt.strands.strands = a.strands;
  opt.synthesizeStrands = !a.noStrands;
  opt.tailPatches = !a.noTails;
  opt.scaleFactor = a.scaleFactor;
  return opt;
}

PipelineStep braidStep(const BraidRunArgs& a, const std::string& scan, const std::string& scaleLines, const std::string& out) {
  PipelineStepBuilder b("braid");
  b.set("scan", scan).set("scale-lines", scaleLines).set("out", out).set("types", a.types).set("seed", a.seed);
  b.set("starts", a.starts).set("strands", a.strands).set("scale-factor", a.scaleFactor);
  b.flag("no-strands", a.noStrands).flag("no-tails", a.noTails);
  if (a.headPose) b.set("head-pose", headPoseArgument(*a.headPose));
  return b.step();
}

}  // namespace hairdig
