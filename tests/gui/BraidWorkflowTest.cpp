// The braid workflow of the main window (gui/BraidWorkspace) and the field views (gui/FieldView,
// gui/FieldPanel), driven headlessly with synthetic mouse events; screenshots compared with
// baselines (HAIRDIG_UPDATE_BASELINES=1 writes them).
#include "TestPaths.h"
#include "GuiTestSupport.h"

#include "algorithms/braid/BraidCurves.h"
#include "algorithms/braid/BraidEvaluation.h"
#include "algorithms/volume/VolumeVdb.h"
#include "gui/BraidWorkspace.h"
#include "gui/DocumentScene.h"
#include "gui/FieldPanel.h"
#include "gui/HeadPanel.h"
#include "gui/MainWindow.h"
#include "gui/UndoAdapter.h"
#include "gui/Viewport3D.h"
#include "io/PointCloudPly.h"
#include "io/StrandIO.h"
#include "model/commands/SetLayerDisplayCommand.h"

#include <QAction>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QPushButton>
#include <QLabel>
#include <QScrollBar>
#include <QToolButton>
#include <QTreeWidget>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QProcess>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include <vtkActor.h>
#include <vtkMapper.h>
#include <vtkPolyData.h>

#include <set>

using namespace hairdig;
using namespace guitest;

namespace {

std::set<std::string> layerNames(const Document& doc) {
  std::set<std::string> out;
  for (const Layer& l : doc.layers()) out.insert(l.name);
  return out;
}

const Layer* layerStartingWith(const Document& doc, const std::string& prefix) {
  for (const Layer& l : doc.layers())
    if (l.name.rfind(prefix, 0) == 0) return &l;
  return nullptr;
}

// Renders once so the camera framing of the last preset is applied before projecting points.
void settle(MainWindow& w) { (void)grabViewport(w); }

QPoint screenOf(MainWindow& w, const Eigen::Vector3f& p) {
  QPointF s;
  if (!w.viewport()->projectToWidget(p, s)) return QPoint(-1, -1);
  return s.toPoint();
}

// A left drag in the viewport from a to b in a few steps (the way a user draws a line).
void drag(MainWindow& w, QPoint a, QPoint b) {
  Viewport3D* vp = w.viewport();
  QTest::mousePress(vp, Qt::LeftButton, Qt::NoModifier, a);
  for (int k = 1; k <= 4; ++k) QTest::mouseMove(vp, a + (b - a) * k / 4);
  QTest::mouseRelease(vp, Qt::LeftButton, Qt::NoModifier, b);
  QCoreApplication::processEvents();
}

// The way a user measures a width: from just outside one edge to just outside the other (the
// surface pick snaps to the edge).
void dragAcross(MainWindow& w, QPoint a, QPoint b, double beyondPixels = 2.0) {
  const QPointF d = QPointF(b - a);
  const double len = std::max(1.0, std::hypot(d.x(), d.y()));
  const QPointF e = d * (beyondPixels / len);
  drag(w, (QPointF(a) - e).toPoint(), (QPointF(b) + e).toPoint());
}

void undoAll(MainWindow& w) {
  QUndoStack* s = w.undoAdapter()->qtStack();
  while (s->canUndo()) s->undo();
}

int undoCount(MainWindow& w) { return w.undoAdapter()->qtStack()->index(); }

}  // namespace

class BraidWorkflowTest : public QObject {
  Q_OBJECT

 private slots:
  void workspaceBelongsToTheWindow() {
    QTemporaryDir recovery;
    MainWindow w(quietWindowOptions(recovery.path()));
    QVERIFY(w.braidWorkspace() != nullptr);
    QCOMPARE(&w.braidWorkspace()->window(), &w);
    QVERIFY(w.findChild<QDockWidget*>("braidDock") != nullptr);
    QVERIFY(w.findChild<QDockWidget*>("fieldsDock") != nullptr);
  }

