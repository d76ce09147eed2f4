#include "gui/MainWindow.h"

#include "gui/BraidWorkspace.h"
#include "gui/CapturePanel.h"
#include "gui/CaptureWorkflow.h"
#include "io/PointCloudPly.h"
#include "gui/DocumentScene.h"
#include "gui/ExampleDialog.h"
#include "gui/FileFormats.h"
#include "gui/HeadPanel.h"
#include "gui/HighlightOverlay.h"
#include "gui/JobRunner.h"
#include "gui/LayersPanel.h"
#include "gui/PanelScrollArea.h"
#include "gui/PhotoWorkspace.h"
#include "gui/Picking.h"
#include "gui/UndoAdapter.h"
#include "gui/Viewport3D.h"
#include "io/ProjectIO.h"
#include "io/json/PipelineJson.h"
#include "model/UndoStack.h"
#include "model/commands/AddLayerCommand.h"
#include "model/commands/MacroCommand.h"
#include "model/commands/SetHeadTransformCommand.h"
#include "model/commands/SetLayerDataCommand.h"
#include "model/commands/SetLayerDisplayCommand.h"
#include "model/commands/SetPipelineCommand.h"
#include "model/commands/SetStrokesCommand.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QPointer>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QSplitter>
#include <QStandardPaths>
#include <QStatusBar>
#include <QStyle>
#include <QToolBar>
#include <QTabBar>
#include <QTimer>
#include <QToolButton>
#include <QTreeWidget>
#include <QUndoStack>
#include <QUndoView>

#include <Eigen/Geometry>

#include <algorithm>
#include <limits>

namespace hairdig {

namespace {

// Height (mm, from the crown down) of the part of a head that camera framing aims at: head and
// neck, so a bust's torso does not shrink the hair in view.
constexpr float kHeadFocusHeight = 280.f;
// Hair segments drawn while the camera moves on a software renderer (Mesa llvmpipe draws about
// 1.5 M line segments per second on one core).
constexpr std::size_t kSoftwareSegmentBudget = 60000;
// At most this many points of one layer enter the framing sample.
constexpr std::size_t kFocusSamplesPerLayer = 20000;
constexpr int kMaxRecentFiles = 8;
const char* kRecentKey = "recentFiles";

QString demoLayerName(const DemoSceneOptions& o) {
  return QString("synthetic hairstyle (%1, seed %2)").arg(QString::fromStdString(o.preset)).arg(o.seed);
}

// The status-bar readout of the viewport: the last frame's time, and while the camera moves with
// a strand subset drawn, which share of the strands it shows.
QString frameTimeText(double ms, std::size_t stride, bool software) {
  const QString time = ms >= 1000 ? QString("%1 s").arg(ms / 1000, 0, 'f', 1) : QString("%1 ms").arg(qRound(ms));
  if (stride > 1) return QString("moving: 1 in %1 strands drawn, %2").arg(stride).arg(time);
  return QString("last frame %1%2").arg(time, software ? " (software OpenGL)" : "");
}

QString vecText(const Eigen::Vector3f& v, int decimals = 2) {
  return QString("%1, %2, %3").arg(v.x(), 0, 'f', decimals).arg(v.y(), 0, 'f', decimals).arg(v.z(), 0, 'f', decimals);
}

}  // namespace

MainWindow::MainWindow(MainWindowOptions options, QWidget* parent)
    : QMainWindow(parent), options_(std::move(options)), doc_(std::make_unique<Document>()),
      undoModel_(std::make_unique<UndoStack>(*doc_)), undo_(std::make_unique<UndoAdapter>(*undoModel_)) {
  setObjectName("mainWindow");
  resize(1440, 900);
  setAcceptDrops(true);
  setDockNestingEnabled(true);

  viewport_ = new Viewport3D(this);
  viewport_->setObjectName("viewport");
  centralSplitter_ = new QSplitter(Qt::Horizontal, this);
  centralSplitter_->setObjectName("centralSplitter");
  centralSplitter_->setChildrenCollapsible(false);
  centralSplitter_->addWidget(viewport_);
  setCentralWidget(centralSplitter_);
  scene_ = std::make_unique<DocumentScene>(*doc_, viewport_->renderer(), [this] { viewport_->requestRender(); });
  overlay_ = std::make_unique<HighlightOverlay>(viewport_->renderer());
  jobs_ = new JobRunner(this);

  if (options_.recoveryDir.isEmpty())
    options_.recoveryDir = QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation) + "/recovery";
  autosaver_ = new Autosaver(*doc_, options_.recoveryDir, options_.autosave, this);

  docObserver_ = doc_->addObserver([this](const DocumentChange& c) {
    updateCounts();
    updateFocus();
    if (c.kind == ChangeKind::LayerRemoved || c.kind == ChangeKind::Reset || c.kind == ChangeKind::LayerChanged) clearPick();
    updateActions();
  });
  connect(undo_->qtStack(), &QUndoStack::indexChanged, this, [this](int) {
    autosaver_->noteEdit();
    updateTitle();
  });
  connect(undo_->qtStack(), &QUndoStack::cleanChanged, this, [this](bool) { updateTitle(); });

  createStatusBar();
  createDocks();
  createActions();
  photoWorkspace_ = new PhotoWorkspace(*this);
  braidWorkspace_ = new BraidWorkspace(*this);
  fitUpperRightDock();
  updateCounts();
  updateTitle();
  updateActions();

  connect(viewport_, &Viewport3D::frameRendered, this, [this](double ms) {
    if (viewport_->isSoftwareRenderer()) scene_->setInteractiveSegmentBudget(kSoftwareSegmentBudget);
    frameLabel_->setText(frameTimeText(ms, scene_->interactiveStrandStride(), viewport_->isSoftwareRenderer()));
  });
  connect(viewport_, &Viewport3D::interactionStarted, this, [this] { scene_->setInteractive(true); });
  connect(viewport_, &Viewport3D::interactionFinished, this, [this] { scene_->setInteractive(false); });
  connect(viewport_, &Viewport3D::clicked, this, [this](QPointF p) { pickAt(p); });

  connect(jobs_, &JobRunner::started, this, [this](const QString& title) {
    setMessage(title + "…");
    progressBar_->setValue(0);
    progressBar_->show();
    cancelButton_->show();
    updateActions();
  });
  connect(jobs_, &JobRunner::progressed, this, [this](const QString& stage, int percent) {
    progressBar_->setValue(percent);
    setMessage(stage.isEmpty() ? jobs_->title() + "…" : QString("%1: %2").arg(jobs_->title(), stage));
  });
  connect(jobs_, &JobRunner::finished, this, [this](bool ok, const QString& message) {
    progressBar_->hide();
    cancelButton_->hide();
    if (!ok) setMessage(message == "cancelled" ? jobs_->title() + " cancelled; nothing changed"
                                               : QString("%1 failed: %2").arg(jobs_->title(), message));
    updateActions();
    emit jobFinished(ok, message);
  });
  connect(autosaver_, &Autosaver::failed, this, [this](const QString& m) { setMessage("autosave failed: " + m); });

  if (options_.offerRecovery) offerRecovery();
  if (options_.loadDemoScene && doc_->layers().empty()) loadDemoScene();
  viewport_->setFocus();
}

