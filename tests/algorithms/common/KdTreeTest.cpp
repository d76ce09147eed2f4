#include "algorithms/common/KdTree.h"
#include "algorithms/common/Random.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

using namespace hairdig;
using Eigen::Vector3f;

namespace {

std::vector<Vector3f> randomPoints(std::size_t n, std::uint64_t seed, float extent = 100.f) {
  Rng rng = itemRng(seed, 0);
  std::vector<Vector3f> pts(n);
  for (auto& p : pts) p = Vector3f(uniform(rng, -extent, extent), uniform(rng, -extent, extent), uniform(rng, -extent, extent));
  return pts;
}

// Same float arithmetic as FLANN's L2_3D (dx*dx + dy*dy + dz*dz in float).
float sq(const Vector3f& a, const Vector3f& b) {
  float r = 0, d = a.x() - b.x();
  r += d * d;
  d = a.y() - b.y();
  r += d * d;
  d = a.z() - b.z();
  r += d * d;
  return r;
}

std::vector<std::pair<float, int>> bruteSorted(const std::vector<Vector3f>& pts, const Vector3f& q) {
  std::vector<std::pair<float, int>> all;
  for (std::size_t i = 0; i < pts.size(); ++i) all.emplace_back(sq(pts[i], q), int(i));
  std::sort(all.begin(), all.end());
  return all;
}

}  // namespace

TEST(KdTree3, NearestMatchesBruteForce) {
  const auto pts = randomPoints(3000, 1);
  const auto queries = randomPoints(500, 2, 120.f);
  KdTree3 tree(pts);
  ASSERT_EQ(tree.size(), pts.size());
  for (const auto& q : queries) {
    const auto ref = bruteSorted(pts, q);
    float d = -1;
    const int i = tree.nearest(q, &d);
    EXPECT_EQ(i, ref[0].second);
    EXPECT_FLOAT_EQ(d, std::sqrt(ref[0].first));   // mm, not squared
  }
}

TEST(KdTree3, KnnMatchesBruteForceSortedByDistance) {
  const auto pts = randomPoints(2000, 3);
  const auto queries = randomPoints(200, 4);
  KdTree3 tree(pts);
  std::vector<int> idx;
  std::vector<float> dist;
  for (const auto& q : queries) {
    const auto ref = bruteSorted(pts, q);
    tree.knn(q, 12, idx, dist);
    ASSERT_EQ(idx.size(), 12u);
    for (int j = 0; j < 12; ++j) {
      EXPECT_EQ(idx[j], ref[j].second);
      EXPECT_FLOAT_EQ(dist[j], std::sqrt(ref[j].first));
    }
  }
  // More neighbours asked than points exist: all of them.
  KdTree3 small(std::vector<Vector3f>{Vector3f(0, 0, 0), Vector3f(1, 0, 0), Vector3f(0, 3, 0)});
  small.knn(Vector3f(0, 0.1f, 0), 10, idx, dist);
  ASSERT_EQ(idx, (std::vector<int>{0, 1, 2}));
  EXPECT_NEAR(dist[2], 2.9f, 1e-6f);
}

TEST(KdTree3, RadiusMatchesBruteForceInclusive) {
  const auto pts = randomPoints(4000, 5);
  const auto queries = randomPoints(300, 6);
  KdTree3 tree(pts);
  std::vector<int> idx;
  std::vector<float> dist;
  std::size_t total = 0;
  for (const auto& q : queries) {
    const float r = 15.f;
    std::vector<int> ref;
    for (const auto& [d, i] : bruteSorted(pts, q))
      if (d <= r * r) ref.push_back(i);
    tree.radius(q, r, idx, &dist);
    EXPECT_EQ(idx, ref);
    ASSERT_EQ(dist.size(), idx.size());
    for (std::size_t j = 0; j < idx.size(); ++j) {
      EXPECT_LE(dist[j], r);
      if (j) {
        EXPECT_LE(dist[j - 1], dist[j]);
      }
    }
    total += ref.size();
  }
  EXPECT_GT(total, 300u);   // the test exercised non-trivial neighbourhoods
  // A point exactly at distance r is included.
  KdTree3 line(std::vector<Vector3f>{Vector3f(0, 0, 0), Vector3f(2, 0, 0), Vector3f(2.5f, 0, 0)});
  line.radius(Vector3f(0, 0, 0), 2.f, idx);
  EXPECT_EQ(idx, (std::vector<int>{0, 1}));
}

TEST(KdTree3, ExactTiesPreferSmallerIndex) {
  std::vector<Vector3f> pts(50, Vector3f(1, 2, 3));
  pts.push_back(Vector3f(0, 0, 0));
  KdTree3 tree(pts);
  EXPECT_EQ(tree.nearest(Vector3f(1, 2, 3.5f)), 0);
  std::vector<int> idx;
  std::vector<float> dist;
  tree.knn(Vector3f(1, 2, 3), 3, idx, dist);
  EXPECT_EQ(idx, (std::vector<int>{0, 1, 2}));
}

