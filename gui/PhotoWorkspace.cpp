#include "gui/PhotoWorkspace.h"

#include "algorithms/database/DefaultDatabase.h"
#include "algorithms/singleview/HairMask.h"
#include "algorithms/singleview/HeadAlignment.h"
#include "algorithms/common/OrientationMap2D.h"
#include "algorithms/singleview/SingleViewPipeline.h"
#include "algorithms/singleview/StandardHead.h"
#include "algorithms/scene/DefaultHead.h"
#include "algorithms/synth/HairstyleSynthesizer.h"
#include "gui/DatabaseLoader.h"
#include "gui/JobRunner.h"
#include "gui/WorkspaceHost.h"
#include "gui/PanelScrollArea.h"
#include "gui/PhotoImages.h"
#include "gui/PhotoLayers.h"
#include "gui/PhotoPanel.h"
#include "gui/PhotoPresenter.h"
#include "gui/PhotoProjection.h"
#include "gui/PhotoResultEdits.h"
#include "gui/PhotoView.h"
#include "gui/SingleViewRecording.h"
#include "gui/SyntheticPhotoDialog.h"
#include "gui/StrokeListEdits.h"
#include "gui/StrokePanel.h"
#include "gui/StrokeViews.h"
#include "gui/UndoAdapter.h"
#include "gui/Viewport3D.h"
#include "algorithms/singleview/ResultOverlay.h"
#include "model/commands/AddLayerCommand.h"
#include "model/commands/LayerUpdateCommand.h"
#include "model/commands/MacroCommand.h"
#include "model/commands/SetLayerDataCommand.h"
#include "model/commands/SetLayerDisplayCommand.h"
#include "model/commands/SetPipelineCommand.h"
#include "model/commands/StrokeEditCommand.h"

#include <QAction>
#include <QActionGroup>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QPushButton>
#include <QRadioButton>
#include <QSpinBox>
#include <QSplitter>
#include <QTimer>
#include <QToolBar>
#include <QToolButton>
#include <QUndoStack>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace hairdig {

namespace {

constexpr std::size_t kResultCacheSize = 64;

std::uint64_t mix(std::uint64_t h, std::uint64_t v) {
  h ^= v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
  return h;
}

std::uint64_t floatBits(double d) {
  std::uint64_t u = 0;
  std::memcpy(&u, &d, sizeof u);
  return u;
}

}  // namespace

PhotoWorkspace::PhotoWorkspace(WorkspaceHost& window) : QObject(window.hostWidget()), host_(window) {
  standardHead_ = std::make_shared<const HeadModel>(defaultHead());
  databaseLoader_ = std::make_unique<DatabaseLoader>(
      host_, standardHead_, [this](const LoadedDatabase& l) { onDatabaseLoaded(l); },
      [this](const QString& why, bool builtIn) {
        if (builtIn) modelWanted_ = false;
        afterJobMessage_ = why;
      });
  presenter_ = std::make_unique<PhotoPresenter>(*this);
  createView();
  createPanels();
  createMenu();
  observer_ = host_.document().addObserver([this](const DocumentChange&) { scheduleRefresh(); });
  connect(host_.jobs(), &JobRunner::finished, this, [this](bool, const QString&) {
    QTimer::singleShot(0, this, [this] {
      // After the window's own "... failed" text, which is set by a later slot of this signal.
      if (!afterJobMessage_.isEmpty()) host_.showMessage(afterJobMessage_);
      afterJobMessage_.clear();
      startModelIfIdle();
      refreshOrientation();
      updateActions();
    });
  });
  connect(host_.jobs(), &JobRunner::started, this, [this](const QString&) { updateActions(); });
  refresh();
}

PhotoWorkspace::~PhotoWorkspace() { host_.document().removeObserver(observer_); }

QWidget* PhotoWorkspace::view() const { return view_; }
QToolBar* PhotoWorkspace::toolBar() const { return view_->toolBar(); }

// ---------------------------------------------------------------------------------------------
// Layout

