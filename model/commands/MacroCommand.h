// Several commands as one undo step ("New from example" adds a head, a hairstyle, a scan and the
// pipeline steps that made them; "Run capture" adds its result layers). redo() runs the parts in
// order, undo() undoes them in reverse.
#pragma once

#include "model/Command.h"

#include <memory>
#include <vector>

namespace hairdig {

class MacroCommand final : public Command {
 public:
  explicit MacroCommand(std::string text) : text_(std::move(text)) {}
  void add(std::unique_ptr<Command> part) { parts_.push_back(std::move(part)); }
  bool empty() const { return parts_.empty(); }
  void redo(Document& doc) override;
  void undo(Document& doc) override;
  std::string text() const override { return text_; }

 private:
  std::string text_;
  std::vector<std::unique_ptr<Command>> parts_;
};

}  // namespace hairdig
