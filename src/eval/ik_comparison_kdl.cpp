#include <algorithm>
#include <chrono>
#include <cmath>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainiksolverpos_nr_jl.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>
#include <memory>
#include <numbers>

#include "ik_comparison_stats.hpp"
#include "rigforge/eval/ik_comparison.hpp"

namespace rigforge {
namespace {

// Forward kinematics that counts its calls: ChainIkSolverPos_NR_JL runs it once per iteration and does not
// report its iteration count otherwise.
class CountingFk final : public KDL::ChainFkSolverPos_recursive {
 public:
  explicit CountingFk(const KDL::Chain& kdlChain) : KDL::ChainFkSolverPos_recursive(kdlChain) {}
  int JntToCart(const KDL::JntArray& q, KDL::Frame& out, int segment = -1) override {
    ++calls;
    return KDL::ChainFkSolverPos_recursive::JntToCart(q, out, segment);
  }
  int JntToCart(const KDL::JntArray& q, std::vector<KDL::Frame>& out, int segment = -1) override {
    ++calls;
    return KDL::ChainFkSolverPos_recursive::JntToCart(q, out, segment);
  }
  int calls = 0;
};

// The benchmark chain as a KDL chain: per ball joint a translation to it and RotX·RotY·RotZ (the Euler
// order of Eigen's eulerAngles(0, 1, 2)), then the effector's offset; `wrist` adds three more axes at the
// tip so that a 6-D solver can meet any tip orientation (position-only IK for NR_JL).
KDL::Chain kdlChainOf(const IkBenchChain& bench, bool wrist) {
  KDL::Chain chain;
  const Skeleton& skeleton = bench.skeleton;
  const auto translation = [](const Vec3& t) { return KDL::Frame(KDL::Vector(t.x(), t.y(), t.z())); };
  for (int j = 0; j < skeleton.jointCount(); ++j) {
    chain.addSegment(
        KDL::Segment(KDL::Joint(KDL::Joint::None), translation(skeleton.restPose[j].translation)));
    if (j + 1 == skeleton.jointCount() && !wrist) break;
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotX)));
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotY)));
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ)));
  }
  return chain;
}

// Joint angles of `pose` for a chain made by kdlChainOf (zeros for the wrist).
KDL::JntArray anglesOf(const Pose& pose, unsigned int variables) {
  KDL::JntArray q(variables);
  for (unsigned int v = 0; v + 2 < variables && v / 3 < pose.local.size(); v += 3) {
    const Eigen::Vector3f euler = pose.local[v / 3].rotation.toRotationMatrix().eulerAngles(0, 1, 2);
    q(v) = euler.x();
    q(v + 1) = euler.y();
    q(v + 2) = euler.z();
  }
  return q;
}

}  // namespace

Result<IkSolverStats> measureKdl(KdlSolver which, const IkBenchChain& bench, IkTargetSet set,
                                 const std::vector<IkBenchCase>& cases, const IkMeasureOptions& options) {
  const bool wrist = which == KdlSolver::kNrJl;
  const KDL::Chain chain = kdlChainOf(bench, wrist);
  const unsigned int variables = chain.getNrOfJoints();
  const double tolerance = options.toleranceFraction * bench.reach;

  CountingFk fk(chain);
  KDL::ChainFkSolverPos_recursive measureFk(chain);
  std::unique_ptr<KDL::ChainIkSolverPos_LMA> lma;
  std::unique_ptr<KDL::ChainIkSolverVel_pinv> velocity;
  std::unique_ptr<KDL::ChainIkSolverPos_NR_JL> nrjl;
  if (which == KdlSolver::kLma) {
    Eigen::Matrix<double, 6, 1> weights;
    weights << 1.0, 1.0, 1.0, 0.0, 0.0, 0.0;
    // LMA stops when |L·Δx| < eps (its CartToJnt compares the norm of the weighted error, though its header
    // speaks of E = |L·Δx|²): eps is the position tolerance itself. (Given its square, KDL solved 1 000×
    // closer than the tolerance the other solvers stop at, and the comparison was not at equal accuracy.)
    lma = std::make_unique<KDL::ChainIkSolverPos_LMA>(chain, weights, tolerance);
  } else {
    KDL::JntArray lower(variables), upper(variables);
    for (unsigned int v = 0; v < variables; ++v) {
      lower(v) = -4.0 * std::numbers::pi;
      upper(v) = 4.0 * std::numbers::pi;
    }
    velocity = std::make_unique<KDL::ChainIkSolverVel_pinv>(chain);
    // NR_JL stops when every twist component is below eps: eps = tolerance / √3 bounds the position error.
    nrjl = std::make_unique<KDL::ChainIkSolverPos_NR_JL>(chain, lower, upper, fk, *velocity, 100,
                                                         tolerance / std::sqrt(3.0));
  }
  std::vector<KDL::Frame> goals;
  std::vector<KDL::JntArray> starts;
  for (const IkBenchCase& each : cases) {
    goals.emplace_back(KDL::Vector(each.target.x(), each.target.y(), each.target.z()));
    starts.push_back(anglesOf(each.start, variables));
  }
  KDL::JntArray q(variables), out(variables);
  const auto solveOne = [&](size_t i) {
    if (set != IkTargetSet::kTracking || i == 0) q = starts[i];
    fk.calls = 0;
    if (lma) {
      lma->CartToJnt(q, goals[i], out);
    } else {
      nrjl->CartToJnt(q, goals[i], out);
    }
    q = out;
  };

  std::vector<IkSolveOutcome> outcomes(cases.size());
  for (size_t i = 0; i < cases.size(); ++i) {
    solveOne(i);
    KDL::Frame tip;
    measureFk.JntToCart(out, tip);
    outcomes[i].effector =
        Vec3(static_cast<float>(tip.p.x()), static_cast<float>(tip.p.y()), static_cast<float>(tip.p.z()));
    outcomes[i].iterations = lma ? lma->lastNrOfIter : std::max(0, fk.calls - 1);
  }
  // The fastest repetition: on a shared machine the slower ones measure other processes too.
  double seconds = 0.0;
  for (int repetition = 0; repetition < std::max(1, options.repetitions); ++repetition) {
    const auto begin = std::chrono::steady_clock::now();
    for (size_t i = 0; i < cases.size(); ++i) solveOne(i);
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    seconds = repetition == 0 ? elapsed : std::min(seconds, elapsed);
  }

  IkSolverStats stats = summarize(bench, set, cases, outcomes, options.toleranceFraction);
  stats.solver = lma ? "kdl-lma" : "kdl-nr-jl";
  const double solves = static_cast<double>(cases.size());
  stats.microsecondsPerSolve = solves > 0 ? 1e6 * seconds / solves : 0.0;
  return stats;
}

}  // namespace rigforge