MainWindow::~MainWindow() {
  jobs_->abandon();
  autosaver_->discard();
  // Everything that observes the document goes before it: Qt deletes child objects only after
  // the members (the document among them) are destroyed.
  delete photoWorkspace_;
  photoWorkspace_ = nullptr;
  delete braidWorkspace_;
  braidWorkspace_ = nullptr;
  for (QDockWidget* d : findChildren<QDockWidget*>()) delete d;
  layersPanel_ = nullptr;
  headPanel_ = nullptr;
  capturePanel_ = nullptr;
  properties_ = nullptr;
  undoView_ = nullptr;
  doc_->removeObserver(docObserver_);
  overlay_.reset();
  scene_.reset();
}

bool MainWindow::isBusy() const { return jobs_->isBusy(); }
QString MainWindow::statusMessage() const { return messageLabel_->text(); }
QString MainWindow::countsText() const { return countsLabel_->text(); }

void MainWindow::setMessage(const QString& text) { messageLabel_->setText(text); }

// ---------------------------------------------------------------------------------------------
// Layout

void MainWindow::createStatusBar() {
  messageLabel_ = new QLabel(this);
  messageLabel_->setObjectName("statusMessage");
  progressBar_ = new QProgressBar(this);
  progressBar_->setRange(0, 100);
  progressBar_->setMaximumWidth(200);
  progressBar_->setTextVisible(true);
  progressBar_->hide();
  cancelButton_ = new QToolButton(this);
  cancelButton_->setObjectName("cancelButton");
  cancelButton_->setText("Cancel");
  cancelButton_->setToolTip("Stop the running job; the document stays as it was");
  cancelButton_->hide();
  connect(cancelButton_, &QToolButton::clicked, this, [this] {
    jobs_->cancel();
    setMessage(jobs_->title() + ": cancelling…");
  });
  countsLabel_ = new QLabel(this);
  frameLabel_ = new QLabel(this);
  frameLabel_->setObjectName("frameTime");
  frameLabel_->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
  frameLabel_->setMinimumWidth(frameLabel_->fontMetrics().horizontalAdvance(frameTimeText(9999, 1, true)) + 8);
  frameLabel_->setToolTip("How long the 3-D view took to draw its last frame (VTK render and copy to the window). "
                          "While the camera moves, large hairstyles draw a strand subset so that navigation stays "
                          "fluid; the full style is drawn when the camera stops.");
  statusBar()->addWidget(messageLabel_, 1);
  statusBar()->addWidget(progressBar_);
  statusBar()->addWidget(cancelButton_);
  statusBar()->addPermanentWidget(countsLabel_);
  statusBar()->addPermanentWidget(frameLabel_);
}

void MainWindow::pushCommand(std::unique_ptr<Command> command) { undo_->push(std::move(command)); }

QDockWidget* MainWindow::addPanel(const QString& title, const char* objectName, QWidget* widget, Qt::DockWidgetArea area) {
  auto* d = new QDockWidget(title, this);
  d->setObjectName(objectName);
  d->setWidget(widget);
  d->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable | QDockWidget::DockWidgetClosable);
  addDockWidget(area, d);
  if (panelsMenu_) panelsMenu_->addAction(d->toggleViewAction());
  return d;
}

QDockWidget* MainWindow::panel(const char* objectName) const { return findChild<QDockWidget*>(objectName); }

QMenu* MainWindow::addMenu(const QString& title) { return menuBar()->addMenu(title); }

void MainWindow::markDocumentClean() { undo_->setClean(); }

void MainWindow::addCentralView(QWidget* view) {
  centralSplitter_->insertWidget(0, view);
  for (int i = 0; i < centralSplitter_->count(); ++i) centralSplitter_->setStretchFactor(i, 1);
}

void MainWindow::setCentralViewShare(QWidget* view, double share) {
  QList<int> sizes = centralSplitter_->sizes();
  const int index = centralSplitter_->indexOf(view);
  if (index < 0) return;
  int total = 0;
  for (int v : sizes) total += v;
  if (total <= 0) total = centralSplitter_->width();
  const int others = std::max(1, int(sizes.size()) - 1);
  for (int i = 0; i < sizes.size(); ++i)
    sizes[i] = i == index ? int(total * share) : int(total * (1 - share)) / others;
  centralSplitter_->setSizes(sizes);
}

void MainWindow::createDocks() {
  auto push = [this](std::unique_ptr<Command> c) { undo_->push(std::move(c)); };
  auto dock = [this](const QString& title, const char* name, QWidget* w, Qt::DockWidgetArea area) {
    auto* d = new QDockWidget(title, this);
    d->setObjectName(name);
    d->setWidget(w);
    d->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable | QDockWidget::DockWidgetClosable);
    addDockWidget(area, d);
    return d;
  };
  layersPanel_ = new LayersPanel(*doc_, push, this);
  QDockWidget* layers = dock("Layers", "layersDock", layersPanel_, Qt::LeftDockWidgetArea);
  connect(layersPanel_, &LayersPanel::exportRequested, this, &MainWindow::onExport);

  properties_ = new QTreeWidget(this);
  properties_->setObjectName("propertiesTree");
  properties_->setColumnCount(2);
  properties_->setHeaderLabels({"Property", "Value"});
  properties_->setRootIsDecorated(false);
  properties_->header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  QDockWidget* props = dock("Properties", "propertiesDock", properties_, Qt::LeftDockWidgetArea);
  splitDockWidget(layers, props, Qt::Vertical);
  clearPick();

  undoView_ = new QUndoView(undo_->qtStack(), this);
  undoView_->setObjectName("undoView");
  undoView_->setEmptyLabel("<document as opened>");
  QDockWidget* history = dock("History", "historyDock", undoView_, Qt::LeftDockWidgetArea);
  splitDockWidget(props, history, Qt::Vertical);

  headPanel_ = new HeadPanel(*doc_, push, this);
  QDockWidget* head = dock("Head", "headDock", new PanelScrollArea(headPanel_, 2 * fontMetrics().height()), Qt::RightDockWidgetArea);
  connect(headPanel_, &HeadPanel::fitRequested, this, [this] { fitHead(); });

  capturePanel_ = new CapturePanel(this);
  QDockWidget* capture = dock("Capture", "captureDock", capturePanel_, Qt::RightDockWidgetArea);
  splitDockWidget(head, capture, Qt::Vertical);
  connect(capturePanel_, &CapturePanel::runRequested, this, [this] { runCapture(); });
  connect(capturePanel_, &CapturePanel::modeSelected, this, [this](int example, int mode) {
    overlay_->clear("modeCover");
    overlay_->clear("modeExample");
    const auto& ex = capturePanel_->inspection();
    if (example >= 0 && std::size_t(example) < ex.size() && mode >= 0) {
      const ExampleVotes& e = ex[std::size_t(example)];
      const Eigen::Vector3f c = modeColor(mode);
      if (std::size_t(mode) < e.modeCoverStrands.size()) overlay_->setStrands("modeCover", e.modeCoverStrands[std::size_t(mode)], c, 2.f);
      if (std::size_t(mode) < e.modeExample.size()) overlay_->setStrands("modeExample", e.modeExample[std::size_t(mode)], {1.f, 1.f, 1.f}, 4.f);
      const std::size_t covers =
          std::size_t(mode) < e.modeCoverStrands.size() ? e.modeCoverStrands[std::size_t(mode)].strandCount() : 0;
      setMessage(QString("%1, mode %2: %3 cover strand%4 (colour), transformed example (white)")
                     .arg(e.name).arg(mode + 1).arg(covers).arg(covers == 1 ? "" : "s"));
    }
    viewport_->requestRender();
  });
  resizeDocks({layers, head}, {400, 340}, Qt::Horizontal);
  resizeDocks({layers, props, history}, {330, 200, 170}, Qt::Vertical);
}