  void scaleLinesRoundTripThroughAHairstyle() {
    ScaleLineSet s;
    s.lines[0] = ScaleSegment{{1, 2, 3}, {4, 5, 6}};
    s.lines[2] = ScaleSegment{{-1, 0, 0}, {-1, 0, 9}};
    const Hairstyle h = scaleLinesToHairstyle(s);
    QCOMPARE(h.strandCount(), std::size_t(3));
    QCOMPARE(h.strandSize(1), std::size_t(1));   // y not drawn
    const auto back = scaleLinesFromHairstyle(h);
    QVERIFY(back.has_value());
    QVERIFY(back->lines[0] && back->lines[0]->b.isApprox(Eigen::Vector3f(4, 5, 6)));
    QVERIFY(!back->lines[1]);
    QVERIFY(back->lines[2] && std::abs(back->lines[2]->length() - 9.f) < 1e-5f);
    QVERIFY(!back->complete());
    Hairstyle wrong;
    const Vec3f three[3] = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
    wrong.addStrand(three);
    QVERIFY(!scaleLinesFromHairstyle(wrong).has_value());
  }

  // Synthetic braid -> three scale lines drawn with the mouse -> fitting -> inspection -> undo.
  void braidCaptureWithTheMouse() {
    QElapsedTimer total;
    total.start();
    QTemporaryDir recovery;
    MainWindow w(quietWindowOptions(recovery.path()));
    w.resize(1440, 900);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.viewport()->setFixedSize(720, 600);
    BraidWorkspace* ws = w.braidWorkspace();

    BraidExampleOptions ex;
    ex.lengthMm = 150.f;
    ex.hairStrands = 1500;
    QVERIFY(ws->newBraidExample(ex));
    QVERIFY(waitForJob(w, 120000));
    qInfo("example ready after %.1f s", total.elapsed() / 1000.0);
    const std::set<std::string> start = layerNames(w.document());
    QVERIFY(start.count(kBraidScanLayerName));
    QCOMPARE(undoCount(w), 0);
    QVERIFY(ws->suggestedScaleLines().has_value());
    const BraidScaleLines truth = *ws->suggestedScaleLines();

    // Fitting is refused without scale lines, with a message naming them.
    QVERIFY(!ws->runFitting());
    QVERIFY2(ws->lastError().contains("scale lines"), qPrintable(ws->lastError()));

    // x and y in the back view (the view the example opens with).
    settle(w);
    ws->setActiveScaleLine(0);
    QCOMPARE(w.viewport()->tool() != nullptr, true);
    dragAcross(w, screenOf(w, truth.x.a), screenOf(w, truth.x.b));
    QCOMPARE(undoCount(w), 1);
    QCOMPARE(ws->activeScaleLine(), 1);   // goes on with y
    drag(w, screenOf(w, truth.y.a), screenOf(w, truth.y.b));
    QCOMPARE(undoCount(w), 2);

    // Bad lines: a click (zero length) and a release off the surface change nothing.
    ws->setActiveScaleLine(0);
    const QPoint onBraid = screenOf(w, 0.5f * (truth.y.a + truth.y.b));
    drag(w, onBraid, onBraid);
    QVERIFY2(ws->lastError().contains("zero length"), qPrintable(ws->lastError()));
    drag(w, onBraid, QPoint(8, 8));
    QVERIFY2(ws->lastError().contains("off the scan surface"), qPrintable(ws->lastError()));
    QCOMPARE(undoCount(w), 2);

    // z from the side.
    ws->setActiveScaleLine(2);
    ws->viewBraid(ViewPreset::Right);
    settle(w);
    dragAcross(w, screenOf(w, truth.z.a), screenOf(w, truth.z.b));
    QCOMPARE(undoCount(w), 3);
    QCOMPARE(ws->activeScaleLine(), -1);   // all three drawn: back to navigation
    const ScaleLineSet drawn = ws->scaleLines();
    QVERIFY(drawn.complete());
    const ScaleSegment* want[3] = {&truth.x, &truth.y, &truth.z};
    for (int k = 0; k < 3; ++k) {
      const float got = drawn.lines[std::size_t(k)]->length(), expect = want[k]->length();
      qInfo("line %s: drawn %.1f mm, synthesizer's %.1f mm", scaleAxisName(k), double(got), double(expect));
      QVERIFY2(std::abs(got - expect) < 0.3f * expect, scaleAxisName(k));
      QVERIFY(QString::fromStdString(ws->overlay().labelText(k)).contains(" mm"));
    }
    // Moving an endpoint handle is one more undoable edit.
    ws->viewBraid(ViewPreset::Back);
    settle(w);
    {
      const QPoint a = screenOf(w, drawn.lines[0]->b);
      drag(w, a, a + QPoint(-6, 0));
      QCOMPARE(undoCount(w), 4);
      w.undoAdapter()->qtStack()->undo();
      QVERIFY(ws->scaleLines().lines[0]->b.isApprox(drawn.lines[0]->b));
    }
    settle(w);
    {
      const ImageCompare c = compareWithBaseline(grabViewport(w), "braid_scale_lines");
      QVERIFY2(c.ok, qPrintable(c.message));
    }

    // Fitting in the background: a small configuration (one type, 60 starts, 150 strands).
    ws->setPatchTypes({BraidType::ThreeStrand});
    ws->setFitSize(60, 150);
    QElapsedTimer fit;
    fit.start();
    QVERIFY(ws->runFitting());
    QVERIFY(w.isBusy());
    const bool fitted = waitForJob(w, 240000);
    QVERIFY2(fitted, qPrintable(ws->lastError()));
    qInfo("fitting took %.1f s", fit.elapsed() / 1000.0);
    QCOMPARE(undoCount(w), 4);
    const Layer* labels = w.document().findByName(kBraidLabelsLayerName);
    QVERIFY(labels);
    const auto cloud = labels->get<PointCloud>();
    QVERIFY(cloud->hasLabels() && cloud->hasColors());
    const auto braided = std::count_if(cloud->labels.begin(), cloud->labels.end(), [](int l) { return l >= 0; });
    QVERIFY(braided > 1000);
    const Layer* centerlines = w.document().findByName(kBraidCenterlinesLayerName);
    QVERIFY(centerlines && centerlines->display.visible);
    QVERIFY(w.document().findByName(kBraidTubesLayerName));
    QVERIFY(layerStartingWith(w.document(), kBraidCandidatesLayerName));
    QVERIFY(layerStartingWith(w.document(), kBraidSelectedLayerName));
    QVERIFY(w.document().findByName(kBraidStrandsLayerName));
    QVERIFY(w.documentScene()->actor(labels->id) != nullptr);
    // The connected centerlines lie near the ground truth.
    const CenterlineError err = centerlineError(ws->exampleTruth(), hairstyleToCenterlines(*centerlines->get<Hairstyle>()));
    qInfo("centerline error %.2f mm (truth->pred %.2f, pred->truth %.2f), coverage %.2f", double(err.mean),
          double(err.truthToPred), double(err.predToTruth), double(err.coverage));
    QVERIFY(err.predToTruth < 3.5f);
    QVERIFY(err.coverage > 0.4f);   // 60 starts may leave an end of the braid unfitted
    // The inspector lists the candidates; selecting one highlights it.
    QVERIFY(!ws->candidates().empty());
    QCOMPARE(ws->candidateTree()->topLevelItemCount(), int(ws->candidates().size()));
    ws->candidateTree()->setCurrentItem(ws->candidateTree()->topLevelItem(0));
    QVERIFY(w.statusMessage().startsWith("candidate"));
    ws->inspectCandidate(-5);   // unknown: clears
    settle(w);
    // The Braid panel has room: the window keeps the 900 px it was given, the Head dock above gives
    // way, every row has its natural height (nothing clipped), the candidate table is in view and
    // shows all its columns without a horizontal scroll bar.
    {
      QCOMPARE(w.height(), 900);
      auto* head = w.findChild<QDockWidget*>("headDock");
      auto* braid = w.findChild<QDockWidget*>("braidDock");
      QVERIFY2(head->height() * 3 < braid->height(), qPrintable(QString("head %1, braid %2").arg(head->height()).arg(braid->height())));
      QCOMPARE(braid->width(), head->width());
      for (const char* axis : {"x", "y", "z"}) {
        auto* button = braid->findChild<QWidget*>(QString("braidDraw") + axis);
        auto* length = braid->findChild<QWidget*>(QString("braidLength") + axis);
        QVERIFY(button && length);
        QVERIFY2(button->height() >= button->sizeHint().height(), axis);
        QVERIFY2(length->height() >= length->sizeHint().height(), axis);
      }
      for (const char* name : {"braidLinesHint", "braidResult"}) {
        auto* label = braid->findChild<QLabel*>(name);
        QVERIFY(label);
        QVERIFY2(label->height() >= label->heightForWidth(label->width()), qPrintable(QString("%1 is cut off: %2 of %3 px").arg(name).arg(label->height()).arg(label->heightForWidth(label->width()))));
      }
      // The result reads as a short form, one count per row, "1 braid" (no "braid(s)").
      {
        const QString result = braid->findChild<QLabel*>("braidResult")->text();
        QVERIFY2(result.contains("<table") && !result.contains("(s)"), qPrintable(result));
        const std::size_t braids = ws->exampleTruth().braids.size();
        QVERIFY2(result.contains(braids == 1 ? QString("1 braid,") : QString("%1 braids,").arg(braids)), qPrintable(result));
        for (const char* row : {"Best type", "Patches", "Points", "Strands", "Scale used"})
          QVERIFY2(result.contains(row), row);
      }
      // The Head panel above is folded to whole rows (summary, Fit button, Placement toggle): no
      // scroll bar, no half-visible spin-box row; unfolding it shows the spin boxes, still unscrolled.
      {
        HeadPanel* hp = w.headPanel();
        auto* headScroll = qobject_cast<QAbstractScrollArea*>(head->widget());
        QVERIFY(headScroll);
        QVERIFY(!hp->placementExpanded());
        QVERIFY(!hp->spinBox(0)->isVisible());
        QVERIFY(!headScroll->verticalScrollBar()->isVisible());
        QVERIFY(hp->fitButton()->isVisible() && hp->placementToggle()->isVisible());
        QVERIFY(headScroll->viewport()->height() >= hp->sizeHint().height());
        QVERIFY2(hp->infoLabel()->text().contains("default head"), qPrintable(hp->infoLabel()->text()));
        hp->placementToggle()->click();
        QVERIFY(hp->spinBox(0)->isVisible());
        QTRY_VERIFY(headScroll->viewport()->height() >= hp->sizeHint().height());
        QVERIFY(!headScroll->verticalScrollBar()->isVisible());
        const int unfolded = headScroll->viewport()->height();
        hp->placementToggle()->click();
        QVERIFY(!hp->spinBox(0)->isVisible());
        // Back to the folded height (within a few pixels of the tab group's rounding).
        QTRY_VERIFY(headScroll->viewport()->height() <= hp->sizeHint().height() + 12);
        QVERIFY(headScroll->viewport()->height() < unfolded);
        QVERIFY(!headScroll->verticalScrollBar()->isVisible());
      }
      QTreeWidget* table = ws->candidateTree();
      QVERIFY(!table->horizontalScrollBar()->isVisible());
      int columns = 0;
      for (int c = 0; c < table->columnCount(); ++c) columns += table->columnWidth(c);
      QVERIFY2(columns <= table->viewport()->width(), qPrintable(QString("columns %1 px in %2 px").arg(columns).arg(table->viewport()->width())));
      QVERIFY(!table->visibleRegion().isEmpty());
    }
    {
      const ImageCompare c = compareWithBaseline(grabViewport(w), "braid_labels_centerlines");
      QVERIFY2(c.ok, qPrintable(c.message));
    }
    {
      const QImage shot = grabWindow(w);
      QVERIFY2(!shot.isNull(), "the 3-D view leaves part of the central area empty");
      shot.save(outputPath("braid_window.png"));
    }
    // The tubes alone.
    {
      Layer l = *labels;
      LayerDisplay d = l.display;
      d.visible = false;
      w.pushCommand(std::make_unique<SetLayerDisplayCommand>(l.id, d));
      settle(w);
      const ImageCompare c = compareWithBaseline(grabViewport(w), "braid_tubes");
      QVERIFY2(c.ok, qPrintable(c.message));
    }

    // Undo every step back to the example.
    undoAll(w);
    QCOMPARE(layerNames(w.document()), start);
    QVERIFY(ws->scaleLinesLayer() == nullptr);
    QCOMPARE(ws->candidateTree()->topLevelItemCount(), 0);
    qInfo("braid scenario took %.1f s", total.elapsed() / 1000.0);
  }

