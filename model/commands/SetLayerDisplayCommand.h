// Changes a layer's display settings (visibility, opacity, colour mode). Consecutive changes of
// the same layer merge into one undo step (an opacity slider drag is one edit).
#pragma once

#include "model/Command.h"
#include "model/Layer.h"

namespace hairdig {

class SetLayerDisplayCommand final : public Command {
 public:
  SetLayerDisplayCommand(LayerId id, LayerDisplay display) : id_(id), display_(std::move(display)) {}
  void redo(Document& doc) override;
  void undo(Document& doc) override;
  std::string text() const override { return "Change display"; }
  int mergeId() const override { return 1; }
  bool mergeWith(const Command& next) override;

 private:
  LayerId id_;
  LayerDisplay display_;
  LayerDisplay previous_;
};

}  // namespace hairdig
