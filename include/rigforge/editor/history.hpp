#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "rigforge/editor/command.hpp"

namespace rigforge::editor {

// The undo and redo stacks of a document. `execute` applies a command and keeps it (folding it into the last
// one when that absorbs it); a new command clears what was undone; the oldest commands are dropped beyond
// `limit`. It also knows whether the document differs from what was last saved, for the question on quit.
class History {
 public:
  explicit History(size_t limit = 256);

  // Applies `command` to `document`; on failure nothing is kept and the document is unchanged.
  Status execute(Document& document, std::unique_ptr<Command> command);
  // Reverts the last applied command; false when there is none.
  bool undo(Document& document);
  // Applies the last undone command again; false when there is none (or it no longer applies).
  bool redo(Document& document);

  bool canUndo() const { return !done_.empty(); }
  bool canRedo() const { return !undone_.empty(); }
  // Labels for the Edit menu, "" when there is nothing to undo or redo.
  std::string undoLabel() const;
  std::string redoLabel() const;
  size_t undoCount() const { return done_.size(); }

  // The document as it is now was saved (or opened).
  void markSaved();
  // The document differs from what was last marked saved.
  bool modified() const { return position_ != saved_; }

 private:
  size_t limit_;
  std::deque<std::unique_ptr<Command>> done_;
  std::vector<std::unique_ptr<Command>> undone_;
  std::int64_t position_ = 0;  // commands applied since the start, minus those undone
  std::int64_t saved_ = 0;     // position when last saved; -1 when that state cannot come back
};

}  // namespace rigforge::editor
