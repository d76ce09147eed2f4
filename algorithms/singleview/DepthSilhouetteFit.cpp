#include "algorithms/singleview/DepthSilhouetteFit.h"

#include "algorithms/singleview/HairMask.h"
#include "algorithms/common/Smoothstep.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>

namespace hairdig {

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Candidate {
  bool valid = false;
  double meanMove = 0;
  std::vector<int> pixels;        // uncovered pixels its target segments reach (sorted, unique)
  std::vector<Vec3f> moved;       // the re-routed strand
};

// Per point: pixel, camera depth, hidden flag.
struct PointInfo {
  int x = -1, y = -1;   // -1 = outside the image
  float z = 0;          // camera depth (mm), 0 = behind the camera
  bool hidden = false;
};

std::vector<PointInfo> projectPoints(const Hairstyle& hair, const Camera& camera, const HeadDepthMap& headDepth,
                                     const DepthSilhouetteFitOptions& o) {
  const auto& P = hair.points();
  const int W = camera.width, H = camera.height;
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
  return info;
}

// The mask pixels the visible projection (segments of lineWidthPx, dilated by coverDilatePx)
// misses; count receives their number.
std::vector<std::uint8_t> uncoveredPixels(const Hairstyle& hair, const std::vector<PointInfo>& info, const Photo& mask,
                                          int W, int H, const DepthSilhouetteFitOptions& o, std::size_t& count) {
  cv::Mat visible(H, W, CV_8UC1, cv::Scalar(0));
  for (std::size_t s = 0; s < hair.strandCount(); ++s)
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
      if (mask.row(y)[x] && !v[x]) uncovered[std::size_t(y) * W + x] = 1, ++count;
  }
  return uncovered;
}

// The re-routing candidate of every strand (see the header): its required forward moves, the
// orientation check of its target segments, the two move profiles, the uncovered pixels it reaches.
struct CandidateBuilder {
  const Hairstyle& hair;
  const Camera& camera;
  const Photo& mask;
  const HeadDepthMap& headDepth;
  const DepthSilhouetteFitOptions& o;
  const std::vector<PointInfo>& info;
  const std::vector<std::uint8_t>& uncovered;
  const OrientationMap* orientation;
  std::function<float(const Vec3f&)> sdf;
  Eigen::Vector3d C;
  int W, H, rad;

  // One strand's points b..e: the required forward move of every hidden point and the targets
  // (hidden points on uncovered pixels).
  struct Needs {
    std::vector<float> req;
    std::vector<std::uint8_t> target;
    std::size_t first = 0, last = 0, targets = 0;
    double sum = 0;
    float worst = 0;
  };

  Needs needs(std::size_t b, std::size_t e) const {
    Needs n;
    n.req.assign(e - b, 0.f);
    n.target.assign(e - b, 0);
    n.first = e - b;
    for (std::size_t i = b; i < e; ++i) {
      const PointInfo& q = info[i];
      if (q.x < 0 || !q.hidden) continue;
      const float front = headDepth.at(q.x, q.y);
      n.req[i - b] = std::max(0.f, q.z - (front - o.clearanceMm));
      if (!uncovered[std::size_t(q.y) * W + q.x]) continue;
      n.target[i - b] = 1;
      n.first = std::min(n.first, i - b);
      n.last = i - b;
      ++n.targets;
      n.sum += n.req[i - b];
      n.worst = std::max(n.worst, n.req[i - b]);
    }
    return n;
  }

  // The photo's orientation where the strand would show (its projection does not change): true
  // when the confidence-weighted mean angle between the target segments and the map exceeds
  // maxOrientationErrorDeg.
  bool runsAcrossOrientation(std::size_t b, std::size_t e, const std::vector<std::uint8_t>& target) const {
    const auto& P = hair.points();
    double err = 0, wsum = 0;
    for (std::size_t k = 0; k + 1 < e - b; ++k) {
      if (!target[k] || !target[k + 1]) continue;
      Eigen::Vector2d pa, pb;
      if (!camera.project(P[b + k].cast<double>(), pa) || !camera.project(P[b + k + 1].cast<double>(), pb)) continue;
      const Eigen::Vector2d d = pb - pa, m = 0.5 * (pa + pb);
      const double len = d.norm();
      const int mx = int(std::lround(m.x())), my = int(std::lround(m.y()));
      if (len < 1e-6 || mx < 0 || my < 0 || mx >= W || my >= H) continue;
      const std::size_t idx = orientation->index(mx, my);
      const double w = double(orientation->confidence[idx]) * len;
      if (!(w > 0)) continue;
      err += w * orientationAngleDifference(float(std::atan2(d.y(), d.x())), orientation->angle[idx]);
      wsum += w;
    }
    return wsum > 0 && err / wsum > double(o.maxOrientationErrorDeg) * kPi / 180.0;
  }

