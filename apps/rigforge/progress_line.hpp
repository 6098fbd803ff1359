#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <string_view>
#include <thread>

#include "rigforge/core/progress.hpp"

namespace rigforge::cli {

// Shows "rigforge: <label> … 2.4 s" on stderr while a long step runs, but only when stderr is a terminal and
// only once the step has taken more than a second, with the step's progress when it reports any
// ("… 2.4 s, 42 % heat weights"); the line is cleared when the ProgressLine goes out of scope. Scripts and
// CI logs see nothing.
class ProgressLine {
 public:
  explicit ProgressLine(std::string label);
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  // A callback for the step's options (`options.progress`) that puts its fraction and stage on the line; it
  // never cancels. It refers to this ProgressLine, which must outlive the step.
  ProgressCallback callback();

 private:
  void show();
  bool record(float fraction, std::string_view stage);

  std::string label_;
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool done_ = false;
  bool printed_ = false;
  float fraction_ = -1.0f;  // last reported, 0–1; negative before the first report
  std::string stage_;       // last reported
  std::thread thread_;
};

}  // namespace rigforge::cli
