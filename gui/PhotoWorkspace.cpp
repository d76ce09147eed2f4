#include "gui/PhotoWorkspace.h"

#include "algorithms/singleview/HairMask.h"
#include "algorithms/singleview/HeadAlignment.h"
#include "algorithms/singleview/OrientationMap2D.h"
#include "algorithms/singleview/SingleViewPipeline.h"
#include "algorithms/singleview/StandardHead.h"
#include "algorithms/synth/DefaultHead.h"
#include "algorithms/synth/HairstyleSynthesizer.h"
#include "gui/JobRunner.h"
#include "gui/WorkspaceHost.h"
#include "gui/PanelScrollArea.h"
#include "gui/PhotoImages.h"
#include "gui/PhotoLayers.h"
#include "gui/PhotoPanel.h"
#include "gui/PhotoProjection.h"
#include "gui/PhotoView.h"
#include "gui/SingleViewRecording.h"
#include "gui/SyntheticPhotoDialog.h"
#include "gui/StrokePanel.h"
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

constexpr std::size_t kCanvasStrandLimit = 1500;   // strands projected onto the photo view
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

PhotoWorkspace::PhotoWorkspace(WorkspaceHost& window) : QObject(window.hostWidget()), window_(window) {
  standardHead_ = std::make_shared<const HeadModel>(defaultHead());
  createView();
  createPanels();
  createMenu();
  observer_ = window_.document().addObserver([this](const DocumentChange&) { scheduleRefresh(); });
  connect(window_.jobs(), &JobRunner::finished, this, [this](bool, const QString&) {
    QTimer::singleShot(0, this, [this] {
      // After the window's own "... failed" text, which is set by a later slot of this signal.
      if (!afterJobMessage_.isEmpty()) window_.showMessage(afterJobMessage_);
      afterJobMessage_.clear();
      startModelIfIdle();
      refreshOrientation();
      updateActions();
    });
  });
  connect(window_.jobs(), &JobRunner::started, this, [this](const QString&) { updateActions(); });
  refresh();
}

PhotoWorkspace::~PhotoWorkspace() { window_.document().removeObserver(observer_); }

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
  window_.addCentralView(view_);
  view_->hide();

  connect(canvas_, &PhotoCanvas::strokeDrawn, this, [this](const QPolygonF& pts, bool example) {
    Stroke2D s;
    s.kind = example ? StrokeKind::Example : StrokeKind::Guide;
    s.photoIndex = currentPhotoIndex();
    for (const QPointF& q : pts) s.points.emplace_back(float(q.x()), float(q.y()));
    std::vector<Stroke2D> all = window_.document().strokes();
    all.push_back(std::move(s));
    pushStrokes(std::move(all), example ? "Draw ponytail curve" : "Draw stroke");
  });
  // Canvas indices are indices into the strokes shown (those of the current photo).
  auto docIndex = [this](int shown) {
    const auto& all = window_.document().strokes();
    const int photo = currentPhotoIndex();
    int k = 0;
    for (std::size_t i = 0; i < all.size(); ++i)
      if (all[i].photoIndex == photo && all[i].kind != StrokeKind::Cut && k++ == shown) return int(i);
    return -1;
  };
  connect(canvas_, &PhotoCanvas::strokeChanged, this, [this, docIndex](int shown, const QPolygonF& pts) {
    const int i = docIndex(shown);
    if (i < 0) return;
    std::vector<Stroke2D> all = window_.document().strokes();
    all[std::size_t(i)].points.clear();
    for (const QPointF& q : pts) all[std::size_t(i)].points.emplace_back(float(q.x()), float(q.y()));
    pushStrokes(std::move(all), "Move stroke points");
  });
  connect(canvas_, &PhotoCanvas::strokesErased, this, [this, docIndex](const QVector<int>& shown) {
    std::vector<int> gone;
    for (int s : shown) gone.push_back(docIndex(s));
    std::vector<Stroke2D> all, old = window_.document().strokes();
    for (std::size_t i = 0; i < old.size(); ++i)
      if (std::find(gone.begin(), gone.end(), int(i)) == gone.end()) all.push_back(old[i]);
    pushStrokes(std::move(all), gone.size() == 1 ? "Erase stroke" : "Erase " + std::to_string(gone.size()) + " strokes");
  });
  auto remove = [this, docIndex](int shown) {
    const int i = docIndex(shown);
    if (i < 0) return;
    std::vector<Stroke2D> all = window_.document().strokes();
    all.erase(all.begin() + i);
    canvas_->setSelectedStroke(-1);
    pushStrokes(std::move(all), "Delete stroke");
  };
  auto reverse = [this, docIndex](int shown) {
    const int i = docIndex(shown);
    if (i < 0) return;
    std::vector<Stroke2D> all = window_.document().strokes();
    all[std::size_t(i)].reverse();
    pushStrokes(std::move(all), "Reverse stroke");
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
  photoDock_ = window_.addPanel("Photo", "photoDock", panel, Qt::RightDockWidgetArea);
  strokePanel_ = new StrokePanel;
  // Scrolls when short, so the upper right column can give way to the Braid and Fields panels.
  strokesDock_ = window_.addPanel("Strokes", "strokesDock", new PanelScrollArea(strokePanel_, 4 * strokePanel_->fontMetrics().height()),
                                  Qt::RightDockWidgetArea);
  // Share the right column with the chapter-3 panels: Photo with Capture, Strokes with Head; both
  // are raised when a photo arrives.
  if (auto* capture = window_.panel("captureDock")) window_.tabifyPanels(capture, photoDock_);
  if (auto* head = window_.panel("headDock")) {
    window_.tabifyPanels(head, strokesDock_);
    // The upper tab follows the lower one: Strokes with Photo, Head with the scan workflows.
    connect(photoDock_, &QDockWidget::visibilityChanged, strokesDock_, [this](bool shown) {
      if (shown) strokesDock_->raise();
    });
    if (auto* capture = window_.panel("captureDock"))
      connect(capture, &QDockWidget::visibilityChanged, head, [head](bool shown) {
        if (shown) head->raise();
      });
  }
  connect(strokePanel_, &StrokePanel::strokeSelected, canvas_, &PhotoCanvas::setSelectedStroke);
  connect(strokePanel_, &StrokePanel::deleteRequested, this, strokePanelHooks_.first);
  connect(strokePanel_, &StrokePanel::reverseRequested, this, strokePanelHooks_.second);
  connect(strokePanel_, &StrokePanel::clearRequested, this, [this] {
    std::vector<Stroke2D> keep;
    const int photo = currentPhotoIndex();
    for (const Stroke2D& s : window_.document().strokes())
      if (s.photoIndex != photo || s.kind == StrokeKind::Cut) keep.push_back(s);
    pushStrokes(std::move(keep), "Clear strokes");
  });
  connect(strokePanel_, &StrokePanel::updateRequested, this, [this] { updateResult(); });
}

