#include "algorithms/singleview/SingleViewRun.h"

#include "algorithms/common/Random.h"
#include "algorithms/singleview/MaskCoverage.h"
#include "algorithms/singleview/StandardHead.h"
#include "algorithms/singleview/HairMask.h"
#include "algorithms/singleview/VisibleSilhouette.h"
#include "algorithms/scene/DefaultHead.h"
#include "model/Error.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <exception>
#include <utility>

namespace hairdig {

namespace {

constexpr std::array<const char*, kSingleViewStageCount> kStageNames = {
    "camera",     "retrieval",   "combination",   "growth",          "hair mask",       "volume fit", "orientation map",
    "depth fit",  "cutting",     "tip extension", "deformation",   "strand shapes",   "final depth fit", "front alignment", "re-cut", "result check"};

int index(SingleViewStageId s) { return static_cast<int>(s); }

bool sameOptionalCamera(const std::optional<Camera>& a, const std::optional<Camera>& b) {
  return a.has_value() == b.has_value() && (!a || sameCamera(*a, *b));
}

bool sameAlignment(const std::optional<HeadAlignment>& a, const std::optional<HeadAlignment>& b) {
  if (a.has_value() != b.has_value()) return false;
  if (!a) return true;
  return sameCamera(a->camera, b->camera) && a->eyesDetected == b->eyesDetected && a->leftEye == b->leftEye &&
         a->rightEye == b->rightEye && a->face == b->face;
}

bool samePhoto(const Photo& a, const Photo& b) {
  return a.width == b.width && a.height == b.height && a.channels == b.channels && a.pixels == b.pixels;
}

std::vector<Stroke2D> guidesOf(const std::vector<Stroke2D>& strokes) {
  std::vector<Stroke2D> out;
  for (const Stroke2D& s : strokes)
    if (s.kind == StrokeKind::Guide) out.push_back(s);
  return out;
}

bool sameGuides(const std::vector<Stroke2D>& a, const std::vector<Stroke2D>& b) {
  const auto ga = guidesOf(a), gb = guidesOf(b);
  if (ga.size() != gb.size()) return false;
  for (std::size_t i = 0; i < ga.size(); ++i)
    if (ga[i].points != gb[i].points) return false;
  return true;
}

}  // namespace

bool sameCamera(const Camera& a, const Camera& b) {
  return a.width == b.width && a.height == b.height && a.fx == b.fx && a.fy == b.fy && a.cx == b.cx &&
         a.cy == b.cy && a.R == b.R && a.t == b.t;
}

const char* singleViewStageName(SingleViewStageId stage) { return kStageNames[std::size_t(index(stage))]; }

struct SingleViewRun::Context {
  const HeadModel* head = nullptr;
  Photo userMask, roughMask;   // normalised (1 channel, 0 / 255)
  // The standard head's depth in the camera: occlusion for retrieval's mask coverage, the depth
  // fits, cutting and the front-most strands.
  HeadDepthMap headDepth;
  // The database projected through the camera (reused while database, camera and options agree).
  std::shared_ptr<const ProjectedDatabase> projected;
  bool projectedVisibleOnly = false;
  float projectedMarginMm = 0;
  std::vector<std::uint8_t> visible;   // strands of the cut hairstyle whose root the camera sees
};

SingleViewRun::SingleViewRun(SingleViewOptions options) : options_(std::move(options)), context_(std::make_unique<Context>()) {}

SingleViewRun::~SingleViewRun() = default;

void SingleViewRun::invalidateFrom(int stage) {
  if (stage >= valid_) return;
  valid_ = stage;
  std::erase_if(result_.stages, [stage](const SingleViewStage& s) {
    for (int k = stage; k < kSingleViewStageCount; ++k)
      if (s.name == kStageNames[std::size_t(k)]) return true;
    return false;
  });
}

void SingleViewRun::setInputs(const SingleViewInputs& in) {
  int first = kSingleViewStageCount;
  auto at = [&first](SingleViewStageId s) { first = std::min(first, index(s)); };
  if (!samePhoto(in.photo, inputs_.photo) || !sameOptionalCamera(in.camera, inputs_.camera) ||
      !sameAlignment(in.alignment, inputs_.alignment) || in.head != inputs_.head)
    at(SingleViewStageId::Camera);
  if (in.database != inputs_.database || !sameGuides(in.strokes, inputs_.strokes)) at(SingleViewStageId::Retrieval);
  if (!samePhoto(in.mask, inputs_.mask) || !samePhoto(in.roughMask, inputs_.roughMask))
    at(options_.retrieval.coverageWeight > 0.f ? SingleViewStageId::Retrieval : SingleViewStageId::HairMask);
  if (in.database != inputs_.database || in.head != inputs_.head) databaseChecked_ = false;
  if (first < kSingleViewStageCount || in.strokes.size() != inputs_.strokes.size()) validated_ = false;
  inputs_ = in;
  invalidateFrom(first);
}

void SingleViewRun::setOptions(const SingleViewOptions& options) {
  options_ = options;
  validated_ = false;
  invalidateFrom(0);
}

void SingleViewRun::validate() {
  const SingleViewInputs& in = inputs_;
  Context& c = *context_;
  c.head = in.head ? in.head : &defaultHead();
  const std::string photoName = in.photo.path.empty() ? std::string("photo") : in.photo.path;
  if (in.photo.empty() || in.photo.width <= 0 || in.photo.height <= 0) throwInputError(photoName, "the photo is empty");
  if (!in.database) throw InputError("single-view: no hairstyle database");
  if (!databaseChecked_) {
    checkDatabase(*in.database, *c.head, "hairstyle database");
    databaseChecked_ = true;
  }
  const std::vector<Stroke2D> guides = guidesOf(in.strokes);
  if (guides.empty() && !in.strokes.empty()) throwInputError(in.strokesName, "no guide stroke (only example or cut strokes)");
  validateStrokes(guides, in.photo.width, in.photo.height, in.strokesName);
  if (options_.strands == 0) throw InputError("single-view: --strands must be at least 1");
  // Masks are checked before any long stage (an empty or missized mask is an input error).
  c.userMask = {};
  c.roughMask = {};
  if (!in.mask.empty()) c.userMask = normalizeHairMask(in.mask, in.photo.width, in.photo.height);
  else if (!in.roughMask.empty()) c.roughMask = normalizeHairMask(in.roughMask, in.photo.width, in.photo.height);
  result_.guideStrokes = guides;
  validated_ = true;
}

bool SingleViewRun::enabled(SingleViewStageId stage) const {
  const SingleViewOptions& o = options_;
  switch (stage) {
    case SingleViewStageId::VolumeFit: return o.volumeFit;
    case SingleViewStageId::DepthFit: return o.depthFit;
    case SingleViewStageId::TipExtension: return o.extendTips && o.cut;
    case SingleViewStageId::Deformation: return o.deform;
    case SingleViewStageId::Shapes: return o.refineShapes;
    case SingleViewStageId::FinalDepthFit: return o.depthFit && o.depthFitFinal;
    case SingleViewStageId::FrontAlignment: return o.alignFront;
    case SingleViewStageId::Recut: return o.cut && o.recutFinal;
    default: return true;
  }
}

const SingleViewResult& SingleViewRun::runThrough(SingleViewStageId last, Progress& progress) {
  if (!validated_) validate();
  for (int k = valid_; k <= index(last); ++k) {
    progress.checkCancelled();
    runStage(SingleViewStageId(k), progress);
    valid_ = k + 1;
  }
  if (valid_ == kSingleViewStageCount) progress.report(1.0, "single-view done");
  return result_;
}

SingleViewResult SingleViewRun::takeResult() {
  SingleViewResult out = std::exchange(result_, SingleViewResult());
  invalidateFrom(0);
  validated_ = false;
  return out;
}

void SingleViewRun::runStage(SingleViewStageId stage, Progress& progress) {
  using S = SingleViewStageId;
  // Stages switched off pass their input on unchanged and are not timed.
  if (!enabled(stage)) {
    if (stage == S::VolumeFit) result_.fitted = result_.combined;
    if (stage == S::Deformation) result_.deformed = result_.strands;
    return;
  }
  const SingleViewStageHook& hook = inputs_.stageHook;
  const std::string name = kStageNames[std::size_t(index(stage))];
  if (hook) hook(name, true, result_);
  const auto start = std::chrono::steady_clock::now();
  switch (stage) {
    case S::Camera: camera(progress); break;
    case S::Retrieval: retrieval(progress); break;
    case S::Combination: combination(progress); break;
    case S::Growth: growth(progress); break;
    case S::HairMask: hairMask(progress); break;
    case S::VolumeFit: volumeFit(progress); break;
    case S::OrientationMap: orientationMap(progress); break;
    case S::DepthFit: depthFit(progress); break;
    case S::Cutting: cutting(progress); break;
    case S::TipExtension: tipExtension(progress); break;
    case S::Deformation: deformation(progress); break;
    case S::Shapes: shapes(progress); break;
    case S::FinalDepthFit: finalDepthFit(progress); break;
    case S::FrontAlignment: frontAlignment(progress); break;
    case S::Recut: recut(progress); break;
    case S::ResultCheck: resultCheck(progress); break;
  }
  result_.stages.push_back({name, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()});
  if (hook) hook(name, false, result_);
}

void SingleViewRun::camera(Progress& progress) {
  progress.report(0.0, "head alignment");
  result_.alignment.reset();
  result_.camera = resolveCamera(inputs_, options_, &result_.alignment);
  context_->headDepth = renderHeadDepth(*context_->head, result_.camera);
}

void SingleViewRun::retrieval(Progress& progress) {
  Context& c = *context_;
  const SingleViewOptions& o = options_;
  progress.report(0.02, "example retrieval");
  if (!c.projected || c.projected->database != inputs_.database || !sameCamera(c.projected->camera, result_.camera) ||
      c.projectedVisibleOnly != o.retrieval.visibleStrandsOnly || c.projectedMarginMm != o.retrieval.occlusionMarginMm) {
    c.projected = std::make_shared<const ProjectedDatabase>(
        projectDatabase(*inputs_.database, result_.camera, o.retrieval.visibleStrandsOnly ? &c.headDepth : nullptr,
                        o.retrieval.occlusionMarginMm));
    c.projectedVisibleOnly = o.retrieval.visibleStrandsOnly;
    c.projectedMarginMm = o.retrieval.occlusionMarginMm;
  }
  const ProjectedDatabase& pd = *c.projected;
  // The coverage term needs a mask before the hair-mask stage: the user's, else the rough one.
  std::optional<MaskCells> cells;
  const Photo& known = c.userMask.empty() ? c.roughMask : c.userMask;
  if (o.retrieval.coverageWeight > 0.f && !known.empty()) cells = maskCells(known, o.retrieval.coverageCellPx);
  result_.matches = retrieveExamples(pd, result_.guideStrokes, o.retrieval, cells ? &*cells : nullptr, &c.headDepth);
  for (std::size_t k = 0; k < result_.matches.size(); ++k)
    if (result_.matches[k].example < 0)
      throwInputError(inputs_.strokesName, "stroke " + std::to_string(k) + ": no example strand projects into the photo");
  if (o.combination.consensusWeight > 0) {
    std::vector<int> examples;
    for (const auto& m : result_.matches) examples.push_back(m.example);
    result_.consensusCosts =
        exampleConsensusCosts(pd, result_.guideStrokes, examples, o.retrieval, o.combination.consensusExcessCapPx);
  } else {
    result_.consensusCosts.assign(result_.matches.size(), 0.0);
  }
}

void SingleViewRun::combination(Progress& progress) {
  std::vector<CombinationLabel> labels;
  for (std::size_t k = 0; k < result_.matches.size(); ++k)
    labels.push_back({&inputs_.database->examples[std::size_t(result_.matches[k].example)].strands,
                      result_.matches[k].strand, result_.consensusCosts[k]});
  SubProgress sp(progress, 0.05, 0.2, "combination");
  result_.combination = combineExamples(labels, *context_->head, options_.combination, sp);
}

void SingleViewRun::growth(Progress& progress) {
  CombinedGrowthOptions go;
  go.strands = options_.strands;
  go.seed = splitmix64(options_.seed ^ 0x6772);
  go.grower = options_.growth;
  SubProgress sp(progress, 0.2, 0.35, "growing the combined hairstyle");
  result_.combined = growCombinedHairstyle(result_.combination, *context_->head, go, sp);
  if (result_.combined.empty()) throw InputError("single-view: no strand could be grown from the combined field");
  result_.strokeChecks =
      checkStrokes(result_.combined, result_.camera, &context_->headDepth, result_.guideStrokes, options_.strokeCheck);
}

void SingleViewRun::hairMask(Progress& progress) {
  const SingleViewInputs& in = inputs_;
  progress.report(0.35, "hair mask");
  result_.maskTrimap = {};
  if (!in.mask.empty()) {
    result_.hairMask = context_->userMask;
    result_.maskSource = "user";
    return;
  }
  // GrabCut from everything known: the rough mask or H_c's visible projection (probable hair),
  // the aligned head's face (background), the strokes (definite hair).
  HairMaskPriors priors;
  priors.camera = &result_.camera;
  priors.head = context_->head;
  priors.strokes = result_.guideStrokes;
  if (!in.roughMask.empty()) priors.roughMask = &in.roughMask;
  else priors.hair = &result_.combined;
  if (result_.alignment && result_.alignment->eyesDetected) {
    priors.eyes = {result_.alignment->leftEye, result_.alignment->rightEye};
    priors.faceBox = result_.alignment->face;
  }
  result_.hairMask = automaticHairMask(in.photo, priors, options_.mask, &result_.maskTrimap);
  result_.maskSource = in.roughMask.empty() ? "grabcut from the combined hairstyle, head and strokes"
                                            : "grabcut from the rough mask, head and strokes";
}

void SingleViewRun::volumeFit(Progress& progress) {
  progress.report(0.37, "fitting the hair volume to the mask");
  result_.volumeFit = {};
  result_.fitted = fitVolumeToSilhouette(result_.combined, result_.hairMask, result_.camera, *context_->head,
                                         options_.volume, &result_.volumeFit);
}

void SingleViewRun::orientationMap(Progress& progress) {
  SubProgress sp(progress, 0.375, 0.44, "orientation map");
  result_.orientation = computeOrientationMap(inputs_.photo, &result_.hairMask, options_.orientation, sp);
}

void SingleViewRun::depthFit(Progress& progress) {
  progress.report(0.44, "bringing hidden hair in front of the body");
  result_.depthFit = {};
  result_.fitted = fitDepthToSilhouette(result_.fitted, result_.hairMask, result_.camera, *context_->head,
                                        context_->headDepth, options_.depth, &result_.depthFit, &result_.orientation);
}

void SingleViewRun::cutting(Progress& progress) {
  progress.report(0.45, "cutting to the mask");
  result_.cutStats = {};
  if (options_.cut) {
    result_.cut = cutStrands(result_.fitted, result_.hairMask, result_.camera, &context_->headDepth, options_.cutting,
                             &result_.cutStats);
    if (result_.cut.empty())
      throwInputError(inputs_.photo.path.empty() ? std::string("photo") : inputs_.photo.path,
                      "no strand of the combined hairstyle lies inside the hair mask");
  } else {
    result_.cut = result_.fitted;
  }
  result_.strands = result_.cut;
  context_->visible = visibleRoots(result_.strands, result_.camera, &context_->headDepth);
}

void SingleViewRun::tipExtension(Progress& progress) {
  progress.report(0.46, "extending tips to the mask");
  result_.strands = extendTipsToMask(result_.strands, result_.hairMask, result_.orientation, result_.camera,
                                     *context_->head, &context_->headDepth, options_.tipExtension, &result_.tipExtension);
}

void SingleViewRun::deformation(Progress& progress) {
  SubProgress sp(progress, 0.47, 0.75, "deforming visible strands (Eq. 5.6)");
  const std::vector<std::uint8_t> which =
      options_.deformHiddenRoots ? std::vector<std::uint8_t>(result_.strands.strandCount(), 1) : context_->visible;
  result_.deformedStrands =
      deformStrandsToOrientationMap(result_.strands, result_.camera, result_.orientation, which, options_.deformation, sp);
  result_.deformed = result_.strands;
}

void SingleViewRun::shapes(Progress& progress) {
  const SingleViewOptions& o = options_;
  const std::vector<std::uint8_t>& visible = context_->visible;
  SubProgress sp(progress, 0.75, 1.0, "strand shapes");
  result_.shapeStats = {};
  result_.strands = refineStrandShapes(result_.strands, result_.camera, o.shapes, sp, &result_.shapeStats,
                                       o.keepVisibleProjection ? &visible : nullptr);
  if (result_.strands.offsets() != result_.deformed.offsets()) return;
  auto& pts = result_.strands.points();
  const auto& before = result_.deformed.points();
  if (o.shapeMaxMoveMm > 0) {
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const Vec3f d = pts[i] - before[i];
      const float len = d.norm();
      if (len > o.shapeMaxMoveMm) pts[i] = before[i] + d * (o.shapeMaxMoveMm / len);
    }
  }
  if (!o.refineHiddenRoots) {
    for (std::size_t s = 0; s < result_.strands.strandCount(); ++s)
      if (!visible[s])
        std::copy(before.begin() + std::ptrdiff_t(result_.strands.strandBegin(s)),
                  before.begin() + std::ptrdiff_t(result_.strands.strandEnd(s)),
                  pts.begin() + std::ptrdiff_t(result_.strands.strandBegin(s)));
  }
}