// The upper right dock group (Head tabbed with Strokes) serves the Capture and Photo panels below
// it: beside them it takes its natural height with the head's placement spin boxes open (beside
// Capture the Head tab comes to the front). Beside the Braid panel the Head panel is folded to its
// summary line and Fit button (whole rows, no scroll bar); beside the Fields panel, which uses
// neither the head nor strokes, the group is hidden and comes back with the next other panel
// (only what this hid; View > Panels still shows or hides it by hand). The Placement toggle's
// state is kept per kind of panel.
void MainWindow::fitUpperRightDock() {
  for (const char* name : {"captureDock", "photoDock", "braidDock", "fieldsDock"}) {
    QDockWidget* lower = findChild<QDockWidget*>(name);
    if (!lower) continue;
    if (!frontLowerDock_) frontLowerDock_ = lower;
    connect(lower, &QDockWidget::visibilityChanged, this, [this, lower](bool shown) {
      if (!shown) return;
      frontLowerDock_ = lower;
      applyUpperRightWorkspace(lower);
    });
  }
  for (const char* name : {"headDock", "strokesDock"})
    if (QDockWidget* d = findChild<QDockWidget*>(name))
      connect(d->toggleViewAction(), &QAction::triggered, this, [this, d] { hiddenForFields_.removeAll(d); });
  connect(headPanel_, &HeadPanel::placementToggled, this, [this](bool expanded) {
    const bool beside = frontLowerDock_ && frontLowerDock_->objectName() == "braidDock";
    (beside ? placementOpenBesideBraid_ : placementOpenBesideCapture_) = expanded;
    QTimer::singleShot(0, this, [this] { fitUpperRightDockTo(frontLowerDock_); });
  });
  if (frontLowerDock_) headPanel_->setPlacementExpanded(frontLowerDock_->objectName() == "braidDock" ? placementOpenBesideBraid_ : placementOpenBesideCapture_);
}

void MainWindow::applyUpperRightWorkspace(QDockWidget* lower) {
  QDockWidget* head = findChild<QDockWidget*>("headDock");
  if (!head || !lower) return;
  const QString kind = lower->objectName();
  if (kind == "fieldsDock") {
    if (lower->isFloating()) return;
    for (const char* name : {"headDock", "strokesDock"}) {
      QDockWidget* d = findChild<QDockWidget*>(name);
      if (!d || d->isHidden() || d->isFloating() || dockWidgetArea(d) != dockWidgetArea(lower)) continue;
      hiddenForFields_.push_back(d);
      d->hide();
    }
    return;
  }
  const bool restored = !hiddenForFields_.isEmpty();
  for (const QPointer<QDockWidget>& d : hiddenForFields_)
    if (d) d->show();
  hiddenForFields_.clear();
  if (kind == "captureDock" || (restored && kind == "braidDock")) head->raise();
  else if (restored && kind == "photoDock")
    if (QDockWidget* strokes = findChild<QDockWidget*>("strokesDock")) strokes->raise();
  headPanel_->setPlacementExpanded(kind == "braidDock" ? placementOpenBesideBraid_ : placementOpenBesideCapture_);
  fitUpperRightDockTo(lower);
  // Once the folded or opened panel has laid out its rows.
  QTimer::singleShot(0, this, [this, lower] {
    if (frontLowerDock_ == lower) fitUpperRightDockTo(lower);
  });
}

void MainWindow::fitUpperRightDockTo(QDockWidget* lower) {
  // Resizing the Head dock resizes its tab group (Head, Strokes).
  QDockWidget* head = findChild<QDockWidget*>("headDock");
  if (!head || !lower || head->isHidden() || head->isFloating() || lower->isFloating() ||
      dockWidgetArea(head) != dockWidgetArea(lower))
    return;
  int height = head->sizeHint().height();
  // A tab group's size includes its tab bar.
  for (QTabBar* bar : findChildren<QTabBar*>())
    for (int i = 0; i < bar->count(); ++i)
      if (bar->isVisible() && bar->tabText(i) == head->windowTitle()) height += bar->sizeHint().height();
  // The tab behind in the group keeps a stale geometry: measure the group by the tab in front.
  int upperHeight = head->height();
  if (QDockWidget* strokes = findChild<QDockWidget*>("strokesDock");
      strokes && !strokes->isHidden() && !strokes->isFloating() && !strokes->visibleRegion().isEmpty())
    upperHeight = strokes->height();
  const int total = std::max(upperHeight, head->minimumSizeHint().height()) + lower->height();
  // Beside Photo the upper group shows the Strokes list, which grows with every stroke: the Photo
  // panel keeps its natural height and the list takes the rest of the column.
  if (lower->objectName() == "photoDock") height = std::max(height, total - lower->sizeHint().height());
  resizeDocks({head, lower}, {height, std::max(total - height, lower->minimumSizeHint().height())}, Qt::Vertical);
}

void MainWindow::showEvent(QShowEvent* e) {
  QMainWindow::showEvent(e);
  if (shownOnce_) return;
  shownOnce_ = true;
  // The docks have their real sizes only once the window is laid out.
  QTimer::singleShot(0, this, [this] { fitUpperRightDockTo(frontLowerDock_); });
}

