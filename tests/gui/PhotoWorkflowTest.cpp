// The photo workflow of the main window (gui/PhotoWorkspace), driven headlessly with synthetic
// mouse events: a synthetic photo, head alignment (automatic, then a handle drag), three guide
// strokes drawn with the pen (each retrieves an example and updates the combined hairstyle in the
// background, merged into the stroke's undo step), a ponytail curve, stroke edits, a lasso +
// brush hair mask and the cut; then every step is undone back to the start and the document is
// compared with it. Screenshots of the photo view and the viewport are compared with baselines.
// A small in-memory database (three presets + mirrors) keeps it fast; the default one is never built.
#include "TestPaths.h"
#include "GuiTestSupport.h"

#include "algorithms/singleview/HairMask.h"
#include "algorithms/singleview/HeadAlignment.h"
#include "algorithms/singleview/SingleViewPipeline.h"
#include "algorithms/scene/CaptureRig.h"
#include "algorithms/scene/DefaultHead.h"
#include "gui/AlignmentHandles.h"
#include "gui/MainWindow.h"
#include "gui/PhotoCanvas.h"
#include "gui/PhotoModeling.h"
#include "gui/PhotoWorkspace.h"
#include "gui/StrokePanel.h"
#include "gui/UndoAdapter.h"
#include "gui/Viewport3D.h"
#include "io/json/CameraJson.h"
#include "io/AtomicFile.h"
#include "io/StrandIO.h"
#include "io/json/StrokesJson.h"
#include "model/commands/AddLayerCommand.h"
#include "model/commands/SetLayerDataCommand.h"

#include <QAbstractScrollArea>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QListWidget>
#include <QProcess>
#include <QScrollBar>
#include <QSplitter>
#include <QUndoStack>
#include <QLabel>
#include <QtTest>

#include <cstring>

using namespace hairdig;
using namespace guitest;

namespace {

std::shared_ptr<const HairstyleDatabase> testDatabase() {
  static std::shared_ptr<const HairstyleDatabase> db = [] {
    QuickDatabaseOptions o;
    o.presets = {"straight-short", "straight-long", "wavy"};
    o.sourceStrands = 500;
    NullProgress np;
    QElapsedTimer t;
    t.start();
    auto d = std::make_shared<const HairstyleDatabase>(buildQuickDatabase(defaultHead(), o, np));
    qInfo("test database: %d examples in %.2f s", int(d->size()), t.elapsed() / 1000.0);
    return d;
  }();
  return db;
}

struct Snapshot {
  std::vector<std::tuple<LayerId, std::string, const void*, bool>> layers;
  std::vector<Stroke2D> strokes;
};

const void* dataPointer(const LayerData& d) {
  return std::visit([](const auto& p) -> const void* { return p.get(); }, d);
}

Snapshot snapshot(Document& doc) {
  Snapshot s;
  for (const Layer& l : doc.layers()) s.layers.emplace_back(l.id, l.name, dataPointer(l.data), l.display.visible);
  s.strokes = doc.strokes();
  return s;
}

bool sameStrokes(const std::vector<Stroke2D>& a, const std::vector<Stroke2D>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].kind != b[i].kind || a[i].points != b[i].points) return false;
  return true;
}

// Drags with the left button through image points (converted to canvas widget positions).
void dragOnCanvas(PhotoCanvas* c, const std::vector<QPointF>& imagePoints, Qt::KeyboardModifiers mods = {}) {
  auto w = [c](QPointF p) { return c->toWidget(p).toPoint(); };
  QTest::mousePress(c, Qt::LeftButton, mods, w(imagePoints.front()));
  for (std::size_t i = 1; i < imagePoints.size(); ++i) QTest::mouseMove(c, w(imagePoints[i]));
  QTest::mouseRelease(c, Qt::LeftButton, mods, w(imagePoints.back()));
}

std::vector<QPointF> toPoints(const Stroke2D& s) {
  std::vector<QPointF> p;
  for (const auto& q : s.points) p.emplace_back(q.x(), q.y());
  return p;
}

bool waitForModel(MainWindow& w, PhotoWorkspace* ws, int timeoutMs = 30000) {
  QElapsedTimer t;
  t.start();
  while ((ws->isModelPending() || w.isBusy()) && t.elapsed() < timeoutMs) QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
  QCoreApplication::processEvents();
  return !ws->isModelPending() && !w.isBusy();
}

double totalLength(const Hairstyle& h) {
  double l = 0;
  for (std::size_t s = 0; s < h.strandCount(); ++s) l += h.strandLength(s);
  return l;
}

// Shows the window at the size of the screenshots (the photo canvas and viewport baselines depend
// on it) and gives its photo workspace the small test database and a fast model (fewer strands
// and a coarser combination grid than the default).
PhotoWorkspace* preparePhotoWindow(MainWindow& w, std::size_t strands) {
  w.resize(1500, 990);
  w.show();
  if (!QTest::qWaitForWindowExposed(&w)) return nullptr;
  PhotoWorkspace* ws = w.photoWorkspace();
  ws->setDatabase(testDatabase(), "test database");
  SingleViewOptions o;
  o.strands = strands;
  o.combination.voxelMm = 12;   // recorded in a saved pipeline as --tune combination.voxelMm=12
  ws->setPipelineOptions(o);
  return ws;
}

}  // namespace

class PhotoWorkflowTest : public QObject {
  Q_OBJECT

