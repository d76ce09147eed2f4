#include "gui/BraidWorkflow.h"

#include "gui/SceneBuilder.h"
#include "algorithms/pipeline/PipelineStepBuilder.h"
#include "algorithms/scene/DefaultHead.h"

#include <Eigen/Geometry>

#include <algorithm>

namespace hairdig {

namespace {

void addColoredStrands(Hairstyle& h, const std::vector<Centerline>& lines, const Eigen::Vector3f& rgb) {
  for (const auto& c : lines) {
    if (c.size() < 2) continue;
    std::vector<float> thickness;
    std::vector<Vec3f> colors(c.size(), rgb);
    h.addStrand(c, thickness, colors);
  }
}

}  // namespace

Eigen::Vector3f braidLabelColor(int label, const std::vector<int>& selected) {
  static const Eigen::Vector3f palette[10] = {{0.12f, 0.47f, 0.71f}, {1.00f, 0.50f, 0.05f}, {0.17f, 0.63f, 0.17f},
                                              {0.84f, 0.15f, 0.16f}, {0.58f, 0.40f, 0.74f}, {0.55f, 0.34f, 0.29f},
                                              {0.89f, 0.47f, 0.76f}, {0.74f, 0.74f, 0.13f}, {0.09f, 0.75f, 0.81f},
                                              {0.98f, 0.75f, 0.60f}};
  if (label < 0) return labelColor(-1);
  const auto it = std::find(selected.begin(), selected.end(), label);
  if (it != selected.end()) return palette[std::size_t(it - selected.begin()) % 10];
  return labelColor(label);
}

Hairstyle centerlinesToHairstyle(const BraidCurveSet& curves) {
  Hairstyle h;
  for (const auto& b : curves.braids)
    for (const auto& c : b.centerlines)
      if (c.size() >= 2) h.addStrand(c);
  return h;
}

BraidCurveSet hairstyleToCenterlines(const Hairstyle& style) {
  BraidCurveSet set;
  BraidCurves b;
  for (std::size_t s = 0; s < style.strandCount(); ++s) {
    if (style.strandSize(s) < 2) continue;
    const auto pts = style.strand(s);
    b.centerlines.emplace_back(pts.begin(), pts.end());
    b.radius.emplace_back(pts.size(), 1.f);
  }
  set.braids.push_back(std::move(b));
  return set;
}

BraidExample makeBraidExample(const BraidExampleOptions& o, Progress& progress) {
  progress.report(0.0, "default head");
  auto head = std::make_shared<const HeadModel>(defaultHead());
  BraidSynthOptions so;
  so.type = o.type;
  so.lengthMm = o.lengthMm;
  so.hairStrands = o.hairStrands;
  so.seed = o.seed;
  SubProgress synth(progress, 0.02, 1.0, "synthetic braid and depth scan");
  BraidSynthResult r = synthesizeBraid(*head, so, synth);

  BraidExample ex;
  ex.suggestedLines = r.scaleLines;
  ex.truth = r.truth;
  {
    Layer l;
    l.name = head->name;
    l.data = head;
    ex.layers.push_back(std::move(l));
  }
  Layer scan = makeLayer(kBraidScanLayerName, std::move(r.hairCloud), LayerRole::Input, true);
  scan.sourcePath = "braid/scan.ply";
  const std::size_t scanPoints = scan.get<PointCloud>()->size();
  ex.layers.push_back(std::move(scan));
  ex.layers.push_back(makeLayer(kBraidTruthCenterlinesLayerName, centerlinesToHairstyle(r.truth), LayerRole::Input, false, "cluster"));
  Layer tubes = makeLayer("ground truth tubes", braidTubeMesh(r.truth), LayerRole::Input, false);
  tubes.display.opacity = 0.5f;
  tubes.display.solidColor = Eigen::Vector3f(0.85f, 0.8f, 0.55f);
  ex.layers.push_back(std::move(tubes));
  ex.layers.push_back(makeLayer("ground truth strands", std::move(r.hair), LayerRole::Input, false, "solid"));
  const std::string type = braidTypeName(o.type);
  PipelineStepBuilder step("synth", "braid");
  step.set("type", type).set("length", o.lengthMm).set("strands", o.hairStrands).set("seed", o.seed).set("out", "braid");
  ex.steps.push_back(step.step());
  ex.summary = QString("%1 braid example: %2 scan points; ground truth hidden (tick it in Layers)")
                   .arg(QString::fromStdString(type)).arg(scanPoints);
  return ex;
}

BraidFitOutput runBraidFitting(const BraidFitRequest& req, Progress& progress) {
  if (!req.scan) throw std::invalid_argument("runBraidFitting: no scan");
  BraidRunArgs args = req.args;
  args.headPose.reset();
  if (req.head) {
    const SimilarityTransform& t = req.head->transform;
    if (!(t.scale == 1.f && t.rotation.coeffs() == Eigen::Quaternionf::Identity().coeffs() &&
          t.translation == Eigen::Vector3f::Zero()))
      args.headPose = t;
  }
  const BraidOptions options = braidOptionsFrom(args);
  HeadModel head = defaultHead();
  if (args.headPose) head.transform = *args.headPose;
  BraidInputs in;
  in.scan = *req.scan;
  in.scanName = req.scanName;
  in.scaleLines = req.lines;
  in.scaleLinesName = "scale lines";
  in.head = &head;
  const BraidResult r = runBraidCapture(in, options, progress);

  BraidFitOutput out;
  out.curves = r.structure.curves;
  out.measuredScale = r.measuredScale;
  out.typeErrors = r.typeErrors;
  out.bestType = r.bestType;
  out.stageSeconds = r.stageSeconds;

  const std::size_t n = r.candidates.size();
  std::vector<int> points(n, 0), braidOf(n, -1);
  for (int l : r.structure.pointLabel)
    if (l >= 0 && std::size_t(l) < n) ++points[std::size_t(l)];
  for (std::size_t b = 0; b < r.structure.chains.size(); ++b)
    for (int c : r.structure.chains[b])
      if (c >= 0 && std::size_t(c) < n) braidOf[std::size_t(c)] = int(b);
  std::vector<char> selected(n, 0);
  for (int c : r.structure.selected)
    if (c >= 0 && std::size_t(c) < n) selected[std::size_t(c)] = 1;

  // Fig. 4.6c: every scan point in its label's colour.
  PointCloud labelled = in.scan;
  labelled.labels.assign(r.structure.pointLabel.begin(), r.structure.pointLabel.end());
  labelled.colors.resize(labelled.size());
  for (std::size_t i = 0; i < labelled.size(); ++i) labelled.colors[i] = braidLabelColor(labelled.labels[i], r.structure.selected);

  Hairstyle candidates, chosen;
  TriangleMesh surfaces;
  for (std::size_t c = 0; c < n; ++c) {
    const BraidCandidate& bc = r.candidates[c];
    BraidCandidateInfo info;
    info.label = int(c);
    info.name = bc.name;
    info.error = bc.fit.error;
    info.points = points[c];
    info.selected = selected[c] != 0;
    info.braid = braidOf[c];
    info.center = bc.fit.center;
    for (const auto& cl : bc.geometry.centerlines)
      if (cl.size() >= 2) info.centerlines.addStrand(cl);
    const Eigen::Vector3f color = braidLabelColor(int(c), r.structure.selected);
    info.color = color;
    addColoredStrands(candidates, bc.geometry.centerlines, color);
    if (info.selected) {
      addColoredStrands(chosen, bc.geometry.centerlines, color);
      if (bc.fit.patch >= 0 && std::size_t(bc.fit.patch) < r.database.size()) {
        const TriangleMesh& base = r.database[std::size_t(bc.fit.patch)].surface;
        if (base.vertices.size() == bc.geometry.vertices.size()) {
          const int offset = int(surfaces.vertices.size());
          surfaces.vertices.insert(surfaces.vertices.end(), bc.geometry.vertices.begin(), bc.geometry.vertices.end());
          for (const auto& f : base.faces) surfaces.faces.push_back(f + Eigen::Vector3i::Constant(offset));
        }
      }
    }
    out.candidates.push_back(std::move(info));
  }
  surfaces.computeVertexNormals();

  const std::size_t selectedCount = r.structure.selected.size();
  out.layers.push_back(makeLayer(kBraidLabelsLayerName, std::move(labelled), LayerRole::Intermediate, true, "file"));
  out.layers.push_back(makeLayer(std::string(kBraidCandidatesLayerName) + " (" + std::to_string(n) + ")", std::move(candidates),
                                 LayerRole::Intermediate, false, "file"));
  out.layers.push_back(makeLayer(std::string(kBraidSelectedLayerName) + " (" + std::to_string(selectedCount) + ")",
                                 std::move(chosen), LayerRole::Intermediate, false, "file"));
  if (!surfaces.empty()) {
    Layer s = makeLayer(kBraidSelectedSurfacesLayerName, std::move(surfaces), LayerRole::Intermediate, false);
    s.display.solidColor = Eigen::Vector3f(0.62f, 0.72f, 0.86f);
    s.display.opacity = 0.6f;
    out.layers.push_back(std::move(s));
  }
  out.layers.push_back(makeLayer(kBraidCenterlinesLayerName, centerlinesToHairstyle(r.structure.curves), LayerRole::Result, true, "cluster"));
  if (!r.structure.tubes.empty()) {
    Layer t = makeLayer(kBraidTubesLayerName, r.structure.tubes, LayerRole::Result, true);
    t.display.solidColor = Eigen::Vector3f(0.86f, 0.80f, 0.66f);
    t.display.opacity = 0.35f;
    out.layers.push_back(std::move(t));
  }
  if (options.synthesizeStrands && !r.strands.strands.empty())
    out.layers.push_back(makeLayer(kBraidStrandsLayerName, r.strands.strands, LayerRole::Result, false, "solid"));

  out.candidateCount = n;
  out.selectedCount = selectedCount;
  out.braidCount = r.structure.curves.braids.size();
  out.centerlineCount = r.structure.curves.centerlineCount();
  out.braidedPoints = r.structure.braidPoints;
  out.scanPoints = in.scan.size();
  out.strandsGrown = options.synthesizeStrands;
  out.strandCount = r.strands.strands.strandCount();
  out.strandsInBraid = r.strands.enteredBraid;
  auto count = [](std::size_t k, const char* one, const char* many) { return QString("%1 %2").arg(k).arg(k == 1 ? one : many); };
  out.summary = QString("%1, %2 of %3 patches selected, %4 with %5")
                    .arg(QString::fromStdString(r.bestType)).arg(selectedCount).arg(n)
                    .arg(count(out.braidCount, "braid", "braids"), count(out.centerlineCount, "centerline", "centerlines"));
  if (out.strandsGrown) out.summary += ", " + count(out.strandCount, "strand", "strands");
  out.step = braidStep(args, req.scanPath.empty() ? std::string(kBraidScanFile) : req.scanPath, req.scaleLinesPath, req.outPath);
  return out;
}

}  // namespace hairdig
