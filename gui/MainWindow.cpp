#include "gui/MainWindow.h"

#include "gui/DocumentScene.h"
#include "gui/Viewport3D.h"
#include "model/UndoStack.h"
#include "model/commands/SetLayerDisplayCommand.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QFutureWatcher>
#include <QLabel>
#include <QLocale>
#include <QMenuBar>
#include <QProgressBar>
#include <QStatusBar>
#include <QStyle>
#include <QToolBar>
#include <QtConcurrent/QtConcurrentRun>

#include <Eigen/Geometry>

#include <algorithm>
#include <atomic>
#include <limits>

namespace hairdig {

namespace {

struct DemoResult {
  std::shared_ptr<const HeadModel> head;
  std::shared_ptr<const Hairstyle> style;
  QString error;   // empty on success
};

// Height (mm, from the crown down) of the part of a head that camera framing aims at: head and
// neck, so a bust's torso does not shrink the hair in view.
constexpr float kHeadFocusHeight = 280.f;
// Hair segments drawn while the camera moves on a software renderer (Mesa llvmpipe draws about
// 1.5 M line segments per second on one core).
constexpr std::size_t kSoftwareSegmentBudget = 60000;
// At most this many points of one layer enter the framing sample.
constexpr std::size_t kFocusSamplesPerLayer = 20000;

QString demoLayerName(const DemoSceneOptions& o) {
  return QString("synthetic hairstyle (%1, seed %2)").arg(QString::fromStdString(o.preset)).arg(o.seed);
}

}  // namespace

struct MainWindow::Job {
  std::shared_ptr<CallbackProgress> progress;
  QFutureWatcher<DemoResult> watcher;
};

MainWindow::MainWindow(MainWindowOptions options, QWidget* parent)
    : QMainWindow(parent), options_(std::move(options)), doc_(std::make_unique<Document>()),
      undo_(std::make_unique<UndoStack>(*doc_)) {
  setWindowTitle("hairdig");
  resize(1280, 800);

  viewport_ = new Viewport3D(this);
  setCentralWidget(viewport_);
  scene_ = std::make_unique<DocumentScene>(*doc_, viewport_->renderer(), [this] { viewport_->requestRender(); });
  docObserver_ = doc_->addObserver([this](const DocumentChange&) {
    updateCounts();
    updateFocus();
  });

  messageLabel_ = new QLabel(this);
  progressBar_ = new QProgressBar(this);
  progressBar_->setRange(0, 100);
  progressBar_->setMaximumWidth(180);
  progressBar_->setTextVisible(false);
  progressBar_->hide();
  countsLabel_ = new QLabel(this);
  frameLabel_ = new QLabel(this);
  frameLabel_->setMinimumWidth(90);
  statusBar()->addWidget(messageLabel_, 1);
  statusBar()->addWidget(progressBar_);
  statusBar()->addPermanentWidget(countsLabel_);
  statusBar()->addPermanentWidget(frameLabel_);
  connect(viewport_, &Viewport3D::frameRendered, this, [this](double ms) {
    frameLabel_->setText(QString("%1 ms/frame").arg(ms, 0, 'f', 1));
    if (viewport_->isSoftwareRenderer()) scene_->setInteractiveSegmentBudget(kSoftwareSegmentBudget);
  });
  connect(viewport_, &Viewport3D::interactionStarted, this, [this] { scene_->setInteractive(true); });
  connect(viewport_, &Viewport3D::interactionFinished, this, [this] { scene_->setInteractive(false); });

  createActions();
  updateCounts();
  if (options_.loadDemoScene) loadDemoScene();
  viewport_->setFocus();
}

MainWindow::~MainWindow() {
  if (job_) {
    job_->progress->requestCancel();
    job_->watcher.waitForFinished();
  }
  doc_->removeObserver(docObserver_);
  scene_.reset();
}

bool MainWindow::isBusy() const { return job_ && job_->watcher.isRunning(); }
QString MainWindow::statusMessage() const { return messageLabel_->text(); }
QString MainWindow::countsText() const { return countsLabel_->text(); }

void MainWindow::createActions() {
  QStyle* st = style();
  QMenu* file = menuBar()->addMenu("&File");
  QAction* quit = file->addAction(st->standardIcon(QStyle::SP_DialogCloseButton), "&Quit");
  quit->setShortcut(QKeySequence::Quit);
  quit->setMenuRole(QAction::QuitRole);
  connect(quit, &QAction::triggered, this, &QWidget::close);

  QMenu* edit = menuBar()->addMenu("&Edit");
  QAction* undo = edit->addAction(st->standardIcon(QStyle::SP_ArrowBack), "&Undo");
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = edit->addAction(st->standardIcon(QStyle::SP_ArrowForward), "&Redo");
  redo->setShortcut(QKeySequence::Redo);
  auto refreshUndo = [this, undo, redo] {
    undo->setEnabled(undo_->canUndo());
    undo->setText(undo_->canUndo() ? QString("&Undo %1").arg(QString::fromStdString(undo_->undoText())) : "&Undo");
    redo->setEnabled(undo_->canRedo());
    redo->setText(undo_->canRedo() ? QString("&Redo %1").arg(QString::fromStdString(undo_->redoText())) : "&Redo");
  };
  undo_->setChangedCallback(refreshUndo);
  refreshUndo();
  connect(undo, &QAction::triggered, this, [this] { if (undo_->canUndo()) undo_->undo(); });
  connect(redo, &QAction::triggered, this, [this] { if (undo_->canRedo()) undo_->redo(); });

  QMenu* view = menuBar()->addMenu("&View");
  QToolBar* bar = addToolBar("View");
  bar->setObjectName("viewToolBar");
  bar->setMovable(false);
  bar->setToolButtonStyle(Qt::ToolButtonTextOnly);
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
    a->setToolTip(QString("%1 view (%2)").arg(viewPresetName(p.preset), p.key.toString(QKeySequence::NativeText)));
    connect(a, &QAction::triggered, this, [this, preset = p.preset] { viewport_->setViewPreset(preset); });
    if (p.onToolbar) bar->addAction(a);
  }
  view->addSeparator();
  QAction* frame = view->addAction("Frame &all");
  frame->setShortcut(QKeySequence(Qt::Key_F));
  connect(frame, &QAction::triggered, viewport_, &Viewport3D::frameAll);
  QAction* reset = view->addAction(st->standardIcon(QStyle::SP_BrowserReload), "&Reset camera");
  reset->setShortcut(QKeySequence(Qt::Key_Home));
  connect(reset, &QAction::triggered, viewport_, &Viewport3D::resetCamera);
  bar->addSeparator();
  bar->addAction(reset);

