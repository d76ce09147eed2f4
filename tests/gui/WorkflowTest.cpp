// The main window driven headlessly through the chapter 3 workflow: new from example (synthetic
// hairstyle + virtual scan), picking, head nudges with undo / redo, layer display edits, cancel,
// import / export / drag and drop, save and reload, the pipeline script reproducing the example
// headless, crash recovery, the vote plot, and (when the capture pipeline is in the build) a run
// of the capture with undo and redo. Viewport screenshots are compared with baselines.
#include "TestPaths.h"
#include "GuiTestSupport.h"

#include "algorithms/scene/DefaultHead.h"
#include "gui/CapturePanel.h"
#include "gui/CaptureWorkflow.h"
#include "gui/DocumentScene.h"
#include "gui/FileFormats.h"
#include "gui/HeadPanel.h"
#include "gui/JobRunner.h"
#include "gui/LayersPanel.h"
#include "gui/MainWindow.h"
#include "gui/Picking.h"
#include "gui/UndoAdapter.h"
#include "gui/Viewport3D.h"
#include "gui/VotePlot.h"
#include "io/StrandIO.h"
#include "io/json/PipelineJson.h"
#include "model/UndoStack.h"
#include "model/commands/SetLayerDisplayCommand.h"

#include <QAbstractScrollArea>
#include <QAction>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QListWidget>
#include <QLabel>
#include <QLocale>
#include <QMimeData>
#include <QProcess>
#include <QPushButton>
#include <QScrollBar>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QToolButton>
#include <QTreeWidget>
#include <QUndoStack>
#include <QUrl>
#include <QtTest>

#include <filesystem>

using namespace hairdig;
using namespace guitest;

namespace {

ExampleSceneOptions smallExample() {
  ExampleSceneOptions e;
  e.preset = "wavy";
  e.strands = 400;
  e.seed = 3;
  e.cameras = 8;
  return e;
}

// The capture tests' scene: the small example scanned at 2.5 mm spacing (about a third of the
// points), so a capture stays a few seconds.
ExampleSceneOptions smallCaptureExample() {
  ExampleSceneOptions e = smallExample();
  e.spacingMm = 2.5f;
  return e;
}

bool propertiesContain(QTreeWidget* t, const QString& key, const QString& valuePart) {
  for (int i = 0; i < t->topLevelItemCount(); ++i)
    if (t->topLevelItem(i)->text(0) == key && t->topLevelItem(i)->text(1).contains(valuePart)) return true;
  return false;
}

// The widget position (logical pixels) of a world point in the viewport.
QPointF project(Viewport3D* vp, const Eigen::Vector3f& p) {
  const Eigen::Vector4d c = vp->worldToClip() * Eigen::Vector4d(p.x(), p.y(), p.z(), 1.0);
  return {(c.x() / c.w() + 1.0) * 0.5 * vp->width(), (1.0 - c.y() / c.w()) * 0.5 * vp->height()};
}

}  // namespace

class WorkflowTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void undoAdapterMirrorsTheModelStack();
  void exampleWorkflowEndToEnd();
  void cancelLeavesTheDocumentUnchanged();
  void importExportAndDrop();
  void crashRecoveryOffersTheAutosave();
  void votePlotSelectsModes();
  void votePlotLabelsDoNotOverlap();
  void captureRunUndoRedo();
  void headPanelShowsTheFitQuality();
  void captureEqualsTheCommandLine();

 private:
  QTemporaryDir tmp_;
};

void WorkflowTest::initTestCase() { QVERIFY(tmp_.isValid()); }

void WorkflowTest::undoAdapterMirrorsTheModelStack() {
  Document doc;
  UndoStack model(doc);
  UndoAdapter a(model);
  Layer l;
  l.name = "cloud";
  l.data = std::make_shared<const PointCloud>();
  const LayerId id = doc.insertLayer(l);
  for (int i = 1; i <= 5; ++i) {   // a slider drag: five display edits merge into one step
    LayerDisplay d = doc.find(id)->display;
    d.opacity = 1.f - 0.1f * float(i);
    a.push(std::make_unique<SetLayerDisplayCommand>(id, d));
  }
  QCOMPARE(a.qtStack()->count(), 1);
  QCOMPARE(int(model.count()), 1);
  QCOMPARE(doc.find(id)->display.opacity, 0.5f);
  a.qtStack()->undo();
  QCOMPARE(doc.find(id)->display.opacity, 1.f);
  QCOMPARE(int(model.index()), 0);
  a.qtStack()->redo();
  QCOMPARE(doc.find(id)->display.opacity, 0.5f);
  // The clean state stops merging, in both stacks alike.
  a.setClean();
  LayerDisplay d = doc.find(id)->display;
  d.visible = false;
  a.push(std::make_unique<SetLayerDisplayCommand>(id, d));
  QCOMPARE(a.qtStack()->count(), 2);
  QCOMPARE(int(model.count()), 2);
  a.qtStack()->setIndex(0);   // what clicking the first row of QUndoView does
  QCOMPARE(int(model.index()), 0);
  QVERIFY(doc.find(id)->display.visible);
  QCOMPARE(doc.find(id)->display.opacity, 1.f);
}

