// StrokePanel: the Strokes dock of the photo workflow. One row per stroke of the document, in
// order: for a guide stroke the retrieved example as a thumbnail (the example's projected strands
// with its best matching strand highlighted in the stroke's label colour and the user's stroke
// dashed over it, as thesis Fig. 5.3), the example's name, the strand and the mean distance; for an
// example stroke (ponytail curve) its re-projection state. Buttons reverse or delete the selected
// stroke; a status line tells how fresh the combined result is, with Update when it is stale.
#pragma once

#include "model/Camera.h"
#include "model/Hairstyle.h"
#include "model/Stroke2D.h"

#include <QColor>
#include <QImage>
#include <QString>
#include <QVector>
#include <QWidget>

class QLabel;
class QListWidget;
class QPushButton;

namespace hairdig {

struct StrokePanelEntry {
  QImage thumbnail;
  QString title;
  QString detail;
  QColor color;
  // The result does not follow this stroke (StrokeCheck): the entry is marked red, with why.
  bool notFollowed = false;
  QString checkText;
};

// The Fig. 5.3 thumbnail: the example's strands projected with the camera, cropped to them and
// the stroke, on the dimmed photo (may be null); best strand in `color`, the stroke dashed white.
QImage retrievalThumbnail(const Hairstyle& example, int bestStrand, const Camera& camera, const Stroke2D& stroke,
                          const QColor& color, int size, const QImage& photo);

class StrokePanel : public QWidget {
  Q_OBJECT

 public:
  explicit StrokePanel(QWidget* parent = nullptr);
  void setEntries(const QVector<StrokePanelEntry>& entries);
  int count() const;
  void setSelected(int index);
  int selected() const;
  void setStatus(const QString& text, bool stale);
  // Whether entry `index` carries the red "not followed" mark.
  bool isMarkedNotFollowed(int index) const;
  QString statusText() const;
  QPushButton* updateButton() const { return update_; }

 signals:
  void strokeSelected(int index);
  void reverseRequested(int index);
  void deleteRequested(int index);
  void clearRequested();
  void updateRequested();

 private:
  QListWidget* list_;
  QLabel* status_;
  QPushButton *reverse_, *delete_, *clear_, *update_;
  bool filling_ = false;
};

}  // namespace hairdig
