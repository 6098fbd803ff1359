#include "progress_line.hpp"

#include <unistd.h>

#include <cstdio>

namespace rigforge::cli {

ProgressLine::ProgressLine(std::string label)
    : label_(std::move(label)), start_(std::chrono::steady_clock::now()) {
  if (::isatty(STDERR_FILENO) == 1) thread_ = std::thread([this] { show(); });
}

ProgressLine::~ProgressLine() {
  {
    std::lock_guard lock(mutex_);
    done_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
  if (printed_) std::fprintf(stderr, "\r\033[K");
}

ProgressCallback ProgressLine::callback() {
  return [this](float fraction, std::string_view stage) { return record(fraction, stage); };
}

bool ProgressLine::record(float fraction, std::string_view stage) {
  std::lock_guard lock(mutex_);
  fraction_ = fraction;
  stage_.assign(stage);
  return true;
}

void ProgressLine::show() {
  std::unique_lock lock(mutex_);
  if (wake_.wait_for(lock, std::chrono::seconds(1), [this] { return done_; })) return;
  while (!done_) {
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (fraction_ < 0.0f) {
      std::fprintf(stderr, "\rrigforge: %s … %.1f s", label_.c_str(), seconds);
    } else {
      std::fprintf(stderr, "\rrigforge: %s … %.1f s, %.0f %% %s\033[K", label_.c_str(), seconds,
                   100.0f * fraction_, stage_.c_str());
    }
    std::fflush(stderr);
    printed_ = true;
    wake_.wait_for(lock, std::chrono::milliseconds(200), [this] { return done_; });
  }
}

}  // namespace rigforge::cli
