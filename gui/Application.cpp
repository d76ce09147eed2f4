#include "gui/Application.h"

#include "gui/MainWindow.h"
#include "gui/Theme.h"
#include "gui/Viewport3D.h"

#include <QApplication>
#include <QStringList>
#include <QSurfaceFormat>
#include <QTimer>

namespace hairdig {

int runGui(int argc, char** argv, const std::vector<std::string>& files) {
  // VTK needs an OpenGL 3.2 core context; the format must be set before the QApplication exists.
  QSurfaceFormat::setDefaultFormat(Viewport3D::defaultFormat());
  QApplication app(argc, argv);
  QApplication::setApplicationName("hairdig");
  QApplication::setOrganizationName("hairdig");
  applyDarkTheme(app);
  MainWindow window;
  window.show();
  if (!files.empty()) {
    QStringList paths;
    for (const std::string& f : files) paths << QString::fromStdString(f);
    QTimer::singleShot(0, &window, [&window, paths] { window.importFiles(paths); });
  }
  return app.exec();
}

}  // namespace hairdig
