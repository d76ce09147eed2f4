// Replaces a layer's data (a new hairstyle after a cut, a moved head, a re-run result);
// undo restores the previous data pointer.
#pragma once

#include "model/Command.h"
#include "model/Layer.h"

namespace hairdig {

class SetLayerDataCommand final : public Command {
 public:
  SetLayerDataCommand(LayerId id, LayerData data, std::string text)
      : id_(id), data_(std::move(data)), text_(std::move(text)) {}
  void redo(Document& doc) override;
  void undo(Document& doc) override;
  std::string text() const override { return text_; }

 private:
  LayerId id_;
  LayerData data_;
  LayerData previous_;
  std::string text_;
};

}  // namespace hairdig