void PhotoWorkspace::createView() {
  view_ = new PhotoView;
  canvas_ = view_->canvas();
  connect(view_, &PhotoView::toolChosen, this, [this](PhotoCanvas::Tool t) { setTool(t); });
  connect(view_, &PhotoView::overlayToggled, this, [this](PhotoCanvas::Overlay ov, bool on) {
    if (ov == PhotoCanvas::OverlayOrientation && on) refreshOrientation();
  });
  host_.addCentralView(view_);
  view_->hide();

  connect(canvas_, &PhotoCanvas::strokeDrawn, this, [this](const QPolygonF& pts, bool example) {
    pushStrokes(withDrawnStroke(host_.document().strokes(), currentPhotoIndex(), pts, example),
                example ? "Draw ponytail curve" : "Draw stroke");
  });
  // Canvas indices are indices into the strokes shown (those of the current photo).
  auto docIndex = [this](int shown) { return documentStrokeIndex(host_.document().strokes(), currentPhotoIndex(), shown); };
  connect(canvas_, &PhotoCanvas::strokeChanged, this, [this, docIndex](int shown, const QPolygonF& pts) {
    if (const int i = docIndex(shown); i >= 0) pushStrokes(withMovedStroke(host_.document().strokes(), i, pts), "Move stroke points");
  });
  connect(canvas_, &PhotoCanvas::strokesErased, this, [this, docIndex](const QVector<int>& shown) {
    std::vector<int> gone;
    for (int s : shown) gone.push_back(docIndex(s));
    pushStrokes(withoutStrokes(host_.document().strokes(), gone),
                gone.size() == 1 ? "Erase stroke" : "Erase " + std::to_string(gone.size()) + " strokes");
  });
  auto remove = [this, docIndex](int shown) {
    const int i = docIndex(shown);
    if (i < 0) return;
    canvas_->setSelectedStroke(-1);
    pushStrokes(withoutStrokes(host_.document().strokes(), {i}), "Delete stroke");
  };
  auto reverse = [this, docIndex](int shown) {
    if (const int i = docIndex(shown); i >= 0) pushStrokes(withReversedStroke(host_.document().strokes(), i), "Reverse stroke");
  };
  connect(canvas_, &PhotoCanvas::deleteRequested, this, remove);
  connect(canvas_, &PhotoCanvas::reverseRequested, this, reverse);
  connect(canvas_, &PhotoCanvas::strokeSelected, this, [this](int i) {
    if (strokePanel_) strokePanel_->setSelected(i);
  });
  connect(canvas_, &PhotoCanvas::alignDragged, this, [this](HandleKind kind, QPointF from, QPointF to) {
    if (!previewCamera_) dragStart_ = currentCamera();
    previewCamera_ = dragAlignmentHandle(dragStart_, headPivot(*standardHead_), kind, {from.x(), from.y()}, {to.x(), to.y()});
    refreshHead();
  });
  connect(canvas_, &PhotoCanvas::alignFinished, this, [this](HandleKind kind, QPointF from, QPointF to) {
    const Camera start = previewCamera_ ? dragStart_ : currentCamera();
    previewCamera_.reset();
    if ((to - from).manhattanLength() < 0.5) {
      refreshHead();
      return;
    }
    const Camera moved = dragAlignmentHandle(start, headPivot(*standardHead_), kind, {from.x(), from.y()}, {to.x(), to.y()});
    pushCamera(moved, kind == HandleKind::Move ? "Move head" : kind == HandleKind::Rotate ? "Rotate head" : "Scale head");
  });
  connect(canvas_, &PhotoCanvas::maskEdited, this, [this](const QImage& mask, const QString& what) {
    if (!photoLayer() || mask.isNull()) return;
    pushMask(maskFromImage(mask), what.toStdString());
  });
  // Strokes panel signals are connected in createPanels (it exists after this).
  strokePanelHooks_ = {remove, reverse};
}

void PhotoWorkspace::createPanels() {
  panel_ = new PhotoPanel(canvas_->brushRadius(), defaultDatabaseStyles().size());
  connect(panel_, &PhotoPanel::newPhotoRequested, this, &PhotoWorkspace::onNewSyntheticPhoto);
  connect(panel_, &PhotoPanel::alignRequested, this, [this] { alignAutomatically(); });
  connect(panel_, &PhotoPanel::alignByHandRequested, this, [this] { setTool(PhotoCanvas::Tool::Align); });
  connect(panel_, &PhotoPanel::brushRadiusChanged, this, [this](int v) { canvas_->setBrushRadius(v); });
  connect(panel_, &PhotoPanel::subtractToggled, this, [this](bool on) { canvas_->setSubtract(on); });
  connect(panel_, &PhotoPanel::estimateMaskRequested, this, [this] { estimateMask(); });
  connect(panel_, &PhotoPanel::clearMaskRequested, this, [this] { clearMask(); });
  connect(panel_, &PhotoPanel::cutRequested, this, [this] { applyCut(); });
  connect(panel_, &PhotoPanel::finishRequested, this, [this] { finishStrands(); });
  connect(panel_, &PhotoPanel::quickDatabaseRequested, this, [this] { useQuickDatabase(); });
  connect(panel_, &PhotoPanel::defaultDatabaseRequested, this, [this] { useDefaultDatabase(); });
  QWidget* panel = panel_;
  photoDock_ = host_.addPanel("Photo", "photoDock", panel, Qt::RightDockWidgetArea);
  strokePanel_ = new StrokePanel;
  // Scrolls when short, so the upper right column can give way to the Braid and Fields panels.
  strokesDock_ = host_.addPanel("Strokes", "strokesDock", new PanelScrollArea(strokePanel_, 4 * strokePanel_->fontMetrics().height()),
                                  Qt::RightDockWidgetArea);
  // Share the right column with the chapter-3 panels: Photo with Capture, Strokes with Head; both
  // are raised when a photo arrives.
  if (auto* capture = host_.panel("captureDock")) host_.tabifyPanels(capture, photoDock_);
  if (auto* head = host_.panel("headDock")) {
    host_.tabifyPanels(head, strokesDock_);
    // The upper tab follows the lower one: Strokes with Photo, Head with the scan workflows.
    connect(photoDock_, &QDockWidget::visibilityChanged, strokesDock_, [this](bool shown) {
      if (shown) strokesDock_->raise();
    });
    if (auto* capture = host_.panel("captureDock"))
      connect(capture, &QDockWidget::visibilityChanged, head, [head](bool shown) {
        if (shown) head->raise();
      });
  }
  connect(strokePanel_, &StrokePanel::strokeSelected, canvas_, &PhotoCanvas::setSelectedStroke);
  connect(strokePanel_, &StrokePanel::deleteRequested, this, strokePanelHooks_.first);
  connect(strokePanel_, &StrokePanel::reverseRequested, this, strokePanelHooks_.second);
  connect(strokePanel_, &StrokePanel::clearRequested, this, [this] {
    pushStrokes(withoutPhotoStrokes(host_.document().strokes(), currentPhotoIndex()), "Clear strokes");
  });
  connect(strokePanel_, &StrokePanel::updateRequested, this, [this] { updateResult(); });
}

