#include "model/commands/LayerUpdateCommand.h"

#include "model/Document.h"

#include <stdexcept>

namespace hairdig {

void LayerUpdateCommand::redo(Document& doc) {
  for (LayerUpdate& u : updates_) {
    if (u.add) {
      u.layer.id = doc.insertLayer(u.layer);
    } else {
      const Layer* l = doc.find(u.layer.id);
      if (!l) throw std::out_of_range("LayerUpdateCommand: layer vanished");
      u.previous = l->data;
      doc.setLayerData(u.layer.id, u.layer.data);
    }
  }
}

void LayerUpdateCommand::undo(Document& doc) {
  for (auto it = updates_.rbegin(); it != updates_.rend(); ++it) {
    if (it->add) doc.takeLayer(it->layer.id);
    else doc.setLayerData(it->layer.id, it->previous);
  }
}

bool LayerUpdateCommand::mergeWith(const Command& next) {
  const auto* u = dynamic_cast<const LayerUpdateCommand*>(&next);
  if (!u || token_ == 0 || u->token_ != token_) return false;
  // `next` has been redone: its additions carry their ids and its replacements their previous data.
  updates_.insert(updates_.end(), u->updates_.begin(), u->updates_.end());
  return true;
}

std::vector<LayerId> LayerUpdateCommand::layerIds() const {
  std::vector<LayerId> ids;
  for (const LayerUpdate& u : updates_) ids.push_back(u.layer.id);
  return ids;
}

}  // namespace hairdig