  // Lines off the braid are reported by the fitting with the line named.
  void badScaleLinesAreExplained() {
    QTemporaryDir recovery;
    MainWindow w(quietWindowOptions(recovery.path()));
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    BraidWorkspace* ws = w.braidWorkspace();
    BraidExampleOptions ex;
    ex.lengthMm = 120.f;
    ex.hairStrands = 800;
    QVERIFY(ws->newBraidExample(ex));
    QVERIFY(waitForJob(w, 120000));
    ScaleLineSet s = scaleLinesFromBraid(*ws->suggestedScaleLines());
    s.lines[1]->b += Eigen::Vector3f(0, 0, -60);   // y's end 60 mm off the scan
    ws->setScaleLines(s, "Load scale lines");
    ws->setPatchTypes({BraidType::ThreeStrand});
    ws->setFitSize(8, 0);
    QVERIFY(ws->runFitting());
    QVERIFY(!waitForJob(w, 120000));
    QVERIFY2(ws->lastError().contains("Bad scale lines") && ws->lastError().contains("line y"), qPrintable(ws->lastError()));
    QVERIFY(w.document().findByName(kBraidLabelsLayerName) == nullptr);
    // Untick every type: the fitting is refused up front.
    ws->setPatchTypes({});
    QVERIFY(!ws->runFitting());
    QVERIFY(ws->lastError().contains("patch type"));
  }

