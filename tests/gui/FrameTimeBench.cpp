// Frame times of the main window's viewport with 100 000 strands x 100 points (10 M points) plus
// the default head: first frame (geometry build + upload), still frames at full detail, frames
// while orbiting (the level of detail drawn under the mouse), and a colour-mode switch. Not part
// of the default run (it takes ~1 min on llvmpipe); `test_gui bench` runs it and prints the numbers.
// oneTBB before Qt: Qt's "emit" keyword macro clashes with TBB's profiling header.
#include <tbb/parallel_for.h>

#include "GuiTestSupport.h"

#include "algorithms/scene/DefaultHead.h"
#include "gui/DocumentScene.h"
#include "gui/MainWindow.h"
#include "gui/Viewport3D.h"

#include <QElapsedTimer>
#include <QtTest>

#include <cmath>

using namespace hairdig;

namespace {

// Strands rooted on the upper half of a sphere of radius 95 mm, hanging down with a wave.
Hairstyle denseStyle(std::size_t strands, std::size_t samples) {
  std::vector<Eigen::Vector3f> pts(strands * samples);
  std::vector<std::uint32_t> offsets(strands + 1);
  for (std::size_t s = 0; s <= strands; ++s) offsets[s] = std::uint32_t(s * samples);
  tbb::parallel_for(std::size_t(0), strands, [&](std::size_t s) {
    const float golden = 2.39996323f;
    const float z = 1.f - float(s) / float(strands);   // cos of the polar angle in (0, 1]
    const float r = std::sqrt(std::max(0.f, 1.f - z * z));
    const float phi = golden * float(s);
    const Eigen::Vector3f n(r * std::cos(phi), z, r * std::sin(phi));
    Eigen::Vector3f p = n * 96.f + Eigen::Vector3f(0, 10, -5);
    Eigen::Vector3f dir = n;
    for (std::size_t i = 0; i < samples; ++i) {
      pts[s * samples + i] = p;
      dir = (dir + Eigen::Vector3f(0, -0.08f, 0)).normalized();
      p += 3.f * dir + Eigen::Vector3f(std::sin(float(i) * 0.3f + phi), 0, std::cos(float(i) * 0.3f + phi)) * 0.6f;
    }
  });
  Hairstyle h;
  h.assign(std::move(pts), std::move(offsets));
  return h;
}

double renderMs(Viewport3D* vp) {
  const int n = vp->framesRendered();
  vp->requestRender();
  QElapsedTimer t;
  t.start();
  while (vp->framesRendered() <= n && t.elapsed() < 120000) QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
  return vp->lastFrameMilliseconds();
}

}  // namespace

class FrameTimeBench : public QObject {
  Q_OBJECT

 private slots:
  void hundredThousandStrands();
};

void FrameTimeBench::hundredThousandStrands() {
  MainWindowOptions o;
  o.loadDemoScene = false;
  o.offerRecovery = false;
  o.confirmDiscard = false;
  o.recoveryDir = guitest::outputPath("bench-recovery");
  MainWindow w(o);
  w.resize(1440, 900);
  w.show();
  QVERIFY(QTest::qWaitForWindowExposed(&w));
  Viewport3D* vp = w.viewport();
  renderMs(vp);

  QElapsedTimer t;
  t.start();
  auto style = std::make_shared<const Hairstyle>(denseStyle(100000, 100));
  const qint64 genMs = t.elapsed();
  Layer head;
  head.name = "default head";
  head.data = std::make_shared<const HeadModel>(defaultHead());
  w.document().insertLayer(std::move(head));
  t.restart();
  Layer hair;
  hair.name = "100k strands";
  hair.data = style;
  w.document().insertLayer(std::move(hair));
  const qint64 buildMs = t.elapsed();
  vp->resetCamera();
  t.restart();
  const double first = renderMs(vp);
  const qint64 firstWall = t.elapsed();
  double still = 0;
  for (int i = 0; i < 3; ++i) still += renderMs(vp);
  still /= 3;

  const QPoint c = vp->rect().center();
  QTest::mousePress(vp, Qt::LeftButton, Qt::NoModifier, c);
  double orbit = 0, orbitMax = 0;
  const int frames = 20;
  for (int i = 1; i <= frames; ++i) {
    const int n = vp->framesRendered();
    QTest::mouseMove(vp, c + QPoint(6 * i, i % 3));
    QElapsedTimer f;
    f.start();
    while (vp->framesRendered() <= n && f.elapsed() < 60000) QCoreApplication::processEvents(QEventLoop::AllEvents, 2);
    orbit += vp->lastFrameMilliseconds();
    orbitMax = std::max(orbitMax, vp->lastFrameMilliseconds());
  }
  orbit /= frames;
  const QImage lod = vp->grabFramebuffer();
  QTest::mouseRelease(vp, Qt::LeftButton, Qt::NoModifier, c + QPoint(6 * frames, 0));
  const double after = renderMs(vp);
  t.restart();
  LayerDisplay d = w.document().layers().back().display;
  d.colorMode = "scalar";
  w.document().setLayerDisplay(w.document().layers().back().id, d);
  const qint64 recolourMs = t.elapsed();
  const double recoloured = renderMs(vp);
  lod.save(guitest::outputPath("gui_bench_lod.png"));
  vp->grabFramebuffer().save(guitest::outputPath("gui_bench_full.png"));

  qInfo("renderer: %s (software: %s), viewport %dx%d", qPrintable(vp->glRendererName()),
        vp->isSoftwareRenderer() ? "yes" : "no", vp->width(), vp->height());
  qInfo("100000 strands x 100 points: generate %lld ms, document->VTK build %lld ms", genMs, buildMs);
  qInfo("first frame %.0f ms (wall %lld ms incl. upload), still frame %.0f ms", first, firstWall, still);
  qInfo("orbiting (LOD): mean %.1f ms, max %.1f ms per frame over %d frames", orbit, orbitMax, frames);
  qInfo("full-detail frame after the orbit %.0f ms; colour-mode switch %lld ms + frame %.0f ms", after, recolourMs,
        recoloured);
  QVERIFY(orbit < still);
}

int runFrameTimeBench(int argc, char** argv) {
  FrameTimeBench t;
  return QTest::qExec(&t, argc, argv);
}

#include "FrameTimeBench.moc"