void PhotoWorkspace::createMenu() {
  QMenu* menu = host_.addMenu("&Photo");
  menu->setObjectName("photoMenu");
  menu->addAction("New &synthetic photo…", this, &PhotoWorkspace::onNewSyntheticPhoto)
      ->setToolTip("Render a synthetic portrait (chapter 5 input); File > Import opens a real photo");
  menu->addSeparator();
  menu->addAction("&Align head automatically", this, [this] { alignAutomatically(); });
  QMenu* tools = menu->addMenu("&Tool");
  for (const auto& [tool, action] : view_->toolActions()) tools->addAction(action);
  menu->addSeparator();
  menu->addAction("&Update combined hairstyle", this, [this] { updateResult(); });
  menu->addAction("&Estimate hair mask", this, [this] { estimateMask(); });
  menu->addAction("Apply &cut", this, [this] { applyCut(); });
  QAction* finish = menu->addAction("&Finish strands", this, [this] { finishStrands(); });
  finish->setShortcut(QKeySequence("Ctrl+Return"));
  finish->setToolTip("The whole single-view pipeline: combination, cut, deformation to the photo's orientations, strand shapes");
  menu->addSeparator();
  QMenu* db = menu->addMenu("&Database");
  db->addAction("&Quick (10 examples)", this, [this] { useQuickDatabase(); });
  db->addAction("&Default (built in)", this, [this] { useDefaultDatabase(); });
  db->addAction("&Open file…", this, [this] {
       const QString path = QFileDialog::getOpenFileName(host_.hostWidget(), "Open hairstyle database", QString(),
                                                         "Hairstyle databases (*.hdb)");
       if (!path.isEmpty()) openDatabase(path);
     })->setToolTip("A database built from your own strand files with `hairdig database --from DIR --out db.hdb`");
  menu->addSeparator();
  showViewAction_ = menu->addAction("Show photo &view");
  showViewAction_->setCheckable(true);
  connect(showViewAction_, &QAction::toggled, this, [this](bool on) {
    view_->setVisible(on);
    if (!on) return;
    host_.setCentralViewShare(view_, 0.55);
    photoDock_->raise();
    strokesDock_->raise();
  });
}

void PhotoWorkspace::setTool(PhotoCanvas::Tool tool) {
  canvas_->setTool(tool);
  view_->setToolChecked(tool);
  if (photoLayer() && !showViewAction_->isChecked()) showViewAction_->setChecked(true);
  scheduleRefresh();
}

// ---------------------------------------------------------------------------------------------
// Document state

LayerId PhotoWorkspace::photoLayer() const { return photoLayerOf(host_.document()); }
LayerId PhotoWorkspace::maskLayer() const { return hairMaskLayerOf(host_.document()); }
LayerId PhotoWorkspace::resultLayer() const { return hairstyleLayerNamed(host_.document(), kCombinedLayerName); }
LayerId PhotoWorkspace::finalLayer() const { return hairstyleLayerNamed(host_.document(), kSingleViewLayerName); }
LayerId PhotoWorkspace::examplesLayer() const { return hairstyleLayerNamed(host_.document(), kSketchedExamplesLayerName); }

