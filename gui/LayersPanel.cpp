#include "gui/LayersPanel.h"

#include "model/commands/RemoveLayerCommand.h"
#include "model/commands/RenameLayerCommand.h"
#include "model/commands/SetLayerDisplayCommand.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QSignalBlocker>
#include <QSlider>
#include <QToolButton>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace hairdig {

namespace {

enum Column { kName = 0, kColour, kOpacity, kColumns };

// Short enough for the Colour column: strands get one colour per strand, clouds one per label.
QString modeLabel(const QString& mode, LayerKind kind) {
  if (mode == "orientation") return "orientation";
  if (mode == "solid") return "solid";
  if (mode == "cluster") return kind == LayerKind::PointCloud ? "per label" : "per strand";
  if (mode == "scalar") return "scalar";
  if (mode == "file") return "from file";
  return mode;
}

QString roleSuffix(LayerRole r) {
  switch (r) {
    case LayerRole::Input: return {};
    case LayerRole::Intermediate: return " (intermediate)";
    case LayerRole::Result: return " (result)";
  }
  return {};
}

}  // namespace

QStringList LayersPanel::colorModes(LayerKind kind) {
  switch (kind) {
    case LayerKind::Hairstyle: return {"orientation", "solid", "cluster", "scalar", "file"};
    case LayerKind::PointCloud: return {"orientation", "solid", "cluster", "scalar", "file"};
    default: return {};
  }
}

QString LayersPanel::fixedColourText(LayerKind kind) {
  switch (kind) {
    case LayerKind::Head:
    case LayerKind::Mesh: return "shaded";
    case LayerKind::Photo: return "image";
    case LayerKind::VectorField:
    case LayerKind::ScalarField:
    case LayerKind::LabelField: return "Fields panel";
    default: return {};
  }
}

namespace {

QString fixedColourTip(LayerKind kind) {
  switch (kind) {
    case LayerKind::Head:
    case LayerKind::Mesh: return "A shaded surface in its own colour; only its opacity can be changed";
    case LayerKind::Photo: return "Shown in the photo view (Photo > Show photo view)";
    default: return "How the field is drawn (glyphs, streamlines, slice, iso-surface) is set in the Fields panel";
  }
}

}  // namespace

LayersPanel::LayersPanel(Document& doc, Push push, QWidget* parent)
    : QWidget(parent), doc_(doc), push_(std::move(push)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  tree_ = new QTreeWidget(this);
  tree_->setObjectName("layersTree");
  tree_->setColumnCount(kColumns);
  tree_->setHeaderLabels({"Layer", "Colour", "Opacity"});
  tree_->setRootIsDecorated(false);
  tree_->setUniformRowHeights(true);
  tree_->setAlternatingRowColors(true);
  tree_->header()->setStretchLastSection(false);
  tree_->header()->setSectionResizeMode(kName, QHeaderView::Stretch);
  tree_->header()->setSectionResizeMode(kColour, QHeaderView::Fixed);
  {
    // The Colour column fits the widest mode name, no wider: the layer names get the rest.
    QComboBox probe;
    for (const QString& m : colorModes(LayerKind::Hairstyle)) probe.addItem(modeLabel(m, LayerKind::Hairstyle));
    probe.setSizeAdjustPolicy(QComboBox::AdjustToContents);
    tree_->header()->resizeSection(kColour, probe.sizeHint().width() + 4);
  }
  tree_->header()->setSectionResizeMode(kOpacity, QHeaderView::Fixed);
  tree_->header()->resizeSection(kOpacity, 56);
  tree_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
  tree_->setToolTip("Tick to show or hide a layer; double-click a name to rename it.");
  layout->addWidget(tree_);

  auto* buttons = new QHBoxLayout;
  removeButton_ = new QToolButton(this);
  removeButton_->setText("Remove");
  removeButton_->setToolTip("Remove the selected layer (undoable)");
  exportButton_ = new QToolButton(this);
  exportButton_->setText("Export…");
  exportButton_->setToolTip("Write the selected layer to a file");
  buttons->addWidget(removeButton_);
  buttons->addWidget(exportButton_);
  buttons->addStretch(1);
  layout->addLayout(buttons);

  connect(removeButton_, &QToolButton::clicked, this, [this] {
    if (LayerId id = currentLayer()) push_(std::make_unique<RemoveLayerCommand>(id));
  });
  connect(exportButton_, &QToolButton::clicked, this, [this] {
    if (LayerId id = currentLayer()) emit exportRequested(id);
  });
  connect(tree_, &QTreeWidget::currentItemChanged, this, [this](QTreeWidgetItem*, QTreeWidgetItem*) {
    const LayerId id = currentLayer();
    removeButton_->setEnabled(id != 0);
    exportButton_->setEnabled(id != 0);
    if (!updating_) emit currentLayerChanged(id);
  });
  connect(tree_, &QTreeWidget::itemChanged, this, [this](QTreeWidgetItem* item, int column) {
    if (updating_ || column != kName) return;
    const LayerId id = item->data(kName, Qt::UserRole).toULongLong();
    const Layer* l = doc_.find(id);
    if (!l) return;
    const bool visible = item->checkState(kName) == Qt::Checked;
    const std::string name = item->text(kName).trimmed().toStdString();
    if (visible != l->display.visible) changeDisplay(id, [visible](LayerDisplay& d) { d.visible = visible; });
    if (!name.empty() && name != l->name) push_(std::make_unique<RenameLayerCommand>(id, name));
    else if (name.empty()) refreshRow(*l);
  });

  observer_ = doc_.addObserver([this](const DocumentChange& c) {
    if (c.kind == ChangeKind::LayerDisplayChanged || c.kind == ChangeKind::LayerChanged) {
      if (const Layer* l = doc_.find(c.layer)) {
        if (itemFor(c.layer)) {
          refreshRow(*l);
          return;
        }
      }
    }
    if (c.kind != ChangeKind::StrokesChanged) rebuild();
  });
  rebuild();
}

