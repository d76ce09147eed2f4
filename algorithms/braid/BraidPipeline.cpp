#include "algorithms/braid/BraidPipeline.h"

#include "algorithms/common/KdTree.h"
#include "algorithms/scene/DefaultHead.h"
#include "model/Error.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <chrono>
#include <limits>
#include <map>

namespace hairdig {

namespace {

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void checkBraidInputs(const BraidInputs& in, const BraidOptions& opt) {
  if (in.scan.empty()) throwInputError(in.scanName, "the scan has no points");
  if (!in.scan.hasOrientations()) throwInputError(in.scanName, "the scan needs per-point hair orientations (ox oy oz)");
  for (const auto& p : in.scan.positions)
    if (!p.allFinite()) throwInputError(in.scanName, "non-finite point position");
  if (!(opt.scaleFactor > 0.f)) throw InputError("braid: the scale factor must be positive");
}

// 1. The patch database (section 4.3): the chosen types' default models and the user's patches.
std::vector<BraidPatch> patchDatabase(const BraidInputs& in, const BraidOptions& opt) {
  PatchDatabaseOptions db;
  db.models.clear();
  for (BraidType t : opt.types)
    if (t != BraidType::Custom) db.models.push_back(defaultBraidModel(t));
  for (const auto& s : in.extraPatches) db.user.push_back({s.name, s.centerlines});
  db.withTails = opt.tailPatches;
  if (db.models.empty() && db.user.empty())
    throw InputError("braid: the patch database is empty (choose --types or give --patches)");
  try {
    return buildPatchDatabase(db);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("braid: a database patch is invalid: ") + e.what());
  }
}

// The fits of every database patch and what they are ranked by: a key per patch (its type, or
// the user patch's name without "-tail"), shared by the calibration and the selection.
struct PatchFits {
  const BraidPatchFitter& fitter;
  const std::vector<BraidPatch>& database;
  std::vector<std::string> keyOf;
  std::vector<std::vector<FittedPatch>> all;

  int size() const { return int(database.size()); }
  const std::string& key(int p) const { return keyOf[std::size_t(p)]; }