std::shared_ptr<const CameraPhoto> PhotoWorkspace::photoData() const { return cameraPhotoOf(host_.document(), photoLayer()); }

std::shared_ptr<const CameraPhoto> PhotoWorkspace::maskData() const {
  auto m = cameraPhotoOf(host_.document(), maskLayer());
  auto p = photoData();
  if (!m || !p || m->photo().width != p->photo().width || m->photo().height != p->photo().height) return nullptr;
  return m;
}

int PhotoWorkspace::currentPhotoIndex() const { return photoIndexOf(host_.document(), photoLayer()); }

Camera PhotoWorkspace::currentCamera() const {
  if (previewCamera_) return *previewCamera_;
  auto p = photoData();
  if (!p) return Camera{};
  if (p->camera) return *p->camera;
  return unalignedCameraGuess(p->photo().width, p->photo().height);
}

bool PhotoWorkspace::isAligned() const {
  auto p = photoData();
  return p && p->camera.has_value();
}

std::uint64_t PhotoWorkspace::resultKey(const std::vector<Stroke2D>& strokes, const Camera& c) const {
  std::uint64_t h = 1469598103934665603ULL;
  for (const Stroke2D& s : strokes) {
    if (s.kind == StrokeKind::Cut) continue;
    h = mix(h, std::uint64_t(s.kind) * 31 + std::uint64_t(s.photoIndex));
    for (const auto& p : s.points) h = mix(mix(h, floatBits(p.x())), floatBits(p.y()));
  }
  h = mix(h, std::uint64_t(c.width) << 32 | std::uint64_t(c.height));
  for (double v : {c.fx, c.fy, c.cx, c.cy}) h = mix(h, floatBits(v));
  for (int i = 0; i < 9; ++i) h = mix(h, floatBits(c.R.data()[i]));
  for (int i = 0; i < 3; ++i) h = mix(h, floatBits(c.t[i]));
  h = mix(h, std::uint64_t(reinterpret_cast<std::uintptr_t>(database_.get())));
  // Retrieval weighs the hair mask (its coverage term), so a result belongs to its mask too.
  const auto mask = maskData();
  h = mix(h, std::uint64_t(reinterpret_cast<std::uintptr_t>(mask ? mask->image.get() : nullptr)));
  return h;
}

std::vector<Stroke2D> PhotoWorkspace::guideStrokesOfCurrentPhoto() const {
  return guideStrokesOf(host_.document(), currentPhotoIndex());
}

void PhotoWorkspace::rememberCut(std::shared_ptr<const Hairstyle> cut) {
  std::erase_if(cutResults_, [](const std::weak_ptr<const Hairstyle>& w) { return w.expired(); });
  cutResults_.push_back(std::move(cut));
}

bool PhotoWorkspace::resultIsCut() const {
  const Layer* r = host_.document().find(resultLayer());
  auto hair = r ? r->get<Hairstyle>() : nullptr;
  if (!hair) return false;
  return std::any_of(cutResults_.begin(), cutResults_.end(),
                     [&hair](const std::weak_ptr<const Hairstyle>& w) { return w.lock() == hair; });
}

const StrokeModelResult* PhotoWorkspace::currentResult() const {
  auto it = results_.find(resultKey(host_.document().strokes(), currentCamera()));
  return it == results_.end() ? nullptr : it->second.get();
}

// ---------------------------------------------------------------------------------------------
// Edits

void PhotoWorkspace::pushStrokes(std::vector<Stroke2D> strokes, const std::string& text) {
  const std::uint64_t token = nextToken_++;
  strokeClock_.start();
  host_.pushCommand(std::make_unique<StrokeEditCommand>(std::move(strokes), text, token));
  requestModel(token);
}

void PhotoWorkspace::pushCamera(const Camera& camera, const std::string& text) {
  auto p = photoData();
  if (!p) return;
  auto withCamera = std::make_shared<CameraPhoto>(*p);
  withCamera->camera = camera;
  host_.pushCommand(std::make_unique<SetLayerDataCommand>(photoLayer(), std::shared_ptr<const CameraPhoto>(withCamera), text));
  host_.showMessage(QString::fromStdString(text) + (currentResult() || host_.document().strokes().empty()
                                                          ? QString()
                                                          : ": press Update in the Strokes panel to re-run the strokes"));
}

void PhotoWorkspace::pushMask(const Photo& mask, const std::string& text) {
  auto data = std::make_shared<CameraPhoto>(mask);
  LayerUpdate u;
  if (const LayerId id = maskLayer()) {
    u.layer.id = id;
  } else {
    u.layer.name = kHairMaskLayerName;
    u.layer.role = LayerRole::Intermediate;
    u.add = true;
  }
  u.layer.data = std::shared_ptr<const CameraPhoto>(data);
  std::vector<LayerUpdate> ups;
  ups.push_back(std::move(u));
  // With guide strokes the preview is recomputed with the new mask and joins this undo step.
  const bool remodel = !guideStrokesOfCurrentPhoto().empty();
  const std::uint64_t token = remodel ? nextToken_++ : 0;
  host_.pushCommand(std::make_unique<LayerUpdateCommand>(std::move(ups), text, token));
  if (remodel) {
    strokeClock_.start();
    requestModel(token);
  }
}