  // Re-routes the strand by `move` into `moved`; false when a point would end behind the camera or
  // inside the head, or (strict) the root would leave the scalp or a hidden point before the last
  // target would be brought forward outside the mask (the cut would end the strand there). The
  // depth map does not reach beyond the image: a point there after the first target that the move
  // takes into the body goes further forward (steps of clearanceMm) until it is clear, and so do
  // the points after it.
  bool reroute(std::size_t b, std::size_t e, const Needs& n, const std::vector<float>& move, bool strict,
               std::vector<Vec3f>& moved) const {
    const auto& P = hair.points();
    if (strict && move[0] > 0.5f * o.clearanceMm) return false;
    moved.assign(P.begin() + std::ptrdiff_t(b), P.begin() + std::ptrdiff_t(e));
    const float step = std::max(0.5f, o.clearanceMm);
    float carry = 0;
    for (std::size_t k = 0; k < e - b; ++k) {
      float d = std::max(move[k], k >= n.first ? carry : 0.f);
      if (d <= 0) continue;
      const PointInfo& q = info[b + k];
      if (strict && k < n.last && q.hidden && q.x >= 0 && !mask.row(q.y)[q.x]) return false;
      const Eigen::Vector3d p = P[b + k].cast<double>();
      const bool outside = sdf(P[b + k]) >= 0;
      auto at = [&](float dd) { return (C + (p - C) * (double(q.z - dd) / double(q.z))).cast<float>(); };
      if (q.z <= 0 || q.z - d < 1.f) return false;
      Vec3f m = at(d);
      if (outside && q.x < 0 && k >= n.first)
        while (sdf(m) < o.clearanceMm && d <= n.worst + o.maxMoveMm && q.z - d - step >= 1.f) m = at(d += step);
      if (outside && sdf(m) < -o.clearanceMm) return false;
      if (k >= n.first) carry = d;
      moved[k] = m;
    }
    return true;
  }

  // Two move profiles, the first that is valid wins (see the header): A, the hidden points right
  // before the first target (the run back to the last visible point, where the strand passes
  // behind the body's outline) each move as far as they need and before that run the move rises
  // over rampMm to the run's first move; B, the move rises over rampMm to the first target's move.
  // From the first target on both move by the running maximum.
  bool rerouteEitherProfile(std::size_t b, std::size_t e, const Needs& n, std::vector<Vec3f>& moved) const {
    const auto& P = hair.points();
    std::vector<float> arc(e - b, 0.f);
    for (std::size_t i = b + 1; i < e; ++i) arc[i - b] = arc[i - b - 1] + (P[i] - P[i - 1]).norm();
    std::vector<float> tail(e - b, 0.f);
    float run = 0;
    for (std::size_t k = n.first; k < e - b; ++k) {
      if (info[b + k].hidden) run = std::max(run, n.req[k]);
      tail[k] = run;
    }
    auto ramp = [&](std::vector<float>& move, std::size_t end, float d) {
      for (std::size_t k = 0; k < end; ++k)
        move[k] = o.rampMm > 0 ? d * smoothstep01((arc[k] - (arc[end] - o.rampMm)) / o.rampMm) : 0.f;
    };
    std::size_t runStart = n.first;
    while (runStart > 0 && info[b + runStart - 1].hidden) --runStart;
    std::vector<float> move = tail;
    for (std::size_t k = runStart; k < n.first; ++k) move[k] = n.req[k];
    ramp(move, runStart, move[runStart]);
    if (reroute(b, e, n, move, true, moved)) return true;
    move = tail;
    ramp(move, n.first, n.req[n.first]);
    return reroute(b, e, n, move, false, moved);
  }

