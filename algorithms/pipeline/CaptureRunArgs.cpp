#include "algorithms/pipeline/CaptureRunArgs.h"

#include "algorithms/pipeline/HeadPoseArgs.h"
#include "algorithms/pipeline/PipelineStepBuilder.h"
#include "model/Error.h"

#include <algorithm>

namespace hairdig {

std::vector<ExampleDatabaseParams> captureDatabaseParameters(const CaptureRunArgs& a) {
  if (a.dbSet != "thesis" && a.dbSet != "extended") throw InputError("--db-set: unknown set '" + a.dbSet + "' (thesis or extended)");
  return databaseParametersUpTo(a.dbSet == "extended" ? 0.12 : 0.06);
}

CaptureOptions captureOptionsFrom(const CaptureRunArgs& a, std::vector<std::string>* sketchFiles,
                                  const std::function<void(CaptureOptions&)>& adjust) {
  CaptureOptions opt;
  opt.seed = a.seed;
  opt.voting.seed = a.seed;
  opt.synthesis.seed = a.seed;
  opt.synthesis.strandCount = a.strands;
  opt.sketchReplaces = !a.sketchJoins;
  opt.voting.errorThreshold = a.errorThreshold;
  opt.voting.memberThreshold = a.memberThreshold;
  opt.voting.maxVotingCovers = a.votingCovers;
  opt.synthesis.maxWidthMm = a.wispMaxWidth;
  opt.synthesis.minWidthMm = std::min(opt.synthesis.minWidthMm, a.wispMaxWidth);
  opt.synthesis.maxTipExtension = a.tipExtension;
  if (adjust) adjust(opt);
  std::vector<std::string> sketches;
  parseDatabaseSpec(a.db, captureDatabaseParameters(a), opt, sketches);
  if (sketchFiles) *sketchFiles = std::move(sketches);
  return opt;
}

std::vector<ExampleDatabase> loadCaptureDatabases(const std::string& cacheDir, const std::vector<ExampleDatabaseParams>& params,
                                                  CaptureOptions& options, Progress& progress, ExampleCacheStats* stats) {
  if (options.databaseMode == DatabaseMode::None) return {};
  if (options.databaseMode != DatabaseMode::List)
    return loadOrSimulateExampleDatabases(cacheDir, params, options.databaseOptions, progress, stats);
  std::vector<ExampleDatabaseParams> listed;
  std::vector<int> renumbered;
  for (int d : options.databaseList) {
    if (d < 0 || std::size_t(d) >= params.size()) throw InputError("--db: database index " + std::to_string(d) + " out of range");
    listed.push_back(params[std::size_t(d)]);
    renumbered.push_back(int(listed.size()) - 1);
  }
  options.databaseList = std::move(renumbered);
  return loadOrSimulateExampleDatabases(cacheDir, listed, options.databaseOptions, progress, stats);
}

PipelineStep captureStep(const CaptureRunArgs& a, const std::string& cloud, const std::string& out) {
  PipelineStepBuilder b("capture");
  b.set("cloud", cloud).set("out", out).set("db", a.db).set("db-set", a.dbSet).set("seed", a.seed).set("strands", a.strands);
  b.flag("sketch-joins", a.sketchJoins).flag("no-head-fit", a.noHeadFit);
  if (a.headPose) b.set("head-pose", headPoseArgument(*a.headPose));
  b.set("error-threshold", a.errorThreshold).set("member-threshold", a.memberThreshold).set("voting-covers", a.votingCovers);
  b.set("wisp-max-width", a.wispMaxWidth).set("tip-extension", a.tipExtension);
  return b.step();
}

}  // namespace hairdig