void PhotoWorkspace::clearMask() {
  auto p = photoData();
  if (!p || !maskLayer()) return;
  pushMask(Photo::blank(p->photo().width, p->photo().height, 1, 0), "Clear mask");
}

// ---------------------------------------------------------------------------------------------
// Background work

void PhotoWorkspace::setDatabase(std::shared_ptr<const HairstyleDatabase> db, const QString& name, bool builtIn) {
  database_ = std::move(db);
  databaseName_ = name;
  databaseBuiltIn_ = builtIn;
  databaseFile_.clear();
  pipeline_.reset();   // a new database: every stage from retrieval on runs again
  scheduleRefresh();
}

void PhotoWorkspace::setPipelineOptions(const SingleViewOptions& o) {
  pipelineOptions_ = o;
  pipeline_.reset();
  results_.clear();
}

void PhotoWorkspace::onDatabaseLoaded(const LoadedDatabase& l) {
  setDatabase(l.database, l.name, l.builtIn);
  databaseFile_ = l.file;
  host_.showMessage("hairstyle database ready: " + l.name);
}

bool PhotoWorkspace::useQuickDatabase() {
  preferQuickDatabase_ = true;
  if (host_.jobs()->isBusy()) return false;
  databaseLoader_->loadBuiltIn(true);
  return true;
}

bool PhotoWorkspace::useDefaultDatabase() {
  preferQuickDatabase_ = false;
  if (host_.jobs()->isBusy()) return false;
  databaseLoader_->loadBuiltIn(false);
  return true;
}

bool PhotoWorkspace::openDatabase(const QString& path) {
  if (host_.jobs()->isBusy()) return false;
  return databaseLoader_->open(path);
}

void PhotoWorkspace::requestModel(std::uint64_t token) {
  pendingToken_ = token;
  modelWanted_ = true;
  startModelIfIdle();
  scheduleRefresh();
}

bool PhotoWorkspace::updateResult() {
  if (!photoLayer()) return false;
  strokeClock_.start();
  requestModel(0);
  return true;
}

void PhotoWorkspace::startModelIfIdle() {
  if (!modelWanted_) return;
  JobRunner* jobs = host_.jobs();
  if (jobs->isBusy()) {
    if (modelRunning_) {
      jobs->cancel();   // a newer edit: restart with it when the job ends
      afterJobMessage_ = "updating the combined hairstyle for the latest edit…";
    }
    return;
  }
  auto photo = photoData();
  if (!photo) {
    modelWanted_ = false;
    return;
  }
  const int index = currentPhotoIndex();
  StrokeModelInputs in;
  for (const Stroke2D& s : host_.document().strokes())
    if (s.photoIndex == index && s.kind != StrokeKind::Cut) in.strokes.push_back(s);
  const bool guides = std::any_of(in.strokes.begin(), in.strokes.end(), [](const Stroke2D& s) { return s.kind == StrokeKind::Guide; });
  if (guides && !database_) {
    if (!databaseLoader_->isRunning()) databaseLoader_->loadBuiltIn(preferQuickDatabase_);
    return;
  }
  modelWanted_ = false;
  in.database = database_;
  if (!pipeline_) pipeline_ = std::make_shared<SingleViewRun>(pipelineOptions_);
  in.pipeline = pipeline_;
  in.head = standardHead_;
  in.photo = photo->image;
  in.camera = currentCamera();
  if (auto mask = maskData()) in.mask = mask->image;
  for (const Layer& l : host_.document().layers())
    if (auto c = l.get<PointCloud>(); c && !in.cloud) in.cloud = c;
  const std::uint64_t key = resultKey(host_.document().strokes(), in.camera);
  const std::uint64_t token = pendingToken_;
  auto result = std::make_shared<StrokeModelResult>();
  modelRunning_ = true;
  const std::size_t guideCount = std::size_t(std::count_if(in.strokes.begin(), in.strokes.end(), [](const Stroke2D& s) { return s.kind == StrokeKind::Guide; }));
  // A cut the user applied stays applied: the new combination is cut to the current mask too.
  auto cutMask = resultIsCut() ? maskData() : nullptr;
  auto cutStats = std::make_shared<CutStats>();
  jobs->start(
      guideCount ? QString("modelling from %1 stroke%2").arg(guideCount).arg(guideCount == 1 ? "" : "s")
                 : QString("re-projecting ponytail curves"),
      [in, result, cutMask, cutStats](Progress& p) {
        *result = runStrokeModel(in, p);
        if (cutMask && result->combined && !result->combined->empty()) {
          p.report(0.95, "cutting to the hair mask");
          result->combined = std::make_shared<const Hairstyle>(
              runCut(*result->combined, cutMask->photo(), in.camera, *in.head, in.pipeline->options().cutting, cutStats.get()));
        }
      },
      [this, result, key, token, cut = bool(cutMask), cutStats] {
        modelRunning_ = false;
        if (cut && result->combined) {
          rememberCut(result->combined);
          panel_->setCutInfo(QString("cut kept after the edit: %1 of %2 strands shortened, %3 removed (undo the cut to lift it)")
                                .arg(cutStats->strandsCut).arg(cutStats->strandsIn).arg(cutStats->strandsRemoved));
        }
        results_[key] = result;
        while (results_.size() > kResultCacheSize) results_.erase(results_.begin());
        // Apply only when the document still shows these strokes with this camera.
        if (key != resultKey(host_.document().strokes(), currentCamera())) return;
        std::vector<LayerUpdate> ups = previewLayerUpdates(host_.document(), standardHead_, *result);
        if (!ups.empty()) host_.pushCommand(std::make_unique<LayerUpdateCommand>(std::move(ups), "Update combined hairstyle", token));
        lastLatency_ = strokeClock_.isValid() ? strokeClock_.elapsed() / 1000.0 : result->totalSeconds;
        host_.showMessage(previewMessage(*result, lastLatency_));
        if (!host_.viewport()->userMovedCamera()) host_.viewport()->resetCamera();
        emit resultApplied();
        scheduleRefresh();
      },
      [this](const QString& m) {
        modelRunning_ = false;
        if (m != "cancelled") afterJobMessage_ = "modelling from strokes failed: " + m;
        scheduleRefresh();
      });
}