void WorkflowTest::exampleWorkflowEndToEnd() {
  const QString dir = tmp_.path() + "/workflow";
  QDir().mkpath(dir);
  MainWindow w(quietWindowOptions(tmp_.path() + "/recovery-a"));
  w.resize(1440, 900);
  w.show();
  QVERIFY(QTest::qWaitForWindowExposed(&w));

  // Capture needs a scan first (or the pipeline in the build); the tooltip says why.
  QVERIFY(!w.captureAction()->isEnabled());
  QVERIFY2(w.captureAction()->toolTip().contains("needs a point-cloud scan"), qPrintable(w.captureAction()->toolTip()));
  // Fit head has neither a head nor a scan: its tooltip names what is missing, and where to get it.
  QVERIFY(!w.fitHeadAction()->isEnabled());
  QVERIFY2(w.fitHeadAction()->toolTip().contains("needs a head and a point-cloud scan"), qPrintable(w.fitHeadAction()->toolTip()));

  // New from example: head, hidden ground truth, scan; two pipeline steps.
  const ExampleSceneOptions ex = smallExample();
  QVERIFY(w.newFromExample(ex));
  QVERIFY(w.isBusy());
  QVERIFY(w.statusMessage().startsWith("generating example"));
  QVERIFY(waitForJob(w));
  Document& doc = w.document();
  QCOMPARE(int(doc.layers().size()), 3);
  const Layer* head = doc.firstOfKind(LayerKind::Head);
  const Layer* truth = doc.firstOfKind(LayerKind::Hairstyle);
  const Layer* scan = doc.firstOfKind(LayerKind::PointCloud);
  QVERIFY(head && truth && scan);
  QCOMPARE(truth->get<Hairstyle>()->strandCount(), std::size_t(ex.strands));
  QVERIFY(!truth->display.visible);
  QVERIFY(scan->get<PointCloud>()->size() > 1000);
  QCOMPARE(int(doc.pipeline().size()), 2);
  QCOMPARE(w.layersPanel()->tree()->topLevelItemCount(), 3);
  // The head has no colour modes: its Colour cell says how it is drawn, greyed, not its kind name.
  {
    QTreeWidget* tree = w.layersPanel()->tree();
    QTreeWidgetItem* headRow = tree->topLevelItem(w.document().indexOf(head->id));
    QVERIFY(tree->itemWidget(headRow, 1) == nullptr);
    QCOMPARE(headRow->text(1), QString("shaded"));
    QCOMPARE(headRow->foreground(1).color(), tree->palette().color(QPalette::Disabled, QPalette::Text));
    QVERIFY(!headRow->toolTip(1).isEmpty());
    QVERIFY(qobject_cast<QComboBox*>(tree->itemWidget(tree->topLevelItem(w.document().indexOf(scan->id)), 1)));
  }
  QCOMPARE(w.captureAction()->isEnabled(), captureAvailable());

  // Screenshot of the scan, front view, against the baseline (a fixed viewport size, so the
  // baseline does not depend on the dock layout).
  w.viewport()->setFixedSize(720, 600);
  w.viewport()->setViewPreset(ViewPreset::Front);
  {
    const QImage img = grabViewport(w);
    img.save(outputPath("gui_example_scan_front.png"));
    const ImageCompare c = compareWithBaseline(img, "example_scan_front");
    QVERIFY2(c.ok, qPrintable(c.message));
  }
  {
    const QImage shot = grabWindow(w);
    QVERIFY2(!shot.isNull(), "the 3-D view leaves part of the central area empty");
    shot.save(outputPath("gui_example_window.png"));
  }
  w.viewport()->setMinimumSize(160, 120);
  w.viewport()->setMaximumSize(QWIDGETSIZE_MAX, QWIDGETSIZE_MAX);

  // Picking a scan point shows its properties and highlights it.
  {
    const PointCloud& cloud = *scan->get<PointCloud>();
    // A hair point facing the camera: the one with the largest z among label-0 points near x = 0.
    std::size_t best = 0;
    float bestZ = -1e9f;
    for (std::size_t i = 0; i < cloud.size(); ++i)
      if (cloud.labels[i] == 0 && std::abs(cloud.positions[i].x()) < 30 && cloud.positions[i].z() > bestZ)
        bestZ = cloud.positions[i].z(), best = i;
    const QPointF at = project(w.viewport(), cloud.positions[best]);
    QVERIFY(w.pickAt(at));
    QVERIFY(propertiesContain(w.propertiesTree(), "layer", QString::fromStdString(scan->name)));
    QVERIFY(propertiesContain(w.propertiesTree(), "label", "hair"));
  }
  // Picking the ground truth strand through the viewport click (show it first, undoably).
  {
    LayersPanel* lp = w.layersPanel();
    QTreeWidgetItem* truthRow = lp->tree()->topLevelItem(doc.indexOf(truth->id));
    truthRow->setCheckState(0, Qt::Checked);
    QVERIFY(doc.find(truth->id)->display.visible);
    QCOMPARE(w.undoAdapter()->qtStack()->count(), 1);
    lp->tree()->topLevelItem(doc.indexOf(scan->id))->setCheckState(0, Qt::Unchecked);   // scan out of the way
    QCOMPARE(w.undoAdapter()->qtStack()->count(), 2);
    const Hairstyle& hs = *doc.find(truth->id)->get<Hairstyle>();
    const std::size_t s = 17;
    const Eigen::Vector3f tip = hs.points()[hs.strandEnd(s) - 1];
    const QPointF at = project(w.viewport(), tip);
    QTest::mouseClick(w.viewport(), Qt::LeftButton, Qt::NoModifier, at.toPoint());
    QVERIFY(propertiesContain(w.propertiesTree(), "strand", ""));
    QVERIFY(propertiesContain(w.propertiesTree(), "length", "mm"));
    w.undoAdapter()->qtStack()->undo();
    w.undoAdapter()->qtStack()->undo();
    QVERIFY(doc.find(scan->id)->display.visible);
    QVERIFY(!doc.find(truth->id)->display.visible);
    QVERIFY(w.statusMessage().length() > 0);
  }

  // Head nudges: three spin-box steps merge into one undo step; undo restores the identity.
  {
    HeadPanel* hp = w.headPanel();
    const int before = w.undoAdapter()->qtStack()->index();   // the redo tail is dropped by the push
    hp->spinBox(1)->setValue(5.0);
    hp->spinBox(1)->setValue(10.0);
    hp->spinBox(3)->setValue(15.0);
    QCOMPARE(w.undoAdapter()->qtStack()->count(), before + 1);
    auto moved = doc.firstOfKind(LayerKind::Head)->get<HeadModel>();
    QVERIFY(std::abs(moved->transform.translation.y() - 10.f) < 1e-4f);
    const Eigen::Vector3f ypr = yawPitchRollFromRotation(moved->transform.rotation);
    QVERIFY(std::abs(ypr.x() - 15.f) < 1e-3f);
    // The head actor follows the model (vertices moved up by 10 mm).
    w.undoAdapter()->qtStack()->undo();
    QVERIFY(doc.firstOfKind(LayerKind::Head)->get<HeadModel>()->transform.isIdentity());
    QCOMPARE(hp->spinBox(1)->value(), 0.0);
    w.undoAdapter()->qtStack()->redo();
    QVERIFY(std::abs(doc.firstOfKind(LayerKind::Head)->get<HeadModel>()->transform.translation.y() - 10.f) < 1e-4f);
    QCOMPARE(hp->spinBox(1)->value(), 10.0);
    // The Edit menu's actions carry Ctrl+Z / Ctrl+Shift+Z and drive the same history.
    QAction* undoAct = nullptr;
    QAction* redoAct = nullptr;
    for (QAction* a : w.findChildren<QAction*>()) {
      if (a->shortcut() == QKeySequence(Qt::CTRL | Qt::Key_Z)) undoAct = a;
      if (a->shortcut() == QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z)) redoAct = a;
    }
    QVERIFY(undoAct && redoAct);
    QVERIFY(undoAct->text().contains("Nudge head"));
    undoAct->trigger();
    QVERIFY(doc.firstOfKind(LayerKind::Head)->get<HeadModel>()->transform.isIdentity());
    redoAct->trigger();
    QVERIFY(!doc.firstOfKind(LayerKind::Head)->get<HeadModel>()->transform.isIdentity());
  }

  // Colour mode through the layers panel.
  {
    auto* combo = w.layersPanel()->findChild<QComboBox*>(QString("colourMode-%1").arg(scan->id));
    QVERIFY(combo);
    combo->setCurrentIndex(combo->findData("scalar"));
    QCOMPARE(doc.find(scan->id)->display.colorMode, std::string("scalar"));
    w.undoAdapter()->qtStack()->undo();
    QCOMPARE(doc.find(scan->id)->display.colorMode, std::string("orientation"));
    QCOMPARE(combo->currentData().toString(), QString("orientation"));
  }

  // Save, then reload into a fresh window: same layers, data, display and pipeline.
  const QString project = dir + "/example.hairdig";
  QVERIFY(w.saveProjectTo(project));
  QVERIFY(waitForJob(w));
  QVERIFY(QFileInfo::exists(project));
  QVERIFY(QFileInfo(project + ".d").isDir());
  QVERIFY(w.undoAdapter()->isClean());
  QVERIFY(!w.windowTitle().contains('*'));
  {
    MainWindow r(quietWindowOptions(tmp_.path() + "/recovery-b"));
    QVERIFY(r.openProject(project));
    QVERIFY(waitForJob(r));
    QCOMPARE(r.document().layers().size(), doc.layers().size());
    for (std::size_t i = 0; i < doc.layers().size(); ++i) {
      const Layer& a = doc.layers()[i];
      const Layer& b = r.document().layers()[i];
      QCOMPARE(b.name, a.name);
      QCOMPARE(b.kind(), a.kind());
      QCOMPARE(b.display.visible, a.display.visible);
    }
    QCOMPARE(r.document().firstOfKind(LayerKind::Hairstyle)->get<Hairstyle>()->points(),
             doc.firstOfKind(LayerKind::Hairstyle)->get<Hairstyle>()->points());
    QCOMPARE(r.document().firstOfKind(LayerKind::PointCloud)->get<PointCloud>()->positions,
             doc.firstOfKind(LayerKind::PointCloud)->get<PointCloud>()->positions);
    QCOMPARE(r.document().firstOfKind(LayerKind::Head)->get<HeadModel>()->transform.translation,
             doc.firstOfKind(LayerKind::Head)->get<HeadModel>()->transform.translation);
    QCOMPARE(int(r.document().pipeline().size()), 2);
    QCOMPARE(r.projectPath(), project);
  }

  // Save pipeline, run it headless: the script reproduces the example's ground truth exactly.
  const QString pipeline = dir + "/pipeline.json";
  QVERIFY(w.savePipelineTo(pipeline));
  QCOMPARE(int(readPipelineJson(pipeline.toStdString()).size()), 2);
  {
    QProcess p;
    p.start(HAIRDIG_BINARY, {"run", pipeline});
    QVERIFY(p.waitForFinished(60000));
    QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());
    const Hairstyle headless = loadHairstyle((dir + "/" + kExampleTruthFile).toStdString());
    QCOMPARE(headless.points(), doc.firstOfKind(LayerKind::Hairstyle)->get<Hairstyle>()->points());
    QVERIFY(QFileInfo::exists(dir + "/" + kExampleScanFile));
    const PointCloud cloud = importFile((dir + "/" + kExampleScanFile).toStdString()).layer.get<PointCloud>()
                                 ? *importFile((dir + "/" + kExampleScanFile).toStdString()).layer.get<PointCloud>()
                                 : PointCloud{};
    QCOMPARE(cloud.positions, doc.firstOfKind(LayerKind::PointCloud)->get<PointCloud>()->positions);
  }
}

