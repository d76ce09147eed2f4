#include "algorithms/common/KdTree.h"

#include <flann/flann.hpp>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace hairdig {

namespace {

using Distance = flann::L2_3D<float>;
using Index = flann::KDTreeSingleIndex<Distance>;

constexpr float kInf = std::numeric_limits<float>::infinity();

// k best (squared distance, index) pairs, kept sorted; ties broken by the smaller index so the
// answer does not depend on the tree's visiting order.
class KnnResult final : public flann::ResultSet<float> {
 public:
  explicit KnnResult(std::size_t k) : k_(k) { best_.reserve(k); }
  bool full() const override { return best_.size() == k_; }
  float worstDist() const override {
    // FLANN tests "dist < worstDist()"; returning the next float up keeps exact ties with the
    // current worst reachable so that the smaller index can win.
    return full() ? std::nextafter(best_.back().first, kInf) : std::numeric_limits<float>::max();
  }
  void addPoint(float d, std::size_t index) override {
    const std::pair<float, int> item(d, static_cast<int>(index));
    if (full() && !(item < best_.back())) return;
    auto pos = std::upper_bound(best_.begin(), best_.end(), item);
    if (full()) best_.pop_back();
    best_.insert(pos, item);
  }
  const std::vector<std::pair<float, int>>& items() const { return best_; }

 private:
  std::size_t k_;
  std::vector<std::pair<float, int>> best_;
};

// Nearest point only (k = 1 without vector bookkeeping).
class NearestResult final : public flann::ResultSet<float> {
 public:
  bool full() const override { return index_ >= 0; }
  float worstDist() const override {
    return index_ >= 0 ? std::nextafter(best_, kInf) : std::numeric_limits<float>::max();
  }
  void addPoint(float d, std::size_t index) override {
    const int i = static_cast<int>(index);
    if (index_ < 0 || d < best_ || (d == best_ && i < index_)) {
      best_ = d;
      index_ = i;
    }
  }
  int index() const { return index_; }
  float squared() const { return best_; }

 private:
  float best_ = kInf;
  int index_ = -1;
};

// Every point with squared distance <= r2.
class RadiusResult final : public flann::ResultSet<float> {
 public:
  RadiusResult(float r2, std::vector<std::pair<float, int>>& out) : r2_(r2), limit_(std::nextafter(r2, kInf)), out_(out) {}
  bool full() const override { return true; }
  float worstDist() const override { return limit_; }
  void addPoint(float d, std::size_t index) override {
    if (d <= r2_) out_.emplace_back(d, static_cast<int>(index));
  }

 private:
  float r2_, limit_;
  std::vector<std::pair<float, int>>& out_;
};

// Radius walk with a shrinking radius chosen by the caller.
class VisitResult final : public flann::ResultSet<float> {
 public:
  VisitResult(float r2, const KdTree3::Visitor& v) : r2_(r2), visit_(v) {}
  bool full() const override { return true; }
  float worstDist() const override { return r2_ < 0 ? -1.f : std::nextafter(r2_, kInf); }
  void addPoint(float d, std::size_t index) override {
    if (r2_ < 0 || d > r2_) return;
    const float next = visit_(static_cast<int>(index), d);
    r2_ = std::min(r2_, next);
  }

 private:
  float r2_;
  const KdTree3::Visitor& visit_;
};

}  // namespace

struct KdTree3::Impl {
  std::vector<Eigen::Vector3f> points;
  std::unique_ptr<Index> index;
  flann::SearchParams params;