bool PhotoWorkspace::newSyntheticPhoto(const SyntheticPhotoOptions& options) {
  auto out = std::make_shared<SyntheticPhoto>();
  return host_.jobs()->start(
      QString("rendering a synthetic photo (%1, %2 strands)").arg(QString::fromStdString(options.preset)).arg(options.strands),
      [out, options](Progress& p) { *out = makeSyntheticPhoto(options, p); },
      [this, out, options] {
        host_.clearDocument();
        Document& doc = host_.document();
        Layer head;
        head.name = out->head->name;
        head.data = out->head;
        doc.insertLayer(std::move(head));
        Layer truth;
        truth.name = "ground truth (" + options.preset + ", seed " + std::to_string(options.seed) + ")";
        truth.data = out->truth;
        truth.display.visible = false;
        doc.insertLayer(std::move(truth));
        Layer photo;
        photo.name = "synthetic photo (" + options.preset + ", " + options.view + ")";
        Photo image = out->image;
        image.path = "synthetic.png";
        photo.data = std::make_shared<const CameraPhoto>(std::move(image));
        doc.insertLayer(std::move(photo));
        doc.title = "synthetic photo " + options.preset;
        results_.clear();
        host_.markDocumentClean();
        host_.viewport()->resetCamera();
        showViewAction_->setChecked(true);
        host_.showMessage("synthetic photo ready: align the head (Align automatically, or the Align tool), then draw strokes root to tip with the Pen (P)");
        refresh();
        canvas_->fitToView();
        emit photoReady();
      });
}

bool PhotoWorkspace::alignAutomatically() {
  auto p = photoData();
  if (!p) {
    host_.showMessage("Align needs a photo: Photo > New synthetic photo, or File > Import a .png / .jpg");
    return false;
  }
  auto found = std::make_shared<HeadAlignment>();
  return host_.jobs()->start(
      "detecting the face", [p, found](Progress&) { *found = alignHeadAutomatic(p->photo(), HeadAlignmentOptions{}); },
      [this, p, found] {
        detectedFace_ = found;
        detectedFaceImage_ = p->image;
        pushCamera(found->camera, "Align head automatically");
        // A portrait shows much more than the head: zoom onto it for drawing strokes (F shows
        // the whole photo again), unless the user has zoomed already.
        if (canvas_->isFitted()) {
          refreshHead();
          canvas_->frameHead();
        }
        host_.showMessage(QString("head aligned to the detected face (%1, roll %2°); refine with the Align tool (A) if needed")
                                .arg(found->eyesDetected ? "eyes found" : "eyes estimated from the face box")
                                .arg(found->rollDeg, 0, 'f', 1));
      },
      [this](const QString& m) {
        if (m == "cancelled") return;
        const bool noFace = m.contains("no frontal face");
        const QString text = noFace ? "No frontal face found in the photo: place the head by hand with the Align tool (A)"
                                    : "automatic alignment failed: " + m;
        afterJobMessage_ = text;
        canvas_->setHint(text);
        setTool(PhotoCanvas::Tool::Align);
      });
}