  // The least fitting error per key.
  std::map<std::string, float> bestPerKey() const {
    std::map<std::string, float> best;
    for (int p = 0; p < size(); ++p)
      for (const auto& f : all[std::size_t(p)]) {
        auto it = best.find(key(p));
        if (it == best.end() || f.error < it->second) best[key(p)] = f.error;
      }
    return best;
  }
};

std::vector<std::string> patchKeys(const std::vector<BraidPatch>& database) {
  std::vector<std::string> keyOf(database.size());
  for (std::size_t p = 0; p < database.size(); ++p) {
    const BraidPatch& patch = database[p];
    keyOf[p] = patch.type == BraidType::Custom ? (patch.tail ? patch.name.substr(0, patch.name.size() - 5) : patch.name)
                                               : braidTypeName(patch.type);
  }
  return keyOf;
}

// A calibration probe: one of a key's best distinct fits of its regular patch.
struct Probe {
  std::size_t key;
  int patch;
  FittedPatch fit;
};

// Per key, its best distinct regular-patch fits within calibrationErrorRatio of its best one, at
// most calibrationFits of them.
std::vector<Probe> calibrationProbes(const PatchFits& fits, const std::vector<std::string>& keys,
                                     const PatchFitOptions& any, const BraidOptions& opt) {
  std::vector<Probe> probes;
  for (std::size_t ki = 0; ki < keys.size(); ++ki) {
    std::vector<Probe> kp;
    for (int p = 0; p < fits.size(); ++p)
      if (fits.key(p) == keys[ki] && !fits.database[std::size_t(p)].tail)
        for (auto& f : selectCandidates(fits.all[std::size_t(p)], fits.database[std::size_t(p)], any))
          kp.push_back({ki, p, std::move(f)});
    std::stable_sort(kp.begin(), kp.end(), [](const Probe& a, const Probe& b) {
      return a.fit.error != b.fit.error ? a.fit.error < b.fit.error : a.patch < b.patch;
    });
    const float limit = kp.empty() ? 0.f : opt.calibrationErrorRatio * kp.front().fit.error;
    while (!kp.empty() && kp.back().fit.error > limit) kp.pop_back();
    if (int(kp.size()) > opt.calibrationFits) kp.resize(std::size_t(opt.calibrationFits));
    for (auto& q : kp) probes.push_back(std::move(q));
  }
  return probes;
}

// Per key, the calibration factor of least mean refitted error over its probes (1 without probes).
std::map<std::string, float> calibrationFactors(const PatchFits& fits, const std::vector<std::string>& keys,
                                                const std::vector<Probe>& probes, const PatchFitOptions& fo,
                                                const BraidOptions& opt) {
  const std::size_t F = opt.calibrationFactors.size();
  std::vector<float> err(probes.size() * F, 0.f);
  tbb::parallel_for(std::size_t(0), err.size(), [&](std::size_t k) {
    const Probe& q = probes[k / F];
    err[k] = fits.fitter.refitScaled(fits.database[std::size_t(q.patch)], q.fit, opt.calibrationFactors[k % F], fo).error;
  });
  std::map<std::string, float> keyFactor;
  for (std::size_t ki = 0; ki < keys.size(); ++ki) {
    float bestMean = std::numeric_limits<float>::infinity(), factor = 1.f;
    for (std::size_t m = 0; m < F; ++m) {
      double sum = 0;
      int n = 0;
      for (std::size_t q = 0; q < probes.size(); ++q)
        if (probes[q].key == ki) {
          sum += err[q * F + m];
          ++n;
        }
      if (n == 0) break;
      const float mean = float(sum / double(n));
      if (mean < bestMean) {
        bestMean = mean;
        factor = opt.calibrationFactors[m];
      }
    }
    keyFactor[keys[ki]] = factor;
  }
  return keyFactor;
}

// The best distinct fits of every patch whose type is off, refitted with its factor.
void addCalibratedRefits(PatchFits& fits, std::map<std::string, float>& keyFactor, const PatchFitOptions& any,
                         const PatchFitOptions& fo) {
  std::vector<std::pair<int, FittedPatch>> seeds;
  for (int p = 0; p < fits.size(); ++p) {
    if (std::abs(keyFactor[fits.key(p)] - 1.f) <= 1e-3f) continue;
    PatchFitOptions top = any;
    top.keepCandidates = fo.keepCandidates;
    for (auto& f : selectCandidates(fits.all[std::size_t(p)], fits.database[std::size_t(p)], top))
      seeds.emplace_back(p, std::move(f));
  }
  std::vector<FittedPatch> refits(seeds.size());
  tbb::parallel_for(std::size_t(0), seeds.size(), [&](std::size_t k) {
    const auto& [p, f] = seeds[k];
    refits[k] = fits.fitter.refitScaled(fits.database[std::size_t(p)], f, keyFactor.at(fits.key(p)), fo);
    refits[k].start = fo.starts + f.start;
  });
  for (std::size_t k = 0; k < seeds.size(); ++k) fits.all[std::size_t(seeds[k].first)].push_back(std::move(refits[k]));
}

// Off by more than the start jitter: the random starts again with the corrected estimate, for the
// types that now fit well.
void restartCalibrated(PatchFits& fits, std::map<std::string, float>& keyFactor, const Eigen::Vector3f& measuredScale,
                       const PatchFitOptions& fo, const BraidOptions& opt, Progress& progress) {
  std::map<std::string, float> best = fits.bestPerKey();
  float top = std::numeric_limits<float>::infinity();
  for (const auto& [k, v] : best) top = std::min(top, v);
  PatchFitOptions again = fo;
  again.seed = fo.seed ^ 0x5CA1Eull;
  for (int p = 0; p < fits.size(); ++p) {
    const float factor = keyFactor[fits.key(p)];
    if (std::abs(factor - 1.f) <= fo.scaleJitter || best[fits.key(p)] > fo.typeErrorRatio * top) continue;
    const BraidPatch& patch = fits.database[std::size_t(p)];
    SubProgress sub(progress, 0.58, 0.62, "fitting with the calibrated scale");
    const Eigen::Vector3f est = braidPatchScale(patch, measuredScale) * opt.scaleFactor * factor;
    for (auto& f : fits.fitter.fit(patch, p, est, again, sub)) {
      f.start += 2 * fo.starts;
      fits.all[std::size_t(p)].push_back(std::move(f));
    }
  }
}

// Scale calibration, per type: every type's best distinct fits of its regular patch, refitted
// with their scale times each factor; the factor of least mean error corrects the estimate of
// that type's patches, so each type is ranked at its own best scale (Fig. 4.11). Returns the
// factor per key.
std::map<std::string, float> calibrateScales(PatchFits& fits, const Eigen::Vector3f& measuredScale,
                                             const PatchFitOptions& fo, const BraidOptions& opt, Progress& progress) {
  progress.report(0.58, "scale calibration");
  std::vector<std::string> keys;
  for (const auto& k : fits.keyOf)
    if (std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
  PatchFitOptions any = fo;
  any.maxCandidateError = std::numeric_limits<float>::infinity();
  any.keepCandidates = std::max(1, opt.calibrationFits);
  const std::vector<Probe> probes = calibrationProbes(fits, keys, any, opt);
  std::map<std::string, float> keyFactor = calibrationFactors(fits, keys, probes, fo, opt);
  addCalibratedRefits(fits, keyFactor, any, fo);
  progress.checkCancelled();
  restartCalibrated(fits, keyFactor, measuredScale, fo, opt, progress);
  return keyFactor;
}

[[noreturn]] void throwNoBraid(const std::string& scanName, const std::string& name, float error,
                               const BraidPatchFitter::Evidence& e) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "no braid found: the best fitting patch (%s, error %.1f mm^2) explains the hair orientations no "
                "better than straight, unbraided hair (orientation term %.1f vs %.1f for straight hair)",
                name.c_str(), double(error), double(e.patchOrientation), double(e.straightOrientation));
  throwInputError(scanName, buf);
}