void SingleViewRun::finalDepthFit(Progress&) {
  result_.depthFitFinal = {};
  result_.strands = fitDepthToSilhouette(result_.strands, result_.hairMask, result_.camera, *context_->head,
                                         context_->headDepth, options_.depth, &result_.depthFitFinal, &result_.orientation);
}

void SingleViewRun::frontAlignment(Progress& progress) {
  const SingleViewOptions& o = options_;
  SubProgress mp(progress, 0.96, 0.97, "orientation map for the front alignment");
  const OrientationMap fine =
      o.frontFineMap ? computeOrientationMap(inputs_.photo, &result_.hairMask, o.frontOrientation, mp) : OrientationMap{};
  const auto front = frontStrands(result_.strands, result_.camera, &context_->headDepth, o.frontMinPixels);
  SubProgress dp(progress, 0.97, 0.99, "aligning the strands in view to the photo");
  result_.frontAlignedStrands = deformStrandsToOrientationMap(result_.strands, result_.camera,
                                                              o.frontFineMap ? fine : result_.orientation, front,
                                                              o.frontAlignment, dp);
}

void SingleViewRun::recut(Progress&) {
  StrandCutterOptions co = options_.cutting;
  co.lengthVariation = 0;
  result_.recutStats = {};
  Hairstyle recut = cutStrands(result_.strands, result_.hairMask, result_.camera, &context_->headDepth, co,
                               &result_.recutStats);
  if (!recut.empty()) result_.strands = std::move(recut);
}

}  // namespace hairdig

namespace hairdig {

void SingleViewRun::resultCheck(Progress& progress) {
  progress.report(0.995, "checking the result against the strokes and the mask");
  result_.finalStrokeChecks =
      checkStrokes(result_.strands, result_.camera, &context_->headDepth, result_.guideStrokes, options_.strokeCheck);
  result_.maskIoU = maskIoU(visibleSilhouette(result_.strands, result_.camera, &context_->headDepth), result_.hairMask);
}

}  // namespace hairdig