 private slots:
  void workspaceBelongsToTheWindow() {
    QTemporaryDir recovery;
    MainWindow w(quietWindowOptions(recovery.path()));
    QVERIFY(w.photoWorkspace() != nullptr);
    QCOMPARE(&w.photoWorkspace()->window(), &w);
    // The photo view sits in the central splitter, hidden until there is a photo.
    QCOMPARE(w.centralSplitter()->indexOf(w.photoWorkspace()->view()), 0);
    QVERIFY(!w.photoWorkspace()->view()->isVisibleTo(&w));
  }

  void alignmentHandlesMoveRotateAndScaleTheProjectedHead() {
    const Camera cam = viewCamera("front", 600, 600);
    const Eigen::Vector3d pivot = headPivot(defaultHead());
    Eigen::Vector2d c0, c1, e0, e1;
    QVERIFY(cam.project(pivot, c0));
    const Eigen::Vector3d ear = pivot + Eigen::Vector3d(80, 0, 0);
    QVERIFY(cam.project(ear, e0));
    // Move: the pivot follows the mouse exactly.
    const Camera moved = dragAlignmentHandle(cam, pivot, HandleKind::Move, c0, c0 + Eigen::Vector2d(30, -12));
    QVERIFY(moved.project(pivot, c1));
    QVERIFY((c1 - (c0 + Eigen::Vector2d(30, -12))).norm() < 1e-6);
    // Rotate by 90 degrees about the pivot: the pivot stays, a point beside it turns a quarter.
    const Camera rolled = dragAlignmentHandle(cam, pivot, HandleKind::Rotate, c0 + Eigen::Vector2d(50, 0), c0 + Eigen::Vector2d(0, 50));
    QVERIFY(rolled.project(pivot, c1));
    QVERIFY((c1 - c0).norm() < 1e-6);
    QVERIFY(rolled.project(ear, e1));
    const Eigen::Vector2d a = e0 - c0, b = e1 - c0;
    QVERIFY(std::abs(a.dot(b)) < 0.02 * a.squaredNorm());
    QVERIFY(std::abs(a.norm() - b.norm()) < 0.02 * a.norm());
    // Scale x1.5 about the pivot.
    const Camera scaled = dragAlignmentHandle(cam, pivot, HandleKind::Scale, c0 + Eigen::Vector2d(40, 0), c0 + Eigen::Vector2d(60, 0));
    QVERIFY(scaled.project(pivot, c1));
    QVERIFY((c1 - c0).norm() < 1e-6);
    QVERIFY(scaled.project(ear, e1));
    QVERIFY(std::abs((e1 - c1).norm() / (e0 - c0).norm() - 1.5) < 0.05);
    // Handle hit-testing.
    const AlignmentHandleGeometry g = alignmentHandles(cam, pivot);
    QVERIFY(g.radius > 20);
    QCOMPARE(hitAlignmentHandle(g, g.center, 8), HandleKind::Move);
    QCOMPARE(hitAlignmentHandle(g, g.knob(), 8), HandleKind::Rotate);
    QCOMPARE(hitAlignmentHandle(g, g.scaleHandles()[2], 8), HandleKind::Scale);
    QCOMPARE(hitAlignmentHandle(g, g.center + Eigen::Vector2d(3 * g.radius, 0), 8), HandleKind::None);
  }

  void photoWithoutAFaceSaysSo() {
    QTemporaryDir recovery;
    MainWindow w(quietWindowOptions(recovery.path()));
    Layer l;
    l.name = "wall";
    Photo wall = Photo::blank(320, 240, 3, 128);
    wall.path = "wall.png";
    l.data = std::make_shared<const CameraPhoto>(std::move(wall));
    w.pushLayers({l}, "Import wall");
    QCoreApplication::processEvents();
    PhotoWorkspace* ws = w.photoWorkspace();
    QVERIFY(ws->photoLayer() != 0);
    QVERIFY(ws->alignAutomatically());
    QVERIFY(!waitForJob(w));
    QCoreApplication::processEvents();
    QVERIFY2(w.statusMessage().contains("No frontal face"), qPrintable(w.statusMessage()));
    QCOMPARE(ws->canvas()->tool(), PhotoCanvas::Tool::Align);
    QVERIFY(!ws->isAligned());
  }

  // Photo > Database > Open file: a database written by `hairdig database` is used as is; a
  // truncated one is refused with its file named and the current database kept.
  void openDatabaseFile() {
    QTemporaryDir recovery;
    MainWindow w(quietWindowOptions(recovery.path()));
    PhotoWorkspace* ws = w.photoWorkspace();
    const std::string good = (recovery.path() + "/mine.hdb").toStdString();
    writeHairstyleDatabase(good, *testDatabase());
    QVERIFY(ws->openDatabase(QString::fromStdString(good)));
    QVERIFY(waitForJob(w));
    QCoreApplication::processEvents();
    QVERIFY(ws->database());
    QCOMPARE(ws->database()->size(), testDatabase()->size());
    QVERIFY2(w.statusMessage().contains("mine.hdb"), qPrintable(w.statusMessage()));
    const auto opened = ws->database();

    std::string bytes = readWholeFile(good);
    const std::string bad = (recovery.path() + "/broken.hdb").toStdString();
    writeFileAtomically(bad, bytes.substr(0, bytes.size() / 2));
    QVERIFY(ws->openDatabase(QString::fromStdString(bad)));
    QVERIFY(!waitForJob(w));
    QCoreApplication::processEvents();
    QVERIFY2(w.statusMessage().contains("broken.hdb"), qPrintable(w.statusMessage()));
    QCOMPARE(ws->database(), opened);
  }

