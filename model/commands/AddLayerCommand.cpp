#include "model/commands/AddLayerCommand.h"

#include "model/Document.h"

namespace hairdig {

void AddLayerCommand::redo(Document& doc) { layer_.id = doc.insertLayer(layer_, position_); }

void AddLayerCommand::undo(Document& doc) {
  int pos = -1;
  doc.takeLayer(layer_.id, &pos);
  position_ = pos;
}

}  // namespace hairdig
