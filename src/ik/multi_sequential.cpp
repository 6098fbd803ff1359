#include <algorithm>
#include <set>

#include "chain_state.hpp"
#include "multi_mode.hpp"
#include "rigforge/ik/chain_solver.hpp"

namespace rigforge {
namespace {

// True when joint `ancestor` is `joint` or lies above it.
bool isAncestorOrSelf(const Skeleton& skeleton, int ancestor, int joint) {
  for (int at = joint; at != kNoParent; at = skeleton.parents[at]) {
    if (at == ancestor) return true;
  }
  return false;
}

// Chains solved one after another by their own solvers, as in the source thesis. In kSequential mode all
// chains form one stage in the user's solve order. In kPriority mode (Hecker et al. 2008) each priority level
// is a stage, lowest first, and a chain of a later level loses its leading joints that belong to chains of
// earlier levels (a limb chain starting at the chest starts below it), so that the spine, once solved, stays
// fixed. A stage whose later chains move an earlier chain's effector is repeated up to `passes` times, until
// every chain of the stage converged.
class SequentialMode final : public MultiModeSolver {
 public:
  Status bind(const Skeleton& skeleton, const IkArmature& armature) override {
    stages_.clear();
    const std::vector<int> order = solveOrder(armature);
    passes_ = armature.settings.passes;
    std::vector<int> levels;
    if (armature.mode == ArmatureMode::kPriority) {
      for (const ArmatureChain& entry : armature.chains) levels.push_back(entry.priority);
      std::sort(levels.begin(), levels.end());
      levels.erase(std::unique(levels.begin(), levels.end()), levels.end());
    } else {
      levels.push_back(-1);
    }
    std::set<int> fixedJoints;
    for (const int level : levels) {
      Stage stage;
      std::set<int> levelJoints;
      for (const int c : order) {
        const ArmatureChain& entry = armature.chains[c];
        if (level >= 0 && entry.priority != level) continue;
        Result<IkChain> chain = trimmed(skeleton, entry.chain, fixedJoints);
        if (!chain) return chain.error();
        std::unique_ptr<ChainSolver> solver = createSolver(chain->solver, chain->settings);
        if (!solver) {
          return makeError(
              ErrorCode::kUnsupported,
              "expected an available solver, found none for \"" + std::string(toString(chain->solver)) + "\"",
              skeleton.name, "chain " + entry.chain.name + " solver");
        }
        if (Status status = solver->bind(skeleton, *chain); !status) return status;
        levelJoints.insert(chain->joints.begin(), chain->joints.end());
        stage.entries.push_back({c, chain->joints, std::move(solver)});
      }
      for (size_t i = 0; i < stage.entries.size(); ++i) {
        const int effector = armature.chains[stage.entries[i].chain].chain.joints.back();
        for (size_t j = i + 1; j < stage.entries.size(); ++j) {
          for (const int joint : stage.entries[j].joints) {
            if (isAncestorOrSelf(skeleton, joint, effector)) stage.repeated = true;
          }
        }
      }
      fixedJoints.insert(levelJoints.begin(), levelJoints.end());
      stages_.push_back(std::move(stage));
    }
    measure_.assign(armature.chains.size(), ChainState{});
    for (size_t c = 0; c < armature.chains.size(); ++c) {
      if (Status status = measure_[c].bind(skeleton, armature.chains[c].chain); !status) return status;
    }
    weight_.assign(armature.chains.size(), 0.0f);
    for (size_t c = 0; c < armature.chains.size(); ++c) weight_[c] = armature.chains[c].chain.weight;
    iterations_.assign(armature.chains.size(), 0);
    return {};
  }

  Result<int> solve(Pose& pose, std::span<const IkTarget> targets,
                    const SolveParameters& parameters) override {
    std::fill(iterations_.begin(), iterations_.end(), 0);
    int passes = 0;
    for (Stage& stage : stages_) {
      const int stagePasses = stage.repeated ? passes_ : 1;
      for (int pass = 0; pass < stagePasses; ++pass) {
        for (Entry& entry : stage.entries) {
          if (weight_[entry.chain] <= 0.0f) continue;
          Result<SolveResult> result = entry.solver->solve(pose, targets[entry.chain], parameters);
          if (!result) return result.error();
          iterations_[entry.chain] += result->iterations;
        }
        passes = std::max(passes, pass + 1);
        if (stage.repeated && stageConverged(stage, pose, targets, parameters)) break;
      }
    }
    return passes;
  }

  int chainIterations(int chain, int) const override { return iterations_[chain]; }

 private:
  struct Entry {
    int chain = 0;
    std::vector<int> joints;  // the joints this stage's solver moves (the chain, trimmed in kPriority)
    std::unique_ptr<ChainSolver> solver;
  };
  struct Stage {
    std::vector<Entry> entries;
    bool repeated = false;  // a later chain moves an earlier chain's effector
  };

  // `chain` without its leading joints in `fixed`; an error when a fixed joint remains inside it.
  static Result<IkChain> trimmed(const Skeleton& skeleton, const IkChain& chain, const std::set<int>& fixed) {
    IkChain kept = chain;
    size_t first = 0;
    while (first < chain.joints.size() && fixed.count(chain.joints[first])) ++first;
    if (first == chain.joints.size()) {
      return makeError(ErrorCode::kUsage,
                       "expected a chain with joints of its own below the higher-priority chains, found all "
                       "its joints in them",
                       skeleton.name, "chain " + chain.name);
    }
    kept.joints.assign(chain.joints.begin() + static_cast<std::ptrdiff_t>(first), chain.joints.end());
    for (const int joint : kept.joints) {
      if (fixed.count(joint)) {
        return makeError(
            ErrorCode::kUsage,
            "expected the joints shared with higher-priority chains at the chain's root, found \"" +
                skeleton.jointNames[joint] + "\" inside it",
            skeleton.name, "chain " + chain.name);
      }
    }
    std::erase_if(kept.constraints, [&](const JointConstraint& constraint) {
      return std::find(kept.joints.begin(), kept.joints.end(), constraint.joint) == kept.joints.end();
    });
    return kept;
  }

  bool stageConverged(const Stage& stage, const Pose& pose, std::span<const IkTarget> targets,
                      const SolveParameters& parameters) {
    for (const Entry& entry : stage.entries) {
      if (weight_[entry.chain] <= 0.0f) continue;
      ChainState& state = measure_[entry.chain];
      state.load(pose);
      if (!state.measure(targets[entry.chain], parameters, 0).converged) return false;
    }
    return true;
  }

  std::vector<Stage> stages_;
  std::vector<ChainState> measure_;
  std::vector<float> weight_;
  std::vector<int> iterations_;  // per chain, in the last solve
  int passes_ = 1;
};

}  // namespace

std::unique_ptr<MultiModeSolver> createSequentialMode() { return std::make_unique<SequentialMode>(); }

}  // namespace rigforge