// The candidate selection of a patch: co, with the tail limit for tail patches.
PatchFitOptions selectionOptions(const BraidPatch& patch, const PatchFitOptions& co, const PatchFitOptions& fo,
                                 float globalBest) {
  PatchFitOptions po = co;
  if (patch.tail) po.maxCandidateError = std::min(fo.maxCandidateError, fo.tailCandidateErrorRatio * globalBest);
  return po;
}

// Early no-braid test (the same evidence test as after the polish, before propagation and polish,
// which only refine braids): when no candidate of the random starts explains the orientations
// better than straight hair, the scan has no braid.
void earlyNoBraidTest(const PatchFits& fits, const PatchFitOptions& co, const PatchFitOptions& fo, float globalBest,
                      const BraidOptions& opt, const std::string& scanName) {
  bool braided = false, rejected = false;
  std::string rejName;
  FittedPatch rejFit;
  BraidPatchFitter::Evidence rejEv;
  for (int p = 0; p < fits.size() && !braided; ++p) {
    const BraidPatch& patch = fits.database[std::size_t(p)];
    for (const auto& f : selectCandidates(fits.all[std::size_t(p)], patch, selectionOptions(patch, co, fo, globalBest))) {
      const BraidPatchFitter::Evidence e = fits.fitter.evidence(patch, f, fo);
      if (e.patchOrientation <= opt.braidEvidenceRatio * e.straightOrientation) {
        braided = true;
        break;
      }
      if (!rejected || f.error < rejFit.error) {
        rejected = true;
        rejName = patch.name;
        rejFit = f;
        rejEv = e;
      }
    }
  }
  if (!braided && rejected) throwNoBraid(scanName, rejName, rejFit.error, rejEv);
}

