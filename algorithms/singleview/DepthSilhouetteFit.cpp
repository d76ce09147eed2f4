#include "algorithms/singleview/DepthSilhouetteFit.h"

#include "algorithms/singleview/HairMask.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <functional>

namespace hairdig {

namespace {

float smoothstep01(float t) {
  t = std::clamp(t, 0.f, 1.f);
  return t * t * (3 - 2 * t);
}

struct Candidate {
  bool valid = false;
  double meanMove = 0;
  std::vector<int> pixels;        // uncovered pixels its target segments reach (sorted, unique)
  std::vector<Vec3f> moved;       // the re-routed strand
};

}  // namespace

Hairstyle fitDepthToSilhouette(const Hairstyle& hair, const Photo& maskIn, const Camera& camera, const HeadModel& head,
                               const HeadDepthMap& headDepth, const DepthSilhouetteFitOptions& o,
                               DepthSilhouetteFitStats* stats) {
  const Photo mask = normalizeHairMask(maskIn, camera.width, camera.height);
  DepthSilhouetteFitStats st;
  const int W = camera.width, H = camera.height;
  if (hair.empty() || headDepth.width != W || headDepth.height != H) {
    if (stats) *stats = st;
    return hair;
  }
  const auto& P = hair.points();
  const std::size_t nStrands = hair.strandCount();

  // Per point: pixel, camera depth, hidden flag.
  struct PointInfo {
    int x = -1, y = -1;   // -1 = outside the image
    float z = 0;          // camera depth (mm), 0 = behind the camera
    bool hidden = false;
  };
  std::vector<PointInfo> info(hair.pointCount());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, hair.pointCount()), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i < r.end(); ++i) {
      Eigen::Vector2d px;
      double z = 0;
      if (!camera.project(P[i].cast<double>(), px, &z) || z <= 0) continue;
      info[i].z = float(z);
      const int x = int(std::lround(px.x())), y = int(std::lround(px.y()));
      if (x < 0 || y < 0 || x >= W || y >= H) continue;
      info[i] = {x, y, float(z), headDepth.occluded(camera, P[i], o.occlusionMarginMm)};
    }
  });

  // The visible projection and the uncovered mask pixels.
  cv::Mat visible(H, W, CV_8UC1, cv::Scalar(0));
  for (std::size_t s = 0; s < nStrands; ++s)
    for (std::size_t i = hair.strandBegin(s) + 1; i < hair.strandEnd(s); ++i) {
      const PointInfo &a = info[i - 1], &b = info[i];
      if (a.x < 0 || b.x < 0 || a.hidden || b.hidden) continue;
      cv::line(visible, cv::Point(a.x, a.y), cv::Point(b.x, b.y), cv::Scalar(255), std::max(1, o.lineWidthPx));
    }
  if (o.coverDilatePx > 0)
    cv::dilate(visible, visible,
               cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * o.coverDilatePx + 1, 2 * o.coverDilatePx + 1)));
  std::vector<std::uint8_t> uncovered(std::size_t(W) * H, 0);
  for (int y = 0; y < H; ++y) {
    const std::uint8_t* v = visible.ptr<std::uint8_t>(y);
    for (int x = 0; x < W; ++x)
      if (mask.row(y)[x] && !v[x]) uncovered[std::size_t(y) * W + x] = 1, ++st.uncoveredPixels;
  }
  if (st.uncoveredPixels == 0) {
    if (stats) *stats = st;
    return hair;
  }

  const std::function<float(const Vec3f&)> sdf = headDistanceFunction(head);
  const Eigen::Vector3d C = camera.center();
  const int rad = std::max(0, o.lineWidthPx / 2);

  std::vector<Candidate> cand(nStrands);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nStrands), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t s = r.begin(); s < r.end(); ++s) {
      const std::size_t b = hair.strandBegin(s), e = hair.strandEnd(s);
      if (e - b < 2) continue;
      // Required forward move of every hidden point; targets are hidden points on uncovered pixels.
      std::vector<float> req(e - b, 0.f);
      std::vector<std::uint8_t> target(e - b, 0);
      std::size_t first = e - b, targets = 0;
      double sum = 0;
      float worst = 0;
      for (std::size_t i = b; i < e; ++i) {
        const PointInfo& q = info[i];
        if (q.x < 0 || !q.hidden) continue;
        const float front = headDepth.at(q.x, q.y);
        req[i - b] = std::max(0.f, q.z - (front - o.clearanceMm));
        if (!uncovered[std::size_t(q.y) * W + q.x]) continue;
        target[i - b] = 1;
        first = std::min(first, i - b);
        ++targets;
        sum += req[i - b];
        worst = std::max(worst, req[i - b]);
      }
      if (!targets || worst > o.maxMoveMm) continue;
      Candidate& c = cand[s];
      c.meanMove = sum / double(targets);
      // The move per point (see the header), applied along the view rays.
      std::vector<float> arc(e - b, 0.f);
      for (std::size_t i = b + 1; i < e; ++i) arc[i - b] = arc[i - b - 1] + (P[i] - P[i - 1]).norm();
      std::vector<float> move(e - b, 0.f);
      const float d0 = req[first];
      for (std::size_t k = 0; k < first; ++k)
        move[k] = o.rampMm > 0 ? d0 * smoothstep01((arc[k] - (arc[first] - o.rampMm)) / o.rampMm) : 0.f;
      float run = 0;
      for (std::size_t k = first; k < e - b; ++k) {
        if (info[b + k].hidden) run = std::max(run, req[k]);
        move[k] = run;
      }
      c.moved.assign(P.begin() + std::ptrdiff_t(b), P.begin() + std::ptrdiff_t(e));
      bool ok = true;
      for (std::size_t k = 0; k < e - b && ok; ++k) {
        if (move[k] <= 0) continue;
        const PointInfo& q = info[b + k];
        if (q.z <= 0 || q.z - move[k] < 1.f) {
          ok = false;
          break;
        }
        const Eigen::Vector3d p = P[b + k].cast<double>();
        const Vec3f m = (C + (p - C) * (double(q.z - move[k]) / double(q.z))).cast<float>();
        if (sdf(m) < -o.clearanceMm && sdf(P[b + k]) >= 0) ok = false;
        c.moved[k] = m;
      }
      if (!ok) {
        c.moved.clear();
        continue;
      }
      // Uncovered pixels of the target segments.
      auto mark = [&](double fx, double fy) {
        const int x0 = int(std::lround(fx)), y0 = int(std::lround(fy));
        for (int dy = -rad; dy <= rad; ++dy)
          for (int dx = -rad; dx <= rad; ++dx) {
            const int x = x0 + dx, y = y0 + dy;
            if (x < 0 || y < 0 || x >= W || y >= H) continue;
            const int idx = y * W + x;
            if (uncovered[std::size_t(idx)]) c.pixels.push_back(idx);
          }
      };
      for (std::size_t k = 0; k < e - b; ++k) {
        if (!target[k]) continue;
        const PointInfo& q = info[b + k];
        mark(q.x, q.y);
        if (k + 1 < e - b && target[k + 1]) {
          const PointInfo& n = info[b + k + 1];
          const int steps = std::max(std::abs(n.x - q.x), std::abs(n.y - q.y));
          for (int t = 1; t < steps; ++t)
            mark(q.x + (n.x - q.x) * double(t) / steps, q.y + (n.y - q.y) * double(t) / steps);
        }
      }
      std::sort(c.pixels.begin(), c.pixels.end());
      c.pixels.erase(std::unique(c.pixels.begin(), c.pixels.end()), c.pixels.end());
      c.valid = !c.pixels.empty();
    }
  });

  std::vector<std::size_t> order;
  for (std::size_t s = 0; s < nStrands; ++s)
    if (cand[s].valid) order.push_back(s);
  st.candidates = order.size();
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return cand[a].meanMove < cand[b].meanMove; });
  Hairstyle out = hair;
  std::vector<Vec3f>& Q = out.points();
  double moveSum = 0;
  std::size_t moveN = 0;
  for (std::size_t s : order) {
    const Candidate& c = cand[s];
    int gain = 0;
    for (int idx : c.pixels) gain += uncovered[std::size_t(idx)];
    if (gain < o.minGainPx) continue;
    for (int idx : c.pixels) uncovered[std::size_t(idx)] = 0;
    st.coveredPixels += std::size_t(gain);
    ++st.strandsMoved;
    const std::size_t b = hair.strandBegin(s);
    for (std::size_t k = 0; k < c.moved.size(); ++k) {
      const float d = (c.moved[k] - P[b + k]).norm();
      if (d > 0.1f) moveSum += d, ++moveN;
      Q[b + k] = c.moved[k];
    }
  }
  st.meanMoveMm = moveN ? float(moveSum / double(moveN)) : 0.f;
  if (stats) *stats = st;
  return out;
}

}  // namespace hairdig
