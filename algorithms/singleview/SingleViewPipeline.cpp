#include "algorithms/singleview/SingleViewPipeline.h"
#include "algorithms/singleview/SingleViewRun.h"

#include "algorithms/common/Random.h"
#include "algorithms/singleview/MaskCoverage.h"
#include "algorithms/singleview/StandardHead.h"
#include "algorithms/scene/DefaultHead.h"
#include "io/json/CameraJson.h"
#include "model/Error.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <chrono>
#include <exception>
#include <cstdio>
#include <cstring>
#include <cmath>
#include <limits>
#include <optional>
#include <algorithm>

namespace hairdig {

namespace {

constexpr float kMaxRootDistanceMm = 10.f;   // median root distance from the scalp of an aligned example

}  // namespace

void checkDatabase(const HairstyleDatabase& db, const HeadModel& head, const std::string& name) {
  if (db.empty()) throwInputError(name, "the hairstyle database holds no example");
  if (db.headFingerprint != headFingerprint(head))
    throwInputError(name, "the hairstyle database was built for a different standard head");
  for (std::size_t i = 0; i < db.size(); ++i)
    if (db.examples[i].strands.empty()) throwInputError(name, "example " + std::to_string(i) + " has no strand");
  // Alignment: the examples' roots must lie on the standard head's scalp (a database of strands in
  // other units, another up axis or another head frame has them far from it).
  const auto sdf = headSignedDistance(head);
  const Eigen::AlignedBox3f box = hairBox(head);
  for (std::size_t i = 0; i < db.size(); ++i) {
    const Hairstyle& h = db.examples[i].strands;
    const std::size_t n = h.strandCount(), step = std::max<std::size_t>(1, n / 32);
    std::vector<float> d;
    for (std::size_t s = 0; s < n; s += step) {
      if (h.strandSize(s) == 0) continue;
      const Vec3f& r = h.root(s);
      d.push_back(box.contains(r) ? std::abs(sdf->sample(r)) : std::numeric_limits<float>::infinity());
    }
    if (d.empty()) continue;
    std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
    const float median = d[d.size() / 2];
    if (!(median <= kMaxRootDistanceMm)) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.0f mm", double(median));
      throwInputError(name, "example " + std::to_string(i) + " ('" + db.examples[i].name +
                                "') is not aligned with the standard head: its strand roots lie a median of " +
                                (std::isfinite(median) ? std::string(buf) : std::string("far (outside the hair volume)")) +
                                " from the scalp (rebuild the database from strands aligned to the head, with the "
                                "right --units / --up)");
    }
  }
}

Camera resolveCamera(const SingleViewInputs& in, const SingleViewOptions& o, std::optional<HeadAlignment>* alignment) {
  const std::string photoName = in.photo.path.empty() ? std::string("photo") : in.photo.path;
  if (in.camera) {
    const Camera& c = *in.camera;
    if (const std::string p = cameraProblem(c); !p.empty()) throw InputError("camera: " + p);
    if (c.width != in.photo.width || c.height != in.photo.height)
      throw InputError("camera: its image is " + std::to_string(c.width) + "x" + std::to_string(c.height) +
                       " but the photo is " + std::to_string(in.photo.width) + "x" + std::to_string(in.photo.height));
    return c;
  }
  if (in.alignment && (in.alignment->camera.width != in.photo.width || in.alignment->camera.height != in.photo.height))
    throw InputError("head alignment: it was made for another photo size");
  const HeadAlignment a = in.alignment ? *in.alignment : alignHeadAutomatic(in.photo, o.alignment);
  if (alignment) *alignment = a;
  return a.camera;
}

