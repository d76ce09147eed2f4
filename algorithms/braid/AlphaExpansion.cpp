#include "algorithms/braid/AlphaExpansion.h"

#include <maxflow/graph.h>

#include <stdexcept>

namespace hairdig {

double pottsEnergy(const PottsGraph& g, const std::vector<int>& l) {
  double e = 0;
  for (int i = 0; i < g.nodes; ++i) e += g.data[std::size_t(i) * std::size_t(g.labels) + std::size_t(l[std::size_t(i)])];
  for (std::size_t k = 0; k < g.edges.size(); ++k)
    if (l[std::size_t(g.edges[k][0])] != l[std::size_t(g.edges[k][1])]) e += g.weights[k];
  return e;
}

std::vector<int> alphaExpansion(const PottsGraph& g, std::vector<int> lab, const AlphaExpansionOptions& o,
                                double* energy) {
  if (g.nodes < 0 || g.labels < 1 || g.data.size() != std::size_t(g.nodes) * std::size_t(g.labels) ||
      g.weights.size() != g.edges.size())
    throw std::invalid_argument("alpha expansion: inconsistent graph sizes");
  for (const auto& e : g.edges)
    if (e[0] < 0 || e[1] < 0 || e[0] >= g.nodes || e[1] >= g.nodes) throw std::invalid_argument("alpha expansion: bad edge");
  const auto D = [&](int i, int l) { return double(g.data[std::size_t(i) * std::size_t(g.labels) + std::size_t(l)]); };
  if (lab.empty()) {
    lab.resize(std::size_t(g.nodes));
    for (int i = 0; i < g.nodes; ++i) {
      int best = 0;
      for (int l = 1; l < g.labels; ++l)
        if (D(i, l) < D(i, best)) best = l;
      lab[std::size_t(i)] = best;
    }
  }
  if (lab.size() != std::size_t(g.nodes)) throw std::invalid_argument("alpha expansion: initial labelling size");
  for (int v : lab)
    if (v < 0 || v >= g.labels) throw std::invalid_argument("alpha expansion: initial label out of range");
  double best = pottsEnergy(g, lab);
  using Graph = maxflow::Graph<double, double, double>;
  std::vector<double> c0(std::size_t(g.nodes)), c1(std::size_t(g.nodes));
  for (int cycle = 0; cycle < o.maxCycles; ++cycle) {
    bool improved = false;
    for (int alpha = 0; alpha < g.labels; ++alpha) {
      Graph graph(g.nodes, int(g.edges.size()));
      graph.add_node(g.nodes);
      // x_i = 0 keeps l_i (source side), x_i = 1 takes alpha (sink side).
      for (int i = 0; i < g.nodes; ++i) {
        c0[std::size_t(i)] = D(i, lab[std::size_t(i)]);
        c1[std::size_t(i)] = lab[std::size_t(i)] == alpha ? c0[std::size_t(i)] : D(i, alpha);
      }
      for (std::size_t k = 0; k < g.edges.size(); ++k) {
        const int i = g.edges[k][0], j = g.edges[k][1];
        const double w = g.weights[k];
        const int li = lab[std::size_t(i)], lj = lab[std::size_t(j)];
        const double A = li != lj ? w : 0.0, B = li != alpha ? w : 0.0, C = alpha != lj ? w : 0.0, Dd = 0.0;
        // E = A + (C - A) x_i + (D - C) x_j + (B + C - A - D) (1 - x_i) x_j
        c1[std::size_t(i)] += C - A;
        c1[std::size_t(j)] += Dd - C;
        const double pair = B + C - A - Dd;
        if (pair > 0) graph.add_edge(i, j, pair, 0.0);
      }
      for (int i = 0; i < g.nodes; ++i) {
        // Cost of the sink side (x = 1) is the source capacity and vice versa.
        const double a = c1[std::size_t(i)], b = c0[std::size_t(i)];
        const double m = std::min(a, b);
        graph.add_tweights(i, a - m, b - m);
      }
      graph.maxflow();
      std::vector<int> next = lab;
      bool changed = false;
      for (int i = 0; i < g.nodes; ++i)
        if (graph.what_segment(i) == Graph::SINK && next[std::size_t(i)] != alpha) {
          next[std::size_t(i)] = alpha;
          changed = true;
        }
      if (!changed) continue;
      const double e = pottsEnergy(g, next);
      if (e < best - 1e-9) {
        best = e;
        lab = std::move(next);
        improved = true;
      }
    }
    if (!improved) break;
  }
  if (energy) *energy = best;
  return lab;
}

}  // namespace hairdig
