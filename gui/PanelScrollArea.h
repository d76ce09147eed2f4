// PanelScrollArea: a dock panel that scrolls vertically when its dock is short instead of
// squashing its rows (labels clipped to a few pixels, cut-off hints). It asks its dock column for
// no more width than the panel's minimum (plus the scroll bar), so putting a panel in one never
// widens the shared right column; it may shrink to `minimumHeight` pixels.
#pragma once

#include <QScrollArea>

namespace hairdig {

class PanelScrollArea : public QScrollArea {
  Q_OBJECT

 public:
  // Takes ownership of panel. minimumHeight in pixels (< 0: six text lines).
  explicit PanelScrollArea(QWidget* panel, int minimumHeight = -1, QWidget* parent = nullptr);

  QSize minimumSizeHint() const override;   // the panel's minimum width + scroll bar, minimumHeight
  QSize sizeHint() const override;          // the same width; the panel's natural height

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;   // follows the panel's layout changes

 private:
  int minimumHeight_ = 0;
};

}  // namespace hairdig
