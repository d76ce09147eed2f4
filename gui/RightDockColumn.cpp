#include "gui/RightDockColumn.h"

#include "gui/HeadPanel.h"

#include <QAction>
#include <QDockWidget>
#include <QMainWindow>
#include <QTabBar>
#include <QTimer>

#include <algorithm>

namespace hairdig {

// The upper right dock group (Head tabbed with Strokes) serves the Capture and Photo panels below
// it: beside them it takes its natural height with the head's placement spin boxes open (beside
// Capture the Head tab comes to the front). Beside the Braid panel the Head panel is folded to its
// summary line and Fit button (whole rows, no scroll bar); beside the Fields panel, which uses
// neither the head nor strokes, the group is hidden and comes back with the next other panel
// (only what this hid; View > Panels still shows or hides it by hand). The Placement toggle's
// state is kept per kind of panel.
RightDockColumn::RightDockColumn(QMainWindow& window, HeadPanel* headPanel)
    : QObject(&window), window_(window), headPanel_(headPanel) {
  for (const char* name : {"captureDock", "photoDock", "braidDock", "fieldsDock"}) {
    QDockWidget* lower = window_.findChild<QDockWidget*>(name);
    if (!lower) continue;
    if (!frontLowerDock_) frontLowerDock_ = lower;
    connect(lower, &QDockWidget::visibilityChanged, this, [this, lower](bool shown) {
      if (!shown) return;
      frontLowerDock_ = lower;
      apply(lower);
    });
  }
  for (const char* name : {"headDock", "strokesDock"})
    if (QDockWidget* d = window_.findChild<QDockWidget*>(name))
      connect(d->toggleViewAction(), &QAction::triggered, this, [this, d] { hiddenForFields_.removeAll(d); });
  connect(headPanel_, &HeadPanel::placementToggled, this, [this](bool expanded) {
    const bool beside = frontLowerDock_ && frontLowerDock_->objectName() == "braidDock";
    (beside ? placementOpenBesideBraid_ : placementOpenBesideCapture_) = expanded;
    QTimer::singleShot(0, this, [this] { fitTo(frontLowerDock_); });
  });
  if (frontLowerDock_) headPanel_->setPlacementExpanded(frontLowerDock_->objectName() == "braidDock" ? placementOpenBesideBraid_ : placementOpenBesideCapture_);
}

void RightDockColumn::apply(QDockWidget* lower) {
  QDockWidget* head = window_.findChild<QDockWidget*>("headDock");
  if (!head || !lower) return;
  const QString kind = lower->objectName();
  if (kind == "fieldsDock") {
    if (lower->isFloating()) return;
    for (const char* name : {"headDock", "strokesDock"}) {
      QDockWidget* d = window_.findChild<QDockWidget*>(name);
      if (!d || d->isHidden() || d->isFloating() || window_.dockWidgetArea(d) != window_.dockWidgetArea(lower)) continue;
      hiddenForFields_.push_back(d);
      d->hide();
    }
    return;
  }
  const bool restored = !hiddenForFields_.isEmpty();
  for (const QPointer<QDockWidget>& d : hiddenForFields_)
    if (d) d->show();
  hiddenForFields_.clear();
  if (kind == "captureDock" || (restored && kind == "braidDock")) head->raise();
  else if (restored && kind == "photoDock")
    if (QDockWidget* strokes = window_.findChild<QDockWidget*>("strokesDock")) strokes->raise();
  headPanel_->setPlacementExpanded(kind == "braidDock" ? placementOpenBesideBraid_ : placementOpenBesideCapture_);
  fitTo(lower);
  // Once the folded or opened panel has laid out its rows.
  QTimer::singleShot(0, this, [this, lower] {
    if (frontLowerDock_ == lower) fitTo(lower);
  });
}

void RightDockColumn::fitTo(QDockWidget* lower) {
  // Resizing the Head dock resizes its tab group (Head, Strokes).
  QDockWidget* head = window_.findChild<QDockWidget*>("headDock");
  if (!head || !lower || head->isHidden() || head->isFloating() || lower->isFloating() ||
      window_.dockWidgetArea(head) != window_.dockWidgetArea(lower))
    return;
  int height = head->sizeHint().height();
  // A tab group's size includes its tab bar.
  for (QTabBar* bar : window_.findChildren<QTabBar*>())
    for (int i = 0; i < bar->count(); ++i)
      if (bar->isVisible() && bar->tabText(i) == head->windowTitle()) height += bar->sizeHint().height();
  // The tab behind in the group keeps a stale geometry: measure the group by the tab in front.
  int upperHeight = head->height();
  if (QDockWidget* strokes = window_.findChild<QDockWidget*>("strokesDock");
      strokes && !strokes->isHidden() && !strokes->isFloating() && !strokes->visibleRegion().isEmpty())
    upperHeight = strokes->height();
  const int total = std::max(upperHeight, head->minimumSizeHint().height()) + lower->height();
  // Beside Photo the upper group shows the Strokes list, which grows with every stroke: the Photo
  // panel keeps its natural height and the list takes the rest of the column.
  if (lower->objectName() == "photoDock") height = std::max(height, total - lower->sizeHint().height());
  window_.resizeDocks({head, lower}, {height, std::max(total - height, lower->minimumSizeHint().height())}, Qt::Vertical);
}

}  // namespace hairdig