TEST(KdTree3, VisitRadiusShrinksAndStops) {
  const auto pts = randomPoints(3000, 7);
  KdTree3 tree(pts);
  const Vector3f q(1, 2, 3);
  // Full walk visits exactly the radius set.
  std::vector<int> visited, ref;
  tree.visitRadius(q, 20.f, [&](int i, float d2) {
    EXPECT_LE(d2, 400.f);
    visited.push_back(i);
    return 400.f;
  });
  tree.radius(q, 20.f, ref);
  std::sort(visited.begin(), visited.end());
  std::sort(ref.begin(), ref.end());
  EXPECT_EQ(visited, ref);
  // Shrinking to the best found so far ends at the nearest point.
  float best = 400.f;
  int bestIdx = -1;
  tree.visitRadius(q, 20.f, [&](int i, float d2) {
    if (d2 < best) best = d2, bestIdx = i;
    return best;
  });
  EXPECT_EQ(bestIdx, tree.nearest(q));
  // Stopping after the first hit calls the visitor once.
  int calls = 0;
  tree.visitRadius(q, 20.f, [&](int, float) {
    ++calls;
    return -1.f;
  });
  EXPECT_EQ(calls, 1);
}

TEST(KdTree3, EmptyTree) {
  KdTree3 tree(std::vector<Vector3f>{});
  float d = 0;
  EXPECT_EQ(tree.nearest(Vector3f::Zero(), &d), -1);
  EXPECT_TRUE(std::isinf(d));
  std::vector<int> idx{1};
  std::vector<float> dist{1};
  tree.knn(Vector3f::Zero(), 3, idx, dist);
  EXPECT_TRUE(idx.empty());
  tree.radius(Vector3f::Zero(), 5, idx);
  EXPECT_TRUE(idx.empty());
  std::vector<Vector3f> qs(3, Vector3f::Zero());
  tree.nearestBatch(qs, idx);
  EXPECT_EQ(idx, (std::vector<int>{-1, -1, -1}));
}

TEST(KdTree3, RejectsNonFinitePoints) {
  std::vector<Vector3f> pts{Vector3f(0, 0, 0), Vector3f(NAN, 0, 0)};
  EXPECT_THROW(KdTree3{pts}, std::invalid_argument);
}

TEST(KdTree3, BatchEqualsSingleQueriesForAnyThreadCount) {
  const auto pts = randomPoints(5000, 8);
  const auto queries = randomPoints(4000, 9);
  KdTree3 tree(pts);
  std::vector<int> n1, k1;
  std::vector<float> nd1, kd1;
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    tree.nearestBatch(queries, n1, &nd1);
    tree.knnBatch(queries, 5, k1, kd1);
  }
  std::vector<int> n2, k2;
  std::vector<float> nd2, kd2;
  tree.nearestBatch(queries, n2, &nd2);
  tree.knnBatch(queries, 5, k2, kd2);
  EXPECT_EQ(n1, n2);
  EXPECT_EQ(nd1, nd2);
  EXPECT_EQ(k1, k2);
  EXPECT_EQ(kd1, kd2);
  std::vector<int> idx;
  std::vector<float> dist;
  for (std::size_t i = 0; i < queries.size(); i += 97) {
    EXPECT_EQ(n2[i], tree.nearest(queries[i]));
    tree.knn(queries[i], 5, idx, dist);
    for (int j = 0; j < 5; ++j) EXPECT_EQ(k2[i * 5 + j], idx[j]);
  }
}

TEST(KdTree3, ConcurrentConstQueriesAgree) {
  const auto pts = randomPoints(20000, 10);
  const auto queries = randomPoints(20000, 11);
  KdTree3 tree(pts);
  std::vector<int> serial(queries.size());
  for (std::size_t i = 0; i < queries.size(); ++i) serial[i] = tree.nearest(queries[i]);
  // Four raw threads hammer the same tree with knn + radius + nearest at once.
  std::atomic<int> mismatches{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      std::vector<int> idx;
      std::vector<float> dist;
      for (std::size_t i = t; i < queries.size(); i += 2) {
        if (tree.nearest(queries[i]) != serial[i]) ++mismatches;
        tree.knn(queries[i], 3, idx, dist);
        if (idx.empty() || idx[0] != serial[i]) ++mismatches;
        tree.radius(queries[i], 5.f, idx);
        if (!idx.empty() && idx[0] != serial[i]) ++mismatches;
      }
    });
  for (auto& th : threads) th.join();
  EXPECT_EQ(mismatches.load(), 0);
}

TEST(KdTree3, LeafSizeDoesNotChangeAnswers) {
  const auto pts = randomPoints(3000, 12);
  const auto queries = randomPoints(300, 13);
  const KdTree3 ref(pts, 16);
  std::vector<int> a, b;
  std::vector<float> da, db;
  for (int leaf : {1, 4, 32, 200}) {
    const KdTree3 tree(pts, leaf);
    for (const auto& q : queries) {
      EXPECT_EQ(tree.nearest(q), ref.nearest(q));
      tree.knn(q, 7, a, da);
      ref.knn(q, 7, b, db);
      EXPECT_EQ(a, b);
      tree.radius(q, 12.f, a);
      ref.radius(q, 12.f, b);
      EXPECT_EQ(a, b);
    }
  }
}
