// The first window: MainWindow shows the demo scene (default head + synthetic hairstyle) in the
// VTK viewport under Xvfb; the grabbed frame must show head and hair, framed, on the gradient.
// Also: SceneBuilder conversions, DocumentScene's per-layer updates, camera navigation.
#include "TestPaths.h"
#include "GuiTestSupport.h"

#include "gui/DocumentScene.h"
#include "gui/MainWindow.h"
#include "gui/SceneBuilder.h"
#include "gui/Viewport3D.h"
#include "model/Document.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include <QElapsedTimer>
#include <QImage>
#include <QLabel>
#include <QSignalSpy>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QToolBar>
#include <QWidgetAction>
#include <QWheelEvent>
#include <QtTest>

#include <cmath>
#include <ctime>

using namespace hairdig;

namespace {

QString outputPath(const char* name) { return QString(HAIRDIG_GUI_TEST_OUTPUT_DIR) + "/" + name; }

// The viewport's background colour at image row y (gradient bottom (0.10,0.11,0.13) to top
// (0.29,0.33,0.39), as Viewport3D sets it).
QColor backgroundAt(int y, int height) {
  const double t = 1.0 - double(y) / std::max(1, height - 1);   // 0 at the bottom row, 1 at the top
  auto mix = [t](double a, double b) { return int(std::lround(255.0 * (a + (b - a) * t))); };
  return QColor(mix(0.10, 0.29), mix(0.11, 0.33), mix(0.13, 0.39));
}

bool isBackground(const QColor& c, int y, int height) {
  const QColor b = backgroundAt(y, height);
  return std::abs(c.red() - b.red()) <= 14 && std::abs(c.green() - b.green()) <= 14 &&
         std::abs(c.blue() - b.blue()) <= 14;
}

// Skin: warm, red > green > blue with a clear red-blue gap, not too dark.
bool isSkin(const QColor& c) {
  return c.red() > 90 && c.red() > c.green() + 8 && c.green() > c.blue() && c.red() - c.blue() > 25;
}

// Orientation-coloured hair (|tangent| RGB): green or blue dominates (strands run down or back).
bool isHair(const QColor& c) {
  return std::max(c.green(), c.blue()) > 100 && std::max(c.green(), c.blue()) > c.red() + 25;
}

struct Coverage {
  double foreground = 0, skin = 0, hair = 0;
};

Coverage coverage(const QImage& img, QRect r) {
  long fg = 0, skin = 0, hair = 0, n = 0;
  for (int y = r.top(); y <= r.bottom(); ++y)
    for (int x = r.left(); x <= r.right(); ++x) {
      const QColor c = img.pixelColor(x, y);
      ++n;
      if (isBackground(c, y, img.height())) continue;
      ++fg;
      skin += isSkin(c);
      hair += isHair(c);
    }
  return {double(fg) / n, double(skin) / n, double(hair) / n};
}

Hairstyle twoStrands() {
  Hairstyle h;
  const std::vector<Vec3f> alongX = {Vec3f(0, 0, 0), Vec3f(1, 0, 0), Vec3f(2, 0, 0)};
  const std::vector<Vec3f> single = {Vec3f(5, 5, 5)};
  const std::vector<Vec3f> alongMinusZ = {Vec3f(0, 1, 0), Vec3f(0, 1, -1), Vec3f(0, 1, -2), Vec3f(0, 1, -3)};
  h.addStrand(alongX);
  h.addStrand(single);
  h.addStrand(alongMinusZ);
  return h;
}

}  // namespace

class MainWindowTest : public QObject {
  Q_OBJECT

 public:

 private slots:
  void hairstylePolyDataHasOneLinePerDrawableStrand();
  void orientationColoursAreAbsoluteTangents();
  void largeHairstyleConvertsQuickly();
  void documentSceneRebuildsOnlyWhatChanged();
  void documentSceneDrawsASubsetWhileInteractive();
  void firstWindowShowsHeadAndHair();
  void mouseNavigationMovesTheCamera();
  void closingWhileGeneratingIsSafe();
  void toolBarIconsAreDrawn();
};

