#include "algorithms/singleview/HairstyleCombination.h"

#include "algorithms/common/ScalpSampler.h"
#include "algorithms/common/AlphaExpansion.h"
#include "algorithms/common/StrandOccupancy.h"
#include "algorithms/singleview/StandardHead.h"
#include "model/Error.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace hairdig {

namespace {

// Distance (mm) from c to the polyline s (Eq. 5.4's min over the best strand's samples, taken over
// its segments).
float distanceToStrand(const Vec3f& c, std::span<const Vec3f> s) {
  if (s.size() == 1) return (c - s[0]).norm();
  float best = std::numeric_limits<float>::infinity();
  for (std::size_t k = 0; k + 1 < s.size(); ++k) {
    const Vec3f ab = s[k + 1] - s[k];
    const float l2 = ab.squaredNorm();
    const float t = l2 > 0 ? std::clamp((c - s[k]).dot(ab) / l2, 0.f, 1.f) : 0.f;
    best = std::min(best, (c - (s[k] + t * ab)).squaredNorm());
  }
  return std::sqrt(best);
}

void checkCombinationInputs(std::span<const CombinationLabel> labels, const HairstyleCombinationOptions& o) {
  if (labels.empty()) throw InputError("combination: no retrieved example to combine");
  for (std::size_t l = 0; l < labels.size(); ++l) {
    const auto& L = labels[l];
    if (!L.example || L.example->empty() || L.bestStrand < 0 || std::size_t(L.bestStrand) >= L.example->strandCount())
      throw InputError("combination: label " + std::to_string(l) + " has no valid example strand");
  }
  if (!(o.voxelMm > 0) || !(o.tau >= -1 && o.tau <= 1) || !(o.dataCapMm > 0) || !(o.consensusWeight >= 0)) throw InputError("combination: invalid options");
}

// Fields F_l and hair volumes of every label's example on one common grid over box.
void exampleFields(std::span<const CombinationLabel> labels, const Eigen::AlignedBox3f& box,
                   const HairstyleCombinationOptions& o, Progress& progress, CombinationResult& r,
                   std::vector<ScalarGrid>& volumes) {
  const int L = int(labels.size());
  OrientationFieldOptions fo;
  fo.voxelMm = o.voxelMm;
  fo.directed = true;
  fo.paddingMm = 0;
  r.fields.resize(L);
  volumes.resize(L);
  for (int l = 0; l < L; ++l) {
    SubProgress sp(progress, 0.4 * l / L, 0.4 * (l + 1) / L, "field of example " + std::to_string(l + 1));
    r.fields[l] = buildOrientationFieldFromStrands(*labels[l].example, box, fo, sp);
    const VectorGrid& d = r.fields[l].direction;
    volumes[l] = ScalarGrid(d.nx(), d.ny(), d.nz(), d.origin(), d.voxelSize(), 0.f);
    markStrandOccupancy(*labels[l].example, volumes[l], o.occupancyDilation);
  }
  const VectorGrid& ref = r.fields[0].direction;
  for (int l = 1; l < L; ++l)
    if (r.fields[l].direction.nx() != ref.nx() || r.fields[l].direction.ny() != ref.ny() ||
        r.fields[l].direction.nz() != ref.nz())
      throw std::logic_error("combination: fields on different grids");
}

// The MRF runs over the active cells: those inside some label's hair volume, dilated by
// activeMarginCells (elsewhere the combined volume is empty and a cell's label cannot matter; it
// keeps its data arg-min). Node n is active cell cells[n]; node[cell] = n or -1.
std::vector<int> activeCells(const VectorGrid& ref, const std::vector<ScalarGrid>& volumes,
                             const HairstyleCombinationOptions& o, std::vector<int>& node) {
  const int nx = ref.nx(), ny = ref.ny(), nz = ref.nz(), L = int(volumes.size());
  node.assign(std::size_t(nx) * ny * nz, -1);
  std::vector<int> cells;
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) {
        bool active = false;
        const int m = std::max(0, o.activeMarginCells);
        for (int dz = -m; dz <= m && !active; ++dz)
          for (int dy = -m; dy <= m && !active; ++dy)
            for (int dx = -m; dx <= m && !active; ++dx) {
              if (!ref.inside(x + dx, y + dy, z + dz)) continue;
              const std::size_t j = ref.index(x + dx, y + dy, z + dz);
              for (int l = 0; l < L && !active; ++l) active = volumes[l].data()[j] > 0;
            }
        if (active) {
          node[ref.index(x, y, z)] = int(cells.size());
          cells.push_back(int(ref.index(x, y, z)));
        }
      }
  return cells;
}

