// KdTree3: exact nearest-neighbour, k-nearest and radius queries over a fixed set of 3-D points
// (mm), backed by FLANN's single KD-tree (KDTreeSingleIndex, exact search, L2 in 3-D). FLANN stays
// behind the .cpp (pimpl).
//
// Distances returned by every query are Euclidean distances in mm (NOT squared), except for
// visitRadius, whose callback works on squared distances for speed (documented there).
// Query results are sorted by (distance, index), so equal inputs give equal outputs.
//
// Thread safety: the index is built once in the constructor and never mutated; FLANN's
// KDTreeSingleIndex::findNeighbors is const and keeps its search state on the caller's stack, so
// all const queries may run concurrently from any number of threads. The batch queries run in
// parallel with oneTBB; each query is independent, so their output does not depend on the
// thread count.
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <functional>
#include <memory>
#include <span>
#include <vector>

namespace hairdig {

class KdTree3 {
 public:
  // Copies the points; indices returned by queries are positions in this vector. leafSize: points
  // per leaf (small favours nearest queries, ~32 favours radius queries of tens of neighbours).
  // Throws std::invalid_argument for non-finite points.
  explicit KdTree3(std::vector<Eigen::Vector3f> points, int leafSize = 16);
  explicit KdTree3(std::span<const Eigen::Vector3f> points, int leafSize = 16);
  ~KdTree3();
  KdTree3(KdTree3&&) noexcept;
  KdTree3& operator=(KdTree3&&) noexcept;
  KdTree3(const KdTree3&) = delete;
  KdTree3& operator=(const KdTree3&) = delete;

  std::size_t size() const;
  bool empty() const { return size() == 0; }
  const std::vector<Eigen::Vector3f>& points() const;
  const Eigen::Vector3f& point(int i) const { return points()[static_cast<std::size_t>(i)]; }

  // Index of the nearest point (smallest index among exact ties), or -1 for an empty tree;
  // *dist receives its distance in mm (infinity for an empty tree).
  int nearest(const Eigen::Vector3f& q, float* dist = nullptr) const;
  // The min(k, size()) nearest points, closest first; dist in mm.
  void knn(const Eigen::Vector3f& q, int k, std::vector<int>& idx, std::vector<float>& dist) const;
  // All points with distance <= r (mm), closest first; *dist in mm when given.
  void radius(const Eigen::Vector3f& q, float r, std::vector<int>& idx, std::vector<float>* dist = nullptr) const;

  // Low-level radius walk without allocation: visit(index, squaredDistance) is called for every
  // point whose squared distance is <= the current squared radius (start: r*r), in tree order
  // (not sorted). visit returns the new squared radius, which may only shrink; returning a
  // negative value stops the walk. Used by metrics that only need "is there a match within r".
  using Visitor = std::function<float(int index, float squaredDistance)>;
  void visitRadius(const Eigen::Vector3f& q, float r, const Visitor& visit) const;

  // Batch queries, parallel (oneTBB) and deterministic.
  // nearestBatch: idx[i] / dist[i] (mm) of the nearest point to queries[i] (-1 / inf when empty).
  void nearestBatch(std::span<const Eigen::Vector3f> queries, std::vector<int>& idx,
                    std::vector<float>* dist = nullptr) const;
  // knnBatch: row-major queries.size() x k arrays; missing neighbours (size() < k) are -1 / inf.
  void knnBatch(std::span<const Eigen::Vector3f> queries, int k, std::vector<int>& idx,
                std::vector<float>& dist) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hairdig
