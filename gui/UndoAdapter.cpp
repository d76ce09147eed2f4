#include "gui/UndoAdapter.h"

#include "model/UndoStack.h"

#include <QUndoCommand>
#include <QUndoStack>

namespace hairdig {

namespace {

// Mirrors one entry of the model stack; the first redo() (QUndoStack::push) is the model's push.
class Proxy final : public QUndoCommand {
 public:
  Proxy(UndoStack& model, const QString& text, bool merged) : QUndoCommand(text), model_(model), merged_(merged) {}
  void redo() override {
    if (first_) {
      first_ = false;
      return;
    }
    model_.redo();
  }
  void undo() override { model_.undo(); }
  int id() const override { return 1; }
  bool mergeWith(const QUndoCommand* other) override { return static_cast<const Proxy*>(other)->merged_; }

 private:
  UndoStack& model_;
  bool merged_;
  bool first_ = true;
};

}  // namespace

UndoAdapter::UndoAdapter(UndoStack& model, QObject* parent) : QObject(parent), model_(model), qt_(new QUndoStack(this)) {}

UndoAdapter::~UndoAdapter() = default;

void UndoAdapter::push(std::unique_ptr<Command> cmd) {
  const QString text = QString::fromStdString(cmd->text());
  const std::size_t before = model_.index();
  model_.push(std::move(cmd));
  const bool merged = model_.index() == before;
  qt_->push(new Proxy(model_, text, merged));
}

void UndoAdapter::setClean() {
  model_.setClean();
  qt_->setClean();
}

bool UndoAdapter::isClean() const { return qt_->isClean(); }

void UndoAdapter::clear() {
  qt_->clear();
  model_.clear();
}

}  // namespace hairdig
