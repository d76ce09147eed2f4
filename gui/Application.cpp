#include "gui/Application.h"

#include <QApplication>
#include <QMainWindow>

namespace hairdig {

int runGui(int argc, char** argv) {
  QApplication app(argc, argv);
  QMainWindow w;
  w.setWindowTitle("hairdig");
  w.resize(1280, 800);
  w.show();
  return app.exec();
}

}  // namespace hairdig
