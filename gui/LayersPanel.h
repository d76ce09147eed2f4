// LayersPanel: the list of every dataset of the Document (a view; it never owns data). One row per
// layer: visibility check box and name (double-click renames; the tooltip tells kind and source),
// colour mode (hairstyles and clouds; other kinds show their kind there), opacity slider. Every change is a Command handed to the push callback (undoable); rows
// follow the document through its observer, so undo/redo and loads show up here at once.
#pragma once

#include "model/Command.h"
#include "model/Document.h"

#include <QWidget>

#include <functional>
#include <memory>

class QTreeWidget;
class QTreeWidgetItem;
class QToolButton;

namespace hairdig {

class LayersPanel : public QWidget {
  Q_OBJECT

 public:
  using Push = std::function<void(std::unique_ptr<Command>)>;
  LayersPanel(Document& doc, Push push, QWidget* parent = nullptr);
  ~LayersPanel() override;

  // The selected layer, 0 when none.
  LayerId currentLayer() const;
  void setCurrentLayer(LayerId id);
  QTreeWidget* tree() const { return tree_; }
  // The colour modes offered for a layer kind (first = default); empty = no choice.
  static QStringList colorModes(LayerKind kind);
  // What the Colour column says for a layer without colour modes (greyed; the tooltip says more):
  // "shaded" (heads, meshes), "image" (photos), "Fields panel" (fields).
  static QString fixedColourText(LayerKind kind);

 signals:
  void currentLayerChanged(LayerId id);
  void exportRequested(LayerId id);

 private:
  void rebuild();
  void refreshRow(const Layer& layer);
  QTreeWidgetItem* itemFor(LayerId id) const;
  void changeDisplay(LayerId id, const std::function<void(LayerDisplay&)>& edit);

  Document& doc_;
  Push push_;
  int observer_ = 0;
  QTreeWidget* tree_ = nullptr;
  QToolButton* removeButton_ = nullptr;
  QToolButton* exportButton_ = nullptr;
  bool updating_ = false;
};

}  // namespace hairdig
