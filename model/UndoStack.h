// UndoStack: a linear history of Commands over one Document, with a clean index for
// "modified" tracking. push() runs the command's redo() and drops any redo tail.
#pragma once

#include "model/Command.h"

#include <functional>
#include <memory>
#include <vector>

namespace hairdig {

class UndoStack {
 public:
  explicit UndoStack(Document& doc) : doc_(doc) {}

  void push(std::unique_ptr<Command> cmd);
  bool canUndo() const { return index_ > 0; }
  bool canRedo() const { return index_ < commands_.size(); }
  void undo();
  void redo();
  std::size_t count() const { return commands_.size(); }
  std::size_t index() const { return index_; }   // number of commands applied
  std::string undoText() const;
  std::string redoText() const;
  const Command& command(std::size_t i) const { return *commands_.at(i); }
  void setClean() { clean_ = index_; }
  bool isClean() const { return clean_ == index_; }
  void clear();
  void setChangedCallback(std::function<void()> cb) { changed_ = std::move(cb); }

 private:
  Document& doc_;
  std::vector<std::unique_ptr<Command>> commands_;
  std::size_t index_ = 0;
  std::size_t clean_ = 0;
  std::function<void()> changed_;
};

}  // namespace hairdig
