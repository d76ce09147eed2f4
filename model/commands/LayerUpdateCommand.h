// Adds layers and / or replaces the data of existing layers as one undoable edit: the derived
// results of the photo workflow (the combined hairstyle of the strokes, the re-projected sketched
// examples, the head the result grows on). A token ties the update to the edit that asked for it:
// a StrokeEditCommand, or a LayerUpdateCommand (a mask edit), with the same token absorbs the
// update (UndoStack merge), so one undo step removes a stroke or a mask edit together with the
// result it produced.
#pragma once

#include "model/Command.h"
#include "model/Layer.h"

#include <cstdint>
#include <vector>

namespace hairdig {

struct LayerUpdate {
  // add = true: `layer` is inserted (id 0 = a new id is assigned, kept for redo);
  // add = false: the layer with layer.id gets layer.data (name and display stay).
  Layer layer;
  bool add = false;
  LayerData previous;   // filled by redo() for a replacement
};

class LayerUpdateCommand final : public Command {
 public:
  static constexpr int kMergeId = 7;
  LayerUpdateCommand(std::vector<LayerUpdate> updates, std::string text, std::uint64_t token = 0)
      : updates_(std::move(updates)), text_(std::move(text)), token_(token) {}
  void redo(Document& doc) override;
  void undo(Document& doc) override;
  std::string text() const override { return text_; }
  int mergeId() const override { return kMergeId; }
  // Absorbs a later LayerUpdateCommand with this command's (non-zero) token.
  bool mergeWith(const Command& next) override;
  std::uint64_t token() const { return token_; }
  // After redo(): the ids of the layers, in the order given (new ids for additions).
  std::vector<LayerId> layerIds() const;

 private:
  std::vector<LayerUpdate> updates_;
  std::string text_;
  std::uint64_t token_;
};

}  // namespace hairdig
