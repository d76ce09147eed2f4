#include "model/commands/SetStrokesCommand.h"

#include "model/Document.h"

namespace hairdig {

void SetStrokesCommand::redo(Document& doc) {
  previous_ = doc.strokes();
  doc.setStrokes(strokes_);
}

void SetStrokesCommand::undo(Document& doc) { doc.setStrokes(previous_); }

}  // namespace hairdig