  // The uncovered pixels (within rad of the line) of the target segments, sorted and unique.
  std::vector<int> targetPixels(std::size_t b, std::size_t e, const std::vector<std::uint8_t>& target) const {
    std::vector<int> pixels;
    auto mark = [&](double fx, double fy) {
      const int x0 = int(std::lround(fx)), y0 = int(std::lround(fy));
      for (int dy = -rad; dy <= rad; ++dy)
        for (int dx = -rad; dx <= rad; ++dx) {
          const int x = x0 + dx, y = y0 + dy;
          if (x < 0 || y < 0 || x >= W || y >= H) continue;
          const int idx = y * W + x;
          if (uncovered[std::size_t(idx)]) pixels.push_back(idx);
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
    std::sort(pixels.begin(), pixels.end());
    pixels.erase(std::unique(pixels.begin(), pixels.end()), pixels.end());
    return pixels;
  }

  // The candidate of strand s; rejected is set when the orientation check refused it.
  Candidate build(std::size_t s, bool& rejected) const {
    Candidate c;
    const std::size_t b = hair.strandBegin(s), e = hair.strandEnd(s);
    if (e - b < 2) return c;
    const Needs n = needs(b, e);
    if (!n.targets || n.worst > o.maxMoveMm) return c;
    if (orientation && o.maxOrientationErrorDeg > 0 && runsAcrossOrientation(b, e, n.target)) {
      rejected = true;
      return c;
    }
    c.meanMove = n.sum / double(n.targets);
    if (!rerouteEitherProfile(b, e, n, c.moved)) {
      c.moved.clear();
      return c;
    }
    c.pixels = targetPixels(b, e, n.target);
    c.valid = !c.pixels.empty();
    return c;
  }
};

// Greedy cover of the uncovered pixels by the candidates in order (least mean move first), each
// accepted strand belonging to the region (8-connected uncovered pixels) where it covers most;
// strands of regions covered less than minRegionCover are dropped. Returns the re-routed style.
Hairstyle applyGreedyCover(const Hairstyle& hair, const std::vector<Candidate>& cand, const std::vector<std::size_t>& order,
                           std::vector<std::uint8_t>& uncovered, int W, int H, const DepthSilhouetteFitOptions& o,
                           DepthSilhouetteFitStats& st) {
  cv::Mat uncoveredImage(H, W, CV_8UC1, cv::Scalar(0)), region;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) uncoveredImage.at<std::uint8_t>(y, x) = uncovered[std::size_t(y) * W + x];
  const int regions = cv::connectedComponents(uncoveredImage, region, 8, CV_32S);
  std::vector<std::size_t> regionSize(std::size_t(regions), 0), regionCovered(std::size_t(regions), 0);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) ++regionSize[std::size_t(region.at<int>(y, x))];
  struct Accepted {
    std::size_t strand;
    int region, gain;
  };
  std::vector<Accepted> accepted;
  std::vector<int> gainPerRegion(std::size_t(regions), 0);
  for (std::size_t s : order) {
    const Candidate& c = cand[s];
    int gain = 0;
    for (int idx : c.pixels) gain += uncovered[std::size_t(idx)];
    if (gain < o.minGainPx) continue;
    std::fill(gainPerRegion.begin(), gainPerRegion.end(), 0);
    for (int idx : c.pixels)
      if (uncovered[std::size_t(idx)]) {
        const int l = region.at<int>(idx / W, idx % W);
        ++gainPerRegion[std::size_t(l)];
        ++regionCovered[std::size_t(l)];
        uncovered[std::size_t(idx)] = 0;
      }
    accepted.push_back({s, int(std::max_element(gainPerRegion.begin(), gainPerRegion.end()) - gainPerRegion.begin()), gain});
  }
  const auto& P = hair.points();
  Hairstyle out = hair;
  std::vector<Vec3f>& Q = out.points();
  double moveSum = 0;
  std::size_t moveN = 0;
  for (const Accepted& a : accepted) {
    const std::size_t l = std::size_t(a.region);
    if (double(regionCovered[l]) < double(o.minRegionCover) * double(regionSize[l])) {
      ++st.strandsInSparseRegions;
      continue;
    }
    const Candidate& c = cand[a.strand];
    st.coveredPixels += std::size_t(a.gain);
    ++st.strandsMoved;
    const std::size_t b = hair.strandBegin(a.strand);
    for (std::size_t k = 0; k < c.moved.size(); ++k) {
      const float d = (c.moved[k] - P[b + k]).norm();
      if (d > 0.1f) moveSum += d, ++moveN;
      Q[b + k] = c.moved[k];
    }
  }
  st.meanMoveMm = moveN ? float(moveSum / double(moveN)) : 0.f;
  return out;
}

}  // namespace

Hairstyle fitDepthToSilhouette(const Hairstyle& hair, const Photo& maskIn, const Camera& camera, const HeadModel& head,
                               const HeadDepthMap& headDepth, const DepthSilhouetteFitOptions& o,
                               DepthSilhouetteFitStats* stats, const OrientationMap* orientation) {
  const Photo mask = normalizeHairMask(maskIn, camera.width, camera.height);
  DepthSilhouetteFitStats st;
  const int W = camera.width, H = camera.height;
  if (hair.empty() || headDepth.width != W || headDepth.height != H) {
    if (stats) *stats = st;
    return hair;
  }
  const std::size_t nStrands = hair.strandCount();
  const std::vector<PointInfo> info = projectPoints(hair, camera, headDepth, o);
  std::vector<std::uint8_t> uncovered = uncoveredPixels(hair, info, mask, W, H, o, st.uncoveredPixels);
  if (st.uncoveredPixels == 0) {
    if (stats) *stats = st;
    return hair;
  }
  if (orientation && (orientation->width != W || orientation->height != H)) orientation = nullptr;
  const CandidateBuilder builder{hair,        camera,      mask, headDepth, o, info, uncovered, orientation,
                                 headDistanceFunction(head), camera.center(), W, H, std::max(0, o.lineWidthPx / 2)};
  std::atomic<std::size_t> rejectedByOrientation{0};
  std::vector<Candidate> cand(nStrands);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nStrands), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t s = r.begin(); s < r.end(); ++s) {
      bool rejected = false;
      cand[s] = builder.build(s, rejected);
      if (rejected) ++rejectedByOrientation;
    }
  });
  std::vector<std::size_t> order;
  for (std::size_t s = 0; s < nStrands; ++s)
    if (cand[s].valid) order.push_back(s);
  st.candidates = order.size();
  st.rejectedByOrientation = rejectedByOrientation.load();
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return cand[a].meanMove < cand[b].meanMove; });
  Hairstyle out = applyGreedyCover(hair, cand, order, uncovered, W, H, o, st);
  if (stats) *stats = st;
  return out;
}

}  // namespace hairdig
