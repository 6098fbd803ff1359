#pragma once

#include <string>

#include "rigforge/core/result.hpp"
#include "rigforge/editor/document.hpp"

namespace rigforge::editor {

// One edit of the document that can be undone. Every change the editor makes goes through a command run by
// the History, so the document is only ever changed by apply and revert.
class Command {
 public:
  virtual ~Command() = default;

  // What the edit is called in the Edit menu ("Select LeftFoot", "Move LeftFoot").
  virtual std::string label() const = 0;
  // Makes the edit. On failure the document is unchanged and the error says why.
  virtual Status apply(Document& document) = 0;
  // Undoes the last successful apply exactly; the document is as apply found it (apply may then run again).
  virtual void revert(Document& document) = 0;
  // Folds `next`, applied right after this command, into this one, so that a drag or a slider is one undo
  // step: afterwards revert undoes both. False (the default) when the two are different edits.
  virtual bool absorb(const Command& next) {
    (void)next;
    return false;
  }
};

}  // namespace rigforge::editor