void WorkflowTest::cancelLeavesTheDocumentUnchanged() {
  MainWindow w(quietWindowOptions(tmp_.path() + "/recovery-c"));
  w.show();
  ExampleSceneOptions small = smallExample();
  small.strands = 100;
  QVERIFY(w.newFromExample(small));
  QVERIFY(waitForJob(w));
  std::vector<LayerData> before;
  for (const Layer& l : w.document().layers()) before.push_back(l.data);
  const int undoCount = w.undoAdapter()->qtStack()->count();

  ExampleSceneOptions big = smallExample();
  big.strands = 60000;
  QVERIFY(w.newFromExample(big));
  QVERIFY(!w.newFromExample(big));   // one job at a time
  auto* cancel = w.findChild<QToolButton*>("cancelButton");
  QVERIFY(cancel && cancel->isVisible());
  QTest::qWait(150);
  QSignalSpy done(&w, &MainWindow::jobFinished);
  QTest::mouseClick(cancel, Qt::LeftButton);
  QVERIFY(done.wait(30000));
  QCOMPARE(done.first().at(0).toBool(), false);
  QCOMPARE(done.first().at(1).toString(), QString("cancelled"));
  QVERIFY(w.statusMessage().contains("cancelled"));
  QCOMPARE(w.document().layers().size(), before.size());
  for (std::size_t i = 0; i < before.size(); ++i) QVERIFY(w.document().layers()[i].data == before[i]);
  QCOMPARE(w.undoAdapter()->qtStack()->count(), undoCount);
  QVERIFY(!cancel->isVisible());
}

