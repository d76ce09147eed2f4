// RightDockColumn: the layout of the window's right dock column. Its upper group (Head tabbed
// with Strokes) serves the workflow panel in front below it (Capture, Photo, Braid or Fields):
// its height follows that panel (natural height with the placement spin boxes open beside
// Capture / Photo, folded beside Braid, the Strokes list taking the rest beside Photo), and beside
// Fields, which needs neither, the group hides until another panel comes to the front.
#pragma once

#include <QList>
#include <QObject>
#include <QPointer>

class QDockWidget;
class QMainWindow;

namespace hairdig {

class HeadPanel;

class RightDockColumn : public QObject {
  Q_OBJECT

 public:
  // After the window's docks exist (headDock, strokesDock, captureDock, photoDock, braidDock, fieldsDock).
  RightDockColumn(QMainWindow& window, HeadPanel* headPanel);

  // Sizes the upper group for the panel in front (once the window is laid out).
  void fit() { fitTo(frontLowerDock_); }

 private:
  void apply(QDockWidget* lower);
  void fitTo(QDockWidget* lower);

  QMainWindow& window_;
  HeadPanel* headPanel_;
  QDockWidget* frontLowerDock_ = nullptr;          // the panel in front below the Head / Strokes dock
  QList<QPointer<QDockWidget>> hiddenForFields_;   // upper docks hidden beside the Fields panel
  bool placementOpenBesideCapture_ = true;         // Head panel's spin boxes beside Capture / Photo
  bool placementOpenBesideBraid_ = false;          // ... beside Braid
};

}  // namespace hairdig