// Every tool-bar button of the window and of the photo view shows an icon from resources/icons
// (compiled in, drawn by Qt's SVG icon engine): a pixmap with visible line pixels, the same
// size as the bar's icons.
void MainWindowTest::toolBarIconsAreDrawn() {
  QTemporaryDir recovery;
  MainWindowOptions o = guitest::quietWindowOptions(recovery.path());
  o.loadDemoScene = false;
  MainWindow w(o);
  int checked = 0;
  for (QToolBar* bar : w.findChildren<QToolBar*>()) {
    for (QAction* a : bar->actions()) {
      if (a->isSeparator() || a->text().isEmpty() || qobject_cast<QWidgetAction*>(a)) continue;
      QVERIFY2(!a->icon().isNull(), qPrintable(bar->objectName() + ": no icon for " + a->text()));
      const QImage img = a->icon().pixmap(bar->iconSize()).toImage().convertToFormat(QImage::Format_ARGB32);
      QVERIFY2(!img.isNull(), qPrintable(bar->objectName() + ": the icon of " + a->text() + " draws nothing"));
      int opaque = 0;
      for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x) opaque += qAlpha(img.pixel(x, y)) > 128;
      QVERIFY2(opaque >= 4, qPrintable(QString("%1: the icon of %2 has %3 visible pixels").arg(bar->objectName(), a->text()).arg(opaque)));
      ++checked;
    }
  }
  QVERIFY2(checked >= 20, qPrintable(QString("%1 tool-bar icons").arg(checked)));
}

void MainWindowTest::closingWhileGeneratingIsSafe() {
  QElapsedTimer timer;
  timer.start();
  {
    MainWindowOptions o;
    o.demo.strands = 200000;   // long enough to still be running when the window goes
    MainWindow w(o);
    w.show();
    QVERIFY(w.isBusy());
    QTest::qWait(200);
  }   // the destructor cancels the job and waits for it
  qInfo("window closed %lld ms after opening, mid-generation", qint64(timer.elapsed()));
  QVERIFY(timer.elapsed() < 20000);
}

void MainWindowTest::hairstylePolyDataHasOneLinePerDrawableStrand() {
  const Hairstyle h = twoStrands();
  auto poly = hairstyleToPolyData(h);
  QCOMPARE(poly->GetNumberOfPoints(), vtkIdType(h.pointCount()));
  QCOMPARE(poly->GetNumberOfLines(), vtkIdType(2));   // the single-point strand is skipped
  QCOMPARE(drawableStrandCount(h), std::size_t(2));
  vtkCellArray* lines = poly->GetLines();
  vtkIdType n = 0;
  const vtkIdType* ids = nullptr;
  lines->GetCellAtId(1, n, ids);
  QCOMPARE(n, vtkIdType(4));
  QCOMPARE(ids[0], vtkIdType(4));   // strand 2 starts after 3 + 1 points
  double p[3];
  poly->GetPoint(ids[3], p);
  QCOMPARE(p[2], -3.0);
}

void MainWindowTest::orientationColoursAreAbsoluteTangents() {
  const Hairstyle h = twoStrands();
  LayerDisplay d;
  d.colorMode = "orientation";
  auto rgb = hairstyleColors(h, d);
  QCOMPARE(rgb->GetNumberOfTuples(), vtkIdType(h.pointCount()));
  for (int p = 0; p < 3; ++p) {   // along +x: pure red
    QCOMPARE(int(rgb->GetComponent(p, 0)), 255);
    QCOMPARE(int(rgb->GetComponent(p, 1)), 0);
  }
  for (int p = 4; p < 7; ++p) QCOMPARE(int(rgb->GetComponent(p, 2)), 255);   // along -z: blue (sign-free)
  d.colorMode = "solid";
  auto solid = hairstyleColors(h, d);
  // Solid shading is darker at the root than at the tip, and keeps the hue.
  QVERIFY(solid->GetComponent(4, 0) < solid->GetComponent(6, 0));
  QVERIFY(solid->GetComponent(6, 0) > solid->GetComponent(6, 2));
}