void WorkflowTest::importExportAndDrop() {
  const QString dir = tmp_.path() + "/io";
  QDir().mkpath(dir);
  MainWindow w(quietWindowOptions(tmp_.path() + "/recovery-d"));
  w.show();
  ExampleSceneOptions small = smallExample();
  small.strands = 120;
  QVERIFY(w.newFromExample(small));
  QVERIFY(waitForJob(w));
  Document& doc = w.document();
  const Layer* truth = doc.firstOfKind(LayerKind::Hairstyle);
  const Layer* scan = doc.firstOfKind(LayerKind::PointCloud);
  const Layer* head = doc.firstOfKind(LayerKind::Head);
  const Hairstyle& hs = *truth->get<Hairstyle>();
  QStringList written;
  for (const char* ext : {".hair", ".data", ".obj", ".usda"}) {
    const QString p = dir + "/strands" + ext;
    QVERIFY(w.exportLayerTo(truth->id, p));
    QVERIFY(waitForJob(w));
    QVERIFY(QFileInfo::exists(p));
    if (std::string(ext) != ".usda") written << p;
  }
  QVERIFY(w.exportLayerTo(scan->id, dir + "/scan.ply"));
  QVERIFY(waitForJob(w));
  QVERIFY(w.exportLayerTo(head->id, dir + "/head.obj"));
  QVERIFY(waitForJob(w));
  QVERIFY(QFileInfo::exists(dir + "/head.obj.scalp.txt"));
  // Export to a format the kind cannot take fails with a message and writes nothing.
  QVERIFY(w.exportLayerTo(scan->id, dir + "/scan.hair"));
  QVERIFY(!waitForJob(w));
  QVERIFY(w.statusMessage().contains("cannot be written"));
  QVERIFY(!QFileInfo::exists(dir + "/scan.hair"));

  // Import all of them in one undo step; .obj without faces is polylines, with faces a mesh.
  const std::size_t layersBefore = doc.layers().size();
  QVERIFY(w.importFiles(written + QStringList{dir + "/scan.ply", dir + "/head.obj"}));
  QVERIFY(waitForJob(w));
  QCOMPARE(doc.layers().size(), layersBefore + 5);
  int strands = 0, clouds = 0, meshes = 0;
  for (std::size_t i = layersBefore; i < doc.layers().size(); ++i) {
    const Layer& l = doc.layers()[i];
    if (auto h = l.get<Hairstyle>()) {
      ++strands;
      QCOMPARE(h->strandCount(), hs.strandCount());
      for (std::size_t p = 0; p < hs.pointCount(); p += 97)
        QVERIFY((h->points()[p] - hs.points()[p]).norm() < 1e-3f);   // .data is metres in float
    }
    clouds += l.kind() == LayerKind::PointCloud;
    meshes += l.kind() == LayerKind::Mesh;
  }
  QCOMPARE(strands, 3);
  QCOMPARE(clouds, 1);
  QCOMPARE(meshes, 1);
  w.undoAdapter()->qtStack()->undo();
  QCOMPARE(doc.layers().size(), layersBefore);

  // A peer's strand .ply (per-vertex strand index) imports as strands, not as a point cloud.
  QFile peer(dir + "/peer.ply");
  QVERIFY(peer.open(QIODevice::WriteOnly));
  peer.write("ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\nproperty float y\nproperty float z\n"
             "property int strand_id\nend_header\n0 0 0 4\n9 0 0 1\n0 -50 0 4\n9 -40 0 1\n0 -90 0 4\n");
  peer.close();
  QVERIFY(w.importFiles({dir + "/peer.ply"}));
  QVERIFY(waitForJob(w));
  QCOMPARE(doc.layers().size(), layersBefore + 1);
  const auto peerStrands = doc.layers().back().get<Hairstyle>();
  QVERIFY(peerStrands);
  QCOMPARE(peerStrands->strandCount(), std::size_t(2));
  QCOMPARE(peerStrands->strandSize(1), std::size_t(3));
  w.undoAdapter()->qtStack()->undo();
  QCOMPARE(doc.layers().size(), layersBefore);

  // A bad file: the job fails with the reader's message; nothing is added.
  QFile bad(dir + "/broken.hair");
  QVERIFY(bad.open(QIODevice::WriteOnly));
  bad.write("HAIR\x01\x00", 6);
  bad.close();
  QVERIFY(w.importFiles({dir + "/broken.hair"}));
  QVERIFY(!waitForJob(w));
  QVERIFY(w.statusMessage().contains("broken.hair"));
  QCOMPARE(doc.layers().size(), layersBefore);

  // Drag and drop of a file imports it.
  QMimeData mime;
  mime.setUrls({QUrl::fromLocalFile(dir + "/strands.hair")});
  QDragEnterEvent enter(QPoint(10, 10), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(&w, &enter);
  QVERIFY(enter.isAccepted());
  QDropEvent drop(QPointF(10, 10), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(&w, &drop);
  QVERIFY(waitForJob(w));
  QCOMPARE(doc.layers().size(), layersBefore + 1);
  QCOMPARE(doc.layers().back().name, std::string("strands.hair"));
}

void WorkflowTest::crashRecoveryOffersTheAutosave() {
  const QString recovery = tmp_.path() + "/recovery-e";
  QString stale;
  {
    MainWindowOptions o = quietWindowOptions(recovery);
    o.autosave.editsPerSave = 2;
    MainWindow w(o);
    ExampleSceneOptions small = smallExample();
    small.strands = 80;
    QVERIFY(w.newFromExample(small));
    QVERIFY(waitForJob(w));
    const Layer* scan = w.document().firstOfKind(LayerKind::PointCloud);
    w.layersPanel()->tree()->topLevelItem(w.document().indexOf(scan->id))->setCheckState(0, Qt::Unchecked);
    QCOMPARE(w.autosaver()->savesDone(), 0);
    w.headPanel()->spinBox(0)->setValue(3.0);   // the second edit triggers an autosave
    w.autosaver()->waitForWrite();
    QTRY_COMPARE(w.autosaver()->savesDone(), 1);
    QVERIFY(QFileInfo::exists(w.autosaver()->recoveryPath()));
    // Simulate a crash: the file stays behind under a process id that no longer runs.
    stale = recovery + "/autosave-999999.hairdig";
    QVERIFY(QFile::rename(w.autosaver()->recoveryPath(), stale));
    QVERIFY(QDir().rename(w.autosaver()->recoveryPath() + ".d", stale + ".d"));
  }
  QCOMPARE(Autosaver::staleRecoveryFiles(recovery), QStringList{stale});
  QString asked;
  MainWindowOptions o = quietWindowOptions(recovery);
  o.askRestore = [&asked](const QString& path) {
    asked = path;
    return true;
  };
  MainWindow r(o);
  QCOMPARE(asked, stale);
  QCOMPARE(int(r.document().layers().size()), 3);
  QVERIFY(!r.document().firstOfKind(LayerKind::PointCloud)->display.visible);
  QVERIFY(std::abs(r.document().firstOfKind(LayerKind::Head)->get<HeadModel>()->transform.translation.x() - 3.f) < 1e-5f);
  QVERIFY(r.windowTitle().contains('*'));   // restored work is unsaved
  QVERIFY(Autosaver::staleRecoveryFiles(recovery).isEmpty());
  QVERIFY(!QFileInfo::exists(stale));
}

void WorkflowTest::votePlotSelectsModes() {
  VotePlot plot;
  plot.resize(360, 280);
  VotePlotData d;
  d.title = "example 1";
  for (int i = 0; i < 60; ++i) {
    const int m = i % 3;
    d.votes.emplace_back(float(m * 10) + 0.3f * float(i % 7), float(m * 5) - 0.2f * float(i % 5));
    d.voteMode.push_back(m);
  }
  d.modes = {{1, 0}, {11, 5}, {21, 10}};
  d.modeSupport = {20, 20, 20};
  plot.setData(d);
  plot.show();
  QVERIFY(QTest::qWaitForWindowExposed(&plot));
  QSignalSpy clicked(&plot, &VotePlot::modeClicked);
  QTest::mouseClick(&plot, Qt::LeftButton, Qt::NoModifier, plot.modePosition(2).toPoint());
  QCOMPARE(clicked.count(), 1);
  QCOMPARE(clicked.first().at(0).toInt(), 2);
  QCOMPARE(plot.selectedMode(), 2);
  // Far from every mode: no selection change.
  QTest::mouseClick(&plot, Qt::LeftButton, Qt::NoModifier, QPoint(2, 2));
  QCOMPARE(clicked.count(), 1);
  plot.grab().save(outputPath("gui_vote_plot.png"));
}

void WorkflowTest::votePlotLabelsDoNotOverlap() {
  // 60 modes in two tight clusters (what a real capture shows): the numbers must not overlap, the
  // strongest and the selected mode are numbered, weak modes in the crowd are left unnumbered.
  VotePlot plot;
  plot.resize(290, 200);
  VotePlotData d;
  d.title = "crowded";
  for (int m = 0; m < 60; ++m) {
    const float cx = m % 2 ? 10.f : 0.f;
    d.modes.emplace_back(cx + 0.4f * float(m % 7), 0.3f * float(m % 5));
    d.modeSupport.push_back(float(100 - m));
  }
  d.votes = d.modes;
  d.voteMode.resize(d.modes.size());
  for (std::size_t m = 0; m < d.modes.size(); ++m) d.voteMode[m] = int(m);
  plot.setData(d);
  plot.setSelectedMode(41);
  plot.show();
  QVERIFY(QTest::qWaitForWindowExposed(&plot));
  const auto labels = plot.modeLabels();
  QVERIFY(labels.size() >= 3);
  QVERIFY(labels.size() <= VotePlot::kLabelledModes + 1);
  bool strongest = false, selected = false;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    strongest = strongest || labels[i].mode == 0;
    selected = selected || labels[i].mode == 41;
    QVERIFY(QRectF(plot.rect()).contains(labels[i].rect));
    QVERIFY(labels[i].rect.top() > 20);   // clear of the title
    for (std::size_t j = 0; j < i; ++j)
      QVERIFY2(!labels[i].rect.intersects(labels[j].rect),
               qPrintable(QString("labels %1 and %2 overlap").arg(labels[i].mode + 1).arg(labels[j].mode + 1)));
  }
  QVERIFY(strongest);
  QVERIFY(selected);
  plot.grab().save(outputPath("gui_vote_plot_crowded.png"));
}

void WorkflowTest::captureRunUndoRedo() {
  if (!captureAvailable()) QSKIP("the capture pipeline is not in this build yet");
  MainWindow w(quietWindowOptions(tmp_.path() + "/recovery-f"));
  w.resize(1440, 900);
  w.show();
  QVERIFY(QTest::qWaitForWindowExposed(&w));
  QVERIFY(w.newFromExample(smallCaptureExample()));
  QVERIFY(waitForJob(w));
  const std::size_t before = w.document().layers().size();
  QVERIFY(w.captureAction()->isEnabled());
  CaptureRunArgs small;
  small.strands = 3000;
  QVERIFY(w.runCapture(small));
  QVERIFY(waitForJob(w, 120000));
  QVERIFY(w.document().layers().size() > before);
  QCOMPARE(int(w.document().pipeline().size()), 3);
  QCOMPARE(w.document().pipeline().back().command, std::string("capture"));
  CapturePanel* cp = w.capturePanel();
  QVERIFY(!cp->inspection().empty());
  // The panel's result is a form of one row per stage; the last row is the captured strand count.
  {
    const QString summary = cp->findChild<QLabel*>("captureSummary")->text();
    const Layer* captured = w.document().findByName("captured strands");
    QVERIFY(captured);
    for (const char* row : {"Cover strands", "Votes", "Clusters", "Strands"}) QVERIFY2(summary.contains(row), row);
    QVERIFY2(summary.contains(QLocale().toString(qulonglong(captured->get<Hairstyle>()->strandCount()))), qPrintable(summary));
  }
  const ExampleVotes& first = cp->inspection().front();
  QVERIFY(!first.plot.votes.empty());
  if (!first.plot.modes.empty()) {
    QTest::mouseClick(cp->plot(), Qt::LeftButton, Qt::NoModifier, cp->plot()->modePosition(0).toPoint());
    QCOMPARE(cp->plot()->selectedMode(), 0);
    const std::size_t covers = first.modeCoverStrands.empty() ? 0 : first.modeCoverStrands[0].strandCount();
    QVERIFY2(w.statusMessage().contains(QString("mode 1: %1 cover strand%2 (").arg(covers).arg(covers == 1 ? "" : "s")),
             qPrintable(w.statusMessage()));
    // The example chooser leads with votes and modes (the database name may be cut off; the tooltip has it all).
    auto* chooser = cp->findChild<QComboBox*>("exampleChooser");
    QVERIFY(chooser && chooser->isEnabled());
    const QString shown = chooser->currentText();
    QVERIFY2(shown.indexOf(" votes, ") > 0 && shown.indexOf(" votes, ") < shown.indexOf('('), qPrintable(shown));
    QCOMPARE(chooser->itemData(0, Qt::ToolTipRole).toString(), first.name);
  }
  // Every layer name and colour mode fits its column in the default layout (no "clusters (transformed exa…").
  {
    QTreeWidget* tree = w.layersPanel()->tree();
    const QFontMetrics fm(tree->font());
    for (int i = 0; i < tree->topLevelItemCount(); ++i) {
      QTreeWidgetItem* item = tree->topLevelItem(i);
      const int room = tree->visualItemRect(item).width() > 0 ? tree->columnWidth(0) - 28 : 0;   // minus the check box
      QVERIFY2(fm.horizontalAdvance(item->text(0)) <= room, qPrintable(item->text(0) + " is cut off"));
      if (auto* combo = qobject_cast<QComboBox*>(tree->itemWidget(item, 1)))
        for (int k = 0; k < combo->count(); ++k)
          QVERIFY2(fm.horizontalAdvance(combo->itemText(k)) + 28 <= tree->columnWidth(1),
                   qPrintable(combo->itemText(k) + " is cut off"));
    }
  }
  const QImage img = grabViewport(w);
  img.save(outputPath("gui_capture_result.png"));
  QVERIFY(viewportFillsCentralArea(w));
  // Beside the Capture panel the Head panel has its natural height in a 900 px window (no scroll bar).
  {
    QCOMPARE(w.height(), 900);
    auto* headScroll = qobject_cast<QAbstractScrollArea*>(w.findChild<QDockWidget*>("headDock")->widget());
    QVERIFY(headScroll);
    QVERIFY2(!headScroll->verticalScrollBar()->isVisible(), qPrintable(w.headPanel()->fitQualityLabel()->text()));
  }
  w.grab().save(outputPath("gui_capture_window.png"));
  w.undoAdapter()->qtStack()->undo();
  QCOMPARE(w.document().layers().size(), before);
  QCOMPARE(int(w.document().pipeline().size()), 2);
  w.undoAdapter()->qtStack()->redo();
  QVERIFY(w.document().layers().size() > before);
  QCOMPARE(int(w.document().pipeline().size()), 3);
}

// Run capture from the GUI (one database, a moved head, a small strand count) -> Save pipeline ->
// `hairdig run`: the script's capture.hair holds the GUI's captured strands bit for bit, and the
// step was built from the command's own options (head placement included).
void WorkflowTest::captureEqualsTheCommandLine() {
  MainWindow w(quietWindowOptions(tmp_.path() + "/recovery-g"));
  w.show();
  QVERIFY(QTest::qWaitForWindowExposed(&w));
  QVERIFY(w.newFromExample(smallCaptureExample()));
  QVERIFY(waitForJob(w));
  // One database ticked (index 7, c0.03_k1.5); the head nudged 2 mm up: the fit starts from there.
  QListWidget* list = w.capturePanel()->databaseList();
  for (int i = 0; i < list->count(); ++i) list->item(i)->setCheckState(i == 7 ? Qt::Checked : Qt::Unchecked);
  QCOMPARE(w.capturePanel()->selectedDatabases(), std::vector<int>{7});
  w.headPanel()->spinBox(1)->setValue(2.0);
  QVERIFY(!w.document().firstOfKind(LayerKind::Head)->get<HeadModel>()->transform.isIdentity());
  CaptureRunArgs args;
  args.strands = 1500;
  args.seed = 5;
  QElapsedTimer timer;
  timer.start();
  QVERIFY(w.runCapture(args));
  QVERIFY(waitForJob(w, 120000));
  qInfo("GUI capture took %.1f s", timer.elapsed() / 1000.0);
  const Layer* captured = w.document().findByName("captured strands");
  QVERIFY(captured);
  const Hairstyle gui = *captured->get<Hairstyle>();
  QVERIFY(gui.strandCount() > 100);
  const PipelineStep& step = w.document().pipeline().back();
  QCOMPARE(step.command, std::string("capture"));
  auto argAfter = [&step](const std::string& flag) {
    const auto it = std::find(step.args.begin(), step.args.end(), flag);
    return it != step.args.end() && it + 1 != step.args.end() ? *(it + 1) : std::string();
  };
  QCOMPARE(argAfter("--db"), std::string("7"));
  QCOMPARE(argAfter("--seed"), std::string("5"));
  QCOMPARE(argAfter("--strands"), std::string("1500"));
  QVERIFY(!argAfter("--head-pose").empty());

  const QString dir = tmp_.path() + "/capture-replay";
  QDir().mkpath(dir);
  QVERIFY(w.savePipelineTo(dir + "/pipeline.json"));
  QProcess p;
  timer.restart();
  p.start(HAIRDIG_BINARY, {"run", dir + "/pipeline.json"});
  QVERIFY(p.waitForFinished(180000));
  QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());
  qInfo("hairdig run took %.1f s", timer.elapsed() / 1000.0);
  const Hairstyle headless = loadHairstyle((dir + "/capture.hair").toStdString());
  QCOMPARE(headless.offsets(), gui.offsets());
  QVERIFY2(headless.points() == gui.points(), "the GUI's captured strands differ from hairdig capture's");
}