void MainWindow::createActions() {
  QStyle* st = style();
  // File
  QMenu* file = menuBar()->addMenu("&File");
  QAction* newDoc = file->addAction(st->standardIcon(QStyle::SP_FileIcon), "&New", QKeySequence::New, this, [this] {
    if (maybeDiscard()) clearDocument();
  });
  newDoc->setToolTip("Start an empty document");
  file->addAction("New from &example…", QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_N), this, &MainWindow::onNewFromExample)
      ->setToolTip("Synthesise a hairstyle on the default head and scan it (chapter 3 input)");
  file->addAction(st->standardIcon(QStyle::SP_DialogOpenButton), "&Open…", QKeySequence::Open, this, &MainWindow::onOpen)
      ->setToolTip("A project, or any readable file: strands, scans, meshes, photos, volumes, strokes / cameras");
  recentMenu_ = file->addMenu("Open &recent");
  rebuildRecentMenu();
  file->addSeparator();
  saveAction_ = file->addAction(st->standardIcon(QStyle::SP_DialogSaveButton), "&Save project", QKeySequence::Save, this, &MainWindow::onSave);
  file->addAction("Save project &as…", QKeySequence::SaveAs, this, &MainWindow::onSaveAs);
  file->addAction("Save &pipeline…", this, &MainWindow::onSavePipeline)
      ->setToolTip("Write the steps done so far as a `hairdig run` script that reproduces the result headless");
  file->addSeparator();
  file->addAction("&Import…", QKeySequence(Qt::CTRL | Qt::Key_I), this, &MainWindow::onImport)
      ->setToolTip("Strands (.hair .data .obj), point clouds (.ply), meshes (.obj .ply .off .stl), photos, strokes / cameras (.json)");
  file->addAction("&Export selected layer…", QKeySequence(Qt::CTRL | Qt::Key_E), this, [this] {
    if (LayerId id = layersPanel_->currentLayer()) onExport(id);
    else setMessage("select a layer in the Layers panel to export it");
  });
  file->addSeparator();
  QAction* quit = file->addAction(st->standardIcon(QStyle::SP_DialogCloseButton), "&Quit", QKeySequence::Quit, this, &QWidget::close);
  quit->setMenuRole(QAction::QuitRole);

  // Edit
  QMenu* edit = menuBar()->addMenu("&Edit");
  QAction* undo = undo_->qtStack()->createUndoAction(this, "&Undo");
  undo->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Z));
  undo->setIcon(st->standardIcon(QStyle::SP_ArrowBack));
  QAction* redo = undo_->qtStack()->createRedoAction(this, "&Redo");
  redo->setShortcuts({QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)});
  redo->setIcon(st->standardIcon(QStyle::SP_ArrowForward));
  edit->addAction(undo);
  edit->addAction(redo);

  // View
  QMenu* view = menuBar()->addMenu("&View");
  QToolBar* bar = addToolBar("View");
  bar->setObjectName("viewToolBar");
  bar->setMovable(false);
  bar->setToolButtonStyle(Qt::ToolButtonTextOnly);
  bar->addAction(undo);
  bar->addAction(redo);
  bar->addSeparator();
  struct Preset {
    ViewPreset preset;
    const char* text;
    QKeySequence key;
    bool onToolbar;
  };
  const Preset presets[] = {
      {ViewPreset::ThreeQuarter, "&Three-quarter", QKeySequence(Qt::Key_0), true},
      {ViewPreset::Front, "&Front", QKeySequence(Qt::Key_1), true},
      {ViewPreset::Back, "&Back", QKeySequence(Qt::CTRL | Qt::Key_1), true},
      {ViewPreset::Right, "&Right side", QKeySequence(Qt::Key_3), true},
      {ViewPreset::Left, "&Left side", QKeySequence(Qt::CTRL | Qt::Key_3), true},
      {ViewPreset::Top, "T&op", QKeySequence(Qt::Key_7), true},
      {ViewPreset::Bottom, "Bo&ttom", QKeySequence(Qt::CTRL | Qt::Key_7), false},
  };
  for (const Preset& p : presets) {
    QAction* a = view->addAction(p.text);
    a->setShortcut(p.key);
    a->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    viewport_->addAction(a);
    a->setToolTip(QString("%1 view (%2)").arg(viewPresetName(p.preset), p.key.toString(QKeySequence::NativeText)));
    connect(a, &QAction::triggered, this, [this, preset = p.preset] { viewport_->setViewPreset(preset); });
    if (p.onToolbar) bar->addAction(a);
  }
  view->addSeparator();
  QAction* frame = view->addAction("Frame &all");
  frame->setShortcut(QKeySequence(Qt::Key_F));
  frame->setShortcutContext(Qt::WidgetWithChildrenShortcut);
  viewport_->addAction(frame);
  connect(frame, &QAction::triggered, viewport_, &Viewport3D::frameAll);
  QAction* reset = view->addAction(st->standardIcon(QStyle::SP_BrowserReload), "&Reset camera");
  reset->setShortcut(QKeySequence(Qt::Key_Home));
  reset->setShortcutContext(Qt::WidgetWithChildrenShortcut);
  viewport_->addAction(reset);
  connect(reset, &QAction::triggered, viewport_, &Viewport3D::resetCamera);
  bar->addSeparator();
  bar->addAction(reset);

  view->addSeparator();
  QMenu* colour = view->addMenu("Hair &colour (all hairstyles)");
  auto* group = new QActionGroup(this);
  const std::pair<const char*, const char*> modes[] = {{"orientation", "&Orientation (|tangent| as RGB)"},
                                                       {"solid", "&Solid"},
                                                       {"cluster", "&Per strand"},
                                                       {"scalar", "Root to &tip (scalar)"}};
  for (const auto& [mode, label] : modes) {
    QAction* a = colour->addAction(label);
    a->setCheckable(true);
    a->setChecked(std::string(mode) == LayerDisplay().colorMode);
    group->addAction(a);
    connect(a, &QAction::triggered, this, [this, m = std::string(mode)] {
      auto macro = std::make_unique<MacroCommand>("Colour hair by " + m);
      for (const Layer& l : doc_->layers()) {
        if (l.kind() != LayerKind::Hairstyle || l.display.colorMode == m) continue;
        LayerDisplay d = l.display;
        d.colorMode = m;
        macro->add(std::make_unique<SetLayerDisplayCommand>(l.id, d));
      }
      if (!macro->empty()) undo_->push(std::move(macro));
    });
  }
  view->addSeparator();
  panelsMenu_ = view->addMenu("&Panels");
  for (QDockWidget* d : findChildren<QDockWidget*>()) panelsMenu_->addAction(d->toggleViewAction());

  // Capture (chapter 3)
  QMenu* capture = menuBar()->addMenu("&Capture");
  QToolBar* cbar = addToolBar("Capture");
  cbar->setObjectName("captureToolBar");
  cbar->setMovable(false);
  cbar->setToolButtonStyle(Qt::ToolButtonTextOnly);
  QAction* example = capture->addAction("New from &example…", this, &MainWindow::onNewFromExample);
  QAction* scan = capture->addAction("&Load scan…", this, &MainWindow::onLoadScan);
  scan->setToolTip("Import a point-cloud scan (.ply) to capture");
  fitAction_ = capture->addAction("&Fit head", this, [this] { fitHead(); });
  captureAction_ = capture->addAction("&Run capture", QKeySequence(Qt::CTRL | Qt::Key_R), this, [this] { runCapture(); });
  for (QAction* a : {example, scan, fitAction_, captureAction_}) cbar->addAction(a);
}

// ---------------------------------------------------------------------------------------------
// State display

void MainWindow::updateTitle() {
  const QString name = projectPath_.isEmpty() ? QString::fromStdString(doc_->title) : QFileInfo(projectPath_).fileName();
  setWindowTitle(QString("%1%2 — hairdig").arg(name, undo_->isClean() ? "" : " *"));
}