// The labels' consensus priors: consensusWeight x (their consensus cost - the least one).
std::vector<double> consensusPriors(std::span<const CombinationLabel> labels, const HairstyleCombinationOptions& o) {
  const int L = int(labels.size());
  std::vector<double> prior(std::size_t(L), 0.0);
  double lo = std::numeric_limits<double>::infinity();
  for (const auto& lab : labels) lo = std::min(lo, lab.consensusCostPx);
  for (int l = 0; l < L; ++l) {
    const double d = labels[std::size_t(l)].consensusCostPx - lo;
    prior[std::size_t(l)] = o.consensusWeight > 0 ? o.consensusWeight * (std::isfinite(d) ? d : 1e6) : 0.0;
  }
  return prior;
}

// Data term (Eq. 5.4) of every cell and label (cell-major): distance from the cell centre to the
// best strand S_l (mm), capped, plus the consensus prior where no stroke is near, the ownership
// cost and the volume-agreement term (options).
std::vector<double> dataTerm(std::span<const CombinationLabel> labels, const VectorGrid& ref,
                             const std::vector<ScalarGrid>& volumes, const std::vector<double>& prior,
                             const HairstyleCombinationOptions& o) {
  const int nx = ref.nx(), ny = ref.ny(), nz = ref.nz(), L = int(labels.size());
  std::vector<double> unary(std::size_t(nx) * ny * nz * L, 0.0);
  const double nearMm = std::min(double(o.consensusNearMm), double(o.dataCapMm));
  tbb::parallel_for(tbb::blocked_range<int>(0, nz), [&](const tbb::blocked_range<int>& rz) {
    std::vector<float> dist(static_cast<std::size_t>(L));
    for (int z = rz.begin(); z < rz.end(); ++z)
      for (int y = 0; y < ny; ++y)
        for (int x = 0; x < nx; ++x) {
          const Vec3f c = ref.cellCenter(x, y, z);
          const std::size_t i = ref.index(x, y, z);
          float nearest = std::numeric_limits<float>::infinity();
          for (int l = 0; l < L; ++l) {
            dist[std::size_t(l)] = distanceToStrand(c, labels[l].example->strand(std::size_t(labels[l].bestStrand)));
            nearest = std::min(nearest, dist[std::size_t(l)]);
          }
          // The consensus applies only where no stroke is near.
          const double far = o.dataCapMm > nearMm ? std::clamp((double(nearest) - nearMm) / (o.dataCapMm - nearMm), 0.0, 1.0)
                                                  : (nearest >= nearMm ? 1.0 : 0.0);
          for (int l = 0; l < L; ++l)
            unary[i * L + l] = o.dataWeight * std::min(dist[std::size_t(l)], o.dataCapMm) + far * prior[std::size_t(l)];
          if (o.ownershipCost > 0 && nearest <= o.ownershipMm) {
            for (int l = 0; l < L; ++l) {
              if (dist[std::size_t(l)] <= o.ownershipMm) continue;   // l owns the cell too
              bool owned = false;
              for (int k = 0; k < L && !owned; ++k)
                owned = dist[std::size_t(k)] <= o.ownershipMm && labels[k].example != labels[l].example;
              if (owned) unary[i * L + l] += o.ownershipCost;
            }
          }
          if (o.volumeWeight > 0) {
            double v = 0;
            for (int l = 0; l < L; ++l) v += volumes[l].data()[i] > 0;
            v /= L;
            for (int l = 0; l < L; ++l)
              unary[i * L + l] += o.volumeWeight * std::abs((volumes[l].data()[i] > 0 ? 1.0 : 0.0) - v);
          }
        }
  });
  return unary;
}