// Polish: ICP continued from each chosen fit's pose (scale across the braid changed by
// +-polishScaleStep) while that lowers its error; the candidates with their geometry and evidence.
std::vector<BraidCandidate> polishedCandidates(std::vector<FittedPatch>& chosen, const PatchFits& fits,
                                               const PatchFitOptions& fo, const BraidOptions& opt) {
  std::vector<BraidCandidate> out(chosen.size());
  tbb::parallel_for(std::size_t(0), chosen.size(), [&](std::size_t k) {
    FittedPatch f = std::move(chosen[k]);
    const BraidPatch& patch = fits.database[std::size_t(f.patch)];
    for (int round = 0; round < opt.polishRounds; ++round) {
      FittedPatch best;
      best.error = std::numeric_limits<float>::infinity();
      for (const float m : {1.f, 1.f - opt.polishScaleStep, 1.f + opt.polishScaleStep}) {
        FittedPatch g = fits.fitter.refitScaled(patch, f, Eigen::Vector3f(m, 1.f, m), fo);
        if (g.error < best.error) best = std::move(g);
      }
      if (!(best.error < f.error)) break;
      f = std::move(best);
    }
    BraidCandidate& c = out[k];
    c.geometry = fittedGeometry(patch, f);
    c.type = patch.type;
    c.name = patch.name;
    c.period = (patch.period > 0.f ? patch.period : patch.scale.y()) * f.scale.y();
    c.evidence = fits.fitter.evidence(patch, f, fo);
    c.fit = std::move(f);
  });
  return out;
}

// No-braid test: the candidates must explain the orientations better than straight hair.
void keepBraidedCandidates(std::vector<BraidCandidate>& candidates, const BraidOptions& opt, const std::string& scanName) {
  BraidCandidate bestRejected;
  bool rejected = false;
  std::vector<BraidCandidate> braided;
  for (auto& c : candidates) {
    if (c.evidence.patchOrientation <= opt.braidEvidenceRatio * c.evidence.straightOrientation) {
      braided.push_back(std::move(c));
    } else if (!rejected || c.fit.error < bestRejected.fit.error) {
      bestRejected = c;
      rejected = true;
    }
  }
  candidates = std::move(braided);
  if (candidates.empty() && rejected) throwNoBraid(scanName, bestRejected.name, bestRejected.fit.error, bestRejected.evidence);
}