  Impl(std::vector<Eigen::Vector3f> pts, int leafSize) : points(std::move(pts)) {
    if (points.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
      throw std::length_error("KdTree3: too many points");
    for (const auto& p : points)
      if (!p.allFinite()) throw std::invalid_argument("KdTree3: non-finite point");
    params.checks = flann::FLANN_CHECKS_UNLIMITED;
    params.eps = 0.f;
    params.sorted = true;
    params.cores = 1;
    if (!points.empty()) {
      static_assert(sizeof(Eigen::Vector3f) == 3 * sizeof(float), "Vector3f must be packed");
      flann::Matrix<float> data(const_cast<float*>(points.front().data()), points.size(), 3);
      index = std::make_unique<Index>(data, flann::KDTreeSingleIndexParams(std::max(leafSize, 1), true));
      index->buildIndex();
    }
  }

  void search(flann::ResultSet<float>& rs, const Eigen::Vector3f& q) const {
    index->findNeighbors(rs, q.data(), params);
  }
};

KdTree3::KdTree3(std::vector<Eigen::Vector3f> points, int leafSize)
    : impl_(std::make_unique<Impl>(std::move(points), leafSize)) {}
KdTree3::KdTree3(std::span<const Eigen::Vector3f> points, int leafSize)
    : impl_(std::make_unique<Impl>(std::vector<Eigen::Vector3f>(points.begin(), points.end()), leafSize)) {}
KdTree3::~KdTree3() = default;
KdTree3::KdTree3(KdTree3&&) noexcept = default;
KdTree3& KdTree3::operator=(KdTree3&&) noexcept = default;

std::size_t KdTree3::size() const { return impl_->points.size(); }
const std::vector<Eigen::Vector3f>& KdTree3::points() const { return impl_->points; }

int KdTree3::nearest(const Eigen::Vector3f& q, float* dist) const {
  if (!impl_->index) {
    if (dist) *dist = kInf;
    return -1;
  }
  NearestResult rs;
  impl_->search(rs, q);
  if (dist) *dist = std::sqrt(rs.squared());
  return rs.index();
}

void KdTree3::knn(const Eigen::Vector3f& q, int k, std::vector<int>& idx, std::vector<float>& dist) const {
  idx.clear();
  dist.clear();
  if (!impl_->index || k <= 0) return;
  KnnResult rs(std::min<std::size_t>(static_cast<std::size_t>(k), size()));
  impl_->search(rs, q);
  for (const auto& [d, i] : rs.items()) {
    idx.push_back(i);
    dist.push_back(std::sqrt(d));
  }
}

void KdTree3::radius(const Eigen::Vector3f& q, float r, std::vector<int>& idx, std::vector<float>* dist) const {
  idx.clear();
  if (dist) dist->clear();
  if (!impl_->index || !(r >= 0)) return;
  std::vector<std::pair<float, int>> found;
  RadiusResult rs(r * r, found);
  impl_->search(rs, q);
  std::sort(found.begin(), found.end());
  idx.reserve(found.size());
  for (const auto& [d, i] : found) idx.push_back(i);
  if (dist) {
    dist->reserve(found.size());
    for (const auto& [d, i] : found) dist->push_back(std::sqrt(d));
  }
}

void KdTree3::visitRadius(const Eigen::Vector3f& q, float r, const Visitor& visit) const {
  if (!impl_->index || !(r >= 0)) return;
  VisitResult rs(r * r, visit);
  impl_->search(rs, q);
}

void KdTree3::nearestBatch(std::span<const Eigen::Vector3f> queries, std::vector<int>& idx,
                           std::vector<float>* dist) const {
  idx.assign(queries.size(), -1);
  if (dist) dist->assign(queries.size(), kInf);
  if (!impl_->index) return;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, queries.size(), 256), [&](const auto& range) {
    for (std::size_t i = range.begin(); i != range.end(); ++i) {
      NearestResult rs;
      impl_->search(rs, queries[i]);
      idx[i] = rs.index();
      if (dist) (*dist)[i] = std::sqrt(rs.squared());
    }
  });
}

void KdTree3::knnBatch(std::span<const Eigen::Vector3f> queries, int k, std::vector<int>& idx,
                       std::vector<float>& dist) const {
  const std::size_t kk = k > 0 ? static_cast<std::size_t>(k) : 0;
  idx.assign(queries.size() * kk, -1);
  dist.assign(queries.size() * kk, kInf);
  if (!impl_->index || kk == 0) return;
  const std::size_t cap = std::min(kk, size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, queries.size(), 128), [&](const auto& range) {
    for (std::size_t i = range.begin(); i != range.end(); ++i) {
      KnnResult local(cap);
      impl_->search(local, queries[i]);
      const auto& items = local.items();
      for (std::size_t j = 0; j < items.size(); ++j) {
        idx[i * kk + j] = items[j].second;
        dist[i * kk + j] = std::sqrt(items[j].first);
      }
    }
  });
}

}  // namespace hairdig