  view->addSeparator();
  QMenu* colour = view->addMenu("Hair &colour");
  auto* group = new QActionGroup(this);
  const std::pair<const char*, const char*> modes[] = {
      {"orientation", "&Orientation (|tangent| as RGB)"}, {"solid", "&Solid"}, {"cluster", "&Per strand"}};
  for (const auto& [mode, label] : modes) {
    QAction* a = colour->addAction(label);
    a->setCheckable(true);
    a->setChecked(std::string(mode) == LayerDisplay().colorMode);
    group->addAction(a);
    connect(a, &QAction::triggered, this, [this, m = std::string(mode)] {
      for (const Layer& l : doc_->layers()) {
        if (l.kind() != LayerKind::Hairstyle || l.display.colorMode == m) continue;
        LayerDisplay d = l.display;
        d.colorMode = m;
        undo_->push(std::make_unique<SetLayerDisplayCommand>(l.id, d));
      }
    });
  }
}

void MainWindow::setJobStatus(const QString& text, int percent) {
  messageLabel_->setText(text);
  progressBar_->setVisible(percent >= 0);
  if (percent >= 0) progressBar_->setValue(percent);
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
  for (const Layer& l : doc_->layers()) {
    if (!l.display.visible) continue;
    if (auto h = l.get<Hairstyle>()) {
      sample(h->points(), identity, all);
    } else if (auto c = l.get<PointCloud>()) {
      sample(c->positions, identity, all);
    } else if (auto head = l.get<HeadModel>()) {
      // Frame the head and neck, not the shoulders and torso below them.
      float top = -std::numeric_limits<float>::max();
      for (const auto& v : head->mesh.vertices) top = std::max(top, head->transform.apply(v).y());
      const float floor = top - kHeadFocusHeight * head->transform.scale;
      sample(head->mesh.vertices, [&](const Eigen::Vector3f& v) { return head->transform.apply(v); },
             [floor](const Eigen::Vector3f& p) { return p.y() >= floor; });
    }
  }
  viewport_->setFocusPoints(std::move(focus));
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
  startDemoScene();
}

void MainWindow::startDemoScene() {
  job_ = std::make_unique<Job>();
  auto lastPercent = std::make_shared<std::atomic<int>>(-1);
  job_->progress = std::make_shared<CallbackProgress>([this, lastPercent](double f, const std::string& stage) {
    const int percent = int(f * 100.0);
    if (lastPercent->exchange(percent) == percent) return;   // post at most ~100 updates
    const QString text = QString("generating hairstyle… %1").arg(QString::fromStdString(stage));
    QMetaObject::invokeMethod(this, [this, text, percent] { if (isBusy()) setJobStatus(text, percent); },
                              Qt::QueuedConnection);
  });
  setJobStatus("generating hairstyle…", 0);
  connect(&job_->watcher, &QFutureWatcher<DemoResult>::finished, this, [this] {
    const DemoResult r = job_->watcher.result();
    if (r.head) addDemoHead(r.head);
    if (r.style) {
      addDemoHairstyle(r.style);
      setJobStatus("ready", -1);
    } else {
      setJobStatus(QString("hairstyle generation failed: %1").arg(r.error), -1);
    }
    emit demoSceneReady();
  });
  std::shared_ptr<CallbackProgress> progress = job_->progress;
  const DemoSceneOptions demo = options_.demo;
  job_->watcher.setFuture(QtConcurrent::run([this, progress, demo]() -> DemoResult {
    DemoResult r;
    try {
      r.head = std::make_shared<const HeadModel>(demoHead());
      // Show the head while the hair grows.
      QMetaObject::invokeMethod(this, [this, head = r.head] { addDemoHead(head); }, Qt::QueuedConnection);
      r.style = std::make_shared<const Hairstyle>(demoHairstyle(*r.head, demo, *progress));
    } catch (const CancelledError&) {
      r.error = "cancelled";
    } catch (const std::exception& e) {
      r.error = QString::fromUtf8(e.what());
    }
    return r;
  }));
}

void MainWindow::addDemoHead(std::shared_ptr<const HeadModel> head) {
  for (const Layer& l : doc_->layers())
    if (l.get<HeadModel>() == head) return;   // already added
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

}  // namespace hairdig
