// Adds a layer (e.g. an imported scan or a pipeline result); undo removes it again.
#pragma once

#include "model/Command.h"
#include "model/Layer.h"

namespace hairdig {

class AddLayerCommand final : public Command {
 public:
  explicit AddLayerCommand(Layer layer, int position = -1) : layer_(std::move(layer)), position_(position) {}
  void redo(Document& doc) override;
  void undo(Document& doc) override;
  std::string text() const override { return "Add " + layer_.name; }
  LayerId layerId() const { return layer_.id; }

 private:
  Layer layer_;
  int position_;
};

}  // namespace hairdig
