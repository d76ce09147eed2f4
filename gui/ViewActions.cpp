#include "gui/ViewActions.h"

#include "gui/Icons.h"
#include "gui/Viewport3D.h"

#include <QAction>
#include <QKeySequence>
#include <QMenu>
#include <QToolBar>

namespace hairdig {

void addViewActions(QMenu* view, QToolBar* bar, Viewport3D* viewport) {
  struct Preset {
    ViewPreset preset;
    const char* text;
    QKeySequence key;
    const char* icon;
    bool onToolbar;
  };
  const Preset presets[] = {
      {ViewPreset::ThreeQuarter, "&Three-quarter", QKeySequence(Qt::Key_0), "view-three-quarter", true},
      {ViewPreset::Front, "&Front", QKeySequence(Qt::Key_1), "view-front", true},
      {ViewPreset::Back, "&Back", QKeySequence(Qt::CTRL | Qt::Key_1), "view-back", true},
      {ViewPreset::Right, "&Right side", QKeySequence(Qt::Key_3), "view-right", true},
      {ViewPreset::Left, "&Left side", QKeySequence(Qt::CTRL | Qt::Key_3), "view-left", true},
      {ViewPreset::Top, "T&op", QKeySequence(Qt::Key_7), "view-top", true},
      {ViewPreset::Bottom, "Bo&ttom", QKeySequence(Qt::CTRL | Qt::Key_7), "view-bottom", false},
  };
  for (const Preset& p : presets) {
    QAction* a = view->addAction(appIcon(p.icon), p.text);
    a->setShortcut(p.key);
    a->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    viewport->addAction(a);
    a->setToolTip(QString("%1 view (%2)").arg(viewPresetName(p.preset), p.key.toString(QKeySequence::NativeText)));
    QObject::connect(a, &QAction::triggered, viewport, [viewport, preset = p.preset] { viewport->setViewPreset(preset); });
    if (p.onToolbar) bar->addAction(a);
  }
  view->addSeparator();
  QAction* frame = view->addAction(appIcon("frame-all"), "Frame &all");
  frame->setShortcut(QKeySequence(Qt::Key_F));
  frame->setShortcutContext(Qt::WidgetWithChildrenShortcut);
  frame->setToolTip("Frame everything visible (F)");
  viewport->addAction(frame);
  QObject::connect(frame, &QAction::triggered, viewport, &Viewport3D::frameAll);
  QAction* reset = view->addAction(appIcon("reset-camera"), "&Reset camera");
  reset->setShortcut(QKeySequence(Qt::Key_Home));
  reset->setShortcutContext(Qt::WidgetWithChildrenShortcut);
  reset->setToolTip("Reset the camera to the start view (Home)");
  viewport->addAction(reset);
  QObject::connect(reset, &QAction::triggered, viewport, &Viewport3D::resetCamera);
  bar->addSeparator();
  bar->addAction(frame);
  bar->addAction(reset);
}

}  // namespace hairdig