void MainWindowTest::largeHairstyleConvertsQuickly() {
  // 100k strands x 100 points: the size a full capture result has.
  const std::size_t strands = 100000, n = 100;
  std::vector<Vec3f> pts(strands * n);
  std::vector<std::uint32_t> offsets(strands + 1);
  for (std::size_t s = 0; s < strands; ++s) {
    offsets[s] = std::uint32_t(s * n);
    for (std::size_t k = 0; k < n; ++k)
      pts[s * n + k] = Vec3f(float(s % 400), -2.f * float(k), float(s / 400) + std::sin(0.1f * float(k)));
  }
  offsets[strands] = std::uint32_t(strands * n);
  Hairstyle h;
  h.assign(std::move(pts), std::move(offsets));
  QElapsedTimer timer;
  timer.start();
  const std::clock_t cpu0 = std::clock();
  auto poly = hairstyleToPolyData(h, true);
  const double geometryMs = double(timer.nsecsElapsed()) / 1e6;
  const double geometryCpuMs = 1000.0 * double(std::clock() - cpu0) / CLOCKS_PER_SEC;
  timer.restart();
  const std::clock_t cpu1 = std::clock();
  auto rgb = hairstyleColors(h, LayerDisplay());
  const double colourMs = double(timer.nsecsElapsed()) / 1e6;
  const double colourCpuMs = 1000.0 * double(std::clock() - cpu1) / CLOCKS_PER_SEC;
  qInfo("100k x 100 strands: poly data %.0f ms (cpu %.0f ms), orientation colours %.0f ms (cpu %.0f ms)", geometryMs,
        geometryCpuMs, colourMs, colourCpuMs);
  QCOMPARE(poly->GetPoints()->GetData()->GetVoidPointer(0), static_cast<void*>(h.points().front().data()));
  QCOMPARE(poly->GetNumberOfLines(), vtkIdType(strands));
  QCOMPARE(poly->GetNumberOfPoints(), vtkIdType(strands * n));
  QCOMPARE(rgb->GetNumberOfTuples(), vtkIdType(strands * n));
  // A strand running along -y is green.
  QVERIFY(rgb->GetComponent(0, 1) >= 250);
  QCOMPARE(int(rgb->GetComponent(0, 0)), 0);
}

void MainWindowTest::documentSceneRebuildsOnlyWhatChanged() {
  Document doc;
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  int changes = 0;
  DocumentScene scene(doc, renderer, [&] { ++changes; });
  Layer hair;
  hair.name = "hair";
  hair.data = std::make_shared<const Hairstyle>(twoStrands());
  const LayerId hairId = doc.insertLayer(hair);
  Layer photo;
  photo.name = "photo";
  photo.data = std::make_shared<const CameraPhoto>();
  const LayerId photoId = doc.insertLayer(photo);
  QCOMPARE(scene.actorCount(), std::size_t(1));   // photos have no 3D actor
  QVERIFY(scene.actor(photoId) == nullptr);
  QCOMPARE(renderer->GetActors()->GetNumberOfItems(), 1);
  QCOMPARE(scene.buildCount(), std::size_t(1));

  LayerDisplay d = doc.find(hairId)->display;
  d.visible = false;
  d.colorMode = "solid";
  doc.setLayerDisplay(hairId, d);
  QCOMPARE(scene.buildCount(), std::size_t(1));   // display changes do not rebuild geometry
  QVERIFY(!scene.actor(hairId)->GetVisibility());
  auto* poly = vtkPolyData::SafeDownCast(scene.actor(hairId)->GetMapper()->GetInput());
  auto* rgb = vtkUnsignedCharArray::SafeDownCast(poly->GetPointData()->GetScalars());
  QVERIFY(rgb != nullptr);
  QVERIFY(rgb->GetComponent(0, 0) > rgb->GetComponent(0, 2));   // brown, not orientation red

  doc.setLayerData(hairId, std::make_shared<const Hairstyle>(Hairstyle()));
  QCOMPARE(scene.buildCount(), std::size_t(2));
  QCOMPARE(renderer->GetActors()->GetNumberOfItems(), 1);
  doc.takeLayer(hairId);
  QCOMPARE(scene.actorCount(), std::size_t(0));
  QCOMPARE(renderer->GetActors()->GetNumberOfItems(), 0);
  QVERIFY(changes >= 4);
}