// 3. Fitting (section 4.4): random starts of every patch, the scale calibration, the type
// selection, the early no-braid test, propagation, selection and polish of the candidates.
void fitPatches(const BraidPatchFitter& fitter, const BraidInputs& in, const BraidOptions& opt, Progress& progress,
                BraidResult& res) {
  auto t0 = std::chrono::steady_clock::now();
  PatchFitOptions fo = opt.fit;
  fo.seed = opt.seed;
  PatchFits fits{fitter, res.database, patchKeys(res.database), {}};
  const int P = fits.size();
  fits.all.resize(std::size_t(P));
  for (int p = 0; p < P; ++p) {
    const BraidPatch& patch = res.database[std::size_t(p)];
    SubProgress sub(progress, 0.02 + 0.56 * p / P, 0.02 + 0.56 * (p + 1) / P, "fitting");
    const Eigen::Vector3f est = braidPatchScale(patch, res.measuredScale) * opt.scaleFactor;
    fits.all[std::size_t(p)] = fitter.fit(patch, p, est, fo, sub);
  }
  res.stageSeconds["fitting_starts"] = since(t0);
  auto tsub = std::chrono::steady_clock::now();
  std::map<std::string, float> keyFactor;
  if (opt.calibrateScale && !opt.calibrationFactors.empty())
    keyFactor = calibrateScales(fits, res.measuredScale, fo, opt, progress);
  res.stageSeconds["fitting_calibration"] = since(tsub);
  tsub = std::chrono::steady_clock::now();
  std::map<std::string, float> typeBest = fits.bestPerKey();
  float globalBest = std::numeric_limits<float>::infinity();
  for (const auto& [k, v] : typeBest) globalBest = std::min(globalBest, v);
  // Candidates: the best distinct fits of every patch within candidateErrorRatio of the best fit.
  PatchFitOptions co = fo;
  co.maxCandidateError = std::min(fo.maxCandidateError, fo.candidateErrorRatio * globalBest);
  std::string bestKey;
  for (const auto& [k, v] : typeBest)
    if (bestKey.empty() || v < typeBest[bestKey]) bestKey = k;
  if (keyFactor.count(bestKey)) res.scaleCorrection = keyFactor[bestKey];
  for (int p = 0; p < P; ++p)
    if (typeBest[fits.key(p)] > fo.typeErrorRatio * globalBest || (opt.singleType && fits.key(p) != bestKey))
      fits.all[std::size_t(p)].clear();
  earlyNoBraidTest(fits, co, fo, globalBest, opt, in.scanName);
  for (int p = 0; p < P; ++p) {
    const BraidPatch& patch = res.database[std::size_t(p)];
    if (fits.all[std::size_t(p)].empty()) continue;
    SubProgress sub(progress, 0.62, 0.64, "propagating fits");
    const float limit = patch.tail ? std::min(fo.maxCandidateError, fo.tailCandidateErrorRatio * globalBest)
                                   : co.maxCandidateError;
    auto more = fitter.propagate(patch, p, fits.all[std::size_t(p)], limit, fo, sub);
    for (auto& f : more) fits.all[std::size_t(p)].push_back(std::move(f));
  }
  res.stageSeconds["fitting_propagation"] = since(tsub);
  tsub = std::chrono::steady_clock::now();
  std::vector<FittedPatch> chosen;
  for (int p = 0; p < P; ++p) {
    const BraidPatch& patch = res.database[std::size_t(p)];
    for (auto& f : selectCandidates(std::move(fits.all[std::size_t(p)]), patch, selectionOptions(patch, co, fo, globalBest)))
      chosen.push_back(std::move(f));
  }
  res.candidates = polishedCandidates(chosen, fits, fo, opt);
  res.stageSeconds["fitting_polish"] = since(tsub);
  keepBraidedCandidates(res.candidates, opt, in.scanName);
  for (const auto& [k, v] : typeBest) res.typeErrors.push_back({k, v});
  std::sort(res.typeErrors.begin(), res.typeErrors.end(),
            [](const BraidTypeError& a, const BraidTypeError& b) { return a.error < b.error; });
  if (!res.typeErrors.empty()) res.bestType = res.typeErrors.front().type;
  if (res.candidates.empty())
    throwInputError(in.scanName, "no braid found: no patch fits the scan (best fitting error " +
                                     std::to_string(res.typeErrors.empty() ? 0.f : res.typeErrors.front().error) +
                                     " mm^2, limit " + std::to_string(fo.maxCandidateError) + ")");
}

}  // namespace

BraidResult runBraidCapture(const BraidInputs& in, const BraidOptions& opt, Progress& progress) {
  BraidResult res;
  checkBraidInputs(in, opt);

  // 1. Database.
  auto t0 = std::chrono::steady_clock::now();
  progress.report(0.0, "patch database");
  res.database = patchDatabase(in, opt);
  res.stageSeconds["database"] = since(t0);

  // 2. Scale.
  t0 = std::chrono::steady_clock::now();
  const BraidPatchFitter fitter(in.scan, in.scanName);
  res.measuredScale = measureBraidScale(in.scaleLines, fitter.tree(), in.scaleLinesName, opt.scaleCheck);

  // 3. Fitting.
  fitPatches(fitter, in, opt, progress, res);
  res.stageSeconds["fitting"] = since(t0);

  // 4. Structure.
  t0 = std::chrono::steady_clock::now();
  BraidStructureOptions so = opt.structure;
  so.alpha = opt.fit.alpha;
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
    for (const auto& [k, v] : res.strands.stageSeconds) res.stageSeconds["strands_" + k] = v;
  }
  progress.report(1.0, "braid capture done");
  return res;
}

}  // namespace hairdig
