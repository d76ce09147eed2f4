// Command: one undoable edit of a Document (plain C++; the GUI wraps each in a QUndoCommand).
// redo() applies the edit (also the first time), undo() restores the exact previous state.
// mergeWith() lets a drag fold into one step: return true after absorbing `next`.
#pragma once

#include <memory>
#include <string>

namespace hairdig {

class Document;

class Command {
 public:
  virtual ~Command() = default;
  virtual void redo(Document& doc) = 0;
  virtual void undo(Document& doc) = 0;
  virtual std::string text() const = 0;
  // Commands with the same non-negative id may merge consecutive pushes.
  virtual int mergeId() const { return -1; }
  virtual bool mergeWith(const Command& /*next*/) { return false; }
};

}  // namespace hairdig