bool PhotoWorkspace::estimateMask() {
  auto p = photoData();
  const Layer* r = host_.document().find(resultLayer());
  auto hair = r ? r->get<Hairstyle>() : nullptr;
  if (!p || !hair || hair->empty()) {
    host_.showMessage("Estimate mask needs a combined hairstyle: draw strokes first (or paint the mask with the brush)");
    return false;
  }
  const Camera cam = currentCamera();
  auto mask = std::make_shared<Photo>();
  // Everything known about where the hair is: H_c's visible projection, the aligned head's skin
  // and face, the detected eyes and face box (while the camera is the detected one) and the strokes.
  auto face = detectedFace_;
  const bool faceStillApplies = face && face->eyesDetected && detectedFaceImage_ == p->image && face->camera.K() == cam.K() &&
                                face->camera.R == cam.R && face->camera.t == cam.t;
  if (!faceStillApplies) face.reset();
  auto head = standardHead_;
  std::vector<Stroke2D> strokes = guideStrokesOfCurrentPhoto();
  return host_.jobs()->start(
      "estimating the hair mask (GrabCut)",
      [p, hair, cam, mask, face, head, strokes](Progress& prog) {
        prog.report(0.1, "hair trimap from the head, the strokes and the combined hairstyle");
        HairMaskPriors priors;
        priors.camera = &cam;
        priors.head = head.get();
        priors.hair = hair.get();
        priors.strokes = strokes;
        if (face) {
          priors.eyes = {face->leftEye, face->rightEye};
          priors.faceBox = face->face;
        }
        prog.report(0.3, "GrabCut");
        *mask = automaticHairMask(p->photo(), priors, HairMaskOptions{});
      },
      [this, mask] {
        pushMask(*mask, "Estimate hair mask");
        host_.showMessage(QString("hair mask estimated (%1 % of the photo); paint with Subtract where the hair should be cut, then Apply cut")
                                .arg(100 * maskCoverage(*mask), 0, 'f', 1));
      });
}

bool PhotoWorkspace::applyCut() {
  auto mask = maskData();
  const LayerId id = resultLayer();
  const Layer* r = host_.document().find(id);
  auto hair = r ? r->get<Hairstyle>() : nullptr;
  if (!mask || !hair || hair->empty()) {
    host_.showMessage(!mask ? "Apply cut needs a hair mask: paint it with the Mask brush (B) or Estimate mask"
                              : "Apply cut needs a combined hairstyle: draw strokes first");
    return false;
  }
  const Camera cam = currentCamera();
  auto head = standardHead_;
  auto cut = std::make_shared<Hairstyle>();
  auto stats = std::make_shared<CutStats>();
  return host_.jobs()->start(
      "cutting the hairstyle to the mask",
      [hair, mask, cam, head, cut, stats, options = pipelineOptions_.cutting](Progress&) {
        *cut = runCut(*hair, mask->photo(), cam, *head, options, stats.get());
      },
      [this, id, cut, stats] {
        if (!host_.document().find(id)) return;
        rememberCut(cut);
        host_.pushCommand(std::make_unique<SetLayerDataCommand>(id, std::shared_ptr<const Hairstyle>(cut), "Cut hairstyle to mask"));
        const QString msg = QString("cut: %1 of %2 strands shortened, %3 removed, %4 kept")
                                .arg(stats->strandsCut).arg(stats->strandsIn).arg(stats->strandsRemoved).arg(stats->strandsOut);
        panel_->setCutInfo(msg);
        host_.showMessage(msg);
      });
}

