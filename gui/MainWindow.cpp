#include "gui/MainWindow.h"

#include "gui/BraidWorkspace.h"
#include "gui/CapturePanel.h"
#include "gui/CaptureWorkflow.h"
#include "gui/CaptureWorkspace.h"
#include "io/PointCloudPly.h"
#include "gui/DocumentScene.h"
#include "gui/ExampleDialog.h"
#include "gui/FileFormats.h"
#include "gui/HeadPanel.h"
#include "gui/HighlightOverlay.h"
#include "gui/Icons.h"
#include "gui/JobRunner.h"
#include "gui/LayersPanel.h"
#include "gui/PanelScrollArea.h"
#include "gui/PhotoWorkspace.h"
#include "gui/Picking.h"
#include "gui/PropertiesPanel.h"
#include "gui/RecentFiles.h"
#include "gui/RightDockColumn.h"
#include "gui/StatusReadouts.h"
#include "gui/ViewFocus.h"
#include "gui/UndoAdapter.h"
#include "gui/ViewActions.h"
#include "gui/Viewport3D.h"
#include "io/ProjectIO.h"
#include "io/json/PipelineJson.h"
#include "model/UndoStack.h"
#include "model/commands/AddLayerCommand.h"
#include "model/commands/MacroCommand.h"
#include "model/commands/SetLayerDataCommand.h"
#include "model/commands/SetLayerDisplayCommand.h"
#include "model/commands/SetPipelineCommand.h"
#include "model/commands/SetStrokesCommand.h"

#include <QAction>
#include <QActionGroup>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QLocale>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QPointer>
#include <QSplitter>
#include <QStandardPaths>
#include <QStatusBar>
#include <QStyle>
#include <QToolBar>
#include <QTimer>
#include <QUndoStack>
#include <QUndoView>


#include <algorithm>

