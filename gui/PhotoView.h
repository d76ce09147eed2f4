// PhotoView: the photo workflow's view, left of the 3-D viewport: a tool bar (the canvas tools
// with their keys, the overlay menu, Fit) over the PhotoCanvas. It owns the tool and overlay
// actions and reports the user's choices by signal; the workspace (gui/PhotoWorkspace) decides
// what they do.
#pragma once

#include "gui/PhotoCanvas.h"

#include <QWidget>

#include <map>

class QAction;
class QActionGroup;
class QToolBar;

namespace hairdig {

class PhotoView : public QWidget {
  Q_OBJECT

 public:
  explicit PhotoView(QWidget* parent = nullptr);

  PhotoCanvas* canvas() const { return canvas_; }
  QToolBar* toolBar() const { return toolBar_; }
  const std::map<PhotoCanvas::Tool, QAction*>& toolActions() const { return toolActions_; }
  void setToolChecked(PhotoCanvas::Tool tool);
  // The overlay's menu entry (checkable; toggling it shows or hides the overlay).
  QAction* overlayAction(PhotoCanvas::Overlay overlay) const;

 signals:
  void toolChosen(hairdig::PhotoCanvas::Tool tool);
  void overlayToggled(hairdig::PhotoCanvas::Overlay overlay, bool on);

 private:
  void createTools();
  void createOverlayMenu();

  PhotoCanvas* canvas_ = nullptr;
  QToolBar* toolBar_ = nullptr;
  QActionGroup* tools_ = nullptr;
  std::map<PhotoCanvas::Tool, QAction*> toolActions_;
  std::map<int, QAction*> overlayActions_;
};

}  // namespace hairdig
