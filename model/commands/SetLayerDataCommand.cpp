#include "model/commands/SetLayerDataCommand.h"

#include "model/Document.h"

#include <stdexcept>

namespace hairdig {

void SetLayerDataCommand::redo(Document& doc) {
  const Layer* l = doc.find(id_);
  if (!l) throw std::out_of_range("SetLayerDataCommand: layer vanished");
  previous_ = l->data;
  doc.setLayerData(id_, data_);
}

void SetLayerDataCommand::undo(Document& doc) { doc.setLayerData(id_, previous_); }

}  // namespace hairdig