void MainWindow::updateActions() {
  const bool busy = jobs_->isBusy();
  const Layer* cloud = doc_->firstOfKind(LayerKind::PointCloud);
  const Layer* head = doc_->firstOfKind(LayerKind::Head);
  QString why;
  if (!captureAvailable()) why = captureUnavailableReason();
  else if (!cloud) why = "Run capture needs a point-cloud scan: File > New from example, or Capture > Load scan.";
  else if (busy) why = "Run capture waits for the running job to finish.";
  captureAction_->setEnabled(why.isEmpty());
  captureAction_->setToolTip(why.isEmpty() ? "Run the chapter 3 capture on the scan (background job)" : why);
  capturePanel_->setRunAvailable(why.isEmpty(), why);
  QString fitWhy;
  if (!headFitAvailable()) fitWhy = headFitUnavailableReason();
  else if (!cloud && !head)
    fitWhy = "Fit head needs a head and a point-cloud scan: File > New from example adds both (the default head and a scan).";
  else if (!head) fitWhy = "Fit head needs a head layer: File > Import a head mesh, or File > New from example.";
  else if (!cloud) fitWhy = "Fit head needs a point-cloud scan to fit to: Capture > Load scan, or File > New from example.";
  else if (busy) fitWhy = "Fit head waits for the running job to finish.";
  fitAction_->setEnabled(fitWhy.isEmpty());
  fitAction_->setToolTip(fitWhy.isEmpty() ? "Fit the head to the scan's body points (background job)" : fitWhy);
  headPanel_->fitButton()->setEnabled(fitWhy.isEmpty());
  headPanel_->fitButton()->setToolTip(fitAction_->toolTip());
}

void MainWindow::updateCounts() {
  std::size_t strands = 0, hairPoints = 0, cloudPoints = 0;
  for (const Layer& l : doc_->layers()) {
    if (!l.display.visible) continue;
    if (auto h = l.get<Hairstyle>()) {
      strands += h->strandCount();
      hairPoints += h->pointCount();
    } else if (auto c = l.get<PointCloud>()) {
      cloudPoints += c->size();
    }
  }
  const QLocale loc;
  QString text = QString("%1 strands, %2 strand points").arg(loc.toString(qulonglong(strands)), loc.toString(qulonglong(hairPoints)));
  if (cloudPoints) text += QString(", %1 cloud points").arg(loc.toString(qulonglong(cloudPoints)));
  countsLabel_->setText(text);
}

void MainWindow::updateFocus() {
  std::vector<Eigen::Vector3f> focus;
  auto sample = [&focus](const std::vector<Eigen::Vector3f>& pts, auto&& transform, auto&& keep) {
    const std::size_t step = std::max<std::size_t>(1, pts.size() / kFocusSamplesPerLayer);
    for (std::size_t i = 0; i < pts.size(); i += step) {
      const Eigen::Vector3f p = transform(pts[i]);
      if (keep(p)) focus.push_back(p);
    }
  };
  const auto identity = [](const Eigen::Vector3f& p) { return p; };
  const auto all = [](const Eigen::Vector3f&) { return true; };
  float floor = -std::numeric_limits<float>::max();
  for (const Layer& l : doc_->layers()) {
    auto head = l.get<HeadModel>();
    if (!head || !l.display.visible) continue;
    float top = -std::numeric_limits<float>::max();
    for (const auto& v : head->mesh.vertices) top = std::max(top, head->transform.apply(v).y());
    floor = std::max(floor, top - kHeadFocusHeight * head->transform.scale);
  }
  const auto aboveShoulders = [floor](const Eigen::Vector3f& p) { return p.y() >= floor; };
  for (const Layer& l : doc_->layers()) {
    if (!l.display.visible) continue;
    if (auto h = l.get<Hairstyle>()) {
      sample(h->points(), identity, all);
    } else if (auto c = l.get<PointCloud>()) {
      // A scan's body points reach down to the torso: frame the part above the shoulders.
      sample(c->positions, identity, aboveShoulders);
    } else if (auto head = l.get<HeadModel>()) {
      sample(head->mesh.vertices, [&](const Eigen::Vector3f& v) { return head->transform.apply(v); }, aboveShoulders);
    }
  }
  viewport_->setFocusPoints(std::move(focus));
}

// ---------------------------------------------------------------------------------------------
// Picking

bool MainWindow::pickAt(QPointF position) {
  const auto hit = pickNearest(*doc_, viewport_->worldToClip(), viewport_->width(), viewport_->height(), position.x(),
                               position.y());
  if (!hit) {
    clearPick();
    setMessage("nothing under the cursor");
    viewport_->requestRender();
    return false;
  }
  showPick(*hit);
  return true;
}

void MainWindow::clearPick() {
  if (overlay_) overlay_->clear("pick");
  if (!properties_) return;
  properties_->clear();
  auto* hint = new QTreeWidgetItem(properties_, {"(nothing picked)", "click a strand or point in the viewport"});
  hint->setDisabled(true);
}

void MainWindow::showPick(const PickHit& hit) {
  const Layer* l = doc_->find(hit.layer);
  if (!l) return;
  properties_->clear();
  auto row = [this](const QString& k, const QString& v) { new QTreeWidgetItem(properties_, {k, v}); };
  row("layer", QString::fromStdString(l->name));
  const QLocale loc;
  if (auto h = l->get<Hairstyle>()) {
    const std::size_t s = hit.element;
    row("strand", QString("%1 of %2").arg(loc.toString(qulonglong(s))).arg(loc.toString(qulonglong(h->strandCount()))));
    row("points", QString::number(h->strandSize(s)));
    row("length", QString("%1 mm").arg(h->strandLength(s), 0, 'f', 1));
    row("root (mm)", vecText(h->root(s)));
    row("tip (mm)", vecText(h->tip(s)));
    row("picked point", QString("%1 at %2").arg(hit.point - h->strandBegin(s)).arg(vecText(hit.position)));
    if (h->hasThickness()) row("thickness", QString("%1 mm").arg(h->thickness()[hit.point], 0, 'f', 3));
    Hairstyle one = h->subset(std::vector<std::size_t>{s});
    overlay_->setStrands("pick", one, {1.0f, 0.85f, 0.2f}, 3.f);
    layersPanel_->setCurrentLayer(l->id);
    setMessage(QString("picked strand %1 of %2 (%3 mm)").arg(s).arg(QString::fromStdString(l->name)).arg(h->strandLength(s), 0, 'f', 1));
  } else if (auto c = l->get<PointCloud>()) {
    const std::size_t i = hit.element;
    row("point", QString("%1 of %2").arg(loc.toString(qulonglong(i))).arg(loc.toString(qulonglong(c->size()))));
    row("position (mm)", vecText(c->positions[i]));
    if (c->hasOrientations()) row("orientation", vecText(c->orientations[i], 3));
    if (c->hasNormals()) row("normal", vecText(c->normals[i], 3));
    if (c->hasConfidence()) row("confidence", QString::number(c->confidence[i], 'f', 3));
    if (c->hasLabels()) {
      const int lab = c->labels[i];
      row("label", QString("%1%2").arg(lab).arg(lab == 0 ? " (hair)" : lab == 1 ? " (body)" : lab == 2 ? " (outlier)" : ""));
    }
    if (c->hasColors()) row("colour", vecText(c->colors[i], 3));
    overlay_->setPoints("pick", {c->positions[i]}, {1.0f, 0.85f, 0.2f}, 10.f);
    layersPanel_->setCurrentLayer(l->id);
    setMessage(QString("picked point %1 of %2").arg(i).arg(QString::fromStdString(l->name)));
  }
  viewport_->requestRender();
}

// ---------------------------------------------------------------------------------------------
// Documents, files, recovery

