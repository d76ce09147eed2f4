// ViewActions: View menu entries and view tool-bar buttons of the 3-D viewport: the camera
// presets (three-quarter 0, front 1, back Ctrl+1, right 3, left Ctrl+3, top 7, bottom Ctrl+7,
// the numeric-keypad convention of DCC tools), Frame all (F) and Reset camera (Home). The keys
// work while the viewport or a child has focus.
#pragma once

class QMenu;
class QToolBar;

namespace hairdig {

class Viewport3D;

void addViewActions(QMenu* menu, QToolBar* bar, Viewport3D* viewport);

}  // namespace hairdig
