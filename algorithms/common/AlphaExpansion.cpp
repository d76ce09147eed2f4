#include "algorithms/common/AlphaExpansion.h"

#include <maxflow/graph.h>

#include <algorithm>
#include <stdexcept>
#include <string>

namespace hairdig {

namespace {

using Graph = maxflow::Graph<double, double, double>;

void validate(const MrfProblem& p) {
  if (p.nodes < 0 || p.labels < 1) throw std::invalid_argument("alphaExpansion: needs >= 1 label");
  if (p.unary.size() != std::size_t(p.nodes) * std::size_t(p.labels))
    throw std::invalid_argument("alphaExpansion: unary size is not nodes x labels");
  if (!p.edges.empty() && !p.pairwise) throw std::invalid_argument("alphaExpansion: edges without a pairwise term");
  for (const auto& [i, j] : p.edges)
    if (i < 0 || j < 0 || i >= p.nodes || j >= p.nodes || i == j)
      throw std::invalid_argument("alphaExpansion: edge (" + std::to_string(i) + ", " + std::to_string(j) + ") is invalid");
}

// Adds e0 (cost of keeping, x = 0 = SOURCE) and e1 (cost of switching, x = 1 = SINK) to node i.
void addUnary(Graph& g, int i, double e0, double e1, double& constant) {
  const double m = std::min(e0, e1);
  constant += m;
  g.add_tweights(i, e1 - m, e0 - m);
}

}  // namespace

double mrfEnergy(const MrfProblem& p, const std::vector<int>& labels) {
  if (labels.size() != std::size_t(p.nodes)) throw std::invalid_argument("mrfEnergy: labelling has the wrong size");
  double e = 0;
  for (int i = 0; i < p.nodes; ++i) {
    if (labels[i] < 0 || labels[i] >= p.labels) throw std::invalid_argument("mrfEnergy: label out of range");
    e += p.unary[std::size_t(i) * p.labels + labels[i]];
  }
  for (std::size_t k = 0; k < p.edges.size(); ++k)
    e += p.pairwise(int(k), labels[p.edges[k].first], labels[p.edges[k].second]);
  return e;
}

MrfExpansionResult alphaExpansion(const MrfProblem& p, std::vector<int> initial, const MrfExpansionOptions& options,
                                    Progress& progress) {
  validate(p);
  MrfExpansionResult r;
  if (initial.empty()) {
    initial.resize(p.nodes);
    for (int i = 0; i < p.nodes; ++i) {
      const double* u = p.unary.data() + std::size_t(i) * p.labels;
      initial[i] = int(std::min_element(u, u + p.labels) - u);
    }
  }
  r.labels = std::move(initial);
  r.initialEnergy = r.energy = mrfEnergy(p, r.labels);
  if (p.labels == 1 || p.nodes == 0) return r;

  const int moves = std::max(1, options.maxCycles) * p.labels;
  int done = 0;
  for (int cycle = 0; cycle < std::max(1, options.maxCycles); ++cycle) {
    bool improved = false;
    for (int alpha = 0; alpha < p.labels; ++alpha) {
      progress.checkCancelled();
      Graph g(p.nodes, int(p.edges.size()));
      g.add_node(p.nodes);
      double constant = 0;
      for (int i = 0; i < p.nodes; ++i) {
        const double* u = p.unary.data() + std::size_t(i) * p.labels;
        addUnary(g, i, u[r.labels[i]], u[alpha], constant);
      }
      for (std::size_t k = 0; k < p.edges.size(); ++k) {
        const auto [i, j] = p.edges[k];
        const int li = r.labels[i], lj = r.labels[j];
        const double A = p.pairwise(int(k), li, lj);
        double B = p.pairwise(int(k), li, alpha);
        const double C = p.pairwise(int(k), alpha, lj);
        const double D = p.pairwise(int(k), alpha, alpha);
        if (B + C < A + D) B = A + D - C;   // truncation: upper-bounds the true energy
        constant += A;
        addUnary(g, i, 0, C - A, constant);
        addUnary(g, j, 0, D - C, constant);
        const double w = B + C - A - D;
        if (w > 0) g.add_edge(i, j, w, 0);
      }
      g.maxflow();
      std::vector<int> proposal = r.labels;
      bool changed = false;
      for (int i = 0; i < p.nodes; ++i)
        if (g.what_segment(i) == Graph::SINK && proposal[i] != alpha) {
          proposal[i] = alpha;
          changed = true;
        }
      if (changed) {
        const double e = mrfEnergy(p, proposal);
        if (e < r.energy - 1e-9 * std::max(1.0, std::abs(r.energy))) {
          r.energy = e;
          r.labels = std::move(proposal);
          ++r.acceptedMoves;
          improved = true;
        }
      }
      progress.report(double(++done) / moves, "alpha-expansion");
    }
    ++r.cycles;
    r.energyAfterCycle.push_back(r.energy);
    if (!improved) break;
  }
  return r;
}

}  // namespace hairdig
