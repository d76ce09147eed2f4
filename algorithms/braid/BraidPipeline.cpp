#include "algorithms/braid/BraidPipeline.h"

#include "algorithms/common/KdTree.h"
#include "algorithms/synth/DefaultHead.h"
#include "model/Error.h"

#include <algorithm>
#include <chrono>
#include <limits>

namespace hairdig {

namespace {

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

BraidResult runBraidCapture(const BraidInputs& in, const BraidOptions& opt, Progress& progress) {
  BraidResult res;
  if (in.scan.empty()) throwInputError(in.scanName, "the scan has no points");
  if (!in.scan.hasOrientations()) throwInputError(in.scanName, "the scan needs per-point hair orientations (ox oy oz)");
  for (const auto& p : in.scan.positions)
    if (!p.allFinite()) throwInputError(in.scanName, "non-finite point position");
  if (!(opt.scaleFactor > 0.f)) throw InputError("braid: the scale factor must be positive");

  // 1. Database.
  auto t0 = std::chrono::steady_clock::now();
  progress.report(0.0, "patch database");
  PatchDatabaseOptions db;
  db.models.clear();
  for (BraidType t : opt.types)
    if (t != BraidType::Custom) db.models.push_back(defaultBraidModel(t));
  for (const auto& s : in.extraPatches) db.user.push_back({s.name, s.centerlines});
  db.withTails = opt.tailPatches;
  if (db.models.empty() && db.user.empty())
    throw InputError("braid: the patch database is empty (choose --types or give --patches)");
  try {
    res.database = buildPatchDatabase(db);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("braid: a database patch is invalid: ") + e.what());
  }
  res.stageSeconds["database"] = since(t0);

  // 2. Scale.
  t0 = std::chrono::steady_clock::now();
  const BraidPatchFitter fitter(in.scan, in.scanName);
  res.measuredScale = measureBraidScale(in.scaleLines, fitter.tree(), in.scaleLinesName, opt.scaleCheck);

  // 3. Fitting.
  PatchFitOptions fo = opt.fit;
  fo.seed = opt.seed;
  std::map<std::string, float> typeBest;
  const int P = int(res.database.size());
  std::vector<std::vector<FittedPatch>> allFits(static_cast<std::size_t>(P));
  float globalBest = std::numeric_limits<float>::infinity();
  for (int p = 0; p < P; ++p) {
    const BraidPatch& patch = res.database[std::size_t(p)];
    SubProgress sub(progress, 0.02 + 0.6 * p / P, 0.02 + 0.6 * (p + 1) / P, "fitting");
    const Eigen::Vector3f est = braidPatchScale(patch, res.measuredScale) * opt.scaleFactor;
    std::vector<FittedPatch> fits = fitter.fit(patch, p, est, fo, sub);
    const std::string key = patch.type == BraidType::Custom
                                ? (patch.tail ? patch.name.substr(0, patch.name.size() - 5) : patch.name)
                                : braidTypeName(patch.type);
    for (const auto& f : fits) {
      auto it = typeBest.find(key);
      if (it == typeBest.end() || f.error < it->second) typeBest[key] = f.error;
    }
    for (const auto& f : fits) globalBest = std::min(globalBest, f.error);
    allFits[std::size_t(p)] = std::move(fits);
  }
  // Candidates: the best distinct fits of every patch within candidateErrorRatio of the best fit.
  PatchFitOptions co = fo;
  co.maxCandidateError = std::min(fo.maxCandidateError, fo.candidateErrorRatio * globalBest);
  std::vector<std::string> keyOf(static_cast<std::size_t>(P));
  for (int p = 0; p < P; ++p) {
    const BraidPatch& patch = res.database[std::size_t(p)];
    keyOf[std::size_t(p)] = patch.type == BraidType::Custom
                                ? (patch.tail ? patch.name.substr(0, patch.name.size() - 5) : patch.name)
                                : braidTypeName(patch.type);
  }
  for (int p = 0; p < P; ++p) {
    const BraidPatch& patch = res.database[std::size_t(p)];
    if (typeBest[keyOf[std::size_t(p)]] > fo.typeErrorRatio * globalBest) {
      allFits[std::size_t(p)].clear();
      continue;
    }
    SubProgress sub(progress, 0.62, 0.64, "propagating fits");
    auto more = fitter.propagate(patch, p, allFits[std::size_t(p)], co.maxCandidateError, fo, sub);
    for (auto& f : more) allFits[std::size_t(p)].push_back(std::move(f));
  }
  for (int p = 0; p < P; ++p) {
    const BraidPatch& patch = res.database[std::size_t(p)];
    for (auto& f : selectCandidates(std::move(allFits[std::size_t(p)]), patch, co)) {
      BraidCandidate c;
      c.geometry = fittedGeometry(patch, f);
      c.fit = std::move(f);
      c.type = patch.type;
      c.name = patch.name;
      c.period = (patch.period > 0.f ? patch.period : patch.scale.y()) * c.fit.scale.y();
      res.candidates.push_back(std::move(c));
    }
  }
  for (const auto& [k, v] : typeBest) res.typeErrors.push_back({k, v});
  std::sort(res.typeErrors.begin(), res.typeErrors.end(),
            [](const BraidTypeError& a, const BraidTypeError& b) { return a.error < b.error; });
  if (!res.typeErrors.empty()) res.bestType = res.typeErrors.front().type;
  res.stageSeconds["fitting"] = since(t0);
  if (res.candidates.empty())
    throwInputError(in.scanName, "no braid found: no patch fits the scan (best fitting error " +
                                     std::to_string(res.typeErrors.empty() ? 0.f : res.typeErrors.front().error) +
                                     " mm^2, limit " + std::to_string(fo.maxCandidateError) + ")");

  // 4. Structure.
  t0 = std::chrono::steady_clock::now();
  BraidStructureOptions so = opt.structure;
  so.alpha = fo.alpha;
  {
    SubProgress sub(progress, 0.62, 0.8, "structure");
    res.structure = analyzeBraidStructure(fitter.scan(), res.candidates, so, sub, in.scanName);
  }
  res.stageSeconds["structure"] = since(t0);

  // 5. Strands.
  if (opt.synthesizeStrands) {
    t0 = std::chrono::steady_clock::now();
    SubProgress sub(progress, 0.8, 1.0, "strands");
    BraidStrandOptions st = opt.strands;
    st.seed = opt.seed;
    const HeadModel& head = in.head ? *in.head : defaultHead();
    res.strands = synthesizeBraidStrands(fitter.scan(), res.structure.covered, res.structure.curves, head, st, sub);
    res.stageSeconds["strands"] = since(t0);
  }
  progress.report(1.0, "braid capture done");
  return res;
}

}  // namespace hairdig
