#include "gui/PhotoModeling.h"

#include "algorithms/capture/SketchedExamples.h"
#include "algorithms/singleview/HairstyleCombination.h"
#include "algorithms/singleview/HeadAlignment.h"
#include "algorithms/singleview/StandardHead.h"
#include "algorithms/scene/CaptureRig.h"
#include "algorithms/scene/DefaultHead.h"
#include "algorithms/synth/HairstyleSynthesizer.h"
#include "algorithms/scene/PhotoRenderer.h"
#include "model/Error.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>

namespace hairdig {

namespace {

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

SyntheticPhoto makeSyntheticPhoto(const SyntheticPhotoOptions& o, Progress& progress) {
  SyntheticPhoto out;
  out.head = std::make_shared<const HeadModel>(defaultHead());
  HairstyleSynthOptions s;
  s.preset = o.preset;
  s.strands = std::size_t(std::max(1, o.strands));
  s.seed = o.seed;
  SubProgress synth(progress, 0.0, 0.4, "synthesising " + o.preset);
  out.truth = std::make_shared<const Hairstyle>(synthesizeHairstyle(*out.head, s, synth));
  progress.checkCancelled();
  PhotoRenderOptions r;
  r.camera = viewCamera(o.view, o.size, o.size);
  r.seed = o.seed;
  SubProgress render(progress, 0.4, 1.0, "rendering the photo");
  RenderedPhoto photo = renderPhoto(*out.truth, *out.head, r, render);
  out.image = std::move(photo.image);
  out.hairMask = std::move(photo.hairMask);
  out.camera = photo.camera;
  return out;
}

Camera unalignedCameraGuess(int width, int height) {
  const double side = std::min(width, height);
  const double y = 0.45 * height, half = 0.065 * side;
  return cameraFromEyes({0.5 * width - half, y}, {0.5 * width + half, y}, width, height, HeadAlignmentOptions{});
}

HairstyleDatabase buildQuickDatabase(const HeadModel& head, const QuickDatabaseOptions& o, Progress& progress) {
  HairstyleDatabase db;
  const std::size_t n = o.presets.size();
  for (std::size_t i = 0; i < n; ++i) {
    progress.checkCancelled();
    progress.report(double(i) / double(n), "quick database: " + o.presets[i]);
    HairstyleSynthOptions s;
    s.preset = o.presets[i];
    s.strands = o.sourceStrands;
    s.samplesPerStrand = 32;
    s.seed = 10 + i;
    NullProgress np;
    const Hairstyle source = synthesizeHairstyle(head, s, np);
    db.examples.push_back(buildDatabaseExample(source, o.presets[i], head, o.database, 100 + i, np));
  }
  for (std::size_t i = 0; i < n; ++i) db.examples.push_back(mirrorExample(db.examples[i]));
  db.headFingerprint = headFingerprint(head);
  db.hash = 0x91cdbULL;
  progress.report(1.0, "quick database ready");
  return db;
}

Eigen::Vector3f labelColor(int label) {
  // Well separated hues that read on the dark theme and over a photo (Tableau-like).
  static const std::array<Eigen::Vector3f, 10> palette = {
      Eigen::Vector3f(0.98f, 0.60f, 0.16f), Eigen::Vector3f(0.30f, 0.67f, 0.98f), Eigen::Vector3f(0.42f, 0.85f, 0.38f),
      Eigen::Vector3f(0.95f, 0.35f, 0.45f), Eigen::Vector3f(0.72f, 0.52f, 0.98f), Eigen::Vector3f(0.98f, 0.86f, 0.25f),
      Eigen::Vector3f(0.25f, 0.88f, 0.82f), Eigen::Vector3f(0.98f, 0.55f, 0.80f), Eigen::Vector3f(0.68f, 0.80f, 0.30f),
      Eigen::Vector3f(0.60f, 0.75f, 0.95f)};
  return palette[std::size_t(std::max(0, label)) % palette.size()];
}

SingleViewInputs singleViewInputs(const Photo& photo, const std::vector<Stroke2D>& guides, const Camera& camera,
                                  const Photo* mask, const HairstyleDatabase* database, const HeadModel* head) {
  SingleViewInputs in;
  in.photo = photo;
  in.strokes = guides;
  in.camera = camera;
  if (mask) in.mask = *mask;
  in.database = database;
  in.head = head;
  in.strokesName = "the strokes of the photo";
  return in;
}

Hairstyle colourByLabel(const Hairstyle& combined, const LabelGrid& grid) {
  Hairstyle grown = combined;
  // Every point takes the label of its combination cell (the strand's last label outside).
  std::vector<Vec3f> colors(grown.pointCount());
  for (std::size_t s = 0; s < grown.strandCount(); ++s) {
    int last = -1;
    for (std::size_t p = grown.strandBegin(s); p < grown.strandEnd(s); ++p) {
      int x, y, z;
      if (grid.cellOf(grown.points()[p], x, y, z) && grid.at(x, y, z) >= 0) last = grid.at(x, y, z);
      colors[p] = last < 0 ? Vec3f(0.6f, 0.6f, 0.6f) : labelColor(last);
    }
    // Points before the first labelled cell take that label too.
    for (std::size_t p = grown.strandBegin(s); p < grown.strandEnd(s); ++p) {
      int x, y, z;
      if (grid.cellOf(grown.points()[p], x, y, z) && grid.at(x, y, z) >= 0) break;
      if (last >= 0) colors[p] = colors[grown.strandEnd(s) - 1];
    }
  }
  grown.colors() = std::move(colors);
  return grown;
}

StrokeModelResult runStrokeModel(const StrokeModelInputs& in, Progress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  StrokeModelResult out;
  const HeadModel& head = in.head ? *in.head : defaultHead();
  std::vector<Stroke2D> guides, examples;
  for (std::size_t i = 0; i < in.strokes.size(); ++i) {
    const Stroke2D& s = in.strokes[i];
    if (s.points.size() < 2) continue;
    if (s.kind == StrokeKind::Guide) {
      guides.push_back(s);
      out.guideStrokes.push_back(int(i));
    } else if (s.kind == StrokeKind::Example) {
      examples.push_back(s);
      examples.back().photoIndex = 0;
    }
  }
  if (!guides.empty()) {
    if (!in.database || in.database->empty()) throw InputError("no hairstyle database loaded");
    if (!in.pipeline || !in.photo) throw InputError("no photo for the strokes");
    in.pipeline->setInputs(singleViewInputs(*in.photo, guides, in.camera, in.mask.get(), in.database.get(), &head));
    const SingleViewResult& r = in.pipeline->runThrough(SingleViewStageId::Growth, progress);
    out.matches = r.matches;
    out.strokeChecks = r.strokeChecks;
    for (const SingleViewStage& st : r.stages) {
      if (st.name == singleViewStageName(SingleViewStageId::Retrieval)) out.retrievalSeconds = st.seconds;
      if (st.name == singleViewStageName(SingleViewStageId::Combination)) out.combinationSeconds = st.seconds;
      if (st.name == singleViewStageName(SingleViewStageId::Growth)) out.growthSeconds = st.seconds;
    }
    out.combined = std::make_shared<const Hairstyle>(colourByLabel(r.combined, r.combination.labels));
  }
  if (!examples.empty()) {
    progress.report(0.96, "re-projecting example strokes");
    PointCloud surface;
    if (in.cloud) {
      surface = *in.cloud;
    } else {
      if (out.combined) surface.positions = out.combined->points();
      for (const auto& v : head.mesh.vertices) surface.positions.push_back(head.transform.apply(v));
    }
    Hairstyle ex = sketchedExampleStrands(examples, {in.camera}, surface, {}, SketchedExampleOptions{});
    if (!ex.empty()) out.examples = std::make_shared<const Hairstyle>(std::move(ex));
  }
  out.totalSeconds = secondsSince(t0);
  progress.report(1.0, "done");
  return out;
}

Hairstyle runCut(const Hairstyle& hair, const Photo& mask, const Camera& camera, const HeadModel& head,
                 const StrandCutterOptions& options, CutStats* stats) {
  const HeadDepthMap depth = renderHeadDepth(head, camera);
  Hairstyle cut = cutStrands(hair, mask, camera, &depth, options, stats);
  if (hair.hasColors() && !cut.hasColors() && !cut.empty()) {
    // Keep the label colours: a cut strand keeps its root part, so match strands by their roots.
    std::vector<Vec3f> colors;
    colors.reserve(cut.pointCount());
    std::size_t src = 0;
    for (std::size_t s = 0; s < cut.strandCount(); ++s) {
      while (src < hair.strandCount() && (hair.root(src) - cut.root(s)).squaredNorm() > 1e-6f) ++src;
      const std::size_t from = src < hair.strandCount() ? hair.strandBegin(src) : 0;
      const std::size_t avail = src < hair.strandCount() ? hair.strandSize(src) : 0;
      for (std::size_t p = 0; p < cut.strandSize(s); ++p)
        colors.push_back(avail ? hair.colors()[from + std::min(p, avail - 1)] : Vec3f(0.6f, 0.6f, 0.6f));
    }
    cut.colors() = std::move(colors);
  }
  return cut;
}

HeadWireframe headWireframe(const HeadModel& head, float spacing) {
  HeadWireframe w;
  const auto& V = head.mesh.vertices;
  const auto& F = head.mesh.faces;
  if (V.empty()) return w;
  float top = -1e9f;
  for (const auto& v : V) top = std::max(top, v.y());
  const float neck = top - 250.f;   // sections only above the neck (local frame mm)
  auto emit = [&](const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& n, bool hairline) {
    w.from.push_back(head.transform.apply(a));
    w.to.push_back(head.transform.apply(b));
    w.normal.push_back(head.transform.applyToDirection(n));
    w.hairline.push_back(hairline ? 1 : 0);
  };
  for (const auto& f : F) {
    const Eigen::Vector3f& a = V[std::size_t(f[0])];
    const Eigen::Vector3f& b = V[std::size_t(f[1])];
    const Eigen::Vector3f& c = V[std::size_t(f[2])];
    if (std::max({a.y(), b.y(), c.y()}) < neck) continue;
    Eigen::Vector3f n = (b - a).cross(c - a);
    const float len = n.norm();
    if (len <= 0) continue;
    n /= len;
    const std::array<Eigen::Vector3f, 3> P = {a, b, c};
    // Level sets of a scalar over the triangle: the segment where value crosses `level`.
    auto section = [&](const std::array<float, 3>& val, float level, bool hairline) {
      Eigen::Vector3f pts[2];
      int k = 0;
      for (int e = 0; e < 3 && k < 2; ++e) {
        const float va = val[std::size_t(e)] - level, vb = val[std::size_t((e + 1) % 3)] - level;
        if ((va < 0) == (vb < 0)) continue;
        const float t = va / (va - vb);
        pts[k++] = P[std::size_t(e)] + t * (P[std::size_t((e + 1) % 3)] - P[std::size_t(e)]);
      }
      if (k == 2) emit(pts[0], pts[1], n, hairline);
    };
    const std::array<float, 3> ys = {a.y(), b.y(), c.y()}, xs = {a.x(), b.x(), c.x()};
    const float ylo = std::min({a.y(), b.y(), c.y()}), yhi = std::max({a.y(), b.y(), c.y()});
    for (float l = std::ceil(ylo / spacing) * spacing; l < yhi; l += spacing) section(ys, l, false);
    const float xlo = std::min({a.x(), b.x(), c.x()}), xhi = std::max({a.x(), b.x(), c.x()});
    for (float l = std::ceil(xlo / spacing) * spacing; l < xhi; l += spacing) section(xs, l, false);
    if (head.hasScalp()) {
      const std::array<float, 3> sw = {head.scalpWeight[std::size_t(f[0])], head.scalpWeight[std::size_t(f[1])],
                                       head.scalpWeight[std::size_t(f[2])]};
      section(sw, 0.5f, true);
    }
  }
  return w;
}

Eigen::Vector3d headPivot(const HeadModel& head) {
  return head.transform.apply(Eigen::Vector3f(0.f, 10.f, 0.f)).cast<double>();
}

}  // namespace hairdig
