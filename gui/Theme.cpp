#include "gui/Theme.h"

#include <QApplication>
#include <QPalette>
#include <QStyleFactory>

namespace hairdig {

void applyDarkTheme(QApplication& app) {
  app.setStyle(QStyleFactory::create("Fusion"));
  QPalette p;
  const QColor window(45, 47, 51), base(32, 34, 37), alt(39, 41, 45), text(222, 225, 229), dim(128, 132, 138);
  const QColor accent(232, 140, 48);
  p.setColor(QPalette::Window, window);
  p.setColor(QPalette::WindowText, text);
  p.setColor(QPalette::Base, base);
  p.setColor(QPalette::AlternateBase, alt);
  p.setColor(QPalette::ToolTipBase, QColor(25, 26, 28));
  p.setColor(QPalette::ToolTipText, text);
  p.setColor(QPalette::PlaceholderText, dim);
  p.setColor(QPalette::Text, text);
  p.setColor(QPalette::Button, QColor(56, 59, 64));
  p.setColor(QPalette::ButtonText, text);
  p.setColor(QPalette::BrightText, QColor(255, 90, 80));
  p.setColor(QPalette::Link, QColor(110, 170, 240));
  p.setColor(QPalette::Highlight, accent);
  p.setColor(QPalette::HighlightedText, QColor(20, 20, 20));
  p.setColor(QPalette::Light, QColor(70, 73, 79));
  p.setColor(QPalette::Midlight, QColor(60, 63, 68));
  p.setColor(QPalette::Mid, QColor(40, 42, 46));
  p.setColor(QPalette::Dark, QColor(25, 26, 28));
  p.setColor(QPalette::Shadow, QColor(10, 10, 12));
  for (auto role : {QPalette::WindowText, QPalette::Text, QPalette::ButtonText})
    p.setColor(QPalette::Disabled, role, dim);
  p.setColor(QPalette::Disabled, QPalette::Highlight, QColor(80, 80, 80));
  app.setPalette(p);
  app.setStyleSheet(
      "QToolTip { color: #dee1e5; background: #191a1c; border: 1px solid #55585e; padding: 4px; }"
      "QDockWidget::title { background: #383b40; padding: 4px 6px; }"
      "QStatusBar { background: #2a2c30; }"
      "QStatusBar QLabel { padding: 0 6px; }"
      "QGroupBox { border: 1px solid #4a4d53; border-radius: 3px; margin-top: 14px; padding-top: 6px; }"
      "QGroupBox::title { subcontrol-origin: margin; left: 8px; padding: 0 3px; }");
}

}  // namespace hairdig
