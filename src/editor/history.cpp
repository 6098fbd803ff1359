#include "rigforge/editor/history.hpp"

namespace rigforge::editor {

History::History(size_t limit) : limit_(limit == 0 ? 1 : limit) {}

Status History::execute(Document& document, std::unique_ptr<Command> command) {
  if (!command) return makeError(ErrorCode::kUsage, "history: expected a command, found none");
  if (Status status = command->apply(document); !status) return status;
  ++document.revision;
  if (saved_ > position_) saved_ = -1;  // the saved state was undone and is now overwritten
  undone_.clear();
  if (!done_.empty() && done_.back()->absorb(*command)) {
    if (saved_ == position_) saved_ = -1;  // the last step changed after the save
    return {};
  }
  done_.push_back(std::move(command));
  ++position_;
  if (done_.size() > limit_) done_.pop_front();
  return {};
}

bool History::undo(Document& document) {
  if (done_.empty()) return false;
  std::unique_ptr<Command> command = std::move(done_.back());
  done_.pop_back();
  command->revert(document);
  ++document.revision;
  undone_.push_back(std::move(command));
  --position_;
  return true;
}

bool History::redo(Document& document) {
  if (undone_.empty()) return false;
  if (!undone_.back()->apply(document)) return false;
  ++document.revision;
  done_.push_back(std::move(undone_.back()));
  undone_.pop_back();
  ++position_;
  return true;
}

std::string History::undoLabel() const { return done_.empty() ? "" : done_.back()->label(); }

std::string History::redoLabel() const { return undone_.empty() ? "" : undone_.back()->label(); }

void History::markSaved() { saved_ = position_; }

}  // namespace rigforge::editor
