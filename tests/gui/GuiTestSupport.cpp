#include "TestPaths.h"
#include "GuiTestSupport.h"

#include "gui/JobRunner.h"
#include "gui/MainWindow.h"
#include "gui/Viewport3D.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QSignalSpy>
#include <QSplitter>
#include <QtTest>

namespace guitest {

hairdig::MainWindowOptions quietWindowOptions(const QString& recoveryDir) {
  hairdig::MainWindowOptions o;
  o.loadDemoScene = false;
  o.recoveryDir = recoveryDir;
  o.autosave.intervalSeconds = 0;
  o.autosave.editsPerSave = 0;
  o.askRestore = [](const QString&) { return false; };
  o.confirmDiscard = false;
  return o;
}


QString outputPath(const QString& name) { return QString(HAIRDIG_GUI_TEST_OUTPUT_DIR) + "/" + name; }

bool waitForJob(hairdig::MainWindow& w, int timeoutMs) {
  QSignalSpy spy(&w, &hairdig::MainWindow::jobFinished);
  if (!w.isBusy()) return false;
  if (!spy.wait(timeoutMs)) return false;
  return spy.takeFirst().at(0).toBool();
}

QImage grabViewport(hairdig::MainWindow& w) {
  hairdig::Viewport3D* vp = w.viewport();
  const int n = vp->framesRendered();
  vp->requestRender();
  QElapsedTimer t;
  t.start();
  while (vp->framesRendered() <= n && t.elapsed() < 20000) QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
  return vp->grabFramebuffer().convertToFormat(QImage::Format_RGB32);
}

bool viewportFillsCentralArea(hairdig::MainWindow& w) {
  QSplitter* split = w.centralSplitter();
  hairdig::Viewport3D* vp = w.viewport();
  if (!vp->isVisible() || vp->height() != split->height()) return false;
  int used = 0, visible = 0;
  for (int i = 0; i < split->count(); ++i)
    if (QWidget* child = split->widget(i); child->isVisible()) {
      used += child->width();
      ++visible;
    }
  return used + (visible - 1) * split->handleWidth() == split->width();
}

QImage grabWindow(hairdig::MainWindow& w) {
  hairdig::Viewport3D* vp = w.viewport();
  const QSize minimum = vp->minimumSize(), maximum = vp->maximumSize();
  vp->setMinimumSize(160, 120);
  vp->setMaximumSize(QWIDGETSIZE_MAX, QWIDGETSIZE_MAX);
  QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest);
  QCoreApplication::processEvents();
  (void)grabViewport(w);
  const bool fills = viewportFillsCentralArea(w);
  const QImage shot = w.grab().toImage();
  vp->setMinimumSize(minimum);
  vp->setMaximumSize(maximum);
  QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest);
  QCoreApplication::processEvents();
  return fills ? shot : QImage();
}

ImageCompare compareWithBaseline(const QImage& image, const QString& name, int channelTolerance, double maxFraction) {
  ImageCompare r;
  const QString baselinePath = QString(HAIRDIG_GUI_BASELINE_DIR) + "/" + name + ".png";
  const QString candidatePath = outputPath(name + ".candidate.png");
  image.save(candidatePath);
  if (qEnvironmentVariableIsSet("HAIRDIG_UPDATE_BASELINES")) {
    QDir().mkpath(QString(HAIRDIG_GUI_BASELINE_DIR));
    image.save(baselinePath);
  }
  QImage base(baselinePath);
  if (base.isNull()) {
    r.message = QString("no baseline %1; candidate written to %2 (copy it there after checking it)").arg(baselinePath, candidatePath);
    return r;
  }
  base = base.convertToFormat(QImage::Format_RGB32);
  if (base.size() != image.size()) {
    r.message = QString("size %1x%2 differs from the baseline's %3x%4; candidate %5")
                    .arg(image.width()).arg(image.height()).arg(base.width()).arg(base.height()).arg(candidatePath);
    return r;
  }
  QImage diff(image.size(), QImage::Format_RGB32);
  long differing = 0;
  for (int y = 0; y < image.height(); ++y) {
    const QRgb* a = reinterpret_cast<const QRgb*>(image.constScanLine(y));
    const QRgb* b = reinterpret_cast<const QRgb*>(base.constScanLine(y));
    QRgb* d = reinterpret_cast<QRgb*>(diff.scanLine(y));
    for (int x = 0; x < image.width(); ++x) {
      const int dr = std::abs(qRed(a[x]) - qRed(b[x])), dg = std::abs(qGreen(a[x]) - qGreen(b[x])),
                db = std::abs(qBlue(a[x]) - qBlue(b[x]));
      const int m = std::max({dr, dg, db});
      const bool bad = m > channelTolerance;
      differing += bad;
      d[x] = bad ? qRgb(255, 40, 40) : qRgb(qGray(b[x]) / 3, qGray(b[x]) / 3, qGray(b[x]) / 3);
    }
  }
  r.differingFraction = double(differing) / double(std::max<qsizetype>(1, qsizetype(image.width()) * image.height()));
  r.ok = r.differingFraction <= maxFraction;
  if (!r.ok) {
    const QString diffPath = outputPath(name + ".diff.png");
    diff.save(diffPath);
    r.message = QString("%1: %2 % of the pixels differ (limit %3 %); candidate %4, diff %5")
                    .arg(name).arg(100.0 * r.differingFraction, 0, 'f', 2).arg(100.0 * maxFraction, 0, 'f', 2)
                    .arg(candidatePath, diffPath);
  } else {
    QFile::remove(candidatePath);
  }
  return r;
}

}  // namespace guitest
