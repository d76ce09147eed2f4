#include "model/commands/SetLayerDisplayCommand.h"

#include "model/Document.h"

#include <stdexcept>

namespace hairdig {

void SetLayerDisplayCommand::redo(Document& doc) {
  const Layer* l = doc.find(id_);
  if (!l) throw std::out_of_range("SetLayerDisplayCommand: layer vanished");
  previous_ = l->display;
  doc.setLayerDisplay(id_, display_);
}

void SetLayerDisplayCommand::undo(Document& doc) { doc.setLayerDisplay(id_, previous_); }

bool SetLayerDisplayCommand::mergeWith(const Command& next) {
  const auto* n = dynamic_cast<const SetLayerDisplayCommand*>(&next);
  if (!n || n->id_ != id_) return false;
  display_ = n->display_;   // keep our previous_, take the newest value
  return true;
}

}  // namespace hairdig
