#pragma once

// The work of one batch job once the runner decided it must run: the kind's file job, its metrics and
// warnings.

#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "rigforge/batch/batch_plan.hpp"
#include "rigforge/batch/batch_run.hpp"
#include "rigforge/batch/file_jobs.hpp"

namespace rigforge::batch {

// The retarget targets of one stage's run, each loaded once by the first job that needs it and dropped when
// the last job of the run that uses it has finished (memory holds the characters in use, not all of them).
class RetargetTargets {
 public:
  // How many jobs of the run will use the target of `job` (its group and character).
  void expect(const BatchJob& job);
  // The target of `job`, loading it once (other workers wait for the first).
  Result<std::shared_ptr<const RetargetTarget>> acquire(const BatchPlan& plan, const BatchJob& job);
  // `job` no longer needs its target.
  void release(const BatchJob& job);

 private:
  using Loaded = Result<std::shared_ptr<const RetargetTarget>>;
  struct Entry {
    int remaining = 0;
    bool loading = false;
    std::shared_ptr<Loaded> loaded;  // null until loaded
  };
  static std::string keyOf(const BatchJob& job);

  std::mutex mutex_;
  std::condition_variable loadedSignal_;
  std::map<std::string, Entry> entries_;
};

// Runs the job's kind (rigFile, retargetFile, convertFile) and fills `result`'s state (kDone or kFailed),
// metrics, warnings and error. Never throws: an exception becomes the error.
void runJobWork(const BatchPlan& plan, const BatchJob& job, RetargetTargets& targets, BatchJobResult& result);

}  // namespace rigforge::batch
