#include "model/commands/RenameLayerCommand.h"

#include "model/Document.h"

#include <stdexcept>

namespace hairdig {

void RenameLayerCommand::redo(Document& doc) {
  const Layer* l = doc.find(id_);
  if (!l) throw std::out_of_range("RenameLayerCommand: layer vanished");
  previous_ = l->name;
  doc.setLayerName(id_, name_);
}

void RenameLayerCommand::undo(Document& doc) { doc.setLayerName(id_, previous_); }

}  // namespace hairdig
