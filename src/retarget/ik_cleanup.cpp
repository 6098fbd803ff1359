#include "ik_cleanup.hpp"

#include <cmath>

namespace rigforge {

namespace {

const ChainKindIk* entryOf(LimbKind kind, const IkCleanupOptions& options) {
  for (const ChainKindIk& entry : options.byKind) {
    if (entry.kind == kind) return &entry;
  }
  return nullptr;
}

}  // namespace

SolverKind cleanupSolverKind(LimbKind kind, int jointCount, const IkCleanupOptions& options) {
  if (const ChainKindIk* entry = entryOf(kind, options); entry && entry->solver) return *entry->solver;
  if (options.solver) return *options.solver;
  if ((kind == LimbKind::kArm || kind == LimbKind::kLeg) && jointCount == 3) return SolverKind::kTwoBone;
  return options.otherSolver;
}

Status IkCleanup::bind(const Skeleton& target, std::span<const ChainSpec> chains,
                       const IkCleanupOptions& options) {
  options_ = options;
  chains_.clear();
  for (const ChainSpec& spec : chains) {
    IkChain chain;
    chain.joints = spec.joints;
    chain.solver = cleanupSolverKind(spec.kind, static_cast<int>(spec.joints.size()), options);
    const ChainKindIk* entry = entryOf(spec.kind, options);
    chain.settings = entry && entry->settings ? *entry->settings : options.settings;
    chain.name = target.jointNames[static_cast<size_t>(spec.joints.front())];
    std::unique_ptr<ChainSolver> solver = createSolver(chain.solver, chain.settings);
    if (!solver)
      return makeError(ErrorCode::kUnsupported, "expected a known IK solver, found none", target.name);
    if (Status status = solver->bind(target, chain); !status) return status;
    Chain bound;
    bound.joints = spec.joints;
    bound.solver = std::move(solver);
    bound.correction.assign(spec.joints.size(), Quat::Identity());
    bound.imitated.assign(spec.joints.size(), Quat::Identity());
    chains_.push_back(std::move(bound));
  }
  return {};
}

void IkCleanup::reset() {
  for (Chain& chain : chains_) std::fill(chain.correction.begin(), chain.correction.end(), Quat::Identity());
}

SolveResult IkCleanup::solve(int index, Pose& pose, const Vec3& goal, const Quat& parentModel) {
  Chain& chain = chains_[static_cast<size_t>(index)];
  const size_t n = chain.joints.size();
  for (size_t i = 0; i < n; ++i) {
    Quat& local = pose.local[static_cast<size_t>(chain.joints[i])].rotation;
    chain.imitated[i] = local;
    if (options_.warmStart) local = (chain.correction[i] * local).normalized();
  }
  Quat effectorModel = parentModel;
  for (size_t i = 0; i < n; ++i) effectorModel = effectorModel * chain.imitated[i];

  IkTarget target;
  target.position = goal;
  Result<SolveResult> solved = chain.solver->solve(pose, target, options_.parameters);
  if (!solved) {
    for (size_t i = 0; i < n; ++i)
      pose.local[static_cast<size_t>(chain.joints[i])].rotation = chain.imitated[i];
    return {};
  }
  if (options_.keepEffectorOrientation) {
    Quat above = parentModel;
    for (size_t i = 0; i + 1 < n; ++i)
      above = above * pose.local[static_cast<size_t>(chain.joints[i])].rotation;
    pose.local[static_cast<size_t>(chain.joints.back())].rotation =
        (above.conjugate() * effectorModel).normalized();
  }
  for (size_t i = 0; i < n; ++i) {
    const Quat& local = pose.local[static_cast<size_t>(chain.joints[i])].rotation;
    chain.correction[i] = (local * chain.imitated[i].conjugate()).normalized();
  }
  return *solved;
}

}  // namespace rigforge
