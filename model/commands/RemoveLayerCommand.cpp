#include "model/commands/RemoveLayerCommand.h"

#include "model/Document.h"

namespace hairdig {

void RemoveLayerCommand::redo(Document& doc) { removed_ = doc.takeLayer(id_, &position_); }

void RemoveLayerCommand::undo(Document& doc) { doc.insertLayer(removed_, position_); }

}  // namespace hairdig