void MainWindowTest::documentSceneDrawsASubsetWhileInteractive() {
  Hairstyle h;
  std::vector<Vec3f> pts(11);
  for (int s = 0; s < 10; ++s) {
    for (int k = 0; k < 11; ++k) pts[k] = Vec3f(float(s), -float(k), 0.f);
    h.addStrand(pts);
  }
  Document doc;
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  DocumentSceneOptions o;
  o.interactiveSegmentBudget = 30;   // 100 segments -> every 4th strand
  DocumentScene scene(doc, renderer, {}, o);
  Layer layer;
  layer.data = std::make_shared<const Hairstyle>(h);
  const LayerId id = doc.insertLayer(layer);
  vtkActor* full = scene.actor(id);
  vtkActor* lod = scene.interactiveActor(id);
  QVERIFY(full && lod);
  auto* lodPoly = vtkPolyData::SafeDownCast(lod->GetMapper()->GetInput());
  auto* fullPoly = vtkPolyData::SafeDownCast(full->GetMapper()->GetInput());
  QCOMPARE(lodPoly->GetNumberOfLines(), vtkIdType(3));
  QVERIFY(lodPoly->GetPoints() == fullPoly->GetPoints());   // shared, not copied
  QVERIFY(full->GetVisibility() && !lod->GetVisibility());
  scene.setInteractive(true);
  QVERIFY(!full->GetVisibility() && lod->GetVisibility());
  LayerDisplay d = doc.find(id)->display;
  d.colorMode = "cluster";
  doc.setLayerDisplay(id, d);
  QVERIFY(lodPoly->GetPointData()->GetScalars() == fullPoly->GetPointData()->GetScalars());
  d.visible = false;
  doc.setLayerDisplay(id, d);
  QVERIFY(!full->GetVisibility() && !lod->GetVisibility());   // hidden stays hidden
  d.visible = true;
  doc.setLayerDisplay(id, d);
  scene.setInteractive(false);
  QVERIFY(full->GetVisibility() && !lod->GetVisibility());
  scene.setInteractiveSegmentBudget(0);
  QVERIFY(scene.interactiveActor(id) == nullptr);
  QCOMPARE(renderer->GetActors()->GetNumberOfItems(), 1);
}

