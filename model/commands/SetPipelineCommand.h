// Replaces the document's pipeline steps (the headless script "Save pipeline" writes); used as a
// part of the MacroCommand of a workflow step so undoing the step also forgets it in the script.
#pragma once

#include "model/Command.h"
#include "model/Document.h"

#include <vector>

namespace hairdig {

class SetPipelineCommand final : public Command {
 public:
  explicit SetPipelineCommand(std::vector<PipelineStep> steps) : steps_(std::move(steps)) {}
  void redo(Document& doc) override;
  void undo(Document& doc) override;
  std::string text() const override { return "Record pipeline step"; }

 private:
  std::vector<PipelineStep> steps_, previous_;
};

}  // namespace hairdig
