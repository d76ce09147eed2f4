#include "gui/PanelScrollArea.h"

#include <QCoreApplication>
#include <QEvent>
#include <QLayout>
#include <QStyle>

#include <algorithm>

namespace hairdig {

PanelScrollArea::PanelScrollArea(QWidget* panel, int minimumHeight, QWidget* parent)
    : QScrollArea(parent), minimumHeight_(minimumHeight >= 0 ? minimumHeight : 6 * fontMetrics().height()) {
  setWidget(panel);
  setWidgetResizable(true);
  setFrameShape(QFrame::NoFrame);
  setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  setVerticalScrollBarPolicy(Qt::ScrollBarAsNeeded);
}

bool PanelScrollArea::eventFilter(QObject* watched, QEvent* event) {
  // When the panel's contents change (texts, rows) the dock asks again for the size hints and the
  // panel gets its new height for its width at once (QScrollArea re-lays out its widget only on
  // resizes and on its own LayoutRequest, not on the widget's).
  if (watched == widget() && event->type() == QEvent::LayoutRequest) {
    if (QLayout* l = widget()->layout()) l->activate();
    QEvent relayout(QEvent::LayoutRequest);
    QCoreApplication::sendEvent(this, &relayout);
    updateGeometry();
  }
  return QScrollArea::eventFilter(watched, event);
}

QSize PanelScrollArea::minimumSizeHint() const {
  const int inner = widget() ? widget()->minimumSizeHint().width() : 0;
  const int bar = style()->pixelMetric(QStyle::PM_ScrollBarExtent, nullptr, this);
  return {inner + bar + 2 * frameWidth(), minimumHeight_};
}

QSize PanelScrollArea::sizeHint() const {
  const QSize m = minimumSizeHint();
  int inner = widget() ? widget()->sizeHint().height() : m.height();
  // Word-wrapped rows: the height the panel needs at the width it has.
  if (widget() && widget()->hasHeightForWidth() && viewport()->width() > 0)
    inner = std::max(inner, widget()->heightForWidth(viewport()->width()));
  return {m.width(), std::max(m.height(), inner + 2 * frameWidth())};
}

}  // namespace hairdig