// Smoothness (Eq. 5.5) edges over the 6-neighbourhood of the active cells; cellEdges keeps the grid
// indices of each edge for the fields.
void smoothnessEdges(const VectorGrid& ref, const std::vector<int>& node, MrfProblem& mrf,
                     std::vector<std::pair<int, int>>& cellEdges) {
  const int nx = ref.nx(), ny = ref.ny(), nz = ref.nz();
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) {
        const int i = int(ref.index(x, y, z));
        if (node[std::size_t(i)] < 0) continue;
        auto add = [&](int j) {
          if (node[std::size_t(j)] < 0) return;
          mrf.edges.emplace_back(node[std::size_t(i)], node[std::size_t(j)]);
          cellEdges.emplace_back(i, j);
        };
        if (x + 1 < nx) add(int(ref.index(x + 1, y, z)));
        if (y + 1 < ny) add(int(ref.index(x, y + 1, z)));
        if (z + 1 < nz) add(int(ref.index(x, y, z + 1)));
      }
}

// The combined field, occupancy (a cell's label's volume, kept where at least occupancyVote of the
// labels agree), label grid, per-label cell counts, example groups and vote grid from the cell labels.
void assembleCombination(std::span<const CombinationLabel> labels, const std::vector<int>& cellLabel,
                         std::vector<ScalarGrid>& volumes, const HairstyleCombinationOptions& o, CombinationResult& r) {
  const VectorGrid& ref = r.fields[0].direction;
  const int nx = ref.nx(), ny = ref.ny(), nz = ref.nz(), L = int(labels.size());
  const int N = nx * ny * nz;
  const float voxel = ref.voxelSize();
  r.labels = LabelGrid(nx, ny, nz, ref.origin(), voxel, 0);
  r.combined.direction = VectorGrid(nx, ny, nz, ref.origin(), voxel, Vec3f::Zero());
  r.combined.density = ScalarGrid(nx, ny, nz, ref.origin(), voxel, 0.f);
  r.combined.directed = true;
  r.occupancy = ScalarGrid(nx, ny, nz, ref.origin(), voxel, 0.f);
  r.cellsPerLabel.assign(L, 0);
  for (int i = 0; i < N; ++i) {
    const int l = cellLabel[std::size_t(i)];
    r.labels.data()[std::size_t(i)] = l;
    r.combined.direction.data()[std::size_t(i)] = r.fields[l].direction.data()[std::size_t(i)];
    float occ = volumes[l].data()[std::size_t(i)];
    if (occ > 0 && o.occupancyVote > 0) {
      int votes = 0;
      for (int k = 0; k < L; ++k) votes += volumes[k].data()[std::size_t(i)] > 0;
      if (float(votes) < o.occupancyVote * float(L)) occ = 0;
    }
    r.occupancy.data()[std::size_t(i)] = occ;
    r.combined.density.data()[std::size_t(i)] = occ;
    ++r.cellsPerLabel[std::size_t(l)];
  }
  r.exampleGroup.resize(L);
  for (int l = 0; l < L; ++l) {
    r.exampleGroup[l] = l;
    for (int k = 0; k < l; ++k)
      if (labels[k].example == labels[l].example) {
        r.exampleGroup[l] = k;
        break;
      }
  }
  r.vote = ScalarGrid(nx, ny, nz, ref.origin(), voxel, 0.f);
  for (int i = 0; i < N; ++i) {
    int votes = 0;
    for (int k = 0; k < L; ++k) votes += volumes[k].data()[std::size_t(i)] > 0;
    r.vote.data()[std::size_t(i)] = votes > 0 && float(votes) >= o.occupancyVote * float(L) ? 1.f : 0.f;
  }
  r.volumes = std::move(volumes);
}

}  // namespace

