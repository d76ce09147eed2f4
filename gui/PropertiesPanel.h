// PropertiesPanel: the Properties dock: what was picked in the 3-D view, as property / value
// rows: for a strand its index, point count, length, root, tip, the picked point and thickness;
// for a cloud point its position, orientation, normal, confidence, label and colour. Empty: a
// hint row saying how to pick.
#pragma once

#include "model/Layer.h"

#include <QTreeWidget>

namespace hairdig {

struct PickHit;

class PropertiesPanel : public QTreeWidget {
  Q_OBJECT

 public:
  explicit PropertiesPanel(QWidget* parent = nullptr);

  void showNothing();
  // The rows of a picked strand (hit.element) or cloud point of `layer`.
  void showPick(const Layer& layer, const PickHit& hit);
};

}  // namespace hairdig
