#include "gui/Application.h"

#include "gui/MainWindow.h"
#include "gui/Theme.h"
#include "gui/Viewport3D.h"

#include <QApplication>
#include <QSurfaceFormat>

namespace hairdig {

int runGui(int argc, char** argv) {
  // VTK needs an OpenGL 3.2 core context; the format must be set before the QApplication exists.
  QSurfaceFormat::setDefaultFormat(Viewport3D::defaultFormat());
  QApplication app(argc, argv);
  QApplication::setApplicationName("hairdig");
  QApplication::setOrganizationName("hairdig");
  applyDarkTheme(app);
  MainWindow window;
  window.show();
  return app.exec();
}

}  // namespace hairdig
