#pragma once

#include <string>

#include "rigforge/editor/command.hpp"

namespace rigforge::editor {

// Replaces the retarget panel's setup (chain map and options). `what` names the edit ("Limb scale", "Drop
// arm.L"); successive edits of the same `what` fold into one undo step, so dragging a slider is undone at
// once.
class SetRetargetSetup : public Command {
 public:
  SetRetargetSetup(RetargetSetup setup, std::string what)
      : setup_(std::move(setup)), what_(std::move(what)) {}
  std::string label() const override { return what_; }
  Status apply(Document& document) override;
  void revert(Document& document) override;
  bool absorb(const Command& next) override;

 private:
  RetargetSetup setup_;
  std::string what_;
  RetargetSetup previous_;
};

}  // namespace rigforge::editor
