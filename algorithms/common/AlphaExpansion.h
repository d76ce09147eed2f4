// AlphaExpansion: approximate minimisation of a multi-label pairwise MRF energy
//   E(l) = sum_i D_i(l_i) + sum_{(i,j) in edges} V_ij(l_i, l_j)
// by alpha-expansion moves (Boykov, Veksler, Zabih 2001; the graph-cut minimisation the thesis uses for Eq. 4.3 and
// Eq. 5.3, Delong et al.). Each move solves one binary problem "keep l_i or switch to
// alpha" exactly with the Boykov-Kolmogorov max-flow (maxflow::Graph<double>), using the
// Kolmogorov-Zabih construction. Where a pair term is not submodular for the move
// (V(a,b) > V(a,alpha) + V(alpha,b), e.g. the 0/5/100 costs of Eq. 5.5 between three
// mutually incompatible labels) the move energy is truncated (Rother et al. 2005): V(l_i, alpha)
// is raised until the term is submodular, so the move energy bounds the true energy from above
// and equals it at the current labelling; a move is accepted only when the true energy drops,
// hence the energy never increases. Cycles over all labels repeat until no move helps or
// maxCycles. Deterministic (fixed label order, no randomness).
#pragma once

#include "model/Progress.h"

#include <functional>
#include <utility>
#include <vector>

namespace hairdig {

struct MrfProblem {
  int nodes = 0, labels = 0;
  std::vector<double> unary;                   // nodes * labels, row-major by node: D_i(l) = unary[i * labels + l]
  std::vector<std::pair<int, int>> edges;      // neighbour pairs (i, j), i != j
  // V(edge index, l_i, l_j) >= 0 with V(e, l, l) = 0 (not checked; a positive diagonal is honoured).
  std::function<double(int edge, int li, int lj)> pairwise;
};

struct MrfExpansionOptions {
  int maxCycles = 6;    // passes over all labels (a pass without improvement stops earlier)
};

struct MrfExpansionResult {
  std::vector<int> labels;
  double initialEnergy = 0, energy = 0;
  int cycles = 0;                  // passes run
  int acceptedMoves = 0;
  std::vector<double> energyAfterCycle;
};

// Energy of a labelling (labels.size() == nodes, every label in [0, labels)).
double mrfEnergy(const MrfProblem& problem, const std::vector<int>& labels);

// initial: empty = per-node arg-min of the unary term. Throws std::invalid_argument on an
// inconsistent problem; polls cancellation between moves.
MrfExpansionResult alphaExpansion(const MrfProblem& problem, std::vector<int> initial,
                                    const MrfExpansionOptions& options, Progress& progress);

}  // namespace hairdig
