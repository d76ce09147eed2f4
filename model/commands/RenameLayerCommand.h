// Renames a layer.
#pragma once

#include "model/Command.h"
#include "model/Layer.h"

namespace hairdig {

class RenameLayerCommand final : public Command {
 public:
  RenameLayerCommand(LayerId id, std::string name) : id_(id), name_(std::move(name)) {}
  void redo(Document& doc) override;
  void undo(Document& doc) override;
  std::string text() const override { return "Rename to " + name_; }

 private:
  LayerId id_;
  std::string name_, previous_;
};

}  // namespace hairdig