void MainWindowTest::firstWindowShowsHeadAndHair() {
  MainWindow w;   // the real start-up path: hairstyle generated in the background
  QSignalSpy ready(&w, &MainWindow::demoSceneReady);
  QVERIFY(w.statusMessage().startsWith("generating hairstyle"));
  QVERIFY(w.windowTitle().endsWith("hairdig"));
  w.show();
  QVERIFY(QTest::qWaitForWindowExposed(&w));
  QVERIFY(ready.count() > 0 || ready.wait(60000));
  QVERIFY(!w.isBusy());
  QCOMPARE(int(w.document().layers().size()), 2);
  QVERIFY(w.document().firstOfKind(LayerKind::Head) != nullptr);
  const Layer* hairLayer = w.document().firstOfKind(LayerKind::Hairstyle);
  QVERIFY(hairLayer != nullptr);
  const auto style = hairLayer->get<Hairstyle>();
  QCOMPARE(style->strandCount(), std::size_t(3000));
  QVERIFY(w.countsText().contains(QLocale().toString(qulonglong(3000)) + " strands"));

  Viewport3D* vp = w.viewport();
  const int before = vp->framesRendered();
  vp->requestRender();
  QTRY_VERIFY_WITH_TIMEOUT(vp->framesRendered() > before, 20000);

  // Frame time of the default scene (VTK Render + blit), averaged over a few frames.
  QElapsedTimer wall;
  wall.start();
  double sum = 0;
  const int frames = 10;
  for (int i = 0; i < frames; ++i) {
    const int n = vp->framesRendered();
    vp->requestRender();
    QTRY_VERIFY_WITH_TIMEOUT(vp->framesRendered() > n, 20000);
    sum += vp->lastFrameMilliseconds();
  }
  qInfo("GL renderer: %s, MSAA samples %d", qPrintable(vp->glRendererName()), vp->multiSamples());
  qInfo("default scene: %.1f ms per VTK frame, %.1f ms per frame including Qt (%dx%d)", sum / frames,
        double(wall.elapsed()) / frames, vp->width(), vp->height());

  // While orbiting, an over-budget hairstyle draws a strand subset (software renderers).
  {
    const QPoint c = vp->rect().center();
    QTest::mousePress(vp, Qt::LeftButton, Qt::NoModifier, c);
    double orbitSum = 0;
    for (int i = 1; i <= frames; ++i) {
      const int n = vp->framesRendered();
      QTest::mouseMove(vp, c + QPoint(4 * i, 0));
      QTRY_VERIFY_WITH_TIMEOUT(vp->framesRendered() > n, 20000);
      orbitSum += vp->lastFrameMilliseconds();
    }
    // The status bar says the moving frames show a strand subset (3000 strands of 100 points are
    // over the software renderer's segment budget).
    auto* frameTime = w.findChild<QLabel*>("frameTime");
    QVERIFY(frameTime);
    if (vp->isSoftwareRenderer())
      QVERIFY2(frameTime->text().startsWith("moving: 1 in ") && frameTime->text().contains(" strands drawn, "),
               qPrintable(frameTime->text()));
    QTest::mouseRelease(vp, Qt::LeftButton, Qt::NoModifier, c + QPoint(4 * frames, 0));
    qInfo("orbiting: %.1f ms per VTK frame", orbitSum / frames);
    vp->resetCamera();
    const int n = vp->framesRendered();
    QTRY_VERIFY_WITH_TIMEOUT(vp->framesRendered() > n, 20000);
    // At rest: the last frame's time, and what renders it when that explains a slow frame.
    QVERIFY2(frameTime->text().startsWith("last frame ") && frameTime->text().contains(" ms"), qPrintable(frameTime->text()));
    QCOMPARE(frameTime->text().endsWith("(software OpenGL)"), vp->isSoftwareRenderer());
  }

  const QImage img = vp->grabFramebuffer().convertToFormat(QImage::Format_RGB32);
  QVERIFY(!img.isNull());
  QVERIFY(img.save(outputPath("gui_first_window_viewport.png")));
  QVERIFY(guitest::viewportFillsCentralArea(w));
  QVERIFY(w.grab().save(outputPath("gui_first_window.png")));
  QCOMPARE(img.width(), int(std::lround(vp->width() * vp->devicePixelRatioF())));

  const Coverage all = coverage(img, img.rect());
  qInfo("coverage: foreground %.3f, skin %.3f, hair %.3f", all.foreground, all.skin, all.hair);
  QVERIFY2(all.foreground > 0.15, "most of the viewport is plain background");
  QVERIFY2(all.skin > 0.01, "no skin-coloured pixels (head missing or badly lit)");
  QVERIFY2(all.hair > 0.04, "no hair-coloured pixels (hairstyle missing)");
  const int cw = img.width() / 5, ch = img.height() / 5;
  const Coverage centre = coverage(img, QRect(img.width() / 2 - cw / 2, img.height() / 2 - ch / 2, cw, ch));
  QVERIFY2(centre.foreground > 0.9, "the centre of the view is not covered by the scene");
  // Framing: the top of the hair and both sides are inside the view (a border strip is background;
  // the left strip stops above the orientation marker in the lower-left corner).
  const int bw = std::max(4, img.width() / 40), bh = std::max(4, img.height() / 40);
  QVERIFY2(coverage(img, QRect(0, 0, img.width(), bh)).foreground < 0.03, "the scene is cut off at the top");
  QVERIFY2(coverage(img, QRect(0, 0, bw, img.height() * 2 / 3)).foreground < 0.03, "cut off at the left");
  QVERIFY2(coverage(img, QRect(img.width() - bw, 0, bw, img.height())).foreground < 0.03, "cut off at the right");
}