void MainWindow::clearDocument() {
  jobs_->abandon();
  undo_->clear();
  doc_->clear();
  projectPath_.clear();
  capturePanel_->setInspection({}, "No capture run yet.");
  overlay_->clearAll();
  undo_->setClean();
  autosaver_->resetEdits();
  updateTitle();
  setMessage("new document");
}

bool MainWindow::maybeDiscard() {
  if (undo_->isClean() || !options_.confirmDiscard) return true;
  const auto r = QMessageBox::question(this, "Unsaved changes", "The document has unsaved changes. Discard them?",
                                       QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Cancel);
  return r == QMessageBox::Discard;
}

void MainWindow::replaceDocument(Document& loaded, const QString& path) {
  undo_->clear();
  doc_->clear();
  for (const Layer& l : loaded.layers()) doc_->insertLayer(l);
  doc_->setStrokes(loaded.strokes());
  doc_->setPipeline(loaded.pipeline());
  doc_->title = loaded.title;
  projectPath_ = path;
  capturePanel_->setInspection({}, "No capture run yet.");
  overlay_->clearAll();
  undo_->setClean();
  autosaver_->resetEdits();
  updateTitle();
  if (!viewport_->userMovedCamera()) viewport_->resetCamera();
}

bool MainWindow::openProject(const QString& path) {
  auto loaded = std::make_shared<Document>();
  const std::string p = path.toStdString();
  return jobs_->start(
      "opening " + QFileInfo(path).fileName(), [loaded, p](Progress&) { loadProject(p, *loaded); },
      [this, loaded, path] {
        replaceDocument(*loaded, path);
        addRecentFile(path);
        setMessage(QString("opened %1 (%2 layers)").arg(path).arg(doc_->layers().size()));
      });
}

bool MainWindow::saveProjectTo(const QString& path) {
  // A snapshot of the (immutable, shared) layer data is written on the worker thread.
  auto snap = std::make_shared<Document>();
  for (const Layer& l : doc_->layers()) snap->insertLayer(l);
  snap->setStrokes(doc_->strokes());
  snap->setPipeline(doc_->pipeline());
  snap->title = QFileInfo(path).completeBaseName().toStdString();
  const std::string p = path.toStdString();
  const int index = undo_->qtStack()->index();
  return jobs_->start(
      "saving " + QFileInfo(path).fileName(), [snap, p](Progress&) { saveProject(p, *snap); },
      [this, path, index, title = snap->title] {
        doc_->title = title;
        projectPath_ = path;
        if (undo_->qtStack()->index() == index) undo_->setClean();
        autosaver_->discard();
        addRecentFile(path);
        updateTitle();
        setMessage("saved " + path);
      });
}

bool MainWindow::savePipelineTo(const QString& path) {
  try {
    if (doc_->pipeline().empty())
      throw std::runtime_error("no pipeline steps yet (File > New from example, load a scan or run capture first)");
    const bool singleView = std::any_of(doc_->pipeline().begin(), doc_->pipeline().end(),
                                        [](const PipelineStep& s) { return s.command == "single-view"; });
    QStringList inputs;
    if (singleView)
      for (const std::string& f : photoWorkspace_->writePipelineInputs(QFileInfo(path).absolutePath().toStdString()))
        inputs << QString::fromStdString(f);
    const bool braid = std::any_of(doc_->pipeline().begin(), doc_->pipeline().end(),
                                   [](const PipelineStep& s) { return s.command == "braid"; });
    if (braid)
      for (const std::string& f : braidWorkspace_->writePipelineInputs(QFileInfo(path).absolutePath().toStdString()))
        inputs << QString::fromStdString(f);
    const bool cloudFile = std::any_of(doc_->pipeline().begin(), doc_->pipeline().end(), [](const PipelineStep& s) {
      return s.command == "capture" && std::find(s.args.begin(), s.args.end(), kCaptureCloudFile) != s.args.end();
    });
    if (cloudFile) {
      if (!pipelineCloud_) throw std::runtime_error(std::string("the pipeline's capture step needs its cloud (") + kCaptureCloudFile + "), which came from no file");
      writePointCloudPly((QFileInfo(path).absoluteDir().filePath(kCaptureCloudFile)).toStdString(), *pipelineCloud_);
      inputs << kCaptureCloudFile;
    }
    writePipelineJson(path.toStdString(), doc_->pipeline());
    const std::size_t n = doc_->pipeline().size();
    setMessage(QString("pipeline of %1 step%2 written to %3%4; run it with: hairdig run %3")
                   .arg(n).arg(n == 1 ? "" : "s").arg(path)
                   .arg(inputs.isEmpty() ? QString() : " with " + inputs.join(", ") + " beside it"));
    return true;
  } catch (const std::exception& e) {
    setMessage(QString("cannot save the pipeline: %1").arg(QString::fromUtf8(e.what())));
    return false;
  }
}

void MainWindow::pushLayers(std::vector<Layer> layers, const std::string& text, const std::vector<PipelineStep>& newSteps) {
  auto macro = std::make_unique<MacroCommand>(text);
  for (Layer& l : layers) macro->add(std::make_unique<AddLayerCommand>(std::move(l)));
  if (!newSteps.empty()) {
    std::vector<PipelineStep> steps = doc_->pipeline();
    steps.insert(steps.end(), newSteps.begin(), newSteps.end());
    macro->add(std::make_unique<SetPipelineCommand>(std::move(steps)));
  }
  undo_->push(std::move(macro));
}

bool MainWindow::importFiles(const QStringList& paths) {
  if (paths.isEmpty()) return false;
  if (paths.size() == 1 && lowerExtension(paths.front().toStdString()) == ".hairdig") {
    if (!maybeDiscard()) return false;
    return openProject(paths.front());
  }
  auto results = std::make_shared<std::vector<ImportedFile>>();
  std::vector<std::string> files;
  for (const QString& p : paths) files.push_back(p.toStdString());
  const QString title = paths.size() == 1 ? "importing " + QFileInfo(paths.front()).fileName()
                                          : QString("importing %1 files").arg(paths.size());
  return jobs_->start(
      title,
      [results, files](Progress& progress) {
        for (std::size_t i = 0; i < files.size(); ++i) {
          progress.report(double(i) / double(files.size()), files[i]);
          progress.checkCancelled();
          results->push_back(importFile(files[i]));
          if (results->back().kind == ImportKind::Project)
            throw std::runtime_error(files[i] + ": a project; open it on its own with File > Open");
        }
      },
      [this, results, paths] {
        auto macro = std::make_unique<MacroCommand>(paths.size() == 1 ? "Import " + QFileInfo(paths.front()).fileName().toStdString()
                                                                      : "Import " + std::to_string(paths.size()) + " files");
        std::vector<Stroke2D> strokes = doc_->strokes();
        bool strokesChanged = false;
        std::size_t camerasUsed = 0;
        for (ImportedFile& f : *results) {
          if (f.kind == ImportKind::Layer) {
            if (auto h = f.layer.get<Hairstyle>()) f.layer.role = LayerRole::Input, (void)h;
            macro->add(std::make_unique<AddLayerCommand>(std::move(f.layer)));
            for (Layer& more : f.moreLayers) macro->add(std::make_unique<AddLayerCommand>(std::move(more)));
          } else if (f.kind == ImportKind::Strokes) {
            strokes.insert(strokes.end(), f.strokes.begin(), f.strokes.end());
            strokesChanged = true;
          } else if (f.kind == ImportKind::Cameras) {
            // Cameras go to the photo layers without one, in order.
            for (const Layer& l : doc_->layers()) {
              auto p = l.get<CameraPhoto>();
              if (!p || p->camera || camerasUsed >= f.cameras.size()) continue;
              auto withCamera = std::make_shared<CameraPhoto>(*p);
              withCamera->camera = f.cameras[camerasUsed++];
              macro->add(std::make_unique<SetLayerDataCommand>(l.id, std::shared_ptr<const CameraPhoto>(withCamera), "Set camera"));
            }
            if (camerasUsed < f.cameras.size())
              setMessage(QString("%1 of %2 cameras had no photo without a camera").arg(f.cameras.size() - camerasUsed).arg(f.cameras.size()));
          }
        }
        if (strokesChanged) macro->add(std::make_unique<SetStrokesCommand>(strokes, "Import strokes"));
        if (!macro->empty()) undo_->push(std::move(macro));
        for (const QString& p : paths) addRecentFile(p);
        setMessage(paths.size() == 1 ? "imported " + paths.front() : QString("imported %1 files").arg(paths.size()));
        if (!viewport_->userMovedCamera()) viewport_->resetCamera();
      });
}

