#pragma once

#include <cstddef>
#include <deque>
#include <string>

namespace rigforge::editor {

// How much a log message matters.
enum class LogLevel { kInfo, kWarning, kError };

const char* toString(LogLevel level);

// One line of the log panel.
struct LogMessage {
  LogLevel level = LogLevel::kInfo;
  std::string text;  // one line: "walk.bvh:812: expected 96 channel values, found 95"
};

// What the editor tells the user as it works: files opened and saved, warnings of importers, errors of
// commands and jobs. It keeps the newest `limit` messages.
class MessageLog {
 public:
  explicit MessageLog(size_t limit = 1000) : limit_(limit == 0 ? 1 : limit) {}

  void add(LogLevel level, std::string text);
  void info(std::string text) { add(LogLevel::kInfo, std::move(text)); }
  void warning(std::string text) { add(LogLevel::kWarning, std::move(text)); }
  void error(std::string text) { add(LogLevel::kError, std::move(text)); }

  const std::deque<LogMessage>& messages() const { return messages_; }
  // Errors added since the log was made (also those dropped beyond the limit).
  size_t errorCount() const { return errors_; }

 private:
  size_t limit_;
  std::deque<LogMessage> messages_;
  size_t errors_ = 0;
};

}  // namespace rigforge::editor