  // Fields: a vector field slice (glyphs, then streamlines), an occupancy iso-surface and a label
  // slice; a .vdb volume import.
  void fieldViews() {
    QTemporaryDir recovery;
    MainWindow w(quietWindowOptions(recovery.path()));
    w.resize(1440, 900);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.viewport()->setFixedSize(720, 600);
    // A swirl around the y axis inside a sphere of radius 60 mm (3 mm voxels).
    const int n = 48;
    const float voxel = 3.f;
    const Eigen::Vector3f origin = Eigen::Vector3f::Constant(-0.5f * voxel * float(n - 1));
    VectorGrid flow(n, n, n, origin, voxel);
    ScalarGrid occ(n, n, n, origin, voxel);
    LabelGrid labels(n, n, n, origin, voxel, -1);
    for (int z = 0; z < n; ++z)
      for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
          const Eigen::Vector3f p = flow.cellCenter(x, y, z);
          const float r = p.norm();
          if (r < 60.f) {
            flow.at(x, y, z) = Eigen::Vector3f(-p.z(), 0.4f * std::max(20.f, r), p.x()).normalized();
            labels.at(x, y, z) = int(std::atan2(p.z(), p.x()) * 3.f / 3.14159f + 3.f) % 6;
          }
          occ.at(x, y, z) = std::clamp((45.f - r) / 10.f + 0.5f, 0.f, 1.f) * (1.f - 0.3f * (p.y() > 20.f));
        }
    std::vector<Layer> layers(3);
    layers[0].name = "swirl flow";
    layers[0].data = std::make_shared<const VectorGrid>(flow);
    layers[1].name = "ball occupancy";
    layers[1].data = std::make_shared<const ScalarGrid>(occ);
    layers[1].display.opacity = 0.45f;
    layers[1].display.solidColor = Eigen::Vector3f(0.75f, 0.62f, 0.45f);
    layers[2].name = "sector labels";
    layers[2].data = std::make_shared<const LabelGrid>(labels);
    layers[2].display.visible = false;
    w.pushLayers(std::move(layers), "Add fields");
    QCoreApplication::processEvents();
    QVERIFY(!w.findChild<QDockWidget*>("fieldsDock")->visibleRegion().isEmpty());   // new fields raise their panel
    // Beside the Fields panel the Head / Strokes group (unused there) is hidden.
    auto* headDock = w.findChild<QDockWidget*>("headDock");
    auto* strokesDock = w.findChild<QDockWidget*>("strokesDock");
    QVERIFY(headDock && strokesDock);
    QVERIFY(headDock->isHidden() && strokesDock->isHidden());
    // The toolbar keeps Fit head, disabled, saying why.
    QVERIFY(!w.fitHeadAction()->isEnabled());
    QVERIFY2(w.fitHeadAction()->toolTip().contains("needs a head and a point-cloud scan"), qPrintable(w.fitHeadAction()->toolTip()));
    const Layer* fl = w.document().findByName("swirl flow");
    const Layer* ol = w.document().findByName("ball occupancy");
    const Layer* ll = w.document().findByName("sector labels");
    QVERIFY(fl && ol && ll);
    QVERIFY(w.documentScene()->actor(fl->id) && w.documentScene()->actor(ol->id) && w.documentScene()->actor(ll->id));
    auto polyOf = [&](LayerId id) { return vtkPolyData::SafeDownCast(w.documentScene()->actor(id)->GetMapper()->GetInput()); };
    QVERIFY(polyOf(ol->id)->GetNumberOfPolys() > 500);   // the iso-surface