bool MainWindow::exportLayerTo(LayerId id, const QString& path) {
  const Layer* l = doc_->find(id);
  if (!l) return false;
  Layer copy = *l;   // shares the immutable data
  const std::string p = path.toStdString();
  return jobs_->start("exporting " + QFileInfo(path).fileName(), [copy, p](Progress&) { exportLayer(copy, p); },
                      [this, path] { setMessage("exported " + path); });
}

bool MainWindow::newFromExample(const ExampleSceneOptions& options) {
  auto scene = std::make_shared<ExampleScene>();
  return jobs_->start(
      QString("generating example (%1, %2 strands)").arg(QString::fromStdString(options.preset)).arg(options.strands),
      [scene, options](Progress& progress) { *scene = makeExampleScene(options, progress); },
      [this, scene, options] {
        clearDocument();
        Layer head;
        head.name = scene->head->name;
        head.data = scene->head;
        doc_->insertLayer(std::move(head));
        Layer truth;
        truth.name = "ground truth (" + options.preset + ", seed " + std::to_string(options.seed) + ")";
        truth.data = scene->truth;
        truth.display.visible = false;
        truth.sourcePath = kExampleTruthFile;
        doc_->insertLayer(std::move(truth));
        Layer scan;
        scan.name = "scan (" + std::to_string(options.cameras) + " cameras)";
        scan.data = scene->scan;
        scan.sourcePath = kExampleScanFile;
        doc_->insertLayer(std::move(scan));
        doc_->setPipeline(scene->steps);
        doc_->title = "example " + options.preset;
        undo_->setClean();
        updateTitle();
        updateActions();
        viewport_->resetCamera();
        setMessage(QString("example ready: %1 scan points; ground truth hidden (tick it in Layers)").arg(scene->scan->size()));
      });
}

bool MainWindow::fitHead() {
  const Layer* cloudLayer = doc_->firstOfKind(LayerKind::PointCloud);
  const Layer* headLayer = doc_->firstOfKind(LayerKind::Head);
  if (!headFitAvailable() || !cloudLayer || !headLayer) {
    setMessage(!headFitAvailable() ? headFitUnavailableReason() : "Fit head needs a head and a point-cloud scan");
    return false;
  }
  auto cloud = cloudLayer->get<PointCloud>();
  auto head = headLayer->get<HeadModel>();
  const LayerId id = headLayer->id;
  auto fitted = std::make_shared<HeadFitWorkflowResult>();
  return jobs_->start(
      "fitting head", [cloud, head, fitted](Progress& p) { *fitted = fitHeadWorkflow(*cloud, *head, p); },
      [this, id, fitted] {
        if (!doc_->find(id)) return;
        const SimilarityTransform& t = fitted->transform;
        undo_->push(std::make_unique<SetHeadTransformCommand>(id, t, "Fit head to scan"));
        headPanel_->showFitQuality(fitted->quality, t);
        setMessage(QString("head fitted%1: scale %2, translation %3 mm")
                       .arg(fitted->quality.ok() ? "" : " (doubtful: see the Head panel)")
                       .arg(t.scale, 0, 'f', 3).arg(vecText(t.translation, 1)));
      });
}

bool MainWindow::runCapture(const CaptureRunArgs& args) {
  const Layer* cloudLayer = nullptr;
  for (const Layer& l : doc_->layers())
    if (l.kind() == LayerKind::PointCloud && l.display.visible && !cloudLayer) cloudLayer = &l;
  if (!cloudLayer) cloudLayer = doc_->firstOfKind(LayerKind::PointCloud);
  if (!captureAvailable() || !cloudLayer) {
    setMessage(!captureAvailable() ? captureUnavailableReason() : "Run capture needs a point-cloud scan");
    return false;
  }
  CaptureWorkflowInputs in;
  in.cloud = cloudLayer->get<PointCloud>();
  if (const Layer* h = doc_->firstOfKind(LayerKind::Head)) in.head = h->get<HeadModel>();
  in.cloudPath = cloudLayer->sourcePath;
  in.databases = capturePanel_->selectedDatabases();
  in.args = args;
  if (in.databases.empty()) {
    setMessage("tick at least one example database in the Capture panel");
    return false;
  }
  auto result = std::make_shared<CaptureWorkflowResult>();
  return jobs_->start(
      "capturing", [in, result](Progress& p) { *result = runCaptureWorkflow(in, p); },
      [this, result, cloudId = cloudLayer->id, cloud = in.cloud, fromFile = !in.cloudPath.empty()] {
        if (!fromFile) pipelineCloud_ = cloud;
        auto macro = std::make_unique<MacroCommand>("Run capture");
        if (const Layer* h = doc_->firstOfKind(LayerKind::Head); h && result->headTransform)
          macro->add(std::make_unique<SetHeadTransformCommand>(h->id, *result->headTransform, "Fit head"));
        if (const Layer* c = doc_->find(cloudId); c && c->display.visible) {
          LayerDisplay d = c->display;
          d.visible = false;   // the result replaces the scan in view; tick it to compare
          macro->add(std::make_unique<SetLayerDisplayCommand>(cloudId, d));
        }
        for (Layer& l : result->layers) macro->add(std::make_unique<AddLayerCommand>(std::move(l)));
        std::vector<PipelineStep> steps = doc_->pipeline();
        steps.push_back(result->step);
        macro->add(std::make_unique<SetPipelineCommand>(std::move(steps)));
        undo_->push(std::move(macro));
        capturePanel_->setInspection(result->votes, result->panelSummary);
        if (result->headFit && result->headTransform) headPanel_->showFitQuality(*result->headFit, *result->headTransform);
        setMessage("capture done: " + result->summary);
      });
}

