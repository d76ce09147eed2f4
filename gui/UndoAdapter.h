// UndoAdapter: a QUndoStack that mirrors the model's UndoStack, so Qt's undo actions, shortcuts
// and QUndoView drive the Qt-free history. Every user edit is pushed here: the model stack runs
// and owns the Command; the QUndoStack holds one light proxy per model entry whose undo()/redo()
// step the model stack. A push the model merged into its top entry (a slider drag) is merged
// into the top proxy too, so both stacks always have the same length, index and clean state.
#pragma once

#include "model/Command.h"

#include <QObject>

#include <memory>

class QUndoStack;

namespace hairdig {

class UndoStack;

class UndoAdapter : public QObject {
  Q_OBJECT

 public:
  UndoAdapter(UndoStack& model, QObject* parent = nullptr);
  ~UndoAdapter() override;

  QUndoStack* qtStack() const { return qt_; }
  UndoStack& model() const { return model_; }
  // Runs the command (its redo()) and records it. Exceptions of the command propagate (nothing is
  // recorded then).
  void push(std::unique_ptr<Command> cmd);
  void setClean();
  bool isClean() const;
  // Forgets the whole history (a new or loaded document).
  void clear();

 private:
  UndoStack& model_;
  QUndoStack* qt_;
};

}  // namespace hairdig
