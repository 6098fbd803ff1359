#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

namespace rigforge::cli {

// Shows "rigforge: <label> … 2.4 s" on stderr while a long step runs, but only when stderr is a terminal and
// only once the step has taken more than a second; the line is cleared when the ProgressLine goes out of
// scope. Scripts and CI logs see nothing.
class ProgressLine {
 public:
  explicit ProgressLine(std::string label);
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

 private:
  void show();

  std::string label_;
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool done_ = false;
  bool printed_ = false;
  std::thread thread_;
};

}  // namespace rigforge::cli