    FieldPanel* panel = w.braidWorkspace()->fieldPanel();
    panel->setCurrentField(fl->id);
    QCOMPARE(panel->currentField(), fl->id);
    // The field chooser names what a field holds, not the internal kind name ("vector-field").
    {
      auto* chooser = panel->findChild<QComboBox*>("fieldLayer");
      QVERIFY(chooser);
      QCOMPARE(chooser->currentText(), QString("swirl flow (directions)"));
    }
    // Only the rows of the chosen field's kind are shown: vectors (style, density), occupancy (iso
    // level), labels (slice only).
    {
      auto shown = [panel](const char* name) { return panel->findChild<QWidget*>(name)->isVisibleTo(panel); };
      QVERIFY(shown("fieldStyle") && shown("fieldPosition") && !shown("fieldIso"));
      QCOMPARE(panel->findChild<QLabel*>("fieldGrid")->text(), QString("48 × 48 × 48 cells of 3.0 mm"));
      panel->setCurrentField(ol->id);
      QVERIFY(!shown("fieldStyle") && shown("fieldIso"));
      panel->setCurrentField(ll->id);
      QVERIFY(!shown("fieldStyle") && !shown("fieldIso") && shown("fieldPosition") && shown("fieldAxis"));
      panel->setCurrentField(fl->id);
    }
    panel->setSlice(2, 0.5f);
    panel->setVectorStyle(FieldStyle::Glyphs, 2);
    const vtkIdType glyphs = polyOf(fl->id)->GetNumberOfLines();
    QVERIFY(glyphs > 200);
    // Moving the slice to the sphere's edge leaves fewer glyphs.
    panel->setSlice(2, 0.9f);
    QVERIFY(polyOf(fl->id)->GetNumberOfLines() < glyphs);
    panel->setSlice(2, 0.5f);
    w.viewport()->setViewPreset(ViewPreset::ThreeQuarter);
    settle(w);
    {
      const ImageCompare c = compareWithBaseline(grabViewport(w), "field_glyphs_iso");
      QVERIFY2(c.ok, qPrintable(c.message));
    }
    panel->setVectorStyle(FieldStyle::Streamlines, 4);
    QVERIFY(polyOf(fl->id)->GetNumberOfPoints() > 2 * polyOf(fl->id)->GetNumberOfLines());
    // Labels as a coloured slice, occupancy hidden.
    for (const Layer* l : {ol, ll}) {
      LayerDisplay d = l->display;
      d.visible = !d.visible;
      w.pushCommand(std::make_unique<SetLayerDisplayCommand>(l->id, d));
    }
    panel->setCurrentField(ll->id);
    panel->setSlice(1, 0.55f);
    QVERIFY(polyOf(ll->id)->GetNumberOfPolys() > 300);
    settle(w);
    {
      const ImageCompare c = compareWithBaseline(grabViewport(w), "field_streamlines_labels");
      QVERIFY2(c.ok, qPrintable(c.message));
    }
    {
      const QImage shot = grabWindow(w);
      QVERIFY2(!shot.isNull(), "the 3-D view leaves part of the central area empty");
      shot.save(outputPath("fields_window.png"));
    }