void MainWindow::addRecentFile(const QString& path) {
  QSettings s;
  QStringList files = s.value(kRecentKey).toStringList();
  const QString abs = QFileInfo(path).absoluteFilePath();
  files.removeAll(abs);
  files.prepend(abs);
  while (files.size() > kMaxRecentFiles) files.removeLast();
  s.setValue(kRecentKey, files);
  rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
  if (!recentMenu_) return;
  recentMenu_->clear();
  const QStringList files = QSettings().value(kRecentKey).toStringList();
  for (const QString& f : files) {
    QAction* a = recentMenu_->addAction(QFileInfo(f).fileName(), this, [this, f] { importFiles({f}); });
    a->setToolTip(f);
    a->setStatusTip(f);
  }
  if (files.isEmpty()) recentMenu_->addAction("(no recent files)")->setEnabled(false);
  else {
    recentMenu_->addSeparator();
    recentMenu_->addAction("Clear list", this, [this] {
      QSettings().remove(kRecentKey);
      rebuildRecentMenu();
    });
  }
}

void MainWindow::offerRecovery() {
  const QStringList stale = Autosaver::staleRecoveryFiles(options_.recoveryDir);
  if (stale.isEmpty()) return;
  const QString newest = stale.front();
  const QString when = QFileInfo(newest).lastModified().toString("yyyy-MM-dd hh:mm:ss");
  bool restore = false;
  if (options_.askRestore) {
    restore = options_.askRestore(newest);
  } else {
    restore = QMessageBox::question(this, "Restore unsaved work?",
                                    QString("hairdig did not shut down cleanly. A recovery file from %1 was found.\n\n"
                                            "Restore it?").arg(when),
                                    QMessageBox::Yes | QMessageBox::No, QMessageBox::Yes) == QMessageBox::Yes;
  }
  if (restore) {
    try {
      Document loaded;
      loadProject(newest.toStdString(), loaded);
      replaceDocument(loaded, QString());
      // Restored work is unsaved work.
      undo_->qtStack()->resetClean();
      updateTitle();
      setMessage(QString("restored the recovery file from %1; save it to keep it").arg(when));
    } catch (const std::exception& e) {
      setMessage(QString("could not restore the recovery file: %1").arg(QString::fromUtf8(e.what())));
    }
  }
  for (const QString& f : stale) Autosaver::removeRecoveryFile(f);
}

void MainWindow::loadDemoScene() {
  if (!options_.generateInBackground) {
    NullProgress progress;
    auto head = std::make_shared<const HeadModel>(demoHead());
    addDemoHead(head);
    addDemoHairstyle(std::make_shared<const Hairstyle>(demoHairstyle(*head, options_.demo, progress)));
    emit demoSceneReady();
    return;
  }
  auto style = std::make_shared<std::shared_ptr<const Hairstyle>>();
  const DemoSceneOptions demo = options_.demo;
  QPointer<MainWindow> self(this);
  jobs_->start(
      "generating hairstyle",
      [self, style, demo](Progress& progress) {
        auto head = std::make_shared<const HeadModel>(demoHead());
        // Show the head while the hair grows.
        QMetaObject::invokeMethod(self, [self, head] { if (self) self->addDemoHead(head); }, Qt::QueuedConnection);
        *style = std::make_shared<const Hairstyle>(demoHairstyle(*head, demo, progress));
      },
      [this, style] {
        addDemoHairstyle(*style);
        setMessage("ready: drag to orbit, shift-drag to pan, wheel to zoom, click to pick; File > New from example for a scan");
        emit demoSceneReady();
      },
      [this](const QString& m) {
        setMessage("hairstyle generation failed: " + m);
        emit demoSceneReady();
      });
}

void MainWindow::addDemoHead(std::shared_ptr<const HeadModel> head) {
  for (const Layer& l : doc_->layers())
    if (l.kind() == LayerKind::Head) return;   // already added
  Layer layer;
  layer.name = head->name;
  layer.data = std::move(head);
  doc_->insertLayer(std::move(layer), 0);
  if (!viewport_->userMovedCamera()) viewport_->resetCamera();
}

void MainWindow::addDemoHairstyle(std::shared_ptr<const Hairstyle> style) {
  Layer layer;
  layer.name = demoLayerName(options_.demo).toStdString();
  layer.data = std::move(style);
  doc_->insertLayer(std::move(layer));
  if (!viewport_->userMovedCamera()) viewport_->resetCamera();
}

// ---------------------------------------------------------------------------------------------
// Dialog handlers and window events

void MainWindow::onOpen() {
  // Every readable format: a single project opens (importFiles asks before discarding changes),
  // anything else is imported into the document.
  const QStringList paths = QFileDialog::getOpenFileNames(this, "Open", QString(), QString::fromStdString(importFilter()));
  if (!paths.isEmpty()) importFiles(paths);
}

void MainWindow::onSave() {
  if (projectPath_.isEmpty()) onSaveAs();
  else saveProjectTo(projectPath_);
}

void MainWindow::onSaveAs() {
  QString path = QFileDialog::getSaveFileName(this, "Save project", projectPath_, "hairdig projects (*.hairdig)");
  if (path.isEmpty()) return;
  if (!path.endsWith(".hairdig")) path += ".hairdig";
  saveProjectTo(path);
}

void MainWindow::onImport() {
  const QStringList paths = QFileDialog::getOpenFileNames(this, "Import", QString(), QString::fromStdString(importFilter()));
  if (!paths.isEmpty()) importFiles(paths);
}

void MainWindow::onLoadScan() {
  const QString path = QFileDialog::getOpenFileName(this, "Load scan", QString(), "Point clouds (*.ply)");
  if (path.isEmpty()) return;
  importFiles({path});
}

void MainWindow::onExport(LayerId id) {
  const Layer* l = doc_->find(id);
  if (!l) return;
  const std::string filter = exportFilter(l->kind());
  if (filter.empty()) {
    setMessage(QString("%1 layers cannot be exported").arg(layerKindName(l->kind())));
    return;
  }
  QString path = QFileDialog::getSaveFileName(this, "Export " + QString::fromStdString(l->name),
                                              QString::fromStdString(l->name), QString::fromStdString(filter));
  if (path.isEmpty()) return;
  if (QFileInfo(path).suffix().isEmpty()) path += QString::fromStdString(defaultExportExtension(l->kind()));
  exportLayerTo(id, path);
}

void MainWindow::onSavePipeline() {
  QString path = QFileDialog::getSaveFileName(this, "Save pipeline", "pipeline.json", "hairdig pipeline (*.json)");
  if (path.isEmpty()) return;
  if (!path.endsWith(".json")) path += ".json";
  savePipelineTo(path);
}

void MainWindow::onNewFromExample() {
  if (!maybeDiscard()) return;
  ExampleDialog dialog(this);
  if (dialog.exec() == QDialog::Accepted) newFromExample(dialog.options());
}

void MainWindow::closeEvent(QCloseEvent* e) {
  if (!maybeDiscard()) {
    e->ignore();
    return;
  }
  jobs_->abandon();
  autosaver_->discard();
  e->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* e) {
  if (e->mimeData()->hasUrls()) e->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* e) {
  QStringList paths;
  for (const QUrl& u : e->mimeData()->urls())
    if (u.isLocalFile()) paths << u.toLocalFile();
  if (paths.isEmpty()) return;
  e->acceptProposedAction();
  if (!importFiles(paths)) setMessage("busy: wait for the running job, then drop again");
}

}  // namespace hairdig