  // A real photograph (tests/data/photos: the NASA portrait of Eileen Collins, public domain):
  // imported as a file, aligned automatically from the detected face, six guide strokes drawn
  // on her hair with the pen; the result lies on her hair, and undo goes back to the import.
  void realPhotoAlignAndStrokes() {
    const QString photo = QString(HAIRDIG_TEST_DATA_DIR) + "/photos/astronaut.jpg";
    const std::string strokesFile = std::string(HAIRDIG_TEST_DATA_DIR) + "/photos/astronaut_strokes.json";
    QVERIFY2(QFileInfo::exists(photo), qPrintable(photo));
    QTemporaryDir recovery;
    MainWindow w(quietWindowOptions(recovery.path()));
    PhotoWorkspace* ws = preparePhotoWindow(w, 1500);
    QVERIFY(ws);
    QVERIFY(w.importFiles({photo}));
    QVERIFY(waitForJob(w));
    QCoreApplication::processEvents();
    QVERIFY(ws->photoLayer() != 0);
    QVERIFY(ws->view()->isVisible());
    // The Photo panel names the file (one row), its tooltip the whole path.
    {
      auto* info = w.findChild<QLabel*>("photoInfo");
      QVERIFY(info);
      QVERIFY2(info->text().endsWith("· astronaut.jpg") && !info->text().contains("/photos/"), qPrintable(info->text()));
      QVERIFY2(info->toolTip().endsWith("/photos/astronaut.jpg"), qPrintable(info->toolTip()));
    }
    QUndoStack* undo = w.undoAdapter()->qtStack();
    const Snapshot start = snapshot(w.document());
    const int startSteps = undo->count();

    // Automatic alignment: the standard head's eye midpoint lands between her eyes (measured by
    // hand on the 512 x 512 image: (202, 100) and (246, 103)), at the right size.
    QVERIFY(ws->alignAutomatically());
    QVERIFY(waitForJob(w));
    QCoreApplication::processEvents();
    QVERIFY(ws->isAligned());
    QCOMPARE(undo->count(), startSteps + 1);
    QVERIFY(!ws->canvas()->isFitted());   // zoomed onto the head for drawing
    QVERIFY(ws->canvas()->zoom() > 1.5 * double(ws->canvas()->width()) / ws->canvas()->photo().width());
    const double scale = ws->canvas()->photo().width() / 512.0;
    const HeadAlignmentOptions ao;
    Eigen::Vector2d mid, left, right;
    const Camera cam = ws->currentCamera();
    QVERIFY(cam.project(ao.eyeMidpointMm, mid));
    QVERIFY(cam.project(ao.eyeMidpointMm - Eigen::Vector3d(0.5 * ao.eyeDistanceMm, 0, 0), left));
    QVERIFY(cam.project(ao.eyeMidpointMm + Eigen::Vector3d(0.5 * ao.eyeDistanceMm, 0, 0), right));
    const Eigen::Vector2d measuredMid = Eigen::Vector2d(224, 101.5) * scale;
    QVERIFY2((mid - measuredMid).norm() < 8 * scale, qPrintable(QString("eye midpoint %1 px off").arg((mid - measuredMid).norm())));
    const double eyeDistance = (right - left).norm() / scale;
    QVERIFY2(eyeDistance > 36 && eyeDistance < 52, qPrintable(QString("projected eye distance %1 px (measured 44)").arg(eyeDistance)));

    // The strokes drawn with the pen, root to tip; each retrieves an example and updates the
    // combined hairstyle.
    ws->setTool(PhotoCanvas::Tool::GuidePen);
    const std::vector<Stroke2D> strokes = readStrokesJson(strokesFile);
    QVERIFY(strokes.size() >= 3);
    for (std::size_t k = 0; k < strokes.size(); ++k) {
      std::vector<QPointF> pts;
      for (const auto& q : strokes[k].points) pts.emplace_back(q.x() * scale, q.y() * scale);
      dragOnCanvas(ws->canvas(), pts);
      QVERIFY(waitForModel(w, ws));
    }
    QCOMPARE(undo->count(), startSteps + 1 + int(strokes.size()));
    const Layer* r = w.document().find(ws->resultLayer());
    QVERIFY(r && r->get<Hairstyle>());
    const Hairstyle& hair = *r->get<Hairstyle>();
    QVERIFY(hair.strandCount() > 300);
    // The combined hairstyle covers her head: most projected points lie in the box around her
    // hair and face (hand-measured: x 145-310, y 10-200 on the 512 image), and its top reaches
    // the top of her hair (y about 15).
    std::size_t inside = 0, projected = 0;
    double top = 1e9;
    for (const Vec3f& p : hair.points()) {
      Eigen::Vector2d q;
      if (!cam.project(p.cast<double>(), q)) continue;
      ++projected;
      q /= scale;
      top = std::min(top, q.y());
      inside += (q.x() > 145 && q.x() < 310 && q.y() > 10 && q.y() < 200) ? 1 : 0;
    }
    QVERIFY(projected > 0);
    const double insideFraction = double(inside) / double(projected);
    qInfo("real photo: %zu strands, %.1f %% of the points over her head, top at y = %.1f px", hair.strandCount(), 100 * insideFraction, top);
    QVERIFY2(insideFraction > 0.8, qPrintable(QString("%1 % of the points over her head").arg(100 * insideFraction)));
    QVERIFY2(std::abs(top - 15) < 15, qPrintable(QString("top of the hairstyle at y = %1 px").arg(top)));

    // Estimate mask: the automatic mask keeps her hair and leaves her face out (hand-picked pixels
    // of the 512 image: hair above the fringe and at both sides, skin of the forehead, between
    // the eyes, the cheeks, the chin).
    QVERIFY(ws->estimateMask());
    QVERIFY(waitForJob(w));
    QCoreApplication::processEvents();
    QCOMPARE(undo->count(), startSteps + 2 + int(strokes.size()));
    {
      const Layer* m = w.document().find(ws->maskLayer());
      QVERIFY(m && m->get<CameraPhoto>());
      const Photo& mask = m->get<CameraPhoto>()->photo();
      auto at = [&](int x, int y) { return int(mask.row(int(y * scale))[int(x * scale) * mask.channels]); };
      for (auto [x, y] : std::vector<std::pair<int, int>>{{225, 35}, {175, 70}, {290, 80}, {160, 100}})
        QVERIFY2(at(x, y) > 127, qPrintable(QString("hair pixel (%1, %2) left out of the mask").arg(x).arg(y)));
      for (auto [x, y] : std::vector<std::pair<int, int>>{{225, 88}, {224, 102}, {200, 135}, {250, 135}, {225, 170}})
        QVERIFY2(at(x, y) <= 127, qPrintable(QString("skin pixel (%1, %2) in the mask").arg(x).arg(y)));
      qInfo("estimated mask: %.1f %% of the photo", 100 * maskCoverage(mask));
    }
    // The cut hint follows: strokes and a mask exist, so it says how to cut, not to draw strokes.
    {
      auto* cutInfo = w.findChild<QLabel*>("cutInfo");
      QVERIFY(cutInfo);
      QVERIFY2(cutInfo->text().contains("Apply cut") && !cutInfo->text().contains("Draw strokes first"),
               qPrintable(cutInfo->text()));
    }

    ws->setTool(PhotoCanvas::Tool::Align);
    w.viewport()->setViewPreset(ViewPreset::Front);
    QCoreApplication::processEvents();
    const QImage canvasShot = ws->canvas()->grab().toImage().convertToFormat(QImage::Format_RGB32);
    canvasShot.save(outputPath("photo_real_canvas.png"));
    QVERIFY2(viewportFillsCentralArea(w), "the photo and 3-D views leave part of the central area empty");
    w.grab().save(outputPath("photo_real_window.png"));
    const ImageCompare c = compareWithBaseline(canvasShot, "photo_real_canvas");
    QVERIFY2(c.ok, qPrintable(c.message));

    while (undo->index() > startSteps) undo->undo();
    QCoreApplication::processEvents();
    const Snapshot end = snapshot(w.document());
    QVERIFY(end.layers == start.layers);
    QVERIFY(end.strokes.empty());
    QVERIFY(!ws->isAligned());
  }