    // A volume file of the volume pipeline imports as occupancy + flow layers in one undo step.
    QTemporaryDir dir;
    const QString vdb = dir.filePath("hair.vdb");
    HairVolume vol;
    vol.occupancy = occ;
    for (auto& v : vol.occupancy.data()) v = v > 0.5f ? 1.f : 0.f;
    vol.flow = flow;
    writeHairVolumeVdb(vdb.toStdString(), vol);
    const int before = undoCount(w);
    QVERIFY(panel->importVolume(vdb));
    QVERIFY(waitForJob(w, 60000));
    QCOMPARE(undoCount(w), before + 1);
    QVERIFY(w.document().findByName("hair.vdb occupancy"));
    QVERIFY(w.document().findByName("hair.vdb flow"));
    // File > Import (and drag and drop) take the same file: two more layers in one more step.
    const std::size_t layersBefore = w.document().layers().size();
    QVERIFY(w.importFiles({vdb}));
    QVERIFY(waitForJob(w, 60000));
    QCOMPARE(undoCount(w), before + 2);
    QCOMPARE(w.document().layers().size(), layersBefore + 2);
    const Layer* imported = &w.document().layers()[layersBefore];
    QVERIFY(imported->get<ScalarGrid>() && imported->get<ScalarGrid>()->nx() == vol.occupancy.nx());
    QVERIFY(w.document().layers()[layersBefore + 1].get<VectorGrid>());
    // Another panel brings the group back where it was (Head and Strokes tabbed together, Head in
    // front beside Capture), unfolded beside Capture.
    w.findChild<QDockWidget*>("captureDock")->raise();
    settle(w);
    QVERIFY(!headDock->isHidden() && !strokesDock->isHidden());
    QVERIFY(w.tabifiedDockWidgets(headDock).contains(strokesDock));
    QVERIFY(!headDock->visibleRegion().isEmpty());
    QVERIFY(w.headPanel()->placementExpanded());
    QCOMPARE(w.dockWidgetArea(headDock), Qt::RightDockWidgetArea);
    QVERIFY(headDock->geometry().bottom() < w.findChild<QDockWidget*>("captureDock")->geometry().top());
    // A panel closed by hand stays closed: the Fields panel only restores what it hid.
    headDock->toggleViewAction()->trigger();
    QVERIFY(headDock->isHidden());
    w.findChild<QDockWidget*>("fieldsDock")->raise();
    settle(w);
    w.findChild<QDockWidget*>("captureDock")->raise();
    settle(w);
    QVERIFY(headDock->isHidden() && !strokesDock->isHidden());
    undoAll(w);
    QVERIFY(w.document().layers().empty());
    // Without field layers the panel only says how to get one.
    QVERIFY(!panel->findChild<QWidget*>("fieldLayer")->isVisibleTo(panel));
    QVERIFY(!panel->findChild<QWidget*>("fieldAxis")->isVisibleTo(panel));
  }
  // Fit braid from the GUI (a small fit, the head nudged) -> Save pipeline -> `hairdig run`: the
  // script's braid step (scale lines written beside it) gives the GUI's strands, labels and
  // centerlines bit for bit.
  void braidFitEqualsTheCommandLine() {
    QTemporaryDir recovery;
    MainWindow w(quietWindowOptions(recovery.path()));
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    BraidWorkspace* ws = w.braidWorkspace();
    BraidExampleOptions ex;
    ex.lengthMm = 120.f;
    ex.hairStrands = 800;
    QVERIFY(ws->newBraidExample(ex));
    QVERIFY(waitForJob(w, 120000));
    ws->setScaleLines(scaleLinesFromBraid(*ws->suggestedScaleLines()), "Use suggested scale lines");
    w.headPanel()->spinBox(2)->setValue(1.5);   // the head 1.5 mm forward: recorded as --head-pose
    ws->setPatchTypes({BraidType::ThreeStrand});
    ws->setFitSize(16, 120);
    QElapsedTimer timer;
    timer.start();
    QVERIFY(ws->runFitting());
    QVERIFY2(waitForJob(w, 240000), qPrintable(ws->lastError()));
    qInfo("GUI braid fit took %.1f s", timer.elapsed() / 1000.0);
    const Layer* strandsLayer = w.document().findByName(kBraidStrandsLayerName);
    const Layer* labelsLayer = w.document().findByName(kBraidLabelsLayerName);
    const Layer* centerLayer = w.document().findByName(kBraidCenterlinesLayerName);
    QVERIFY(strandsLayer && labelsLayer && centerLayer);
    const PipelineStep& step = w.document().pipeline().back();
    QCOMPARE(step.command, std::string("braid"));
    QVERIFY(std::find(step.args.begin(), step.args.end(), "--head-pose") != step.args.end());

    QTemporaryDir dir;
    QVERIFY(w.savePipelineTo(dir.filePath("pipeline.json")));
    QVERIFY(QFileInfo::exists(dir.filePath("scale-lines.json")));
    QProcess p;
    timer.restart();
    p.start(HAIRDIG_BINARY, {"run", dir.filePath("pipeline.json")});
    QVERIFY(p.waitForFinished(240000));
    QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());
    qInfo("hairdig run took %.1f s", timer.elapsed() / 1000.0);
    // strands.data (metres, float) written from the GUI's strands is the command's file byte for byte.
    const std::string mine = dir.filePath("gui-strands.data").toStdString();
    saveHairstyle(mine, *strandsLayer->get<Hairstyle>());
    QFile a(QString::fromStdString(mine)), b(dir.filePath("braid-fit/strands.data"));
    QVERIFY(a.open(QIODevice::ReadOnly) && b.open(QIODevice::ReadOnly));
    const QByteArray guiBytes = a.readAll(), cliBytes = b.readAll();
    QVERIFY(guiBytes.size() > 1000);
    QVERIFY2(guiBytes == cliBytes, "the GUI's braid strands differ from hairdig braid's");
    const PointCloud labels = readPointCloudPly(dir.filePath("braid-fit/labels.ply").toStdString());
    QCOMPARE(labels.labels, labelsLayer->get<PointCloud>()->labels);
    QCOMPARE(labels.positions, labelsLayer->get<PointCloud>()->positions);
    const Hairstyle centerlines = centerlinesToHairstyle(readBraidCurvesJson(dir.filePath("braid-fit/centerlines.json").toStdString()));
    QCOMPARE(centerlines.offsets(), centerLayer->get<Hairstyle>()->offsets());
    QVERIFY2(centerlines.points() == centerLayer->get<Hairstyle>()->points(), "centerlines differ");
  }
};

int runBraidWorkflowTest(int argc, char** argv) {
  BraidWorkflowTest t;
  return QTest::qExec(&t, argc, argv);
}

#include "BraidWorkflowTest.moc"
