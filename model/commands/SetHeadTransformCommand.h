// Moves a head layer: replaces its similarity transform (world = s R local + t), keeping mesh and
// scalp. Consecutive nudges of the same head (a spin-box drag, repeated arrow steps) merge into
// one undo step.
#pragma once

#include "model/Command.h"
#include "model/HeadModel.h"
#include "model/Layer.h"

#include <memory>

namespace hairdig {

class SetHeadTransformCommand final : public Command {
 public:
  SetHeadTransformCommand(LayerId id, const SimilarityTransform& transform, std::string text = "Move head")
      : id_(id), transform_(transform), text_(std::move(text)) {}
  void redo(Document& doc) override;
  void undo(Document& doc) override;
  std::string text() const override { return text_; }
  int mergeId() const override { return 2; }
  bool mergeWith(const Command& next) override;

 private:
  LayerId id_;
  SimilarityTransform transform_;
  std::string text_;
  std::shared_ptr<const HeadModel> previous_;
};

}  // namespace hairdig