  // One pipeline: the preview after the strokes and the mask is what `hairdig single-view` computes
  // in its first stages from the same photo, strokes, camera, mask and database (H_c and the
  // chosen examples), and Finish strands is what it writes at the end, bit for bit.
  void previewAndFinishEqualTheCommandLine() {
    QTemporaryDir recovery;
    MainWindow w(quietWindowOptions(recovery.path()));
    PhotoWorkspace* ws = preparePhotoWindow(w, 700);
    QVERIFY(ws);
    SyntheticPhotoOptions so;
    so.preset = "wavy";
    so.strands = 1500;
    so.size = 384;
    so.seed = 11;
    QVERIFY(ws->newSyntheticPhoto(so));
    QVERIFY(waitForJob(w));
    QCoreApplication::processEvents();
    const Camera truthCamera = viewCamera(so.view, so.size, so.size);
    {
      auto aligned = std::make_shared<CameraPhoto>(*w.document().find(ws->photoLayer())->get<CameraPhoto>());
      aligned->camera = truthCamera;
      w.pushCommand(std::make_unique<SetLayerDataCommand>(ws->photoLayer(), std::shared_ptr<const CameraPhoto>(aligned), "Align"));
    }
    ws->setTool(PhotoCanvas::Tool::GuidePen);
    const std::vector<Stroke2D> traced =
        traceStrokesFromTruth(*w.document().layers()[1].get<Hairstyle>(), truthCamera, 3, 2, &defaultHead());
    QCOMPARE(traced.size(), std::size_t(3));
    for (const Stroke2D& s : traced) {
      dragOnCanvas(ws->canvas(), toPoints(s));
      QVERIFY(waitForModel(w, ws));
    }
    ws->setTool(PhotoCanvas::Tool::CutLasso);
    dragOnCanvas(ws->canvas(), {QPointF(60, 15), QPointF(325, 15), QPointF(325, 300), QPointF(60, 300), QPointF(60, 17)});
    QVERIFY(waitForModel(w, ws));
    QVERIFY(ws->maskLayer() != 0);
    const StrokeModelResult* preview = ws->currentResult();
    QVERIFY(preview && preview->matches.size() == 3);
    const std::vector<RetrievalMatch> previewMatches = preview->matches;
    const Hairstyle previewHair = *w.document().find(ws->resultLayer())->get<Hairstyle>();

    QVERIFY(ws->finishStrands());
    QVERIFY(waitForJob(w, 300000));
    QCoreApplication::processEvents();
    const Hairstyle finished = *w.document().find(ws->finalLayer())->get<Hairstyle>();
    QTemporaryDir dir;
    const QString script = dir.filePath("pipeline.json");
    QVERIFY(w.savePipelineTo(script));
    QProcess p;
    p.start(HAIRDIG_BINARY, {"run", script});
    QVERIFY(p.waitForFinished(300000));
    QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());
    const Hairstyle combined = loadHairstyle(dir.filePath("single-view/combined.hair").toStdString());
    QCOMPARE(combined.offsets(), previewHair.offsets());
    QVERIFY2(combined.points() == previewHair.points(), "the preview's H_c differs from the command line's");
    const Hairstyle strands = loadHairstyle(dir.filePath("single-view/strands.hair").toStdString());
    QCOMPARE(strands.offsets(), finished.offsets());
    QVERIFY2(strands.points() == finished.points(), "Finish strands differ from the command line's");
    QFile retrieved(dir.filePath("single-view/retrieved.json"));
    QVERIFY(retrieved.open(QIODevice::ReadOnly));
    const QJsonArray matches = QJsonDocument::fromJson(retrieved.readAll()).object()["matches"].toArray();
    QCOMPARE(matches.size(), 3);
    for (int k = 0; k < 3; ++k) {
      QCOMPARE(matches[k].toObject()["example"].toInt(), previewMatches[std::size_t(k)].example);
      QCOMPARE(matches[k].toObject()["strand"].toInt(), int(previewMatches[std::size_t(k)].strand));
    }
  }

  // The result check the photo view shows after Finish strands is the image `hairdig single-view`
  // writes as overlay.png for the same inputs, pixel for pixel; it goes away when the strokes change.
  void resultCheckEqualsTheCommandLineOverlay() {
    QTemporaryDir recovery;
    MainWindow w(quietWindowOptions(recovery.path()));
    PhotoWorkspace* ws = preparePhotoWindow(w, 400);
    QVERIFY(ws);
    SyntheticPhotoOptions so;
    so.preset = "straight-long";
    so.strands = 800;
    so.size = 256;
    so.seed = 5;
    QVERIFY(ws->newSyntheticPhoto(so));
    QVERIFY(waitForJob(w));
    QCoreApplication::processEvents();
    const Camera truthCamera = viewCamera(so.view, so.size, so.size);
    {
      auto aligned = std::make_shared<CameraPhoto>(*w.document().find(ws->photoLayer())->get<CameraPhoto>());
      aligned->camera = truthCamera;
      w.pushCommand(std::make_unique<SetLayerDataCommand>(ws->photoLayer(), std::shared_ptr<const CameraPhoto>(aligned), "Align"));
    }
    QVERIFY(ws->resultOverlay().isNull());
    ws->setTool(PhotoCanvas::Tool::GuidePen);
    const std::vector<Stroke2D> traced =
        traceStrokesFromTruth(*w.document().layers()[1].get<Hairstyle>(), truthCamera, 2, 4, &defaultHead());
    QCOMPARE(traced.size(), std::size_t(2));
    for (const Stroke2D& s : traced) {
      dragOnCanvas(ws->canvas(), toPoints(s));
      QVERIFY(waitForModel(w, ws));
    }
    QVERIFY(ws->finishStrands());
    QVERIFY(waitForJob(w, 300000));
    QCoreApplication::processEvents();
    const QImage shown = ws->resultOverlay();
    QCOMPARE(shown.size(), QSize(so.size, so.size));
    QVERIFY(ws->canvas()->overlays() & PhotoCanvas::OverlayResult);   // Finish turns the result check on
    QCOMPARE(ws->canvas()->resultImage(), shown);
    ws->canvas()->grab().save(outputPath("photo_result_check.png"));
    QVERIFY2(w.statusMessage().contains("silhouette IoU"), qPrintable(w.statusMessage()));

    QTemporaryDir dir;
    const QString script = dir.filePath("pipeline.json");
    QVERIFY(w.savePipelineTo(script));
    QProcess p;
    p.start(HAIRDIG_BINARY, {"run", script});
    QVERIFY(p.waitForFinished(300000));
    QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());
    const QImage cli = QImage(dir.filePath("single-view/overlay.png")).convertToFormat(QImage::Format_RGB888);
    QCOMPARE(cli.size(), shown.size());
    const QImage gui = shown.convertToFormat(QImage::Format_RGB888);
    int differing = 0;
    for (int y = 0; y < gui.height(); ++y)
      differing += std::memcmp(gui.constScanLine(y), cli.constScanLine(y), std::size_t(3 * gui.width())) != 0;
    QVERIFY2(differing == 0, qPrintable(QString("%1 rows of the GUI's result check differ from overlay.png").arg(differing)));
    // The overlay is not a plain copy of the photo: the strands and strokes are drawn on it.
    QVERIFY(gui != ws->canvas()->photo().convertToFormat(QImage::Format_RGB888));

    // A new stroke makes the result check stale: the canvas shows the photo and its overlays again.
    ws->setTool(PhotoCanvas::Tool::GuidePen);
    dragOnCanvas(ws->canvas(), {QPointF(100, 40), QPointF(96, 80), QPointF(92, 120)});
    QVERIFY(waitForModel(w, ws));
    QCoreApplication::processEvents();
    QVERIFY(ws->resultOverlay().isNull());
    QVERIFY(ws->canvas()->resultImage().isNull());
  }

  void syntheticPhotoStrokesCutAndUndo() {
    QTemporaryDir recovery;
    MainWindow w(quietWindowOptions(recovery.path()));
    PhotoWorkspace* ws = preparePhotoWindow(w, 1200);
    QVERIFY(ws);

    SyntheticPhotoOptions so;
    so.preset = "straight-long";
    so.strands = 2500;
    so.size = 512;
    so.seed = 3;
    QVERIFY(ws->newSyntheticPhoto(so));
    QVERIFY(waitForJob(w));
    QCoreApplication::processEvents();
    QVERIFY(ws->photoLayer() != 0);
    QVERIFY(ws->view()->isVisible());
    QCOMPARE(ws->canvas()->photo().size(), QSize(512, 512));
    QVERIFY(!ws->isAligned());
    QUndoStack* undo = w.undoAdapter()->qtStack();
    QCOMPARE(undo->count(), 0);
    const Snapshot start = snapshot(w.document());
    const std::shared_ptr<const Photo> unalignedImage = w.document().find(ws->photoLayer())->get<CameraPhoto>()->image;
    const Camera truthCamera = viewCamera(so.view, so.size, so.size);
    const Eigen::Vector3d pivot = headPivot(defaultHead());
    auto pivotError = [&] {
      Eigen::Vector2d a, b;
      truthCamera.project(pivot, a);
      ws->currentCamera().project(pivot, b);
      return (a - b).norm();
    };

    // Alignment: automatic when the detector finds the synthetic face, else by hand; then one
    // handle drag that moves the head onto the true pivot position. Each is one undo step.
    int steps = 0;
    if (ws->alignAutomatically() && waitForJob(w)) ++steps;
    QCoreApplication::processEvents();
    ws->setTool(PhotoCanvas::Tool::Align);
    Eigen::Vector2d truePivot, shownPivot;
    truthCamera.project(pivot, truePivot);
    ws->currentCamera().project(pivot, shownPivot);
    {
      // Scale to the true size first (a square handle dragged radially), then move.
      const AlignmentHandleGeometry g = alignmentHandles(ws->currentCamera(), pivot);
      const AlignmentHandleGeometry t = alignmentHandles(truthCamera, pivot);
      const Eigen::Vector2d h = g.scaleHandles()[0];
      const Eigen::Vector2d to = g.center + (h - g.center) * (t.radius / g.radius);
      dragOnCanvas(ws->canvas(), {QPointF(h.x(), h.y()), QPointF(0.5 * (h.x() + to.x()), 0.5 * (h.y() + to.y())), QPointF(to.x(), to.y())});
      QCoreApplication::processEvents();
      QCOMPARE(undo->count(), ++steps);
      QCOMPARE(undo->text(undo->count() - 1), QString("Scale head"));
      ws->currentCamera().project(pivot, shownPivot);
      dragOnCanvas(ws->canvas(), {QPointF(shownPivot.x(), shownPivot.y()), QPointF(truePivot.x(), truePivot.y())});
      QCoreApplication::processEvents();
      QCOMPARE(undo->count(), ++steps);
      QCOMPARE(undo->text(undo->count() - 1), QString("Move head"));
    }
    QVERIFY(ws->isAligned());
    QVERIFY2(pivotError() < 3.0, qPrintable(QString("pivot %1 px off").arg(pivotError())));
    // The alignment steps share the photo's pixels with the unaligned version (undo keeps a
    // camera per step, not a copy of the image).
    QVERIFY(w.document().find(ws->photoLayer())->get<CameraPhoto>()->image == unalignedImage);

    // Three guide strokes traced from the truth, drawn with the pen; each edit and its result are
    // one undo step.
    ws->setTool(PhotoCanvas::Tool::GuidePen);
    auto truthLayer = w.document().layers()[1].get<Hairstyle>();
    QVERIFY(truthLayer);
    const std::vector<Stroke2D> traced = traceStrokesFromTruth(*truthLayer, truthCamera, 3, 5, &defaultHead());
    QCOMPARE(traced.size(), std::size_t(3));
    std::vector<double> latencies;
    for (std::size_t k = 0; k < traced.size(); ++k) {
      dragOnCanvas(ws->canvas(), toPoints(traced[k]));
      QCOMPARE(int(w.document().strokes().size()), int(k + 1));
      QVERIFY(ws->isModelPending() || w.isBusy());
      QVERIFY(waitForModel(w, ws));
      QCOMPARE(undo->count(), ++steps);   // the result merged into the stroke's step
      latencies.push_back(ws->lastStrokeToResultSeconds());
      if (const StrokeModelResult* res = ws->currentResult())
        qInfo("stroke %d: retrieval %.3f s, combination %.2f s, growth %.2f s, job %.2f s, edit -> result %.2f s", int(k + 1),
              res->retrievalSeconds, res->combinationSeconds, res->growthSeconds, res->totalSeconds, latencies.back());
      const Layer* r = w.document().find(ws->resultLayer());
      QVERIFY(r && r->get<Hairstyle>());
      QVERIFY(r->get<Hairstyle>()->strandCount() > 100);
      QVERIFY(r->get<Hairstyle>()->hasColors());
      QCOMPARE(ws->strokePanel()->count(), int(k + 1));
      QVERIFY(ws->currentResult() && ws->currentResult()->matches.size() == k + 1);
      // The panel names the retrieved example (not "guide stroke") and the stroke's point count
      // survived the round trip through the mouse (root first).
      auto* list = ws->strokePanel()->findChild<QListWidget*>("strokeList");
      QVERIFY(list && !list->item(int(k))->text().contains("guide stroke"));
      const Stroke2D& drawn = w.document().strokes()[k];
      QVERIFY((drawn.points.front() - traced[k].points.front()).norm() < 1.5);
      QVERIFY((drawn.points.back() - traced[k].points.back()).norm() < 1.5);
    }
    // The Strokes dock keeps its buttons and status line in view (the list scrolls by itself).
    {
      auto* scroll = qobject_cast<QAbstractScrollArea*>(w.findChild<QDockWidget*>("strokesDock")->widget());
      QVERIFY(scroll);
      QTRY_VERIFY(!scroll->verticalScrollBar()->isVisible());
      QVERIFY(!ws->strokePanel()->findChild<QLabel*>("strokeStatus")->visibleRegion().isEmpty());
    }
    // Labels: three strokes, the result's colours come from the label palette.
    {
      const Hairstyle& h = *w.document().find(ws->resultLayer())->get<Hairstyle>();
      int labelled = 0;
      for (const Vec3f& c : h.colors())
        for (int l = 0; l < 3; ++l) labelled += (c - labelColor(l)).norm() < 1e-4f ? 1 : 0;
      QVERIFY(labelled > int(h.pointCount() / 2));
    }

    // A ponytail (example) curve: re-projected into 3-D as the sketched examples layer.
    ws->setTool(PhotoCanvas::Tool::ExamplePen);
    {
      std::vector<QPointF> curve;
      for (int i = 0; i <= 12; ++i) curve.emplace_back(330 + 4 * i, 170 + 14 * i);
      dragOnCanvas(ws->canvas(), curve);
      QVERIFY(waitForModel(w, ws));
      QCOMPARE(undo->count(), ++steps);
      QCOMPARE(w.document().strokes().back().kind, StrokeKind::Example);
      const Layer* ex = w.document().find(ws->examplesLayer());
      QVERIFY(ex && ex->get<Hairstyle>() && ex->get<Hairstyle>()->strandCount() == 1);
    }

    // Edit: select stroke 1 and reverse it (R), then move one of its points; each is one step.
    ws->setTool(PhotoCanvas::Tool::Edit);
    {
      const Stroke2D before = w.document().strokes()[0];
      const QPointF mid(before.points[before.points.size() / 2].x(), before.points[before.points.size() / 2].y());
      QTest::mouseClick(ws->canvas(), Qt::LeftButton, {}, ws->canvas()->toWidget(mid).toPoint());
      QCOMPARE(ws->canvas()->selectedStroke(), 0);
      QTest::keyClick(ws->canvas(), Qt::Key_R);
      QVERIFY(waitForModel(w, ws));
      QCOMPARE(undo->count(), ++steps);
      QVERIFY((w.document().strokes()[0].points.front() - before.points.back()).norm() < 1e-4f);
      const QPointF tip(before.points.front().x(), before.points.front().y());
      dragOnCanvas(ws->canvas(), {tip, tip + QPointF(6, 4), tip + QPointF(12, 8)});
      QVERIFY(waitForModel(w, ws));
      QCOMPARE(undo->count(), ++steps);
      QVERIFY((w.document().strokes()[0].points.back() - before.points.front()).norm() > 10.f);
      // Undo both edits (stroke and result together) and check the stroke is back.
      undo->undo();
      undo->undo();
      steps -= 2;
      QCoreApplication::processEvents();
      QVERIFY(sameStrokes({w.document().strokes()[0]}, {before}));
      QVERIFY(ws->currentResult() != nullptr);   // the cached result of these strokes is shown again
    }

    // Cutting: a lasso mask over the hair above the shoulders, a brush stroke that removes a band
    // across it, then Apply cut.
    ws->setTool(PhotoCanvas::Tool::CutLasso);
    dragOnCanvas(ws->canvas(), {QPointF(90, 20), QPointF(420, 20), QPointF(420, 330), QPointF(90, 330), QPointF(90, 22)});
    QVERIFY(waitForModel(w, ws));   // retrieval weighs the new mask: the preview runs again, in the same step
    QCOMPARE(undo->count(), ++steps);
    QVERIFY(ws->maskLayer() != 0);
    ws->setTool(PhotoCanvas::Tool::CutBrush);
    ws->canvas()->setSubtract(true);
    ws->canvas()->setBrushRadius(20);
    dragOnCanvas(ws->canvas(), {QPointF(90, 315), QPointF(250, 315), QPointF(420, 315)});
    QVERIFY(waitForModel(w, ws));
    QCOMPARE(undo->count(), ++steps);
    const double lengthBefore = totalLength(*w.document().find(ws->resultLayer())->get<Hairstyle>());
    QVERIFY(ws->applyCut());
    QVERIFY(waitForJob(w));
    QCoreApplication::processEvents();
    QCOMPARE(undo->count(), ++steps);
    const double lengthAfter = totalLength(*w.document().find(ws->resultLayer())->get<Hairstyle>());
    QVERIFY2(lengthAfter < 0.95 * lengthBefore, qPrintable(QString("%1 -> %2 mm").arg(lengthBefore).arg(lengthAfter)));

    // The cut stays applied through later stroke edits: reversing stroke 1 twice recombines the
    // same strokes, and the new combination is cut to the mask as well.
    ws->setTool(PhotoCanvas::Tool::Edit);
    {
      const Stroke2D& first = w.document().strokes()[0];
      const QPointF mid(first.points[first.points.size() / 2].x(), first.points[first.points.size() / 2].y());
      QTest::mouseClick(ws->canvas(), Qt::LeftButton, {}, ws->canvas()->toWidget(mid).toPoint());
      QCOMPARE(ws->canvas()->selectedStroke(), 0);
      for (int k = 0; k < 2; ++k) {
        QTest::keyClick(ws->canvas(), Qt::Key_R);
        QVERIFY(waitForModel(w, ws));
        QCOMPARE(undo->count(), ++steps);
      }
      const double lengthKept = totalLength(*w.document().find(ws->resultLayer())->get<Hairstyle>());
      QVERIFY2(std::abs(lengthKept - lengthAfter) < 1e-3 * lengthAfter,
               qPrintable(QString("cut %1 mm, after the edits %2 mm (uncut %3 mm)").arg(lengthAfter).arg(lengthKept).arg(lengthBefore)));
    }

    // Screenshots: the photo view (strokes, mask, head, strands; F shows the whole photo again
    // after the automatic alignment zoomed onto the head) and the 3-D result.
    ws->setTool(PhotoCanvas::Tool::Align);
    QTest::keyClick(ws->canvas(), Qt::Key_F);
    QVERIFY(ws->canvas()->isFitted());
    w.viewport()->setViewPreset(ViewPreset::Front);   // a fixed framing, whenever the results arrived
    QCoreApplication::processEvents();
    const QImage canvasShot = ws->canvas()->grab().toImage().convertToFormat(QImage::Format_RGB32);
    canvasShot.save(outputPath("photo_canvas.png"));
    QVERIFY2(viewportFillsCentralArea(w), "the photo and 3-D views leave part of the central area empty");
    w.grab().save(outputPath("photo_window.png"));
    const QImage viewShot = grabViewport(w);
    viewShot.save(outputPath("photo_viewport.png"));
    const ImageCompare c1 = compareWithBaseline(canvasShot, "photo_canvas");
    QVERIFY2(c1.ok, qPrintable(c1.message));
    const ImageCompare c2 = compareWithBaseline(viewShot, "photo_viewport");
    QVERIFY2(c2.ok, qPrintable(c2.message));

    // Finish strands: the whole single-view pipeline as one more layer and one more step; the
    // combination is hidden, the pipeline gains a single-view step whose inputs Save pipeline
    // writes beside the script.
    {
      QVERIFY(ws->finishStrands());
      QVERIFY(waitForJob(w, 300000));
      QCoreApplication::processEvents();
      QCOMPARE(undo->count(), ++steps);
      const Layer* fin = w.document().find(ws->finalLayer());
      QVERIFY(fin && fin->get<Hairstyle>() && fin->get<Hairstyle>()->strandCount() > 1000);
      QVERIFY(!w.document().find(ws->resultLayer())->display.visible);
      QCOMPARE(w.document().pipeline().back().command, std::string("single-view"));
      QTemporaryDir scriptDir;
      const QString script = scriptDir.filePath("pipeline.json");
      QVERIFY(w.savePipelineTo(script));
      QVERIFY2(w.statusMessage().contains("strokes.json, camera.json, mask.png"), qPrintable(w.statusMessage()));
      std::vector<Stroke2D> guides;
      for (const Stroke2D& st : w.document().strokes())
        if (st.kind == StrokeKind::Guide) guides.push_back(st);
      QVERIFY(sameStrokes(readStrokesJson(scriptDir.filePath("strokes.json").toStdString()), guides));
      QVERIFY(sameCamera(readCameraJson(scriptDir.filePath("camera.json").toStdString()), ws->currentCamera()));
      QVERIFY(QFileInfo::exists(scriptDir.filePath("mask.png")));
      QVERIFY(QFileInfo::exists(scriptDir.filePath("photo.png")));   // a synthetic photo has no file of its own
      QVERIFY2(w.statusMessage().contains("database.hdb"), qPrintable(w.statusMessage()));   // not the built-in one
      qInfo("finish strands: %zu strands; %s", fin->get<Hairstyle>()->strandCount(), qPrintable(w.statusMessage()));

      // The script redoes it headless: the same strands as the layer, bit for bit (same inputs,
      // seed, options and database; the .hair file stores the floats).
      QProcess p;
      p.start(HAIRDIG_BINARY, {"run", script});
      QVERIFY(p.waitForFinished(300000));
      QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());
      const Hairstyle headless = loadHairstyle(scriptDir.filePath("single-view/strands.hair").toStdString());
      const Hairstyle& gui = *fin->get<Hairstyle>();
      QCOMPARE(headless.offsets(), gui.offsets());
      QVERIFY2(headless.points() == gui.points(), "headless strands differ from the GUI's");
    }

    // Undo every step: the document is the one the synthetic photo started with.
    QCOMPARE(undo->count(), steps);
    while (undo->canUndo()) undo->undo();
    QCoreApplication::processEvents();
    const Snapshot end = snapshot(w.document());
    QVERIFY(end.layers == start.layers);
    QVERIFY(sameStrokes(end.strokes, start.strokes));
    QCOMPARE(ws->maskLayer(), LayerId(0));
    QCOMPARE(ws->resultLayer(), LayerId(0));
    QVERIFY(!ws->isAligned());
    QCOMPARE(ws->strokePanel()->count(), 0);
  }
};

int runPhotoWorkflowTest(int argc, char** argv) {
  PhotoWorkflowTest t;
  return QTest::qExec(&t, argc, argv);
}

#include "PhotoWorkflowTest.moc"