CombinationResult combineExamples(std::span<const CombinationLabel> labels, const HeadModel& head,
                                  const HairstyleCombinationOptions& o, Progress& progress) {
  checkCombinationInputs(labels, o);
  const Eigen::AlignedBox3f box = o.box.isEmpty() ? hairBox(head) : o.box;
  const int L = int(labels.size());
  CombinationResult r;
  std::vector<ScalarGrid> volumes;
  exampleFields(labels, box, o, progress, r, volumes);
  const VectorGrid& ref = r.fields[0].direction;
  const int N = ref.nx() * ref.ny() * ref.nz();
  std::vector<int> node;
  const std::vector<int> cells = activeCells(ref, volumes, o, node);
  const std::vector<double> unary = dataTerm(labels, ref, volumes, consensusPriors(labels, o), o);
  progress.report(0.5, "combination data term");

  MrfProblem mrf;
  mrf.nodes = int(cells.size());
  mrf.labels = L;
  mrf.unary.resize(cells.size() * std::size_t(L));
  for (std::size_t n = 0; n < cells.size(); ++n)
    std::copy_n(unary.begin() + std::ptrdiff_t(std::size_t(cells[n]) * L), L, mrf.unary.begin() + std::ptrdiff_t(n * L));
  std::vector<std::pair<int, int>> cellEdges;
  smoothnessEdges(ref, node, mrf, cellEdges);
  const double tau = o.tau, c5 = o.compatibleCost, c100 = o.incompatibleCost;
  std::vector<const std::vector<Vec3f>*> dirs(L);
  for (int l = 0; l < L; ++l) dirs[l] = &r.fields[l].direction.data();
  mrf.pairwise = [&cellEdges, &dirs, tau, c5, c100](int e, int li, int lj) -> double {
    if (li == lj) return 0.0;
    const auto [i, j] = cellEdges[std::size_t(e)];
    const float dot = (*dirs[li])[std::size_t(i)].dot((*dirs[lj])[std::size_t(j)]);
    return dot > tau ? c5 : c100;
  };
  MrfExpansionOptions ao;
  ao.maxCycles = o.maxCycles;
  SubProgress ap(progress, 0.5, 0.95, "alpha-expansion");
  const MrfExpansionResult ar = mrf.nodes > 0 ? alphaExpansion(mrf, {}, ao, ap) : MrfExpansionResult{};
  r.initialEnergy = ar.initialEnergy;
  r.energy = ar.energy;
  r.cycles = ar.cycles;
  // Inactive cells keep their data arg-min, active ones take the expansion's label.
  std::vector<int> cellLabel(std::size_t(N), 0);
  for (int i = 0; i < N; ++i)
    cellLabel[std::size_t(i)] = int(std::min_element(unary.begin() + std::ptrdiff_t(std::size_t(i) * L),
                                                     unary.begin() + std::ptrdiff_t(std::size_t(i + 1) * L)) -
                                    (unary.begin() + std::ptrdiff_t(std::size_t(i) * L)));
  for (std::size_t n = 0; n < cells.size(); ++n) cellLabel[std::size_t(cells[n])] = ar.labels[n];
  assembleCombination(labels, cellLabel, volumes, o, r);
  progress.report(1.0, "combination");
  return r;
}

