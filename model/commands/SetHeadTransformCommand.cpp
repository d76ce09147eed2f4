#include "model/commands/SetHeadTransformCommand.h"

#include "model/Document.h"

#include <stdexcept>

namespace hairdig {

void SetHeadTransformCommand::redo(Document& doc) {
  const Layer* l = doc.find(id_);
  auto head = l ? l->get<HeadModel>() : nullptr;
  if (!head) throw std::out_of_range("SetHeadTransformCommand: head layer vanished");
  previous_ = head;
  auto moved = std::make_shared<HeadModel>(*head);
  moved->transform = transform_;
  doc.setLayerData(id_, std::shared_ptr<const HeadModel>(std::move(moved)));
}

void SetHeadTransformCommand::undo(Document& doc) { doc.setLayerData(id_, previous_); }

bool SetHeadTransformCommand::mergeWith(const Command& next) {
  const auto* n = dynamic_cast<const SetHeadTransformCommand*>(&next);
  if (!n || n->id_ != id_ || n->text_ != text_) return false;
  transform_ = n->transform_;   // keep our previous_ (the state before the first nudge)
  return true;
}

}  // namespace hairdig
