#include "batch_job_work.hpp"

#include <chrono>
#include <exception>

#include "rigforge/rig/rig_report_json.hpp"
#include "rigforge/rig/rigger_choice.hpp"

namespace rigforge::batch {
namespace {

Status runRig(const BatchGroup& group, const BatchJob& job, BatchJobResult& result) {
  Result<std::unique_ptr<AutoRigger>> rigger = makeRigger(group.rigger, group.riggerConfig);
  if (!rigger) return rigger.error();
  RigFileJob work;
  work.mesh = job.input;
  work.output = job.output;
  work.report = job.report;
  work.import = group.import;
  work.options = group.rig;
  Result<CharacterRig> rigged = rigFile(work, **rigger);
  if (!rigged) return rigged.error();
  result.metrics = {{"rigger", rigged->report.rigger},
                    {"joints", rigged->character.skeletons.front().jointCount()},
                    {"rigSeconds", rigged->report.seconds}};
  if (rigged->report.humanoid) result.metrics["humanoid"] = toJson(*rigged->report.humanoid);
  result.warnings = rigged->report.warnings;
  return {};
}

Status runRetarget(const BatchPlan& plan, const BatchGroup& group, const BatchJob& job,
                   RetargetTargets& targets, BatchJobResult& result) {
  Result<std::shared_ptr<const RetargetTarget>> target = targets.acquire(plan, job);
  if (!target) return target.error();
  RetargetFileJob work;
  work.source = job.input;
  work.clip = job.clip;
  work.output = job.output;
  work.import = group.import;
  work.options = group.retarget;
  work.save = group.save;
  Result<RetargetFileOutcome> outcome = retargetFile(work, **target);
  if (!outcome) return outcome.error();
  result.metrics = toJson(outcome->metrics);
  result.metrics["clip"] = outcome->clip;
  result.metrics["sourcePose"] = outcome->sourceReference.reason;
  result.metrics["targetPose"] = outcome->targetReference.reason;
  return {};
}

Status runConvert(const BatchGroup& group, const BatchJob& job, BatchJobResult& result) {
  ConvertFileJob work;
  work.input = job.input;
  work.output = job.output;
  work.import = group.import;
  work.conversion = group.conversion;
  work.save = group.save;
  Result<ConvertFileOutcome> outcome = convertFile(work);
  if (!outcome) return outcome.error();
  result.metrics = {{"clips", outcome->clips}};
  result.warnings = outcome->warnings;
  return {};
}

}  // namespace

std::string RetargetTargets::keyOf(const BatchJob& job) {
  return std::to_string(job.group) + "\n" + job.character;
}

void RetargetTargets::expect(const BatchJob& job) {
  if (job.kind != BatchJobKind::kRetarget) return;
  const std::lock_guard lock(mutex_);
  ++entries_[keyOf(job)].remaining;
}

Result<std::shared_ptr<const RetargetTarget>> RetargetTargets::acquire(const BatchPlan& plan,
                                                                       const BatchJob& job) {
  const std::string key = keyOf(job);
  std::unique_lock lock(mutex_);
  Entry& entry = entries_[key];
  if (!entry.loaded && !entry.loading) {
    entry.loading = true;
    lock.unlock();
    const BatchGroup& group = plan.manifest.groups[static_cast<size_t>(job.group)];
    Result<RetargetTarget> loaded = loadRetargetTarget(job.character, group.import, group.targetPose);
    auto shared = std::make_shared<Loaded>(
        loaded ? Loaded(std::make_shared<const RetargetTarget>(std::move(*loaded))) : Loaded(loaded.error()));
    lock.lock();
    Entry& filled = entries_[key];
    filled.loaded = shared;
    filled.loading = false;
    loadedSignal_.notify_all();
    return *shared;
  }
  loadedSignal_.wait(lock, [&] { return entries_[key].loaded != nullptr; });
  return *entries_[key].loaded;
}

void RetargetTargets::release(const BatchJob& job) {
  if (job.kind != BatchJobKind::kRetarget) return;
  const std::lock_guard lock(mutex_);
  const auto found = entries_.find(keyOf(job));
  if (found != entries_.end() && --found->second.remaining <= 0) entries_.erase(found);
}

void runJobWork(const BatchPlan& plan, const BatchJob& job, RetargetTargets& targets,
                BatchJobResult& result) {
  const auto started = std::chrono::steady_clock::now();
  const BatchGroup& group = plan.manifest.groups[static_cast<size_t>(job.group)];
  Status status;
  try {
    switch (job.kind) {
      case BatchJobKind::kRig:
        status = runRig(group, job, result);
        break;
      case BatchJobKind::kRetarget:
        status = runRetarget(plan, group, job, targets, result);
        break;
      case BatchJobKind::kConvert:
        status = runConvert(group, job, result);
        break;
    }
  } catch (const std::exception& e) {
    status = makeError(ErrorCode::kInvalidData, std::string("the job stopped with an exception: ") + e.what(),
                       job.input);
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  result.state = status ? BatchJobState::kDone : BatchJobState::kFailed;
  if (!status) result.error = status.error().toString();
}

}  // namespace rigforge::batch