Hairstyle growFromField(const OrientationField& field, const ScalarGrid* occupancy, const HeadModel& head,
                        const CombinedGrowthOptions& o, Progress& progress) {
  const std::vector<ScalpSample> roots = sampleScalp(head, o.strands, o.seed);
  std::vector<GrowSeed> seeds(roots.size());
  for (std::size_t i = 0; i < roots.size(); ++i) seeds[i].position = roots[i].position + 0.5f * roots[i].normal;
  const auto sdf = headSignedDistance(head);
  GrowInputs gi;
  gi.field = &field;
  gi.occupancy = occupancy;
  gi.headSignedDistance = sdf.get();
  return growStrands(gi, seeds, o.grower, progress);
}

Hairstyle growCombinedHairstyle(const CombinationResult& c, const HeadModel& head, const CombinedGrowthOptions& o,
                                Progress& progress) {
  if (c.combined.empty()) throw InputError("combination: nothing to grow from (run the combination first)");
  const std::size_t L = c.fields.size();
  if (!o.labelConsistent || L < 2 || c.exampleGroup.size() != L || c.vote.size() != c.labels.size())
    return growFromField(c.combined, &c.occupancy, head, o, progress);
  const std::vector<ScalpSample> roots = sampleScalp(head, o.strands, o.seed);
  std::vector<GrowSeed> seeds(roots.size());
  for (std::size_t i = 0; i < roots.size(); ++i) seeds[i].position = roots[i].position + 0.5f * roots[i].normal;
  const auto sdf = headSignedDistance(head);
  std::vector<std::size_t> groups;
  for (std::size_t l = 0; l < L; ++l)
    if (c.exampleGroup[l] == int(l)) groups.push_back(l);
  // Per group: the strands grown through its field inside its volume where the vote keeps hair,
  // and per seed the candidate's index in them (or none).
  std::vector<Hairstyle> grown(groups.size());
  std::vector<std::vector<int>> strandOfSeed(groups.size(), std::vector<int>(seeds.size(), -1));
  for (std::size_t g = 0; g < groups.size(); ++g) {
    progress.checkCancelled();
    const std::size_t l = groups[g];
    ScalarGrid occ = c.volumes[l];
    for (std::size_t i = 0; i < occ.size(); ++i) occ.data()[i] = occ.data()[i] > 0 && c.vote.data()[i] > 0 ? 1.f : 0.f;
    GrowInputs gi;
    gi.field = &c.fields[l];
    gi.occupancy = &occ;
    gi.headSignedDistance = sdf.get();
    SubProgress sp(progress, double(g) / groups.size(), double(g + 1) / groups.size(), "growing through example " +
                                                                                          std::to_string(g + 1));
    std::vector<std::size_t> kept;
    grown[g] = growStrands(gi, seeds, o.grower, sp, &kept);
    for (std::size_t k = 0; k < kept.size(); ++k) strandOfSeed[g][kept[k]] = int(k);
  }
  // Per seed: the candidate with the largest fraction of points in cells of its own example.
  std::vector<std::pair<int, int>> choice(seeds.size(), {-1, -1});
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, seeds.size()), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i < r.end(); ++i) {
      double best = -1, bestLength = -1;
      for (std::size_t g = 0; g < groups.size(); ++g) {
        const int s = strandOfSeed[g][i];
        if (s < 0) continue;
        const auto pts = grown[g].strand(std::size_t(s));
        std::size_t own = 0, n = 0;
        for (const auto& p : pts) {
          int x, y, z;
          if (!c.labels.cellOf(p, x, y, z)) continue;
          ++n;
          own += c.exampleGroup[std::size_t(c.labels.at(x, y, z))] == int(groups[g]);
        }
        const double f = n ? double(own) / double(n) : 0.0;
        const double len = grown[g].strandLength(std::size_t(s));
        if (f > best + 1e-9 || (std::abs(f - best) <= 1e-9 && len > bestLength)) {
          best = f;
          bestLength = len;
          choice[i] = {int(g), s};
        }
      }
    }
  });
  Hairstyle out;
  for (const auto& [g, s] : choice)
    if (g >= 0) out.addStrand(grown[std::size_t(g)].strand(std::size_t(s)));
  return out;
}

}  // namespace hairdig
