#include "gui/BraidWorkspace.h"

#include "gui/BraidPanel.h"
#include "gui/DocumentScene.h"
#include "gui/FieldPanel.h"
#include "gui/HighlightOverlay.h"
#include "gui/JobRunner.h"
#include "gui/WorkspaceHost.h"
#include "gui/PanelScrollArea.h"
#include "gui/Picking.h"
#include "gui/SceneBuilder.h"
#include "gui/UndoAdapter.h"
#include "model/commands/AddLayerCommand.h"
#include "model/commands/MacroCommand.h"
#include "model/commands/RemoveLayerCommand.h"
#include "model/commands/SetLayerDataCommand.h"
#include "model/commands/SetLayerDisplayCommand.h"
#include "model/commands/SetPipelineCommand.h"
#include "io/PointCloudPly.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QFileDialog>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QMenu>
#include <QMenuBar>
#include <QPushButton>
#include <QSpinBox>
#include <QStringList>
#include <QTimer>
#include <QToolButton>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace hairdig {

namespace {

constexpr float kHandlePixels = 9.f;      // an endpoint handle takes presses this close (pixels)
constexpr float kMinLineMm = 1.f;         // shorter lines are "zero length" (BraidScaleLines' check)
bool isScaleLinesLayer(const Layer& l) { return l.kind() == LayerKind::Hairstyle && l.name == kScaleLinesLayerName; }

bool startsWith(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

bool isFitResultLayer(const Layer& l) {
  for (const char* n : {kBraidLabelsLayerName, kBraidCandidatesLayerName, kBraidSelectedLayerName,
                        kBraidSelectedSurfacesLayerName, kBraidCenterlinesLayerName, kBraidTubesLayerName,
                        kBraidStrandsLayerName})
    if (startsWith(l.name, n)) return true;
  return false;
}

QString mm(float v) { return QString("%1 mm").arg(v, 0, 'f', 1); }

}  // namespace

BraidWorkspace::BraidWorkspace(WorkspaceHost& window) : QObject(window.hostWidget()), host_(window) {
  setObjectName("braidWorkspace");
  overlay_ = std::make_unique<ScaleLineOverlay>(host_.viewport()->renderer());
  host_.documentScene()->setDrawnElsewhere(isScaleLinesLayer);
  createPanel();
  createMenu();
  docObserver_ = host_.document().addObserver([this](const DocumentChange& c) {
    onDocumentChanged();
    // A new field layer brings the Fields panel to the front (it shares a tab with Capture and Braid).
    if (c.kind != ChangeKind::LayerAdded) return;
    const Layer* l = host_.document().find(c.layer);
    const bool field = l && (l->kind() == LayerKind::VectorField || l->kind() == LayerKind::ScalarField ||
                             l->kind() == LayerKind::LabelField);
    if (auto* fields = host_.panel("fieldsDock"); field && fields) fields->raise();
  });
  connect(host_.jobs(), &JobRunner::started, this, [this] { updateFitAvailability(); });
  connect(host_.jobs(), &JobRunner::finished, this, [this] { updateFitAvailability(); });
  onDocumentChanged();
}

// The document, the viewport and its renderer are gone by the time the window's children are
// deleted: nothing here may touch them.
BraidWorkspace::~BraidWorkspace() { host_.document().removeObserver(docObserver_); }

// ---------------------------------------------------------------------------------------------
// Panel and menu

void BraidWorkspace::createPanel() {
  panel_ = new BraidPanel;
  connect(panel_, &BraidPanel::newExampleRequested, this, [this](int type) {
    BraidExampleOptions o;
    o.type = braidPanelType(type);
    newBraidExample(o);
  });
  connect(panel_, &BraidPanel::drawToggled, this, [this](int k, bool on) { setActiveScaleLine(on ? k : -1); });
  connect(panel_, &BraidPanel::clearLineRequested, this, [this](int k) {
    ScaleLineSet s = scaleLines();
    if (!s.lines[std::size_t(k)]) return;
    s.lines[std::size_t(k)].reset();
    setScaleLines(s, std::string("Clear scale line ") + scaleAxisName(k));
  });
  connect(panel_, &BraidPanel::patchTypesChanged, this, [this] { updateFitAvailability(); });
  connect(panel_, &BraidPanel::fitRequested, this, [this] { runFitting(); });
  connect(panel_, &BraidPanel::candidateChosen, this, [this](int label) { inspectCandidate(label); });

  panelScroll_ = new PanelScrollArea(panel_);
  panelScroll_->setObjectName("braidPanelScroll");
  dock_ = host_.addPanel("Braid", "braidDock", panelScroll_, Qt::RightDockWidgetArea);
  fieldPanel_ = new FieldPanel(host_);
  QDockWidget* fields = host_.addPanel("Fields", "fieldsDock", fieldPanel_, Qt::RightDockWidgetArea);
  if (auto* capture = host_.panel("captureDock")) {
    host_.tabifyPanels(capture, dock_);
    host_.tabifyPanels(dock_, fields);
    capture->raise();
  }
  if (auto* head = host_.panel("headDock"))
    connect(dock_, &QDockWidget::visibilityChanged, head, [head](bool shown) {
      if (shown) head->raise();
    });
}

QTreeWidget* BraidWorkspace::candidateTree() const { return panel_->candidateTree(); }

void BraidWorkspace::createMenu() {
  QMenu* menu = host_.addMenu("&Braid");
  QMenu* examples = menu->addMenu("New braid &example");
  for (int k = 0; k < kBraidPanelTypes; ++k)
    examples->addAction(braidPanelTypeLabel(k), this, [this, k] {
      BraidExampleOptions o;
      o.type = braidPanelType(k);
      panel_->setExampleTypeIndex(k);
      newBraidExample(o);
    });
  QAction* back = menu->addAction("View the braid from the &back", this, [this] { viewBraid(ViewPreset::Back); });
  back->setShortcut(QKeySequence(Qt::Key_B));
  back->setShortcutContext(Qt::WidgetWithChildrenShortcut);
  host_.viewport()->addAction(back);
  QAction* side = menu->addAction("View the braid from the &side", this, [this] { viewBraid(ViewPreset::Right); });
  side->setShortcut(QKeySequence(Qt::SHIFT | Qt::Key_B));
  side->setShortcutContext(Qt::WidgetWithChildrenShortcut);
  host_.viewport()->addAction(side);
  menu->addSeparator();
  for (int k = 0; k < 3; ++k) {
    QAction* a = menu->addAction(QString("Draw scale line &%1 (%2)").arg(scaleAxisName(k), scaleAxisMeaning(k)));
    a->setCheckable(true);
    connect(a, &QAction::triggered, this, [this, k](bool on) { setActiveScaleLine(on ? k : -1); });
    drawActions_[std::size_t(k)] = a;
  }
  menu->addAction("Use the example's &suggested scale lines", this, [this] {
    if (!suggested_) {
      host_.showMessage("no suggestion: only a braid example (Braid > New braid example) comes with scale lines");
      return;
    }
    setScaleLines(scaleLinesFromBraid(*suggested_), "Use suggested scale lines");
  });
  menu->addAction("&Load scale lines…", this, [this] {
    const QString path = QFileDialog::getOpenFileName(host_.hostWidget(), "Load scale lines", QString(), "Scale lines (*.json)");
    if (path.isEmpty()) return;
    try {
      setScaleLines(scaleLinesFromBraid(readScaleLinesJson(path.toStdString())), "Load scale lines");
    } catch (const std::exception& e) {
      host_.showMessage(QString::fromUtf8(e.what()));
    }
  });
  menu->addAction("Sa&ve scale lines…", this, [this] {
    const ScaleLineSet s = scaleLines();
    if (!s.complete()) {
      host_.showMessage("draw all three scale lines before saving them");
      return;
    }
    QString path = QFileDialog::getSaveFileName(host_.hostWidget(), "Save scale lines", "lines.json", "Scale lines (*.json)");
    if (path.isEmpty()) return;
    try {
      writeScaleLinesJson(path.toStdString(), s.toBraid());
      host_.showMessage("scale lines written to " + path + " (hairdig braid --scale-lines)");
    } catch (const std::exception& e) {
      host_.showMessage(QString::fromUtf8(e.what()));
    }
  });
  menu->addSeparator();
  fitAction_ = menu->addAction("&Fit braid", QKeySequence(Qt::CTRL | Qt::Key_B), this, [this] { runFitting(); });
  menu->addSeparator();
  QMenu* fields = menu->addMenu("F&ields");
  fields->addAction("&Import volume (.vdb)…", this, [this] {
    const QString path = QFileDialog::getOpenFileName(host_.hostWidget(), "Import volume", QString(), "OpenVDB volumes (*.vdb)");
    if (!path.isEmpty()) fieldPanel_->importVolume(path);
  });
  fields->addAction("&Orientation field of the scan", this, [this] {
    if (const Layer* s = scanLayer()) fieldPanel_->addOrientationFieldOf(s->id);
    else host_.showMessage("needs a point cloud with orientations");
  });
  fields->addAction("Occupancy + &flow of a hairstyle", this, [this] {
    for (const Layer& l : host_.document().layers())
      if (l.kind() == LayerKind::Hairstyle && !isScaleLinesLayer(l) && l.display.visible) {
        fieldPanel_->addVolumeOf(l.id);
        return;
      }
    host_.showMessage("needs a visible hairstyle layer");
  });
  fields->addAction("&Label grid of the patch labels", this, [this] {
    for (const Layer& l : host_.document().layers())
      if (l.kind() == LayerKind::PointCloud && l.get<PointCloud>()->hasLabels()) {
        fieldPanel_->addLabelGridOf(l.id);
        return;
      }
    host_.showMessage("needs a labelled point cloud (fit a braid first)");
  });
}

// ---------------------------------------------------------------------------------------------
// Document state

const Layer* BraidWorkspace::scaleLinesLayer() const {
  for (const Layer& l : host_.document().layers())
    if (isScaleLinesLayer(l)) return &l;
  return nullptr;
}

ScaleLineSet BraidWorkspace::scaleLines() const {
  if (const Layer* l = scaleLinesLayer())
    if (auto s = scaleLinesFromHairstyle(*l->get<Hairstyle>())) return *s;
  return {};
}

const Layer* BraidWorkspace::scanLayer() const {
  const Document& doc = host_.document();
  const QComboBox* combo = panel_ ? panel_->scanCombo() : nullptr;
  const LayerId chosen = combo && combo->currentIndex() >= 0 ? combo->currentData().toULongLong() : 0;
  if (const Layer* l = doc.find(chosen); l && l->kind() == LayerKind::PointCloud) return l;
  for (const Layer& l : doc.layers())
    if (l.name == kBraidScanLayerName && l.kind() == LayerKind::PointCloud) return &l;
  for (const Layer& l : doc.layers())
    if (l.kind() == LayerKind::PointCloud && l.get<PointCloud>()->hasOrientations() && !isFitResultLayer(l)) return &l;
  return nullptr;
}

void BraidWorkspace::onDocumentChanged() {
  refreshScanChoices();
  refreshLines();
  refreshCandidates();
  updateFitAvailability();
  if (fieldPanel_) fieldPanel_->refresh();
}

void BraidWorkspace::refreshScanChoices() {
  QComboBox* combo = panel_->scanCombo();
  const LayerId keep = combo->currentIndex() >= 0 ? combo->currentData().toULongLong() : 0;
  QSignalBlocker block(combo);
  combo->clear();
  int index = -1, preferred = -1;
  for (const Layer& l : host_.document().layers()) {
    if (l.kind() != LayerKind::PointCloud || isFitResultLayer(l)) continue;
    combo->addItem(QString::fromStdString(l.name), QVariant::fromValue<qulonglong>(l.id));
    if (l.id == keep) index = combo->count() - 1;
    if (l.name == kBraidScanLayerName && preferred < 0) preferred = combo->count() - 1;
  }
  if (combo->count() == 0) combo->addItem("(no point cloud: New example or File > Import)", QVariant::fromValue<qulonglong>(0));
  combo->setCurrentIndex(index >= 0 ? index : std::max(preferred, 0));
}

void BraidWorkspace::refreshLines() {
  if (drag_.axis < 0) updateTool();
  const Layer* layer = scaleLinesLayer();
  const ScaleLineSet s = scaleLines();
  overlay_->setLines(s, !layer || layer->display.visible, drag_.axis >= 0 ? drag_.axis : active_);
  for (int k = 0; k < 3; ++k) {
    const auto& l = s.lines[std::size_t(k)];
    panel_->setLineLength(k, l ? l->length() : -1.f);
  }
  host_.viewport()->requestRender();
}

void BraidWorkspace::refreshCandidates() {
  const bool alive = labelsLayer_ != 0 && host_.document().find(labelsLayer_) != nullptr;
  const int want = alive ? int(candidates_.size()) : 0;
  if (panel_->candidateRows() == want) return;
  host_.highlightOverlay()->clear("braidCandidate");
  if (!alive) {
    panel_->setCandidates({});
    panel_->setResultText(labelsLayer_ ? "Fitting undone." : "No fitting yet.");
    return;
  }
  panel_->setResultText(resultText_);
  panel_->setCandidates(candidates_);
}

void BraidWorkspace::updateFitAvailability() {
  QString why;
  const ScaleLineSet s = scaleLines();
  if (!scanLayer()) why = "Needs a scan: Braid > New braid example, or import a point cloud with orientations.";
  else if (!s.complete()) {
    QStringList missing;
    for (int k = 0; k < 3; ++k)
      if (!s.lines[std::size_t(k)]) missing << QString("%1 (%2)").arg(scaleAxisName(k), scaleAxisMeaning(k));
    why = "Draw the scale lines first: " + missing.join(", ") + ".";
  } else if (patchTypes().empty()) why = "Tick at least one patch type.";
  else if (host_.isBusy()) why = "A job is running.";
  panel_->setFitAvailable(why);
  if (fitAction_) fitAction_->setToolTip(panel_->fitToolTip());
}

// ---------------------------------------------------------------------------------------------
// Example

void BraidWorkspace::viewBraid(ViewPreset preset) {
  // The braid: the fitted centerlines, else the example's truth, else the whole scan.
  std::vector<Eigen::Vector3f> focus;
  const Layer* centerlines = host_.document().findByName(kBraidCenterlinesLayerName);
  if (centerlines && centerlines->kind() == LayerKind::Hairstyle) {
    focus = centerlines->get<Hairstyle>()->points();
  } else if (!truth_.braids.empty()) {
    for (const auto& b : truth_.braids)
      for (const auto& c : b.centerlines) focus.insert(focus.end(), c.begin(), c.end());
  }
  if (!focus.empty()) {
    // Some room around the braid: its bounds grown by 40 % (at least 30 mm).
    Eigen::AlignedBox3f box;
    for (const auto& p : focus) box.extend(p);
    const Eigen::Vector3f grow = (0.2f * box.sizes()).cwiseMax(Eigen::Vector3f::Constant(15.f));
    box.min() -= grow;
    box.max() += grow;
    focus.clear();
    for (int c = 0; c < 8; ++c) focus.push_back(box.corner(Eigen::AlignedBox3f::CornerType(c)));
  } else if (const Layer* s = scanLayer()) {
    const auto& pts = s->get<PointCloud>()->positions;
    const std::size_t step = std::max<std::size_t>(1, pts.size() / 20000);
    for (std::size_t i = 0; i < pts.size(); i += step) focus.push_back(pts[i]);
  }
  Viewport3D* vp = host_.viewport();
  vp->setFocusPoints(std::move(focus));
  vp->setViewPreset(preset);
}

bool BraidWorkspace::newBraidExample(const BraidExampleOptions& options) {
  auto ex = std::make_shared<BraidExample>();
  QPointer<BraidWorkspace> self(this);
  return host_.jobs()->start(
      QString("generating braid example (%1)").arg(QString::fromStdString(braidTypeName(options.type))),
      [ex, options](Progress& p) { *ex = makeBraidExample(options, p); },
      [this, ex] {
        setActiveScaleLine(-1);
        host_.clearDocument();
        Document& doc = host_.document();
        for (Layer& l : ex->layers) doc.insertLayer(std::move(l));
        doc.setPipeline(ex->steps);
        doc.title = "braid example";
        suggested_ = ex->suggestedLines;
        truth_ = ex->truth;
        candidates_.clear();
        labelsLayer_ = 0;
        host_.markDocumentClean();
        dock_->raise();
        viewBraid(ViewPreset::Back);
        host_.showMessage(ex->summary + ". Next: draw the three scale lines (Braid panel: x, y, z).");
        onDocumentChanged();
      });
}

// ---------------------------------------------------------------------------------------------
// Scale lines

void BraidWorkspace::setActiveScaleLine(int axis) {
  axis = axis >= 0 && axis < 3 ? axis : -1;
  if (axis >= 0 && !scanLayer()) {
    host_.showMessage("scale lines are drawn on a scan: Braid > New braid example, or import a point cloud");
    axis = -1;
  }
  active_ = axis;
  drag_ = Drag{};
  overlay_->setRubberBand(0, std::nullopt);
  panel_->setDrawChecked(axis);
  for (int k = 0; k < 3; ++k) {
    QSignalBlocker a(drawActions_[std::size_t(k)]);
    drawActions_[std::size_t(k)]->setChecked(k == axis);
  }
  updateTool();
  if (axis >= 0) {
    const char* how[3] = {"from one side of the braid to the other (its full width)",
                          "along the braid over one pattern period",
                          "from the braid's outer surface to its inner side (thickness; the side view, key 3, helps)"};
    host_.showMessage(QString("draw line %1: drag on the scan %2").arg(scaleAxisName(axis), how[axis]));
  }
  refreshLines();
}

void BraidWorkspace::updateTool() {
  // The tool stays installed while lines exist, so their endpoint handles can be dragged in the
  // plain navigation mode too (presses elsewhere orbit as usual).
  const Layer* layer = scaleLinesLayer();
  const bool handles = layer && layer->display.visible && scaleLines().drawnCount() > 0;
  Viewport3D* vp = host_.viewport();
  vp->setTool(active_ >= 0 || handles ? static_cast<ViewportTool*>(this) : nullptr);
  vp->setCursor(active_ >= 0 ? Qt::CrossCursor : Qt::ArrowCursor);
}

void BraidWorkspace::setScaleLines(const ScaleLineSet& lines, const std::string& text) {
  auto style = std::make_shared<const Hairstyle>(scaleLinesToHairstyle(lines));
  if (const Layer* l = scaleLinesLayer()) {
    host_.pushCommand(std::make_unique<SetLayerDataCommand>(l->id, LayerData(style), text));
    return;
  }
  Layer layer;
  layer.name = kScaleLinesLayerName;
  layer.role = LayerRole::Input;
  layer.data = style;
  layer.display.colorMode = "solid";
  auto macro = std::make_unique<MacroCommand>(text);
  macro->add(std::make_unique<AddLayerCommand>(std::move(layer)));
  host_.pushCommand(std::move(macro));
}

std::optional<Eigen::Vector3f> BraidWorkspace::surfaceAt(QPointF position) const {
  const Layer* scan = scanLayer();
  if (!scan) return std::nullopt;
  SurfacePickOptions o;
  o.layers = {scan->id};
  Viewport3D* vp = host_.viewport();
  const auto hit = pickSurface(host_.document(), vp->worldToClip(), vp->width(), vp->height(), position.x(),
                               position.y(), o);
  if (!hit) return std::nullopt;
  return hit->position;
}

ScaleSegment BraidWorkspace::inViewPlane(const ScaleSegment& s) const {
  // Both ends move along the view direction to their mean depth: the line is what the user sees
  // on screen (at a silhouette the two surface picks may lie at different depths, e.g. the
  // braid's flank and its centre), and each end stays within half the depth gap of the surface.
  const Eigen::Vector3f dir = host_.viewport()->viewDirection();
  const float ta = s.a.dot(dir), tb = s.b.dot(dir), mid = 0.5f * (ta + tb);
  return ScaleSegment{s.a + (mid - ta) * dir, s.b + (mid - tb) * dir};
}

bool BraidWorkspace::toolPress(QPointF position, Qt::KeyboardModifiers) {
  // An endpoint handle of any drawn line: move that end.
  // While drawing a line only its own handles are live (a press near another line's end starts
  // the new line there); while navigating every handle is.
  const ScaleLineSet s = scaleLines();
  const Layer* layer = scaleLinesLayer();
  if (!layer || layer->display.visible) {
    float best = kHandlePixels;
    for (int k = 0; k < 3; ++k) {
      const auto& l = s.lines[std::size_t(k)];
      if (!l || (active_ >= 0 && k != active_)) continue;
      for (int end = 0; end < 2; ++end) {
        QPointF p;
        if (!host_.viewport()->projectToWidget(end ? l->b : l->a, p)) continue;
        const float d = float(std::hypot(p.x() - position.x(), p.y() - position.y()));
        if (d < best) {
          best = d;
          drag_ = Drag{k, end ? l->a : l->b, end ? l->b : l->a, true, true, position};
        }
      }
    }
    if (drag_.axis >= 0) {
      overlay_->setRubberBand(drag_.axis, ScaleSegment{drag_.fixed, drag_.moving});
      refreshLines();
      return true;
    }
  }
  if (active_ < 0) return false;
  const auto hit = surfaceAt(position);
  if (!hit) {
    host_.showMessage(QString("line %1: press on the scan surface to start it (dragging here moves the camera)")
                            .arg(scaleAxisName(active_)));
    return false;
  }
  drag_ = Drag{active_, *hit, *hit, false, true, position};
  overlay_->setRubberBand(active_, ScaleSegment{*hit, *hit});
  host_.viewport()->requestRender();
  return true;
}

void BraidWorkspace::toolMove(QPointF position) {
  if (drag_.axis < 0) return;
  if (const auto hit = surfaceAt(position)) {
    drag_.moving = *hit;
    drag_.overSurface = true;
  } else {
    drag_.overSurface = false;
  }
  overlay_->setRubberBand(drag_.axis, ScaleSegment{drag_.fixed, drag_.moving});
  const ScaleSegment seg{drag_.fixed, drag_.moving};
  const float len = (drag_.moveEnd ? seg : inViewPlane(seg)).length();
  host_.showMessage(drag_.overSurface ? QString("line %1: %2").arg(scaleAxisName(drag_.axis), mm(len))
                                        : QString("line %1: the cursor is off the scan surface").arg(scaleAxisName(drag_.axis)));
  host_.viewport()->requestRender();
}

void BraidWorkspace::toolRelease(QPointF position) {
  if (drag_.axis < 0) return;
  const Drag d = drag_;
  drag_ = Drag{};
  overlay_->setRubberBand(0, std::nullopt);
  if (d.moveEnd && std::hypot(position.x() - d.pressAt.x(), position.y() - d.pressAt.y()) < 3.0) {
    refreshLines();   // a click on a handle: nothing changes
    return;
  }
  const auto hit = surfaceAt(position);
  const char* axis = scaleAxisName(d.axis);
  if (!hit) {
    lastError_ = QString("line %1 not drawn: its end is off the scan surface; release the mouse over the braid").arg(axis);
    host_.showMessage(lastError_);
    refreshLines();
    return;
  }
  const ScaleSegment seg = d.moveEnd ? ScaleSegment{d.fixed, *hit} : inViewPlane(ScaleSegment{d.fixed, *hit});
  if (seg.length() < kMinLineMm) {
    lastError_ = QString("line %1 not drawn: zero length; press on one side of the braid and drag to the other").arg(axis);
    host_.showMessage(lastError_);
    refreshLines();
    return;
  }
  lastError_.clear();
  commitLine(d.axis, seg,
             (d.moveEnd ? "Move scale line " : "Draw scale line ") + std::string(axis) + " (" +
                 QString::number(seg.length(), 'f', 1).toStdString() + " mm)");
  if (!d.moveEnd) {
    // Go on with the next line not drawn yet, or back to navigation when all three are there.
    const ScaleLineSet s = scaleLines();
    int next = -1;
    for (int k = 1; k <= 3 && next < 0; ++k)
      if (!s.lines[std::size_t((d.axis + k) % 3)]) next = (d.axis + k) % 3;
    setActiveScaleLine(next);
    host_.showMessage(next >= 0 ? QString("line %1: %2. Now line %3 (%4).")
                                        .arg(axis, mm(seg.length()), scaleAxisName(next), scaleAxisMeaning(next))
                                  : QString("line %1: %2. All three scale lines drawn: tick the patch types and Fit braid.")
                                        .arg(axis, mm(seg.length())));
  }
}

void BraidWorkspace::toolCancel() {
  drag_ = Drag{};
  overlay_->setRubberBand(0, std::nullopt);
  refreshLines();
}

void BraidWorkspace::commitLine(int axis, const ScaleSegment& segment, const std::string& text) {
  ScaleLineSet s = scaleLines();
  s.lines[std::size_t(axis)] = segment;
  setScaleLines(s, text);
}

// ---------------------------------------------------------------------------------------------
// Fitting

void BraidWorkspace::setPatchTypes(const std::vector<BraidType>& types) { panel_->setPatchTypes(types); }

std::vector<BraidType> BraidWorkspace::patchTypes() const { return panel_->patchTypes(); }

void BraidWorkspace::setFitSize(int starts, int strands) { panel_->setFitSize(starts, strands); }

BraidRunArgs BraidWorkspace::fitArgs() const {
  BraidRunArgs a;
  a.types = braidTypesArgument(patchTypes());
  a.noTails = !panel_->tailPatches();
  a.starts = panel_->starts();
  a.noStrands = panel_->strands() == 0;
  a.strands = std::size_t(std::max(1, panel_->strands()));
  a.seed = 1;
  return a;
}

BraidOptions BraidWorkspace::fitOptions() const { return braidOptionsFrom(fitArgs()); }

std::vector<std::string> BraidWorkspace::writePipelineInputs(const std::string& dir) const {
  const std::filesystem::path d(dir);
  std::vector<std::string> written;
  for (const PipelineStep& step : host_.document().pipeline()) {
    if (step.command != "braid") continue;
    for (std::size_t i = 0; i + 1 < step.args.size(); ++i) {
      const std::string& file = step.args[i + 1];
      if (step.args[i] == "--scale-lines") {
        const auto it = pipelineLines_.find(file);
        const ScaleLineSet current = scaleLines();
        if (it == pipelineLines_.end() && !current.complete())
          throw std::runtime_error("the pipeline's braid step needs its scale lines (" + file + "); draw all three");
        writeScaleLinesJson((d / file).string(), it != pipelineLines_.end() ? it->second : current.toBraid());
        written.push_back(file);
      } else if (step.args[i] == "--scan" && file == kBraidScanFile) {
        const auto it = pipelineScans_.find(file);
        if (it == pipelineScans_.end()) throw std::runtime_error("the pipeline's braid step needs its scan, which came from no file");
        writePointCloudPly((d / file).string(), *it->second);
        written.push_back(file);
      }
    }
  }
  return written;
}

bool BraidWorkspace::runFitting() {
  updateFitAvailability();
  const Layer* scan = scanLayer();
  const ScaleLineSet lines = scaleLines();
  if (!panel_->fitAvailable()) {
    lastError_ = panel_->fitToolTip();
    host_.showMessage(lastError_);
    return false;
  }
  setActiveScaleLine(-1);
  BraidFitRequest req;
  req.scan = scan->get<PointCloud>();
  req.scanName = scan->name;
  req.scanPath = scan->sourcePath;
  req.lines = lines.toBraid();
  if (const Layer* h = host_.document().firstOfKind(LayerKind::Head)) req.head = h->get<HeadModel>();
  req.args = fitArgs();
  {
    // Each recorded fit reads its own scale lines and writes its own folder.
    const auto& steps = host_.document().pipeline();
    const long n = std::count_if(steps.begin(), steps.end(), [](const PipelineStep& s) { return s.command == "braid"; });
    const std::string suffix = n == 0 ? "" : "-" + std::to_string(n + 1);
    req.scaleLinesPath = "scale-lines" + suffix + ".json";
    req.outPath = "braid-fit" + suffix;
  }
  auto out = std::make_shared<BraidFitOutput>();
  const LayerId scanId = scan->id;
  panel_->setResultText("Fitting…");
  return host_.jobs()->start(
      "fitting braid patches", [req, out](Progress& p) { *out = runBraidFitting(req, p); },
      [this, out, scanId, req] {
        lastError_.clear();
        auto macro = std::make_unique<MacroCommand>("Fit braid (" + out->bestType + ")");
        for (const Layer& l : host_.document().layers())
          if (isFitResultLayer(l)) macro->add(std::make_unique<RemoveLayerCommand>(l.id));
        if (const Layer* s = host_.document().find(scanId); s && s->display.visible) {
          LayerDisplay d = s->display;
          d.visible = false;   // the labels layer shows the same points in their label colours
          macro->add(std::make_unique<SetLayerDisplayCommand>(scanId, d));
        }
        for (Layer& l : out->layers) macro->add(std::make_unique<AddLayerCommand>(std::move(l)));
        std::vector<PipelineStep> steps = host_.document().pipeline();
        steps.push_back(out->step);
        macro->add(std::make_unique<SetPipelineCommand>(std::move(steps)));
        pipelineLines_[req.scaleLinesPath] = req.lines;
        if (req.scanPath.empty()) pipelineScans_[kBraidScanFile] = req.scan;
        candidates_ = out->candidates;
        resultText_ = braidResultHtml(*out);
        labelsLayer_ = 0;
        host_.pushCommand(std::move(macro));
        for (const Layer& l : host_.document().layers())
          if (l.name == kBraidLabelsLayerName) labelsLayer_ = l.id;
        panel_->setCandidates({});
        refreshCandidates();
        // The result and the candidates in view once the panel has laid out the new text.
        QTimer::singleShot(0, panelScroll_, [this] { panelScroll_->ensureWidgetVisible(panel_->candidateTree(), 0, 0); });
        host_.showMessage("braid fitted: " + out->summary + ". Tick layers to compare; click a candidate to highlight it.");
      },
      [this](const QString& message) {
        QString text = message;
        if (message == "cancelled") text = "Fitting cancelled; nothing changed.";
        else if (message.contains("no braid found"))
          text = "No braid found: " + message +
                 "\nCheck the scale lines (x across the braid, y one pattern period along it, z through it) and the ticked patch types.";
        else if (message.contains("scale lines"))
          text = "Bad scale lines: " + message + "\nRedraw the line named above on the braid's surface.";
        lastError_ = text;
        panel_->setResultText(text, true);
        host_.showMessage(text.section('\n', 0, 0));
      });
}

void BraidWorkspace::inspectCandidate(int label) {
  HighlightOverlay* o = host_.highlightOverlay();
  o->clear("braidCandidate");
  auto it = std::find_if(candidates_.begin(), candidates_.end(), [label](const BraidCandidateInfo& c) { return c.label == label; });
  if (it == candidates_.end()) return;
  o->setStrands("braidCandidate", it->centerlines, it->color, 4.f);
  host_.showMessage(QString("candidate %1 (%2): error %3 mm², %4 points%5")
                          .arg(it->label).arg(QString::fromStdString(it->name)).arg(it->error, 0, 'f', 1).arg(it->points)
                          .arg(it->selected ? ", selected" : ", not selected"));
  host_.viewport()->requestRender();
}

}  // namespace hairdig