void PhotoWorkspace::createMenu() {
  QMenu* menu = window_.addMenu("&Photo");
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
       const QString path = QFileDialog::getOpenFileName(window_.hostWidget(), "Open hairstyle database", QString(),
                                                         "Hairstyle databases (*.hdb)");
       if (!path.isEmpty()) openDatabase(path);
     })->setToolTip("A database built from your own strand files with `hairdig database --from DIR --out db.hdb`");
  menu->addSeparator();
  showViewAction_ = menu->addAction("Show photo &view");
  showViewAction_->setCheckable(true);
  connect(showViewAction_, &QAction::toggled, this, [this](bool on) {
    view_->setVisible(on);
    if (!on) return;
    window_.setCentralViewShare(view_, 0.55);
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

LayerId PhotoWorkspace::photoLayer() const { return photoLayerOf(window_.document()); }
LayerId PhotoWorkspace::maskLayer() const { return hairMaskLayerOf(window_.document()); }
LayerId PhotoWorkspace::resultLayer() const { return hairstyleLayerNamed(window_.document(), kCombinedLayerName); }
LayerId PhotoWorkspace::finalLayer() const { return hairstyleLayerNamed(window_.document(), kSingleViewLayerName); }
LayerId PhotoWorkspace::examplesLayer() const { return hairstyleLayerNamed(window_.document(), kSketchedExamplesLayerName); }

std::shared_ptr<const CameraPhoto> PhotoWorkspace::photoData() const { return cameraPhotoOf(window_.document(), photoLayer()); }

std::shared_ptr<const CameraPhoto> PhotoWorkspace::maskData() const {
  auto m = cameraPhotoOf(window_.document(), maskLayer());
  auto p = photoData();
  if (!m || !p || m->photo().width != p->photo().width || m->photo().height != p->photo().height) return nullptr;
  return m;
}

int PhotoWorkspace::currentPhotoIndex() const { return photoIndexOf(window_.document(), photoLayer()); }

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
  return guideStrokesOf(window_.document(), currentPhotoIndex());
}

void PhotoWorkspace::rememberCut(std::shared_ptr<const Hairstyle> cut) {
  std::erase_if(cutResults_, [](const std::weak_ptr<const Hairstyle>& w) { return w.expired(); });
  cutResults_.push_back(std::move(cut));
}

bool PhotoWorkspace::resultIsCut() const {
  const Layer* r = window_.document().find(resultLayer());
  auto hair = r ? r->get<Hairstyle>() : nullptr;
  if (!hair) return false;
  return std::any_of(cutResults_.begin(), cutResults_.end(),
                     [&hair](const std::weak_ptr<const Hairstyle>& w) { return w.lock() == hair; });
}

const StrokeModelResult* PhotoWorkspace::currentResult() const {
  auto it = results_.find(resultKey(window_.document().strokes(), currentCamera()));
  return it == results_.end() ? nullptr : it->second.get();
}

// ---------------------------------------------------------------------------------------------
// Edits

void PhotoWorkspace::pushStrokes(std::vector<Stroke2D> strokes, const std::string& text) {
  const std::uint64_t token = nextToken_++;
  strokeClock_.start();
  window_.pushCommand(std::make_unique<StrokeEditCommand>(std::move(strokes), text, token));
  requestModel(token);
}

void PhotoWorkspace::pushCamera(const Camera& camera, const std::string& text) {
  auto p = photoData();
  if (!p) return;
  auto withCamera = std::make_shared<CameraPhoto>(*p);
  withCamera->camera = camera;
  window_.pushCommand(std::make_unique<SetLayerDataCommand>(photoLayer(), std::shared_ptr<const CameraPhoto>(withCamera), text));
  window_.showMessage(QString::fromStdString(text) + (currentResult() || window_.document().strokes().empty()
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
  window_.pushCommand(std::make_unique<LayerUpdateCommand>(std::move(ups), text, token));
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

void PhotoWorkspace::startDatabaseJob(bool quick) {
  auto db = std::make_shared<HairstyleDatabase>();
  auto built = std::make_shared<bool>(false);
  auto head = standardHead_;
  databaseRunning_ = true;
  const bool ok = window_.jobs()->start(
      quick ? "building the quick hairstyle database" : "loading the default hairstyle database",
      [db, built, head, quick](Progress& p) {
        if (quick) *db = buildQuickDatabase(*head, QuickDatabaseOptions{}, p);
        else *db = loadOrBuildDefaultDatabase(defaultDatabaseCacheDir(), p, built.get());
      },
      [this, db, built, quick] {
        databaseRunning_ = false;
        const QString name = quick ? QString("quick, %1 examples").arg(db->size())
                                   : QString("default, %1 examples%2").arg(db->size()).arg(*built ? ", built and cached" : "");
        setDatabase(db, name, !quick);
        window_.showMessage("hairstyle database ready: " + name);
      },
      [this](const QString& m) {
        databaseRunning_ = false;
        modelWanted_ = false;
        afterJobMessage_ = "hairstyle database not available: " + m;
      });
  if (!ok) databaseRunning_ = false;
}

bool PhotoWorkspace::useQuickDatabase() {
  preferQuickDatabase_ = true;
  if (window_.jobs()->isBusy()) return false;
  startDatabaseJob(true);
  return true;
}

bool PhotoWorkspace::useDefaultDatabase() {
  preferQuickDatabase_ = false;
  if (window_.jobs()->isBusy()) return false;
  startDatabaseJob(false);
  return true;
}

bool PhotoWorkspace::openDatabase(const QString& path) {
  if (window_.jobs()->isBusy()) return false;
  auto db = std::make_shared<HairstyleDatabase>();
  auto head = standardHead_;
  const std::string file = path.toStdString();
  databaseRunning_ = true;
  const bool ok = window_.jobs()->start(
      "opening the hairstyle database " + QFileInfo(path).fileName(),
      [db, head, file](Progress&) {
        *db = readHairstyleDatabase(file);
        checkDatabase(*db, *head, file);
      },
      [this, db, path, file] {
        databaseRunning_ = false;
        setDatabase(db, QString("%1, %2 examples").arg(QFileInfo(path).fileName()).arg(db->size()));
        databaseFile_ = std::filesystem::absolute(file).string();
        window_.showMessage("hairstyle database ready: " + databaseName_);
      },
      [this](const QString& m) {
        databaseRunning_ = false;
        afterJobMessage_ = "cannot use the hairstyle database: " + m;
      });
  if (!ok) databaseRunning_ = false;
  return ok;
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
  JobRunner* jobs = window_.jobs();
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
  for (const Stroke2D& s : window_.document().strokes())
    if (s.photoIndex == index && s.kind != StrokeKind::Cut) in.strokes.push_back(s);
  const bool guides = std::any_of(in.strokes.begin(), in.strokes.end(), [](const Stroke2D& s) { return s.kind == StrokeKind::Guide; });
  if (guides && !database_) {
    if (!databaseRunning_) startDatabaseJob(preferQuickDatabase_);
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
  for (const Layer& l : window_.document().layers())
    if (auto c = l.get<PointCloud>(); c && !in.cloud) in.cloud = c;
  const std::uint64_t key = resultKey(window_.document().strokes(), in.camera);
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
        if (key != resultKey(window_.document().strokes(), currentCamera())) return;
        std::vector<LayerUpdate> ups;
        if (!window_.document().firstOfKind(LayerKind::Head)) {
          LayerUpdate u;
          u.layer.name = standardHead_->name;
          u.layer.data = standardHead_;
          u.add = true;
          ups.push_back(std::move(u));
        }
        auto layerUpdate = [&](LayerId id, const char* name, std::shared_ptr<const Hairstyle> data, bool example) {
          if (!data) {
            if (!id) return;
            data = std::make_shared<const Hairstyle>();
          }
          LayerUpdate u;
          if (id) {
            const Layer* l = window_.document().find(id);
            if (l && l->data == LayerData(data)) return;
            u.layer.id = id;
          } else {
            u.add = true;
            u.layer.name = name;
            u.layer.role = LayerRole::Result;
            u.layer.display.colorMode = example ? "solid" : "file";
            if (example) u.layer.display.solidColor = Eigen::Vector3f(1.f, 0.45f, 0.85f);
          }
          u.layer.data = std::move(data);
          ups.push_back(std::move(u));
        };
        layerUpdate(resultLayer(), kCombinedLayerName, result->combined, false);
        layerUpdate(examplesLayer(), kSketchedExamplesLayerName, result->examples, true);
        if (!ups.empty()) window_.pushCommand(std::make_unique<LayerUpdateCommand>(std::move(ups), "Update combined hairstyle", token));
        lastLatency_ = strokeClock_.isValid() ? strokeClock_.elapsed() / 1000.0 : result->totalSeconds;
        QString msg;
        if (result->combined)
          msg = QString("combined hairstyle: %1 strands from %2 retrieved examples (%3 s after the edit: retrieval %4 ms, combination %5 s, growth %6 s)")
                    .arg(result->combined->strandCount()).arg(result->matches.size()).arg(lastLatency_, 0, 'f', 2)
                    .arg(int(std::lround(result->retrievalSeconds * 1000))).arg(result->combinationSeconds, 0, 'f', 2)
                    .arg(result->growthSeconds, 0, 'f', 2);
        else msg = result->examples ? QString("%1 ponytail curves re-projected into 3-D").arg(result->examples->strandCount())
                                    : QString("no strokes: the result is empty");
        window_.showMessage(msg);
        if (!window_.viewport()->userMovedCamera()) window_.viewport()->resetCamera();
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
  return window_.jobs()->start(
      QString("rendering a synthetic photo (%1, %2 strands)").arg(QString::fromStdString(options.preset)).arg(options.strands),
      [out, options](Progress& p) { *out = makeSyntheticPhoto(options, p); },
      [this, out, options] {
        window_.clearDocument();
        Document& doc = window_.document();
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
        window_.markDocumentClean();
        window_.viewport()->resetCamera();
        showViewAction_->setChecked(true);
        window_.showMessage("synthetic photo ready: align the head (Align automatically, or the Align tool), then draw strokes root to tip with the Pen (P)");
        refresh();
        canvas_->fitToView();
        emit photoReady();
      });
}

bool PhotoWorkspace::alignAutomatically() {
  auto p = photoData();
  if (!p) {
    window_.showMessage("Align needs a photo: Photo > New synthetic photo, or File > Import a .png / .jpg");
    return false;
  }
  auto found = std::make_shared<HeadAlignment>();
  return window_.jobs()->start(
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
        window_.showMessage(QString("head aligned to the detected face (%1, roll %2°); refine with the Align tool (A) if needed")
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
  const Layer* r = window_.document().find(resultLayer());
  auto hair = r ? r->get<Hairstyle>() : nullptr;
  if (!p || !hair || hair->empty()) {
    window_.showMessage("Estimate mask needs a combined hairstyle: draw strokes first (or paint the mask with the brush)");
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
  return window_.jobs()->start(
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
        window_.showMessage(QString("hair mask estimated (%1 % of the photo); paint with Subtract where the hair should be cut, then Apply cut")
                                .arg(100 * maskCoverage(*mask), 0, 'f', 1));
      });
}

bool PhotoWorkspace::applyCut() {
  auto mask = maskData();
  const LayerId id = resultLayer();
  const Layer* r = window_.document().find(id);
  auto hair = r ? r->get<Hairstyle>() : nullptr;
  if (!mask || !hair || hair->empty()) {
    window_.showMessage(!mask ? "Apply cut needs a hair mask: paint it with the Mask brush (B) or Estimate mask"
                              : "Apply cut needs a combined hairstyle: draw strokes first");
    return false;
  }
  const Camera cam = currentCamera();
  auto head = standardHead_;
  auto cut = std::make_shared<Hairstyle>();
  auto stats = std::make_shared<CutStats>();
  return window_.jobs()->start(
      "cutting the hairstyle to the mask",
      [hair, mask, cam, head, cut, stats, options = pipelineOptions_.cutting](Progress&) {
        *cut = runCut(*hair, mask->photo(), cam, *head, options, stats.get());
      },
      [this, id, cut, stats] {
        if (!window_.document().find(id)) return;
        rememberCut(cut);
        window_.pushCommand(std::make_unique<SetLayerDataCommand>(id, std::shared_ptr<const Hairstyle>(cut), "Cut hairstyle to mask"));
        const QString msg = QString("cut: %1 of %2 strands shortened, %3 removed, %4 kept")
                                .arg(stats->strandsCut).arg(stats->strandsIn).arg(stats->strandsRemoved).arg(stats->strandsOut);
        panel_->setCutInfo(msg);
        window_.showMessage(msg);
      });
}

bool PhotoWorkspace::finishStrands() {
  auto photo = photoData();
  const std::vector<Stroke2D> guides = guideStrokesOfCurrentPhoto();
  if (!photo || !photo->camera || guides.empty() || !database_) {
    window_.showMessage(!photo ? "Finish strands needs a photo: Photo > New synthetic photo, or File > Import"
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
  const bool builtIn = databaseBuiltIn_;
  const std::string dbFile = databaseFile_;
  const PipelineStep step = singleViewStep(photoFileOnDisk(*photo) ? std::filesystem::absolute(photo->photo().path).string()
                                                                   : std::string("photo.png"),
                                           bool(mask), !dbFile.empty() ? dbFile : builtIn ? std::string() : "database.hdb",
                                           pipelineOptions_);
  return window_.jobs()->start(
      QString("finishing strands from %1 stroke%2").arg(guides.size()).arg(guides.size() == 1 ? "" : "s"),
      [in, pipeline, db, head, result](Progress& p) mutable {
        in.database = db.get();
        in.head = head.get();
        // The preview's stages are reused while their inputs are the same.
        pipeline->setInputs(in);
        *result = pipeline->runThrough(SingleViewStageId::ResultCheck, p);
      },
      [this, result, step, db, builtIn, dbFile, key = resultKey(window_.document().strokes(), *photo->camera)] {
        pipelineDatabase_ = builtIn || !dbFile.empty() ? nullptr : db;
        auto macro = std::make_unique<MacroCommand>("Finish strands");
        auto strands = std::make_shared<const Hairstyle>(std::move(result->strands));
        if (const LayerId id = finalLayer()) {
          macro->add(std::make_unique<SetLayerDataCommand>(id, strands, "Finish strands"));
        } else {
          Layer l;
          l.name = kSingleViewLayerName;
          l.role = LayerRole::Result;
          l.data = strands;
          macro->add(std::make_unique<AddLayerCommand>(std::move(l)));
        }
        // The preview shows what Finish combined: when it is stale (the camera moved without Update),
        // it takes the pipeline's H_c, so the two never disagree about the chosen examples.
        const StrokeModelResult* shown = currentResult();
        const bool stale = !shown || shown->matches.size() != result->matches.size() ||
                           !std::equal(shown->matches.begin(), shown->matches.end(), result->matches.begin(),
                                       [](const RetrievalMatch& a, const RetrievalMatch& b) {
                                         return a.example == b.example && a.strand == b.strand;
                                       });
        if (const LayerId id = resultLayer(); id && stale && !resultIsCut())
          macro->add(std::make_unique<SetLayerDataCommand>(
              id, std::make_shared<const Hairstyle>(colourByLabel(result->combined, result->combination.labels)),
              "Update combined hairstyle"));
        if (const Layer* c = window_.document().find(resultLayer()); c && c->display.visible) {
          LayerDisplay d = c->display;
          d.visible = false;   // the finished strands replace the combination in view; tick it to compare
          macro->add(std::make_unique<SetLayerDisplayCommand>(c->id, d));
        }
        std::vector<PipelineStep> steps = window_.document().pipeline();
        steps.push_back(step);
        macro->add(std::make_unique<SetPipelineCommand>(std::move(steps)));
        window_.pushCommand(std::move(macro));
        double total = 0;
        for (const SingleViewStage& st : result->stages) total += st.seconds;
        finishKey_ = key;
        finishChecks_ = result->finalStrokeChecks;
        finishMaskIoU_ = result->maskIoU;
        const auto followed = std::count_if(finishChecks_.begin(), finishChecks_.end(), [](const StrokeCheck& c) { return c.followed; });
        window_.showMessage(QString("finished: %1 strands (%2 deformed to the photo, mask from %3) in %4 s; silhouette IoU %5 "
                                    "against the hair mask; %6 of %7 strokes followed")
                                .arg(strands->strandCount()).arg(result->deformedStrands)
                                .arg(QString::fromStdString(result->maskSource)).arg(total, 0, 'f', 1)
                                .arg(result->maskIoU, 0, 'f', 2).arg(followed).arg(finishChecks_.size()));
        refreshStrokes();
      });
}

std::vector<std::string> PhotoWorkspace::writePipelineInputs(const std::string& dir) const {
  auto photo = photoData();
  if (!photo) throw std::runtime_error("the pipeline's single-view step needs the photo, which is no longer in the document");
  auto mask = maskData();
  return writeSingleViewInputs(dir, *photo, guideStrokesOfCurrentPhoto(), currentCamera(), mask.get(), pipelineDatabase_.get());
}

void PhotoWorkspace::refreshOrientation() {
  if (!(canvas_->overlays() & PhotoCanvas::OverlayOrientation) || orientationRunning_) return;
  auto p = photoData();
  if (!p) return;
  auto m = maskData();
  const std::pair<const void*, const void*> key{p.get(), m.get()};
  if (key == orientationKey_) return;
  if (window_.jobs()->isBusy()) return;   // retried when the running job ends
  auto image = std::make_shared<QImage>();
  orientationRunning_ = true;
  const bool started = window_.jobs()->start(
      "computing the 2-D orientation map",
      [p, m, image](Progress& prog) {
        const OrientationMap map = computeOrientationMap(p->photo(), m ? &m->photo() : nullptr, OrientationMap2DOptions{}, prog);
        *image = orientationToImage(map);
      },
      [this, image, key] {
        orientationRunning_ = false;
        orientationKey_ = key;
        orientationImage_ = *image;
        canvas_->setOrientationImage(orientationImage_);
        window_.showMessage(key.second ? "orientation map inside the hair mask: hue = direction, opacity = confidence"
                                       : "orientation map of the whole photo (paint or estimate a hair mask to restrict it)");
      },
      [this](const QString&) { orientationRunning_ = false; });
  if (!started) orientationRunning_ = false;
}

void PhotoWorkspace::onNewSyntheticPhoto() {
  SyntheticPhotoDialog dialog(synthDefaults_, window_.hostWidget());
  if (dialog.exec() != QDialog::Accepted) return;
  synthDefaults_ = dialog.options();
  if (!newSyntheticPhoto(synthDefaults_)) window_.showMessage("busy: wait for the running job, then try again");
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

void PhotoWorkspace::refresh() {
  auto p = photoData();
  if (p.get() != shownPhoto_) {
    const bool newImage = !shownPhoto_ || !p || shownPhoto_->image != p->image;
    shownPhoto_ = p.get();
    if (newImage) {
      photoImage_ = p ? photoToImage(p->photo()) : QImage();
      canvas_->setPhoto(photoImage_);
      orientationKey_ = {nullptr, nullptr};
      canvas_->setOrientationImage({});
    }
    if (p && !showViewAction_->isChecked()) showViewAction_->setChecked(true);
    if (!p && showViewAction_->isChecked()) showViewAction_->setChecked(false);
  }
  auto m = maskData();
  if (m.get() != shownMask_) {
    shownMask_ = m.get();
    canvas_->setMaskImage(m ? photoToImage(m->photo()) : QImage());
  }
  refreshHead();
  refreshStrands();
  refreshStrokes();
  refreshOrientation();
  updateActions();
}

void PhotoWorkspace::refreshHead() {
  auto p = photoData();
  if (!p) {
    canvas_->setHeadLines({}, {});
    canvas_->setHandles({}, false);
    return;
  }
  if (wireframeHead_ != standardHead_.get()) {
    wireframe_ = headWireframe(*standardHead_);
    wireframeHead_ = standardHead_.get();
  }
  const Camera cam = currentCamera();
  const ProjectedHead head = projectHeadWireframe(wireframe_, cam);
  canvas_->setHeadLines(head.contours, head.hairline);
  canvas_->setHandles(alignmentHandles(cam, headPivot(*standardHead_)), true);
}

void PhotoWorkspace::refreshStrands() {
  const Layer* r = window_.document().find(resultLayer());
  auto hair = r && r->display.visible ? r->get<Hairstyle>() : nullptr;
  if (!hair || !photoData()) {
    canvas_->setStrandPaths({}, {});
    return;
  }
  const Camera cam = currentCamera();
  // Points hidden behind the head are not drawn (the depth map is cached per camera; while a
  // handle is dragged the last one is reused).
  if (!previewCamera_) {
    const std::uint64_t key = resultKey({}, cam);
    if (key != depthKey_ || !headDepth_) {
      headDepth_ = std::make_shared<const HeadDepthMap>(renderHeadDepth(*standardHead_, cam));
      depthKey_ = key;
    }
  }
  const ProjectedStrands shown = projectStrands(*hair, cam, previewCamera_ ? nullptr : headDepth_.get(), kCanvasStrandLimit);
  canvas_->setStrandPaths(shown.paths, shown.colors);
}

void PhotoWorkspace::refreshStrokes() {
  const auto& all = window_.document().strokes();
  const int photo = currentPhotoIndex();
  const StrokeModelResult* result = currentResult();
  const Camera cam = currentCamera();
  QVector<PhotoCanvas::CanvasStroke> shown;
  QVector<StrokePanelEntry> entries;
  int guide = 0, example = 0;
  for (std::size_t i = 0; i < all.size(); ++i) {
    const Stroke2D& s = all[i];
    if (s.photoIndex != photo || s.kind == StrokeKind::Cut) continue;
    PhotoCanvas::CanvasStroke c;
    for (const auto& q : s.points) c.points << QPointF(q.x(), q.y());
    c.example = s.kind == StrokeKind::Example;
    StrokePanelEntry e;
    if (c.example) {
      c.color = QColor(255, 115, 215);
      c.label = QString("P%1").arg(++example);
      e.title = QString("%1  ponytail curve").arg(c.label);
      e.detail = result && result->examples ? "re-projected into 3-D (sketched examples layer)" : "waiting for the re-projection";
      e.thumbnail = retrievalThumbnail(Hairstyle{}, -1, cam, s, c.color, 96, photoImage_);
    } else {
      const int label = guide++;
      c.color = toQColor(labelColor(label));
      c.label = QString::number(label + 1);
      e.title = QString("%1  guide stroke").arg(c.label);
      const RetrievalMatch* m = nullptr;
      if (result)
        for (std::size_t g = 0; g < result->guideStrokes.size(); ++g)
          if (result->guideStrokes[g] == int(i) && g < result->matches.size()) m = &result->matches[g];
      if (m && database_ && m->example >= 0 && std::size_t(m->example) < database_->size()) {
        const DatabaseExample& ex = database_->examples[std::size_t(m->example)];
        e.title = QString("%1  %2%3").arg(c.label, QString::fromStdString(ex.name), ex.mirrored ? " (mirrored)" : "");
        e.detail = QString("strand %1 · %2 px mean distance").arg(m->strand).arg(m->samples ? m->cost / m->samples : m->cost, 0, 'f', 1);
        e.thumbnail = retrievalThumbnail(ex.strands, m->strand, cam, s, c.color, 96, photoImage_);
        // The finished strands' check when Finish ran on these strokes, else the preview's.
        std::size_t g = 0;
        while (g < result->guideStrokes.size() && result->guideStrokes[g] != int(i)) ++g;
        const std::vector<StrokeCheck>& checks =
            finishKey_ == resultKey(all, cam) && !finishChecks_.empty() ? finishChecks_ : result->strokeChecks;
        if (g < checks.size() && !checks[g].followed) {
          e.notFollowed = true;
          e.checkText = QString::fromStdString(describeStrokeCheck(g, checks[g]));
        }
      } else {
        e.detail = isModelPending() ? "retrieving…" : "not retrieved for this camera (Update)";
        e.thumbnail = retrievalThumbnail(Hairstyle{}, -1, cam, s, c.color, 96, photoImage_);
      }
    }
    e.color = c.color;
    shown.push_back(c);
    entries.push_back(e);
  }
  canvas_->setStrokes(shown);
  strokePanel_->setEntries(entries);
  QString status;
  bool stale = false;
  if (!photoData()) status = "No photo: Photo > New synthetic photo, or File > Import a portrait.";
  else if (entries.isEmpty()) status = "Draw strokes on the photo with the Pen (P), root to tip.";
  else if (isModelPending()) status = "Updating the combined hairstyle in the background…";
  else if (result) {
    status = result->combined ? QString("Combined hairstyle: %1 strands from %2 strokes (%3 s).")
                                    .arg(result->combined->strandCount()).arg(result->matches.size())
                                    .arg(result->totalSeconds, 0, 'f', 2)
                              : QString("Ponytail curves re-projected.");
    if (finishKey_ == resultKey(all, cam) && !finishChecks_.empty())
      status += QString(" Finished strands: silhouette IoU %1 against the hair mask.").arg(finishMaskIoU_, 0, 'f', 2);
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
  strokePanel_->setStatus(status, stale);
}

void PhotoWorkspace::updateActions() {
  auto p = photoData();
  const bool busy = window_.jobs()->isBusy();
  if (p) {
    // The file's name (its folder in the tooltip): a long path would wrap the row.
    const QString path = QString::fromStdString(p->photo().path);
    panel_->setPhotoInfo(QString("%1 × %2 px%3").arg(p->photo().width).arg(p->photo().height)
                             .arg(path.isEmpty() ? QString() : " · " + QFileInfo(path).fileName()),
                         path);
  } else {
    panel_->setPhotoInfo("No photo. Render a synthetic one, or File > Import a .png / .jpg portrait.", QString());
  }
  if (!p) panel_->setAlignInfo("—");
  else if (p->camera) {
    panel_->setAlignInfo(QString("Aligned: focal %1 px, head %2 mm from the camera.")
                            .arg(p->camera->fx, 0, 'f', 0).arg(p->camera->toCamera(headPivot(*standardHead_)).z(), 0, 'f', 0));
  } else {
    panel_->setAlignInfo("Not aligned yet: the head is a centred guess.");
  }
  const Layer* r = window_.document().find(resultLayer());
  const bool hasHair = r && r->get<Hairstyle>() && !r->get<Hairstyle>()->empty();
  panel_->setAvailable(p && !busy, !busy && hasHair, !busy && hasHair && maskData(), !busy && hasHair && isAligned());
  // The hint follows the state; a job's own report (cut applied, cut kept) stays until the next hint.
  static const QString kNoHairHint = "Draw strokes first; then paint or estimate the mask and apply the cut.";
  static const QString kMaskHint = "Estimate the mask or paint it (Add / Subtract), then Apply cut.";
  static const QString kCutHint = "Paint with Subtract where the hair should end, then Apply cut.";
  const QString hint = !hasHair ? kNoHairHint : maskData() ? kCutHint : kMaskHint;
  const QString now = panel_->cutInfo();
  if (now.isEmpty() || !hasHair || now == kNoHairHint || now == kMaskHint || now == kCutHint) panel_->setCutInfo(hint);
  panel_->setDatabaseInfo(database_ ? QString("Using: %1").arg(databaseName_)
                                   : QString("None loaded yet: the %1 one is loaded on the first stroke.")
                                         .arg(preferQuickDatabase_ ? "quick" : "default"));
  if (p && !canvas_->photo().isNull() && canvas_->tool() != PhotoCanvas::Tool::Align && !isAligned())
    canvas_->setHint("Align the head first: Align automatically, or the Align tool (A)");
  else if (p && window_.document().strokes().empty() && canvas_->tool() != PhotoCanvas::Tool::GuidePen)
    canvas_->setHint(isAligned() ? "Head aligned. Draw strokes root to tip with the Pen (P)" : "Drag the ring, knob and squares to fit the head to the photo");
  else if (canvas_->tool() == PhotoCanvas::Tool::GuidePen)
    canvas_->setHint("Pen: draw from the root toward the tip");
  else
    canvas_->setHint(QString());
}

}  // namespace hairdig
