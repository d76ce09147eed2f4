// Removes a layer; undo puts it back at the same position with the same id.
#pragma once

#include "model/Command.h"
#include "model/Layer.h"

namespace hairdig {

class RemoveLayerCommand final : public Command {
 public:
  explicit RemoveLayerCommand(LayerId id) : id_(id) {}
  void redo(Document& doc) override;
  void undo(Document& doc) override;
  std::string text() const override { return "Remove " + (removed_.name.empty() ? "layer" : removed_.name); }

 private:
  LayerId id_;
  Layer removed_;
  int position_ = -1;
};

}  // namespace hairdig
