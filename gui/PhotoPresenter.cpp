#include "gui/PhotoPresenter.h"

#include "algorithms/common/OrientationMap2D.h"
#include "algorithms/singleview/StandardHead.h"
#include "gui/JobRunner.h"
#include "gui/PhotoImages.h"
#include "gui/PhotoPanel.h"
#include "gui/PhotoProjection.h"
#include "gui/PhotoView.h"
#include "gui/PhotoWorkspace.h"
#include "gui/StrokePanel.h"
#include "gui/StrokeViews.h"
#include "gui/WorkspaceHost.h"

#include <QAction>
#include <QFileInfo>

namespace hairdig {

namespace {

constexpr std::size_t kCanvasStrandLimit = 1500;   // strands projected onto the photo view

}  // namespace

PhotoPresenter::PhotoPresenter(PhotoWorkspace& workspace) : ws_(workspace) {}

void PhotoPresenter::refreshOrientation() {
  if (!(ws_.canvas_->overlays() & PhotoCanvas::OverlayOrientation) || orientationRunning_) return;
  auto p = ws_.photoData();
  if (!p) return;
  auto m = ws_.maskData();
  const std::pair<const void*, const void*> key{p.get(), m.get()};
  if (key == orientationKey_) return;
  if (ws_.host_.jobs()->isBusy()) return;   // retried when the running job ends
  auto image = std::make_shared<QImage>();
  orientationRunning_ = true;
  const bool started = ws_.host_.jobs()->start(
      "computing the 2-D orientation map",
      [p, m, image](Progress& prog) {
        const OrientationMap map = computeOrientationMap(p->photo(), m ? &m->photo() : nullptr, OrientationMap2DOptions{}, prog);
        *image = orientationToImage(map);
      },
      [this, image, key] {
        orientationRunning_ = false;
        orientationKey_ = key;
        orientationImage_ = *image;
        ws_.canvas_->setOrientationImage(orientationImage_);
        ws_.host_.showMessage(key.second ? "orientation map inside the hair mask: hue = direction, opacity = confidence"
                                       : "orientation map of the whole photo (paint or estimate a hair mask to restrict it)");
      },
      [this](const QString&) { orientationRunning_ = false; });
  if (!started) orientationRunning_ = false;
}

void PhotoPresenter::refresh() {
  auto p = ws_.photoData();
  if (p.get() != shownPhoto_) {
    const bool newImage = !shownPhoto_ || !p || shownPhoto_->image != p->image;
    shownPhoto_ = p.get();
    if (newImage) {
      photoImage_ = p ? photoToImage(p->photo()) : QImage();
      ws_.canvas_->setPhoto(photoImage_);
      orientationKey_ = {nullptr, nullptr};
      ws_.canvas_->setOrientationImage({});
    }
    if (p && !ws_.showViewAction_->isChecked()) ws_.showViewAction_->setChecked(true);
    if (!p && ws_.showViewAction_->isChecked()) ws_.showViewAction_->setChecked(false);
  }
  auto m = ws_.maskData();
  if (m.get() != shownMask_) {
    shownMask_ = m.get();
    ws_.canvas_->setMaskImage(m ? photoToImage(m->photo()) : QImage());
  }
  const QImage check = ws_.resultOverlay();
  ws_.canvas_->setResultImage(check);
  if (QAction* a = ws_.view_->overlayAction(PhotoCanvas::OverlayResult)) a->setEnabled(!check.isNull());
  refreshHead();
  refreshStrands();
  refreshStrokes();
  refreshOrientation();
  updateActions();
}

void PhotoPresenter::refreshHead() {
  auto p = ws_.photoData();
  if (!p) {
    ws_.canvas_->setHeadLines({}, {});
    ws_.canvas_->setHandles({}, false);
    return;
  }
  if (wireframeHead_ != ws_.standardHead_.get()) {
    wireframe_ = headWireframe(*ws_.standardHead_);
    wireframeHead_ = ws_.standardHead_.get();
  }
  const Camera cam = ws_.currentCamera();
  const ProjectedHead head = projectHeadWireframe(wireframe_, cam);
  ws_.canvas_->setHeadLines(head.contours, head.hairline);
  ws_.canvas_->setHandles(alignmentHandles(cam, headPivot(*ws_.standardHead_)), true);
}

void PhotoPresenter::refreshStrands() {
  const Layer* r = ws_.host_.document().find(ws_.resultLayer());
  auto hair = r && r->display.visible ? r->get<Hairstyle>() : nullptr;
  if (!hair || !ws_.photoData()) {
    ws_.canvas_->setStrandPaths({}, {});
    return;
  }
  const Camera cam = ws_.currentCamera();
  // Points hidden behind the head are not drawn (the depth map is cached per camera; while a
  // handle is dragged the last one is reused).
  if (!ws_.previewCamera_) {
    const std::uint64_t key = ws_.resultKey({}, cam);
    if (key != depthKey_ || !headDepth_) {
      headDepth_ = std::make_shared<const HeadDepthMap>(renderHeadDepth(*ws_.standardHead_, cam));
      depthKey_ = key;
    }
  }
  const ProjectedStrands shown = projectStrands(*hair, cam, ws_.previewCamera_ ? nullptr : headDepth_.get(), kCanvasStrandLimit);
  ws_.canvas_->setStrandPaths(shown.paths, shown.colors);
}

void PhotoPresenter::refreshStrokes() {
  const auto& all = ws_.host_.document().strokes();
  const int photo = ws_.currentPhotoIndex();
  const StrokeModelResult* result = ws_.currentResult();
  const Camera cam = ws_.currentCamera();
  const bool finished = ws_.finishKey_ == ws_.resultKey(all, cam) && !ws_.finishChecks_.empty();
  StrokeViewInputs in;
  in.strokes = &all;
  in.photoIndex = photo;
  in.result = result;
  in.database = ws_.database_.get();
  in.camera = cam;
  in.photo = photoImage_;
  in.finishChecks = finished ? &ws_.finishChecks_ : nullptr;
  in.pending = ws_.isModelPending();
  const StrokeViews views = buildStrokeViews(in);
  const QVector<StrokePanelEntry>& entries = views.entries;
  ws_.canvas_->setStrokes(views.canvas);
  ws_.strokePanel_->setEntries(entries);
  QString status;
  bool stale = false;
  if (!ws_.photoData()) status = "No photo: Photo > New synthetic photo, or File > Import a portrait.";
  else if (entries.isEmpty()) status = "Draw strokes on the photo with the Pen (P), root to tip.";
  else if (ws_.isModelPending()) status = "Updating the combined hairstyle in the background…";
  else if (result) {
    status = result->combined ? QString("Combined hairstyle: %1 strands from %2 strokes (%3 s).")
                                    .arg(result->combined->strandCount()).arg(result->matches.size())
                                    .arg(result->totalSeconds, 0, 'f', 2)
                              : QString("Ponytail curves re-projected.");
    if (finished)
      status += QString(" Finished strands: silhouette IoU %1 against the hair mask.").arg(ws_.finishMaskIoU_, 0, 'f', 2);
    for (const StrokePanelEntry& e : entries)
      if (e.notFollowed) {
        status += " Red: the result does not follow that stroke.";
        break;
      }
  }
  else {
    status = "The combined hairstyle is out of date (camera or strokes changed).";
    stale = true;
  }
  ws_.strokePanel_->setStatus(status, stale);
}

void PhotoPresenter::updateActions() {
  auto p = ws_.photoData();
  const bool busy = ws_.host_.jobs()->isBusy();
  if (p) {
    // The file's name (its folder in the tooltip): a long path would wrap the row.
    const QString path = QString::fromStdString(p->photo().path);
    ws_.panel_->setPhotoInfo(QString("%1 × %2 px%3").arg(p->photo().width).arg(p->photo().height)
                             .arg(path.isEmpty() ? QString() : " · " + QFileInfo(path).fileName()),
                         path);
  } else {
    ws_.panel_->setPhotoInfo("No photo. Render a synthetic one, or File > Import a .png / .jpg portrait.", QString());
  }
  if (!p) ws_.panel_->setAlignInfo("—");
  else if (p->camera) {
    ws_.panel_->setAlignInfo(QString("Aligned: focal %1 px, head %2 mm from the camera.")
                            .arg(p->camera->fx, 0, 'f', 0).arg(p->camera->toCamera(headPivot(*ws_.standardHead_)).z(), 0, 'f', 0));
  } else {
    ws_.panel_->setAlignInfo("Not aligned yet: the head is a centred guess.");
  }
  const Layer* r = ws_.host_.document().find(ws_.resultLayer());
  const bool hasHair = r && r->get<Hairstyle>() && !r->get<Hairstyle>()->empty();
  ws_.panel_->setAvailable(p && !busy, !busy && hasHair, !busy && hasHair && ws_.maskData(), !busy && hasHair && ws_.isAligned());
  // The hint follows the state; a job's own report (cut applied, cut kept) stays until the next hint.
  static const QString kNoHairHint = "Draw strokes first; then paint or estimate the mask and apply the cut.";
  static const QString kMaskHint = "Estimate the mask or paint it (Add / Subtract), then Apply cut.";
  static const QString kCutHint = "Paint with Subtract where the hair should end, then Apply cut.";
  const QString hint = !hasHair ? kNoHairHint : ws_.maskData() ? kCutHint : kMaskHint;
  const QString now = ws_.panel_->cutInfo();
  if (now.isEmpty() || !hasHair || now == kNoHairHint || now == kMaskHint || now == kCutHint) ws_.panel_->setCutInfo(hint);
  ws_.panel_->setDatabaseInfo(ws_.database_ ? QString("Using: %1").arg(ws_.databaseName_)
                                   : QString("None loaded yet: the %1 one is loaded on the first stroke.")
                                         .arg(ws_.preferQuickDatabase_ ? "quick" : "default"));
  if (p && !ws_.canvas_->photo().isNull() && ws_.canvas_->tool() != PhotoCanvas::Tool::Align && !ws_.isAligned())
    ws_.canvas_->setHint("Align the head first: Align automatically, or the Align tool (A)");
  else if (p && ws_.host_.document().strokes().empty() && ws_.canvas_->tool() != PhotoCanvas::Tool::GuidePen)
    ws_.canvas_->setHint(ws_.isAligned() ? "Head aligned. Draw strokes root to tip with the Pen (P)" : "Drag the ring, knob and squares to fit the head to the photo");
  else if (ws_.canvas_->tool() == PhotoCanvas::Tool::GuidePen)
    ws_.canvas_->setHint("Pen: draw from the root toward the tip");
  else
    ws_.canvas_->setHint(QString());
}

}  // namespace hairdig
