#include "rigforge/editor/background_job.hpp"

namespace rigforge::editor {

JobThread::JobThread(std::string label, Work work)
    : label_(std::move(label)),
      progress_([this](float fraction, std::string_view stage) { return record(fraction, stage); }),
      thread_([this, work = std::move(work)] {
        work(progress_);
        finished_.store(true, std::memory_order_release);
      }) {}

JobThread::~JobThread() {
  cancel();
  wait();
}

std::string JobThread::stage() const {
  const std::lock_guard lock(stageMutex_);
  return stage_;
}

void JobThread::wait() {
  if (thread_.joinable()) thread_.join();
}

bool JobThread::record(float fraction, std::string_view stage) {
  fraction_.store(fraction, std::memory_order_relaxed);
  {
    const std::lock_guard lock(stageMutex_);
    if (stage_ != stage) stage_.assign(stage);
  }
  return !cancelRequested();
}

}  // namespace rigforge::editor
