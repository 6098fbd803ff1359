#include "rigforge/editor/retarget_commands.hpp"

namespace rigforge::editor {

Status SetRetargetSetup::apply(Document& document) {
  previous_ = document.retarget;
  document.retarget = setup_;
  return {};
}

void SetRetargetSetup::revert(Document& document) { document.retarget = previous_; }

bool SetRetargetSetup::absorb(const Command& next) {
  const auto* same = dynamic_cast<const SetRetargetSetup*>(&next);
  if (same == nullptr || same->what_ != what_) return false;
  setup_ = same->setup_;
  return true;
}

}  // namespace rigforge::editor
