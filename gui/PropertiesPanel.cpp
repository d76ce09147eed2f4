#include "gui/PropertiesPanel.h"

#include "gui/Picking.h"
#include "gui/VectorText.h"

#include <QHeaderView>
#include <QLocale>

namespace hairdig {

PropertiesPanel::PropertiesPanel(QWidget* parent) : QTreeWidget(parent) {
  setObjectName("propertiesTree");
  setColumnCount(2);
  setHeaderLabels({"Property", "Value"});
  setRootIsDecorated(false);
  header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  showNothing();
}

void PropertiesPanel::showNothing() {
  clear();
  auto* hint = new QTreeWidgetItem(this, {"(nothing picked)", "click a strand or point in the viewport"});
  hint->setDisabled(true);
}

void PropertiesPanel::showPick(const Layer& l, const PickHit& hit) {
  clear();
  auto row = [this](const QString& k, const QString& v) { new QTreeWidgetItem(this, {k, v}); };
  row("layer", QString::fromStdString(l.name));
  const QLocale loc;
  if (auto h = l.get<Hairstyle>()) {
    const std::size_t s = hit.element;
    row("strand", QString("%1 of %2").arg(loc.toString(qulonglong(s))).arg(loc.toString(qulonglong(h->strandCount()))));
    row("points", QString::number(h->strandSize(s)));
    row("length", QString("%1 mm").arg(h->strandLength(s), 0, 'f', 1));
    row("root (mm)", vecText(h->root(s)));
    row("tip (mm)", vecText(h->tip(s)));
    row("picked point", QString("%1 at %2").arg(hit.point - h->strandBegin(s)).arg(vecText(hit.position)));
    if (h->hasThickness()) row("thickness", QString("%1 mm").arg(h->thickness()[hit.point], 0, 'f', 3));
  } else if (auto c = l.get<PointCloud>()) {
    const std::size_t i = hit.element;
    row("point", QString("%1 of %2").arg(loc.toString(qulonglong(i))).arg(loc.toString(qulonglong(c->size()))));
    row("position (mm)", vecText(c->positions[i]));
    if (c->hasOrientations()) row("orientation", vecText(c->orientations[i], 3));
    if (c->hasNormals()) row("normal", vecText(c->normals[i], 3));
    if (c->hasConfidence()) row("confidence", QString::number(c->confidence[i], 'f', 3));
    if (c->hasLabels()) {
      const int lab = c->labels[i];
      row("label", QString("%1%2").arg(lab).arg(lab == 0 ? " (hair)" : lab == 1 ? " (body)" : lab == 2 ? " (outlier)" : ""));
    }
    if (c->hasColors()) row("colour", vecText(c->colors[i], 3));
  }
}

}  // namespace hairdig
