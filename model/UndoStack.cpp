#include "model/UndoStack.h"

#include "model/Document.h"

namespace hairdig {

void UndoStack::push(std::unique_ptr<Command> cmd) {
  cmd->redo(doc_);
  commands_.resize(index_);
  if (clean_ > index_) clean_ = static_cast<std::size_t>(-1);   // the clean state is gone
  if (!commands_.empty() && index_ != clean_ && cmd->mergeId() >= 0 &&
      commands_.back()->mergeId() == cmd->mergeId() && commands_.back()->mergeWith(*cmd)) {
    if (changed_) changed_();
    return;
  }
  commands_.push_back(std::move(cmd));
  index_ = commands_.size();
  if (changed_) changed_();
}

void UndoStack::undo() {
  if (!canUndo()) return;
  commands_[--index_]->undo(doc_);
  if (changed_) changed_();
}

void UndoStack::redo() {
  if (!canRedo()) return;
  commands_[index_++]->redo(doc_);
  if (changed_) changed_();
}

std::string UndoStack::undoText() const { return canUndo() ? commands_[index_ - 1]->text() : std::string(); }
std::string UndoStack::redoText() const { return canRedo() ? commands_[index_]->text() : std::string(); }

void UndoStack::clear() {
  commands_.clear();
  index_ = clean_ = 0;
  if (changed_) changed_();
}

}  // namespace hairdig
