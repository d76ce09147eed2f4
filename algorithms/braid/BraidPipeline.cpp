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
  const int P = int(res.database.size());
  std::vector<std::string> keyOf(static_cast<std::size_t>(P));
  for (int p = 0; p < P; ++p) {
    const BraidPatch& patch = res.database[std::size_t(p)];
    keyOf[std::size_t(p)] = patch.type == BraidType::Custom
                                ? (patch.tail ? patch.name.substr(0, patch.name.size() - 5) : patch.name)
                                : braidTypeName(patch.type);
  }
  std::vector<std::vector<FittedPatch>> allFits(static_cast<std::size_t>(P));
  for (int p = 0; p < P; ++p) {
    const BraidPatch& patch = res.database[std::size_t(p)];
    SubProgress sub(progress, 0.02 + 0.56 * p / P, 0.02 + 0.56 * (p + 1) / P, "fitting");
    const Eigen::Vector3f est = braidPatchScale(patch, res.measuredScale) * opt.scaleFactor;
    allFits[std::size_t(p)] = fitter.fit(patch, p, est, fo, sub);
  }
  const auto bestPerKey = [&] {
    std::map<std::string, float> best;
    for (int p = 0; p < P; ++p)
      for (const auto& f : allFits[std::size_t(p)]) {
        auto it = best.find(keyOf[std::size_t(p)]);
        if (it == best.end() || f.error < it->second) best[keyOf[std::size_t(p)]] = f.error;
      }
    return best;
  };
  res.stageSeconds["fitting_starts"] = since(t0);
  auto tsub = std::chrono::steady_clock::now();
  // Scale calibration, per type: every type's best distinct fits of its regular patch, refitted
  // with their scale times each factor; the factor of least mean error corrects the estimate of
  // that type's patches, so each type is ranked at its own best scale (Fig. 4.11).
  std::map<std::string, float> keyFactor;
  if (opt.calibrateScale && !opt.calibrationFactors.empty()) {
    progress.report(0.58, "scale calibration");
    std::vector<std::string> keys;
    for (const auto& k : keyOf)
      if (std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
    PatchFitOptions any = fo;
    any.maxCandidateError = std::numeric_limits<float>::infinity();
    any.keepCandidates = std::max(1, opt.calibrationFits);
    struct Probe {
      std::size_t key;
      int patch;
      FittedPatch fit;
    };
    std::vector<Probe> probes;
    for (std::size_t ki = 0; ki < keys.size(); ++ki) {
      std::vector<Probe> kp;
      for (int p = 0; p < P; ++p)
        if (keyOf[std::size_t(p)] == keys[ki] && !res.database[std::size_t(p)].tail)
          for (auto& f : selectCandidates(allFits[std::size_t(p)], res.database[std::size_t(p)], any))
            kp.push_back({ki, p, std::move(f)});
      std::stable_sort(kp.begin(), kp.end(), [](const Probe& a, const Probe& b) {
        return a.fit.error != b.fit.error ? a.fit.error < b.fit.error : a.patch < b.patch;
      });
      const float limit = kp.empty() ? 0.f : opt.calibrationErrorRatio * kp.front().fit.error;
      while (!kp.empty() && kp.back().fit.error > limit) kp.pop_back();
      if (int(kp.size()) > opt.calibrationFits) kp.resize(std::size_t(opt.calibrationFits));
      for (auto& q : kp) probes.push_back(std::move(q));
    }
    const std::size_t F = opt.calibrationFactors.size();
    std::vector<float> err(probes.size() * F, 0.f);
    tbb::parallel_for(std::size_t(0), err.size(), [&](std::size_t k) {
      const Probe& q = probes[k / F];
      err[k] = fitter.refitScaled(res.database[std::size_t(q.patch)], q.fit, opt.calibrationFactors[k % F], fo).error;
    });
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
    // The best distinct fits of every patch whose type is off, refitted with its factor.
    std::vector<std::pair<int, FittedPatch>> seeds;
    for (int p = 0; p < P; ++p) {
      if (std::abs(keyFactor[keyOf[std::size_t(p)]] - 1.f) <= 1e-3f) continue;
      PatchFitOptions top = any;
      top.keepCandidates = fo.keepCandidates;
      for (auto& f : selectCandidates(allFits[std::size_t(p)], res.database[std::size_t(p)], top)) seeds.emplace_back(p, std::move(f));
    }
    std::vector<FittedPatch> refits(seeds.size());
    tbb::parallel_for(std::size_t(0), seeds.size(), [&](std::size_t k) {
      const auto& [p, f] = seeds[k];
      refits[k] = fitter.refitScaled(res.database[std::size_t(p)], f, keyFactor[keyOf[std::size_t(p)]], fo);
      refits[k].start = fo.starts + f.start;
    });
    for (std::size_t k = 0; k < seeds.size(); ++k) allFits[std::size_t(seeds[k].first)].push_back(std::move(refits[k]));
    progress.checkCancelled();
    // Off by more than the start jitter: the random starts again with the corrected estimate, for
    // the types that now fit well.
    std::map<std::string, float> best = bestPerKey();
    float top = std::numeric_limits<float>::infinity();
    for (const auto& [k, v] : best) top = std::min(top, v);
    PatchFitOptions again = fo;
    again.seed = fo.seed ^ 0x5CA1Eull;
    for (int p = 0; p < P; ++p) {
      const float factor = keyFactor[keyOf[std::size_t(p)]];
      if (std::abs(factor - 1.f) <= fo.scaleJitter || best[keyOf[std::size_t(p)]] > fo.typeErrorRatio * top) continue;
      const BraidPatch& patch = res.database[std::size_t(p)];
      SubProgress sub(progress, 0.58, 0.62, "fitting with the calibrated scale");
      const Eigen::Vector3f est = braidPatchScale(patch, res.measuredScale) * opt.scaleFactor * factor;
      for (auto& f : fitter.fit(patch, p, est, again, sub)) {
        f.start += 2 * fo.starts;
        allFits[std::size_t(p)].push_back(std::move(f));
      }
    }
  }
  res.stageSeconds["fitting_calibration"] = since(tsub);
  tsub = std::chrono::steady_clock::now();
  std::map<std::string, float> typeBest = bestPerKey();
  float globalBest = std::numeric_limits<float>::infinity();
  for (const auto& [k, v] : typeBest) globalBest = std::min(globalBest, v);
  // Candidates: the best distinct fits of every patch within candidateErrorRatio of the best fit.
  PatchFitOptions co = fo;
  co.maxCandidateError = std::min(fo.maxCandidateError, fo.candidateErrorRatio * globalBest);
  std::string bestKey;
  for (const auto& [k, v] : typeBest)
    if (bestKey.empty() || v < typeBest[bestKey]) bestKey = k;
  if (keyFactor.count(bestKey)) res.scaleCorrection = keyFactor[bestKey];
  const auto noBraid = [&](const std::string& name, float error, const BraidPatchFitter::Evidence& e) {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "no braid found: the best fitting patch (%s, error %.1f mm^2) explains the hair orientations no "
                  "better than straight, unbraided hair (orientation term %.1f vs %.1f for straight hair)",
                  name.c_str(), double(error), double(e.patchOrientation), double(e.straightOrientation));
    throwInputError(in.scanName, buf);
  };
  for (int p = 0; p < P; ++p)
    if (typeBest[keyOf[std::size_t(p)]] > fo.typeErrorRatio * globalBest ||
        (opt.singleType && keyOf[std::size_t(p)] != bestKey))
      allFits[std::size_t(p)].clear();
  // Early no-braid test (the same evidence test as below, before propagation and polish, which only
  // refine braids): when no candidate of the random starts explains the orientations better than
  // straight hair, the scan has no braid.
  {
    bool braided = false, rejected = false;
    std::string rejName;
    FittedPatch rejFit;
    BraidPatchFitter::Evidence rejEv;
    for (int p = 0; p < P && !braided; ++p) {
      const BraidPatch& patch = res.database[std::size_t(p)];
      PatchFitOptions po = co;
      if (patch.tail) po.maxCandidateError = std::min(fo.maxCandidateError, fo.tailCandidateErrorRatio * globalBest);
      for (const auto& f : selectCandidates(allFits[std::size_t(p)], patch, po)) {
        const BraidPatchFitter::Evidence e = fitter.evidence(patch, f, fo);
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
    if (!braided && rejected) noBraid(rejName, rejFit.error, rejEv);
  }
  for (int p = 0; p < P; ++p) {
    const BraidPatch& patch = res.database[std::size_t(p)];
    if (allFits[std::size_t(p)].empty()) continue;
    SubProgress sub(progress, 0.62, 0.64, "propagating fits");
    const float limit = patch.tail ? std::min(fo.maxCandidateError, fo.tailCandidateErrorRatio * globalBest)
                                   : co.maxCandidateError;
    auto more = fitter.propagate(patch, p, allFits[std::size_t(p)], limit, fo, sub);
    for (auto& f : more) allFits[std::size_t(p)].push_back(std::move(f));
  }
  res.stageSeconds["fitting_propagation"] = since(tsub);
  tsub = std::chrono::steady_clock::now();
  std::vector<FittedPatch> chosen;
  for (int p = 0; p < P; ++p) {
    const BraidPatch& patch = res.database[std::size_t(p)];
    PatchFitOptions po = co;
    if (patch.tail) po.maxCandidateError = std::min(fo.maxCandidateError, fo.tailCandidateErrorRatio * globalBest);
    for (auto& f : selectCandidates(std::move(allFits[std::size_t(p)]), patch, po)) chosen.push_back(std::move(f));
  }
  // Polish: ICP continued from each candidate's pose while that lowers its error.
  res.candidates.resize(chosen.size());
  tbb::parallel_for(std::size_t(0), chosen.size(), [&](std::size_t k) {
    FittedPatch f = std::move(chosen[k]);
    const BraidPatch& patch = res.database[std::size_t(f.patch)];
    for (int round = 0; round < opt.polishRounds; ++round) {
      FittedPatch best;
      best.error = std::numeric_limits<float>::infinity();
      for (const float m : {1.f, 1.f - opt.polishScaleStep, 1.f + opt.polishScaleStep}) {
        FittedPatch g = fitter.refitScaled(patch, f, Eigen::Vector3f(m, 1.f, m), fo);
        if (g.error < best.error) best = std::move(g);
      }
      if (!(best.error < f.error)) break;
      f = std::move(best);
    }
    BraidCandidate& c = res.candidates[k];
    c.geometry = fittedGeometry(patch, f);
    c.type = patch.type;
    c.name = patch.name;
    c.period = (patch.period > 0.f ? patch.period : patch.scale.y()) * f.scale.y();
    c.evidence = fitter.evidence(patch, f, fo);
    c.fit = std::move(f);
  });
  res.stageSeconds["fitting_polish"] = since(tsub);
  // No-braid test: the candidates must explain the orientations better than straight hair.
  {
    BraidCandidate bestRejected;
    bool rejected = false;
    std::vector<BraidCandidate> braided;
    for (auto& c : res.candidates) {
      if (c.evidence.patchOrientation <= opt.braidEvidenceRatio * c.evidence.straightOrientation) {
        braided.push_back(std::move(c));
      } else if (!rejected || c.fit.error < bestRejected.fit.error) {
        bestRejected = c;
        rejected = true;
      }
    }
    res.candidates = std::move(braided);
    if (res.candidates.empty() && rejected) noBraid(bestRejected.name, bestRejected.fit.error, bestRejected.evidence);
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
    for (const auto& [k, v] : res.strands.stageSeconds) res.stageSeconds["strands_" + k] = v;
  }
  progress.report(1.0, "braid capture done");
  return res;
}

}  // namespace hairdig
