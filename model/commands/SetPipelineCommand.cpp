#include "model/commands/SetPipelineCommand.h"

namespace hairdig {

void SetPipelineCommand::redo(Document& doc) {
  previous_ = doc.pipeline();
  doc.setPipeline(steps_);
}

void SetPipelineCommand::undo(Document& doc) { doc.setPipeline(previous_); }

}  // namespace hairdig