void MainWindowTest::mouseNavigationMovesTheCamera() {
  MainWindowOptions o;
  o.generateInBackground = false;
  o.demo.strands = 200;
  MainWindow w(o);
  w.show();
  QVERIFY(QTest::qWaitForWindowExposed(&w));
  Viewport3D* vp = w.viewport();
  QTRY_VERIFY_WITH_TIMEOUT(vp->framesRendered() > 0, 20000);
  vtkCamera* cam = vp->renderer()->GetActiveCamera();

  vp->setViewPreset(ViewPreset::Front);
  QTRY_VERIFY_WITH_TIMEOUT(vp->framesRendered() > 1, 20000);
  double dop[3];
  cam->GetDirectionOfProjection(dop);
  QVERIFY(std::abs(dop[2] + 1.0) < 1e-6);   // looking along -z at the face
  QVERIFY(!vp->userMovedCamera());
  const double distance = cam->GetDistance();

  const QPoint c = vp->rect().center();
  QSignalSpy started(vp, &Viewport3D::interactionStarted), finished(vp, &Viewport3D::interactionFinished);
  QTest::mousePress(vp, Qt::LeftButton, Qt::NoModifier, c);
  QCOMPARE(started.count(), 1);
  QTest::mouseMove(vp, c + QPoint(100, 0));
  QTest::mouseRelease(vp, Qt::LeftButton, Qt::NoModifier, c + QPoint(100, 0));
  QCOMPARE(finished.count(), 1);
  cam->GetDirectionOfProjection(dop);
  QVERIFY(std::abs(dop[0]) > 0.3);   // orbited about the vertical axis by ~40 degrees
  QVERIFY(std::abs(dop[1]) < 1e-6);
  QVERIFY(std::abs(cam->GetDistance() - distance) < 1e-6 * distance);
  QVERIFY(vp->userMovedCamera());

  QWheelEvent wheel(QPointF(c), vp->mapToGlobal(QPointF(c)), QPoint(), QPoint(0, 120), Qt::NoButton,
                    Qt::NoModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(vp, &wheel);
  QVERIFY(cam->GetDistance() < distance * 0.95);   // wheel forward zooms in
  QCOMPARE(started.count(), 2);
  QVERIFY(finished.wait(2000));   // a wheel burst ends after a short pause

  double fp[3];
  cam->GetFocalPoint(fp);
  QTest::mousePress(vp, Qt::LeftButton, Qt::ShiftModifier, c);
  QTest::mouseMove(vp, c + QPoint(0, 50));
  QTest::mouseRelease(vp, Qt::LeftButton, Qt::ShiftModifier, c + QPoint(0, 50));
  double fp2[3];
  cam->GetFocalPoint(fp2);
  QVERIFY(fp2[1] > fp[1] + 1.0);   // dragging down moves the camera (and focal point) up

  vp->resetCamera();
  QVERIFY(!vp->userMovedCamera());
}

int runMainWindowTest(int argc, char** argv) {
  MainWindowTest t;
  return QTest::qExec(&t, argc, argv);
}

#include "MainWindowTest.moc"
