// AlphaExpansion: multi-label energy minimisation for Potts smoothness by alpha-expansion
// (Boykov, Veksler and Zabih 2001, "Fast approximate energy minimization via graph cuts"; the
// graph-cut solver [25] that section 4.5 uses for Eq. 4.3). Each expansion move is one binary
// s-t min cut (Kolmogorov-Zabih construction) solved with the Boykov-Kolmogorov maxflow library
// (maxflow::Graph); cycles over all labels repeat until no move lowers the energy.
//   E(l) = sum_i D(i, l_i) + sum_(i,j) w_ij [l_i != l_j]
// Deterministic (labels are visited in index order).
#pragma once

#include <array>
#include <vector>

namespace hairdig {

struct AlphaExpansionOptions {
  int maxCycles = 5;   // full passes over all labels
};

struct PottsGraph {
  int nodes = 0, labels = 0;
  std::vector<float> data;                     // nodes x labels, node-major: data[i * labels + l] (>= 0)
  std::vector<std::array<int, 2>> edges;       // undirected neighbour pairs
  std::vector<float> weights;                  // one Potts penalty (>= 0) per edge
};

double pottsEnergy(const PottsGraph& g, const std::vector<int>& labels);

// Starts from `initial` (empty: the per-node minimum of the data term); returns the labelling.
// Throws std::invalid_argument on inconsistent sizes or out-of-range indices.
std::vector<int> alphaExpansion(const PottsGraph& g, std::vector<int> initial = {},
                                const AlphaExpansionOptions& options = {}, double* energy = nullptr);

}  // namespace hairdig
