#include "model/commands/MacroCommand.h"

namespace hairdig {

void MacroCommand::redo(Document& doc) {
  for (auto& p : parts_) p->redo(doc);
}

void MacroCommand::undo(Document& doc) {
  for (auto it = parts_.rbegin(); it != parts_.rend(); ++it) (*it)->undo(doc);
}

}  // namespace hairdig
