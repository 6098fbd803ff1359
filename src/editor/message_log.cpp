#include "rigforge/editor/message_log.hpp"

namespace rigforge::editor {

const char* toString(LogLevel level) {
  switch (level) {
    case LogLevel::kInfo:
      return "info";
    case LogLevel::kWarning:
      return "warning";
    case LogLevel::kError:
      return "error";
  }
  return "info";
}

void MessageLog::add(LogLevel level, std::string text) {
  if (level == LogLevel::kError) ++errors_;
  messages_.push_back(LogMessage{level, std::move(text)});
  if (messages_.size() > limit_) messages_.pop_front();
}

}  // namespace rigforge::editor
