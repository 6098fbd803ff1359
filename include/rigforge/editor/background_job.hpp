#pragma once

#include <atomic>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <utility>

#include "rigforge/core/progress.hpp"
#include "rigforge/core/result.hpp"

namespace rigforge::editor {

// The thread under a BackgroundJob, whatever its result: runs one function on a thread of its own, hands it
// a progress callback that keeps the last fraction and stage where the UI thread can read them, and answers
// false from that callback once cancel() was called. Destroying it cancels and joins, so the function never
// outlives it; a function that stops reporting keeps the destructor waiting until it returns.
class JobThread {
 public:
  using Work = std::function<void(const ProgressCallback& progress)>;

  // Starts `work` at once; `label` names the job for the UI ("Rigging HUMAN.blend").
  JobThread(std::string label, Work work);
  ~JobThread();
  JobThread(const JobThread&) = delete;
  JobThread& operator=(const JobThread&) = delete;

  const std::string& label() const { return label_; }
  float fraction() const { return fraction_.load(std::memory_order_relaxed); }  // last reported, 0–1
  std::string stage() const;  // last reported, empty before the first report
  // Makes every later progress report return false; the function then returns (a kCancelled error).
  void cancel() { cancelRequested_.store(true, std::memory_order_relaxed); }
  bool cancelRequested() const { return cancelRequested_.load(std::memory_order_relaxed); }
  bool finished() const { return finished_.load(std::memory_order_acquire); }  // the function returned
  // Blocks until the function returned. Called by the owner only (the thread that made the job).
  void wait();

 private:
  bool record(float fraction, std::string_view stage);

  std::string label_;
  std::atomic<float> fraction_{0.0f};
  std::atomic<bool> cancelRequested_{false};
  std::atomic<bool> finished_{false};
  mutable std::mutex stageMutex_;
  std::string stage_;          // guarded by stageMutex_
  ProgressCallback progress_;  // record(), handed to the function
  std::thread thread_;         // last: starts once every member above exists
};

// A long library call (rig, retarget, weights) run off the UI thread: `work` gets a progress callback to
// pass into the call's options (`options.progress = progress`), the UI polls fraction() and stage() each
// frame and may cancel(), and once finished() the result is taken exactly once. Neither copyable nor movable
// (the thread refers to it): the editor keeps jobs by pointer. Destroying a running job cancels and joins.
template <typename T>
class BackgroundJob {
 public:
  using Work = std::function<Result<T>(const ProgressCallback& progress)>;

  BackgroundJob(std::string label, Work work)
      : thread_(std::move(label), [this, work = std::move(work)](const ProgressCallback& progress) {
          result_.emplace(work(progress));
        }) {}

  const std::string& label() const { return thread_.label(); }
  float fraction() const { return thread_.fraction(); }
  std::string stage() const { return thread_.stage(); }
  void cancel() { thread_.cancel(); }
  bool cancelRequested() const { return thread_.cancelRequested(); }
  bool finished() const { return thread_.finished(); }
  void wait() { thread_.wait(); }

  // The function's result once finished, the first time only; nullopt while running and after it was taken.
  std::optional<Result<T>> takeResult() {
    if (!thread_.finished() || !result_) return std::nullopt;
    std::optional<Result<T>> taken = std::move(result_);
    result_.reset();
    return taken;
  }

 private:
  std::optional<Result<T>> result_;  // written by the job's thread before it finishes
  JobThread thread_;                 // after result_, so that it joins before result_ goes
};

}  // namespace rigforge::editor
