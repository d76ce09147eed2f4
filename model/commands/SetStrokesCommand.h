// Replaces the document's strokes: drawing, editing, reversing and erasing strokes are all this
// command with the new list (strokes are small; the whole list is the undo state).
#pragma once

#include "model/Command.h"
#include "model/Stroke2D.h"

#include <vector>

namespace hairdig {

class SetStrokesCommand final : public Command {
 public:
  SetStrokesCommand(std::vector<Stroke2D> strokes, std::string text)
      : strokes_(std::move(strokes)), text_(std::move(text)) {}
  void redo(Document& doc) override;
  void undo(Document& doc) override;
  std::string text() const override { return text_; }

 private:
  std::vector<Stroke2D> strokes_, previous_;
  std::string text_;
};

}  // namespace hairdig