namespace hairdig {

namespace {

// Hair segments drawn while the camera moves on a software renderer (Mesa llvmpipe draws about
// 1.5 M line segments per second on one core).
constexpr std::size_t kSoftwareSegmentBudget = 60000;

QString demoLayerName(const DemoSceneOptions& o) {
  return QString("synthetic hairstyle (%1, seed %2)").arg(QString::fromStdString(o.preset)).arg(o.seed);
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
  capture_ = new CaptureWorkspace(*this, headPanel_, capturePanel_);
  createActions();
  photoWorkspace_ = new PhotoWorkspace(*this);
  braidWorkspace_ = new BraidWorkspace(*this);
  rightColumn_ = new RightDockColumn(*this, headPanel_);
  updateCounts();
  updateTitle();
  updateActions();

  connect(viewport_, &Viewport3D::frameRendered, this, [this](double ms) {
    if (viewport_->isSoftwareRenderer()) scene_->setInteractiveSegmentBudget(kSoftwareSegmentBudget);
    status_->setFrameTime(ms, scene_->interactiveStrandStride(), viewport_->isSoftwareRenderer());
  });
  connect(viewport_, &Viewport3D::interactionStarted, this, [this] { scene_->setInteractive(true); });
  connect(viewport_, &Viewport3D::interactionFinished, this, [this] { scene_->setInteractive(false); });
  connect(viewport_, &Viewport3D::clicked, this, [this](QPointF p) { pickAt(p); });

  connect(jobs_, &JobRunner::started, this, [this](const QString& title) {
    setMessage(title + "…");
    status_->setJobRunning(true);
    updateActions();
  });
  connect(jobs_, &JobRunner::progressed, this, [this](const QString& stage, int percent) {
    status_->setProgress(percent);
    setMessage(stage.isEmpty() ? jobs_->title() + "…" : QString("%1: %2").arg(jobs_->title(), stage));
  });
  connect(jobs_, &JobRunner::finished, this, [this](bool ok, const QString& message) {
    status_->setJobRunning(false);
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
  delete capture_;
  capture_ = nullptr;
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
QTreeWidget* MainWindow::propertiesTree() const { return properties_; }
QString MainWindow::statusMessage() const { return status_->message(); }
QString MainWindow::countsText() const { return status_->counts(); }

void MainWindow::setMessage(const QString& text) { status_->setMessage(text); }

// ---------------------------------------------------------------------------------------------
// Layout

void MainWindow::createStatusBar() {
  status_ = new StatusReadouts(statusBar());
  connect(status_, &StatusReadouts::cancelRequested, this, [this] {
    jobs_->cancel();
    setMessage(jobs_->title() + ": cancelling…");
  });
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

void MainWindow::markDocumentClean() {
  undo_->setClean();
  updateTitle();
  updateActions();
}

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

  properties_ = new PropertiesPanel(this);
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

  capturePanel_ = new CapturePanel(this);
  QDockWidget* capture = dock("Capture", "captureDock", capturePanel_, Qt::RightDockWidgetArea);
  splitDockWidget(head, capture, Qt::Vertical);
  resizeDocks({layers, head}, {400, 340}, Qt::Horizontal);
  resizeDocks({layers, props, history}, {330, 200, 170}, Qt::Vertical);
}

void MainWindow::showEvent(QShowEvent* e) {
  QMainWindow::showEvent(e);
  if (shownOnce_) return;
  shownOnce_ = true;
  // The docks have their real sizes only once the window is laid out.
  QTimer::singleShot(0, this, [this] { rightColumn_->fit(); });
}

void MainWindow::createActions() {
  QStyle* st = style();
  // File
  QMenu* file = menuBar()->addMenu("&File");
  QAction* newDoc = file->addAction(appIcon("new"), "&New", QKeySequence::New, this, [this] {
    if (maybeDiscard()) clearDocument();
  });
  newDoc->setToolTip("Start an empty document");
  file->addAction(appIcon("new-example"), "New from &example…", QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_N), this, &MainWindow::onNewFromExample)
      ->setToolTip("Synthesise a hairstyle on the default head and scan it (chapter 3 input)");
  file->addAction(appIcon("open"), "&Open…", QKeySequence::Open, this, &MainWindow::onOpen)
      ->setToolTip("A project, or any readable file: strands, scans, meshes, photos, volumes, strokes / cameras");
  recent_ = new RecentFiles(file->addMenu("Open &recent"), [this](const QString& f) { importFiles({f}); }, this);
  file->addSeparator();
  saveAction_ = file->addAction(appIcon("save"), "&Save project", QKeySequence::Save, this, &MainWindow::onSave);
  file->addAction("Save project &as…", QKeySequence::SaveAs, this, &MainWindow::onSaveAs);
  file->addAction("Save &pipeline…", this, &MainWindow::onSavePipeline)
      ->setToolTip("Write the steps done so far as a `hairdig run` script that reproduces the result headless");
  file->addSeparator();
  file->addAction(appIcon("import"), "&Import…", QKeySequence(Qt::CTRL | Qt::Key_I), this, &MainWindow::onImport)
      ->setToolTip("Strands (.hair .data .obj), point clouds (.ply), meshes (.obj .ply .off .stl), photos, strokes / cameras (.json)");
  file->addAction(appIcon("export"), "&Export selected layer…", QKeySequence(Qt::CTRL | Qt::Key_E), this, [this] {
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
  undo->setIcon(appIcon("undo"));
  QAction* redo = undo_->qtStack()->createRedoAction(this, "&Redo");
  redo->setShortcuts({QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)});
  redo->setIcon(appIcon("redo"));
  edit->addAction(undo);
  edit->addAction(redo);

  // View
  QMenu* view = menuBar()->addMenu("&View");
  QToolBar* bar = addToolBar("View");
  bar->setObjectName("viewToolBar");
  bar->setMovable(false);
  bar->setToolButtonStyle(Qt::ToolButtonIconOnly);
  // 20 px line icons: legible at a glance, the bars barely taller than text-only ones.
  const QSize iconSize(20, 20);
  bar->setIconSize(iconSize);
  bar->addAction(undo);
  bar->addAction(redo);
  bar->addSeparator();
  addViewActions(view, bar, viewport_);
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
  cbar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  cbar->setIconSize(iconSize);
  QAction* example = capture->addAction(appIcon("new-example"), "New from &example…", this, &MainWindow::onNewFromExample);
  QAction* scan = capture->addAction(appIcon("load-scan"), "&Load scan…", this, &MainWindow::onLoadScan);
  scan->setToolTip("Import a point-cloud scan (.ply) to capture");
  fitAction_ = capture->addAction(appIcon("fit-head"), "&Fit head", this, [this] { fitHead(); });
  captureAction_ = capture->addAction(appIcon("run"), "&Run capture", QKeySequence(Qt::CTRL | Qt::Key_R), this, [this] { runCapture(); });
  for (QAction* a : {example, scan, fitAction_, captureAction_}) cbar->addAction(a);
}

// ---------------------------------------------------------------------------------------------
// State display

void MainWindow::updateTitle() {
  const QString name = projectPath_.isEmpty() ? QString::fromStdString(doc_->title) : QFileInfo(projectPath_).fileName();
  setWindowTitle(QString("%1%2 — hairdig").arg(name, undo_->isClean() ? "" : " *"));
}

void MainWindow::updateActions() {
  if (capture_) capture_->updateAvailability(fitAction_, captureAction_);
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
  status_->setCounts(text);
}

void MainWindow::updateFocus() { viewport_->setFocusPoints(cameraFocusPoints(*doc_)); }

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
  if (properties_) properties_->showNothing();
}

void MainWindow::showPick(const PickHit& hit) {
  const Layer* l = doc_->find(hit.layer);
  if (!l) return;
  properties_->showPick(*l, hit);
  if (auto h = l->get<Hairstyle>()) {
    const std::size_t s = hit.element;
    Hairstyle one = h->subset(std::vector<std::size_t>{s});
    overlay_->setStrands("pick", one, {1.0f, 0.85f, 0.2f}, 3.f);
    layersPanel_->setCurrentLayer(l->id);
    setMessage(QString("picked strand %1 of %2 (%3 mm)").arg(s).arg(QString::fromStdString(l->name)).arg(h->strandLength(s), 0, 'f', 1));
  } else if (auto c = l->get<PointCloud>()) {
    const std::size_t i = hit.element;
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
        recent_->add(path);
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
        recent_->add(path);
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
      const auto pipelineCloud = capture_->pipelineCloud();
      if (!pipelineCloud) throw std::runtime_error(std::string("the pipeline's capture step needs its cloud (") + kCaptureCloudFile + "), which came from no file");
      writePointCloudPly((QFileInfo(path).absoluteDir().filePath(kCaptureCloudFile)).toStdString(), *pipelineCloud);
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
        for (const QString& p : paths) recent_->add(p);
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

bool MainWindow::newFromExample(const ExampleSceneOptions& options) { return capture_->newFromExample(options); }
bool MainWindow::fitHead() { return capture_->fitHead(); }
bool MainWindow::runCapture(const CaptureRunArgs& args) { return capture_->runCapture(args); }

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