LayersPanel::~LayersPanel() { doc_.removeObserver(observer_); }

LayerId LayersPanel::currentLayer() const {
  QTreeWidgetItem* item = tree_->currentItem();
  return item ? item->data(kName, Qt::UserRole).toULongLong() : 0;
}

void LayersPanel::setCurrentLayer(LayerId id) {
  if (QTreeWidgetItem* item = itemFor(id)) tree_->setCurrentItem(item);
}

QTreeWidgetItem* LayersPanel::itemFor(LayerId id) const {
  for (int i = 0; i < tree_->topLevelItemCount(); ++i) {
    QTreeWidgetItem* item = tree_->topLevelItem(i);
    if (item->data(kName, Qt::UserRole).toULongLong() == id) return item;
  }
  return nullptr;
}

void LayersPanel::changeDisplay(LayerId id, const std::function<void(LayerDisplay&)>& edit) {
  const Layer* l = doc_.find(id);
  if (!l) return;
  LayerDisplay d = l->display;
  edit(d);
  push_(std::make_unique<SetLayerDisplayCommand>(id, d));
}

void LayersPanel::refreshRow(const Layer& layer) {
  QTreeWidgetItem* item = itemFor(layer.id);
  if (!item) return;
  updating_ = true;
  item->setText(kName, QString::fromStdString(layer.name));
  item->setCheckState(kName, layer.display.visible ? Qt::Checked : Qt::Unchecked);
  QString tip = QString("%1: %2%3").arg(QString::fromStdString(layer.name), layerKindName(layer.kind()), roleSuffix(layer.role));
  if (!layer.sourcePath.empty()) tip += "\nfrom " + QString::fromStdString(layer.sourcePath);
  item->setToolTip(kName, tip);
  if (!tree_->itemWidget(item, kColour)) {
    item->setText(kColour, fixedColourText(layer.kind()));
    item->setToolTip(kColour, fixedColourTip(layer.kind()));
    item->setForeground(kColour, tree_->palette().brush(QPalette::Disabled, QPalette::Text));
  }
  if (auto* combo = qobject_cast<QComboBox*>(tree_->itemWidget(item, kColour))) {
    const QSignalBlocker block(combo);
    const int i = combo->findData(QString::fromStdString(layer.display.colorMode));
    combo->setCurrentIndex(std::max(0, i));
  }
  if (auto* slider = qobject_cast<QSlider*>(tree_->itemWidget(item, kOpacity))) {
    const QSignalBlocker block(slider);
    slider->setValue(int(std::lround(layer.display.opacity * 100.f)));
  }
  updating_ = false;
}

void LayersPanel::rebuild() {
  const LayerId keep = currentLayer();
  updating_ = true;
  tree_->clear();
  for (const Layer& l : doc_.layers()) {
    auto* item = new QTreeWidgetItem(tree_);
    item->setFlags(item->flags() | Qt::ItemIsUserCheckable | Qt::ItemIsEditable);
    item->setData(kName, Qt::UserRole, QVariant::fromValue<qulonglong>(l.id));
    const LayerId id = l.id;
    const QStringList modes = colorModes(l.kind());
    if (!modes.isEmpty()) {
      auto* combo = new QComboBox;
      combo->setObjectName(QString("colourMode-%1").arg(id));
      for (const QString& m : modes) combo->addItem(modeLabel(m, l.kind()), m);
      combo->setToolTip("How the layer is coloured: orientation = |direction| as RGB, scalar = root-to-tip "
                        "(strands) or confidence (clouds), per strand / per label = one colour each, from file = the "
                        "colours stored in the file");
      connect(combo, &QComboBox::currentIndexChanged, this, [this, id, combo](int) {
        const std::string m = combo->currentData().toString().toStdString();
        changeDisplay(id, [m](LayerDisplay& d) { d.colorMode = m; });
      });
      tree_->setItemWidget(item, kColour, combo);
    }
    auto* slider = new QSlider(Qt::Horizontal);
    slider->setObjectName(QString("opacity-%1").arg(id));
    slider->setRange(5, 100);
    slider->setToolTip("Opacity");
    connect(slider, &QSlider::valueChanged, this, [this, id](int v) {
      changeDisplay(id, [v](LayerDisplay& d) { d.opacity = float(v) / 100.f; });
    });
    tree_->setItemWidget(item, kOpacity, slider);
  }
  updating_ = false;
  for (const Layer& l : doc_.layers()) refreshRow(l);
  updating_ = true;
  if (QTreeWidgetItem* item = itemFor(keep)) tree_->setCurrentItem(item);
  updating_ = false;
  const LayerId id = currentLayer();
  removeButton_->setEnabled(id != 0);
  exportButton_->setEnabled(id != 0);
}

}  // namespace hairdig