Photo projectedHairMask(const Hairstyle& hair, const Camera& camera, int radiusPx) {
  cv::Mat m(camera.height, camera.width, CV_8UC1, cv::Scalar(0));
  for (std::size_t s = 0; s < hair.strandCount(); ++s) {
    const auto pts = hair.strand(s);
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      Eigen::Vector2d a, b;
      if (!camera.project(pts[i].cast<double>(), a) || !camera.project(pts[i + 1].cast<double>(), b)) continue;
      cv::line(m, cv::Point(int(std::lround(a.x())), int(std::lround(a.y()))),
               cv::Point(int(std::lround(b.x())), int(std::lround(b.y()))), cv::Scalar(255), 2);
    }
  }
  const int r = std::max(1, radiusPx);
  const cv::Mat k = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * r + 1, 2 * r + 1));
  cv::morphologyEx(m, m, cv::MORPH_CLOSE, k);
  Photo out = Photo::blank(camera.width, camera.height, 1, 0);
  std::memcpy(out.pixels.data(), m.data, out.pixels.size());
  return out;
}

std::vector<Stroke2D> traceStrokesFromTruth(const Hairstyle& truth, const Camera& camera, int count, std::uint64_t seed,
                                            const HeadModel* head, float minLengthPx) {
  std::vector<Stroke2D> out;
  if (count <= 0 || truth.empty()) return out;
  std::optional<HeadDepthMap> depth;
  if (head) depth = renderHeadDepth(*head, camera);
  struct Candidate {
    std::size_t strand;
    Eigen::Vector2f root, tip;
  };
  std::vector<Candidate> cand;
  for (std::size_t s = 0; s < truth.strandCount(); ++s) {
    const auto pts = truth.strand(s);
    if (pts.size() < 2) continue;
    if (depth && depth->occluded(camera, pts[0], 2.f)) continue;
    bool inside = true;
    float len = 0;
    Eigen::Vector2d prev;
    for (std::size_t i = 0; i < pts.size() && inside; ++i) {
      Eigen::Vector2d px;
      if (!camera.project(pts[i].cast<double>(), px) || px.x() < 2 || px.y() < 2 || px.x() > camera.width - 3 ||
          px.y() > camera.height - 3)
        inside = false;
      if (i) len += float((px - prev).norm());
      prev = px;
    }
    if (!inside || len < minLengthPx) continue;
    Eigen::Vector2d r, t;
    camera.project(pts.front().cast<double>(), r);
    camera.project(pts.back().cast<double>(), t);
    cand.push_back({s, r.cast<float>(), t.cast<float>()});
  }
  if (cand.empty()) return out;
  Rng rng = itemRng(seed, 0);
  std::vector<std::size_t> chosen{std::size_t(uniform01(rng) * cand.size()) % cand.size()};
  std::vector<float> dmin(cand.size(), std::numeric_limits<float>::infinity());
  while (int(chosen.size()) < count && chosen.size() < cand.size()) {
    const Candidate& c = cand[chosen.back()];
    std::size_t best = 0;
    float bd = -1;
    for (std::size_t i = 0; i < cand.size(); ++i) {
      const float d = (cand[i].root - c.root).norm() + 0.5f * (cand[i].tip - c.tip).norm();
      dmin[i] = std::min(dmin[i], d);
      if (dmin[i] > bd) bd = dmin[i], best = i;
    }
    if (bd <= 0) break;
    chosen.push_back(best);
  }
  for (std::size_t ci : chosen) {
    const auto pts = truth.strand(cand[ci].strand);
    const std::vector<Vec3f> r = resamplePolyline(pts, 24);
    Stroke2D s;
    s.kind = StrokeKind::Guide;
    for (const auto& p : r) {
      Eigen::Vector2d px;
      camera.project(p.cast<double>(), px);
      s.points.push_back(px.cast<float>());
    }
    out.push_back(std::move(s));
  }
  return out;
}

SingleViewResult runSingleView(const SingleViewInputs& in, const SingleViewOptions& o, Progress& progress) {
  SingleViewRun run(o);
  run.setInputs(in);
  run.runThrough(SingleViewStageId::ResultCheck, progress);
  return run.takeResult();
}

}  // namespace hairdig