int runWorkflowTest(int argc, char** argv) {
  WorkflowTest t;
  return QTest::qExec(&t, argc, argv);
}

// The Head panel shows a fit's quality; a doubtful one is a warning that opens the placement spin
// boxes, and moving the head afterwards marks the shown quality as the fit's.
void WorkflowTest::headPanelShowsTheFitQuality() {
  Document doc;
  doc.insertLayer(makeLayer("default head", defaultHead(), LayerRole::Input));
  HeadPanel panel(doc, [&doc](std::unique_ptr<Command> c) { c->redo(doc); });
  panel.setPlacementExpanded(false);
  QVERIFY(panel.fitQualityLabel()->isHidden());
  HeadFitQuality good;
  good.facePoints = 4000;
  good.inliers = 3700;
  good.inlierShare = 0.92f;
  good.rmsMm = 0.6f;
  good.minScale = 0.6f;
  good.maxScale = 1.6f;
  panel.showFitQuality(good, SimilarityTransform{});
  // A good fit adds no line: its numbers are the summary line's tooltip.
  QVERIFY(panel.fitQualityLabel()->isHidden());
  QVERIFY2(panel.infoLabel()->toolTip().contains("inliers 92 % of 4000 face/neck points"), qPrintable(panel.infoLabel()->toolTip()));
  QVERIFY(panel.infoLabel()->toolTip().contains("bounds 0.60-1.60"));
  panel.setPlacementExpanded(true);
  QVERIFY(panel.fitQualityLabel()->isHidden());
  panel.setPlacementExpanded(false);
  HeadFitQuality bad = good;
  bad.inlierShare = 0.08f;
  bad.problems = {"only 8 % of the 9000 face/neck points lie within 3.0 mm of the head's skin"};
  QSignalSpy toggled(&panel, &HeadPanel::placementToggled);
  panel.showFitQuality(bad, SimilarityTransform{});
  QVERIFY(panel.fitQualityLabel()->text().contains("looks wrong"));
  QVERIFY(panel.fitQualityLabel()->text().contains("only 8 %"));
  QVERIFY(panel.fitQualityLabel()->text().contains("Fit: 8 % of 4000 face/neck points"));
  QVERIFY(!panel.fitQualityLabel()->isHidden());
  QVERIFY(panel.placementExpanded());
  QCOMPARE(toggled.count(), 1);
  QVERIFY(!panel.fitQualityLabel()->text().contains("placed by hand"));
  panel.spinBox(0)->setValue(12.0);
  QVERIFY(panel.fitQualityLabel()->text().contains("placed by hand"));
}

#include "WorkflowTest.moc"
