#include "algorithms/capture/WispConnection.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <stdexcept>

namespace hairdig {

std::vector<Vec3f> connectWisp(std::span<const Vec3f> ex, std::span<const Vec3f> target,
                               std::span<const std::uint8_t> fixed, const WispConnectionOptions& o) {
  const int n = static_cast<int>(ex.size());
  if (target.size() != ex.size() || fixed.size() != ex.size())
    throw std::invalid_argument("connectWisp: example, target and fixed differ in size");
  std::vector<Vec3f> out(ex.begin(), ex.end());
  bool anyFixed = false, anyFree = false;
  for (int i = 0; i < n; ++i) {
    if (fixed[static_cast<std::size_t>(i)]) {
      out[static_cast<std::size_t>(i)] = target[static_cast<std::size_t>(i)];
      anyFixed = true;
    } else {
      anyFree = true;
    }
  }
  if (!anyFree) return out;
  if (!anyFixed && o.positionWeight <= 0) return out;
  // Unknown numbering.
  std::vector<int> var(static_cast<std::size_t>(n), -1);
  int nu = 0;
  for (int i = 0; i < n; ++i)
    if (!fixed[static_cast<std::size_t>(i)]) var[static_cast<std::size_t>(i)] = nu++;
  std::vector<Eigen::Triplet<double>> trip;
  std::vector<Eigen::Vector3d> rhs;
  int row = 0;
  auto addRow = [&](std::initializer_list<std::pair<int, double>> terms, Eigen::Vector3d b) {
    bool any = false;
    for (auto [i, c] : terms) {
      const int v = var[static_cast<std::size_t>(i)];
      if (v >= 0) {
        trip.emplace_back(row, v, c);
        any = true;
      } else {
        b -= c * out[static_cast<std::size_t>(i)].cast<double>();
      }
    }
    if (!any) return;
    rhs.push_back(b);
    ++row;
  };
  for (int i = 0; i + 1 < n; ++i)
    if (var[static_cast<std::size_t>(i)] >= 0 && var[static_cast<std::size_t>(i + 1)] >= 0)
      addRow({{i, 1.0}, {i + 1, -1.0}}, (ex[static_cast<std::size_t>(i)] - ex[static_cast<std::size_t>(i + 1)]).cast<double>());
  const double sa = std::sqrt(std::max(0.f, o.alpha));
  for (int i = 1; i + 1 < n; ++i)
    if (var[static_cast<std::size_t>(i)] >= 0) addRow({{i - 1, sa}, {i, -2 * sa}, {i + 1, sa}}, Eigen::Vector3d::Zero());
  if (o.positionWeight > 0) {
    const double sb = std::sqrt(double(o.positionWeight));
    for (int i = 0; i < n; ++i)
      if (var[static_cast<std::size_t>(i)] >= 0) addRow({{i, sb}}, sb * ex[static_cast<std::size_t>(i)].cast<double>());
  }
  // Free samples not tied to any fixed one by a smoothness term (a whole free strand without the
  // positional term) were handled above; a free run at an end is tied through its neighbour.
  Eigen::SparseMatrix<double> A(row, nu);
  A.setFromTriplets(trip.begin(), trip.end());
  const Eigen::SparseMatrix<double> AtA = Eigen::SparseMatrix<double>(A.transpose()) * A;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(AtA);
  if (solver.info() != Eigen::Success) return out;
  for (int k = 0; k < 3; ++k) {
    Eigen::VectorXd b(row);
    for (int r = 0; r < row; ++r) b[r] = rhs[static_cast<std::size_t>(r)][k];
    const Eigen::VectorXd x = solver.solve(A.transpose() * b);
    if (solver.info() != Eigen::Success) return out;
    for (int i = 0; i < n; ++i)
      if (var[static_cast<std::size_t>(i)] >= 0) out[static_cast<std::size_t>(i)][k] = static_cast<float>(x[var[static_cast<std::size_t>(i)]]);
  }
  return out;
}

}  // namespace hairdig