bool PhotoWorkspace::finishStrands() {
  auto photo = photoData();
  const std::vector<Stroke2D> guides = guideStrokesOfCurrentPhoto();
  if (!photo || !photo->camera || guides.empty() || !database_) {
    host_.showMessage(!photo ? "Finish strands needs a photo: Photo > New synthetic photo, or File > Import"
                        : !photo->camera ? "Finish strands needs the head aligned: Align automatically, or the Align tool (A)"
                        : guides.empty() ? "Finish strands needs guide strokes: draw them root to tip with the Pen (P)"
                                         : "Finish strands needs the hairstyle database, which is still loading");
    return false;
  }
  auto mask = maskData();
  auto db = database_;
  auto head = standardHead_;
  if (!pipeline_) pipeline_ = std::make_shared<SingleViewRun>(pipelineOptions_);
  auto pipeline = pipeline_;
  SingleViewInputs in = singleViewInputs(photo->photo(), guides, *photo->camera, mask ? &mask->photo() : nullptr, nullptr, nullptr);
  auto result = std::make_shared<SingleViewResult>();
  auto overlay = std::make_shared<Photo>();
  const bool builtIn = databaseBuiltIn_;
  const std::string dbFile = databaseFile_;
  const PipelineStep step = singleViewStep(photoFileOnDisk(*photo) ? std::filesystem::absolute(photo->photo().path).string()
                                                                   : std::string("photo.png"),
                                           bool(mask), !dbFile.empty() ? dbFile : builtIn ? std::string() : "database.hdb",
                                           pipelineOptions_);
  return host_.jobs()->start(
      QString("finishing strands from %1 stroke%2").arg(guides.size()).arg(guides.size() == 1 ? "" : "s"),
      [in, pipeline, db, head, result, overlay](Progress& p) mutable {
        in.database = db.get();
        in.head = head.get();
        // The preview's stages are reused while their inputs are the same.
        pipeline->setInputs(in);
        *result = pipeline->runThrough(SingleViewStageId::ResultCheck, p);
        // The result check, drawn as `hairdig single-view` draws overlay.png.
        p.report(0.99, "drawing the result check");
        const HeadDepthMap headDepth = renderHeadDepth(*head, result->camera);
        *overlay = renderResultOverlay(in.photo, result->strands, result->camera, &headDepth, result->hairMask, result->guideStrokes,
                                       result->finalStrokeChecks);
      },
      [this, result, overlay, step, db, builtIn, dbFile, key = resultKey(host_.document().strokes(), *photo->camera)] {
        pipelineDatabase_ = builtIn || !dbFile.empty() ? nullptr : db;
        auto strands = std::make_shared<const Hairstyle>(std::move(result->strands));
        host_.pushCommand(finishStrandsCommand(host_.document(), strands, *result, currentResult(), resultIsCut(), step));
        double total = 0;
        for (const SingleViewStage& st : result->stages) total += st.seconds;
        finishKey_ = key;
        finishChecks_ = result->finalStrokeChecks;
        finishMaskIoU_ = result->maskIoU;
        resultOverlay_ = photoToImage(*overlay);
        showResultCheck();
        const auto followed = std::count_if(finishChecks_.begin(), finishChecks_.end(), [](const StrokeCheck& c) { return c.followed; });
        host_.showMessage(QString("finished: %1 strands (%2 deformed to the photo, mask from %3) in %4 s; silhouette IoU %5 "
                                    "against the hair mask; %6 of %7 strokes followed")
                                .arg(strands->strandCount()).arg(result->deformedStrands)
                                .arg(QString::fromStdString(result->maskSource)).arg(total, 0, 'f', 1)
                                .arg(result->maskIoU, 0, 'f', 2).arg(followed).arg(finishChecks_.size()));
        refreshStrokes();
      });
}

QImage PhotoWorkspace::resultOverlay() const {
  return finishKey_ != 0 && finishKey_ == resultKey(host_.document().strokes(), currentCamera()) ? resultOverlay_ : QImage();
}

void PhotoWorkspace::showResultCheck() {
  if (QAction* a = view_->overlayAction(PhotoCanvas::OverlayResult)) a->setChecked(true);
  refresh();
}

std::vector<std::string> PhotoWorkspace::writePipelineInputs(const std::string& dir) const {
  auto photo = photoData();
  if (!photo) throw std::runtime_error("the pipeline's single-view step needs the photo, which is no longer in the document");
  auto mask = maskData();
  return writeSingleViewInputs(dir, *photo, guideStrokesOfCurrentPhoto(), currentCamera(), mask.get(), pipelineDatabase_.get());
}

void PhotoWorkspace::onNewSyntheticPhoto() {
  SyntheticPhotoDialog dialog(synthDefaults_, host_.hostWidget());
  if (dialog.exec() != QDialog::Accepted) return;
  synthDefaults_ = dialog.options();
  if (!newSyntheticPhoto(synthDefaults_)) host_.showMessage("busy: wait for the running job, then try again");
}

// ---------------------------------------------------------------------------------------------
// Display

void PhotoWorkspace::scheduleRefresh() {
  if (refreshQueued_) return;
  refreshQueued_ = true;
  QTimer::singleShot(0, this, [this] {
    refreshQueued_ = false;
    refresh();
  });
}

// ---------------------------------------------------------------------------------------------
// Display (gui/PhotoPresenter)

void PhotoWorkspace::refresh() { presenter_->refresh(); }
void PhotoWorkspace::refreshHead() { presenter_->refreshHead(); }
void PhotoWorkspace::refreshStrands() { presenter_->refreshStrands(); }
void PhotoWorkspace::refreshStrokes() { presenter_->refreshStrokes(); }
void PhotoWorkspace::refreshOrientation() { presenter_->refreshOrientation(); }
void PhotoWorkspace::updateActions() { presenter_->updateActions(); }

}  // namespace hairdig
