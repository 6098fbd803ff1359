#include "rigforge/eval/ik_comparison.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "rigforge/kinematics/forward_kinematics.hpp"

namespace rigforge {
namespace {

TEST(IkComparisonHarness, CasesAreSeededAndOfTheRightKind) {
  const IkBenchChain chain = makeBenchChain(5, 7);
  EXPECT_EQ(chain.skeleton.jointCount(), 5);
  EXPECT_EQ(chain.chain.joints.size(), 5u);
  EXPECT_GT(chain.reach, 4 * 0.05);
  EXPECT_LT(chain.reach, 4 * 0.3);
  const std::vector<IkBenchCase> reachable = makeBenchCases(chain, IkTargetSet::kReachable, 30, 3);
  const std::vector<IkBenchCase> again = makeBenchCases(chain, IkTargetSet::kReachable, 30, 3);
  const std::vector<IkBenchCase> unreachable = makeBenchCases(chain, IkTargetSet::kUnreachable, 30, 3);
  ASSERT_EQ(reachable.size(), 30u);
  const Vec3 root = chain.skeleton.restPose[0].translation;
  for (size_t i = 0; i < reachable.size(); ++i) {
    EXPECT_EQ(reachable[i].target, again[i].target);
    EXPECT_LE((reachable[i].target - root).norm(), chain.reach + 1e-5);
    EXPECT_GE((unreachable[i].target - root).norm(), 1.2 * chain.reach - 1e-5);
    // Same direction, farther out.
    EXPECT_GT((reachable[i].target - root).normalized().dot((unreachable[i].target - root).normalized()),
              0.9999f);
  }
  const std::vector<IkBenchCase> tracking = makeBenchCases(chain, IkTargetSet::kTracking, 20, 3);
  for (size_t i = 1; i < tracking.size(); ++i) {
    const float step = (tracking[i].target - tracking[i - 1].target).norm();
    EXPECT_GT(step, 0.0f);
    EXPECT_LT(step, 0.1f * chain.reach);
  }
}

TEST(IkComparisonHarness, SuccessIsCountedAgainstTheTolerance) {
  const IkBenchChain chain = makeBenchChain(3, 1);
  std::vector<IkBenchCase> cases = makeBenchCases(chain, IkTargetSet::kReachable, 4, 1);
  // Two targets exactly at the start pose's effector (already solved), two 2 cm away from it (inside the
  // reach, so that no solver takes its out-of-reach shortcut).
  const Vec3 start = computeJointPositions(chain.skeleton, cases[0].start).back();
  cases[0].target = start;
  cases[1].target = start;
  const Vec3 inwards = (chain.skeleton.restPose[0].translation - start).normalized();
  cases[2].target = start + 0.02f * inwards;
  cases[3].target = start + 0.015f * inwards;
  for (const IkBenchCase& each : cases) {
    ASSERT_LT((each.target - chain.skeleton.restPose[0].translation).norm(), chain.reach);
  }
  IkMeasureOptions options;
  options.repetitions = 1;
  options.maxIterations = 0;  // the solver may not move: exactly the two solved cases succeed
  Result<IkSolverStats> stats =
      measureSolver(SolverKind::kDampedLeastSquares, chain, IkTargetSet::kReachable, cases, options);
  ASSERT_TRUE(stats.ok()) << stats.error().toString();
  EXPECT_EQ(stats->solves, 4);
  EXPECT_DOUBLE_EQ(stats->successRate, 0.5);
  EXPECT_NEAR(stats->meanError, (0.02 + 0.015) / 4, 1e-4);
  // Errors 0, 0, 0.015, 0.02: the median is the upper middle one, p95 and max the largest.
  EXPECT_NEAR(stats->medianError, 0.015, 1e-4);
  EXPECT_NEAR(stats->p95Error, 0.02, 1e-4);
  EXPECT_NEAR(stats->maxError, 0.02, 1e-4);
  EXPECT_EQ(stats->meanIterations, 0.0);
  options.maxIterations = 200;
  stats = measureSolver(SolverKind::kDampedLeastSquares, chain, IkTargetSet::kReachable, cases, options);
  ASSERT_TRUE(stats.ok());
  EXPECT_GT(stats->meanIterations, 0.0);
}

TEST(IkComparisonHarness, KdlSolvesReachableTargets) {
#ifdef RIGFORGE_SANITIZER_BUILD
  GTEST_SKIP()
      << "orocos KDL frees Eigen memory that the ASan build aligns by hand (see tests/CMakeLists.txt)";
#endif
  const IkBenchChain chain = makeBenchChain(5, 11);
  const std::vector<IkBenchCase> cases = makeBenchCases(chain, IkTargetSet::kReachable, 20, 5);
  IkMeasureOptions options;
  options.repetitions = 1;
  for (const KdlSolver solver : {KdlSolver::kLma, KdlSolver::kNrJl}) {
    Result<IkSolverStats> stats = measureKdl(solver, chain, IkTargetSet::kReachable, cases, options);
    ASSERT_TRUE(stats.ok()) << stats.error().toString();
    EXPECT_GE(stats->successRate, 0.9) << stats->solver;
    EXPECT_LT(stats->meanError, 0.1 * chain.reach) << stats->solver;
    EXPECT_GT(stats->meanIterations, 0.0) << stats->solver;
  }
}

TEST(IkComparisonHarness, KdlStartsFromTheSamePoseAsOurSolvers) {
#ifdef RIGFORGE_SANITIZER_BUILD
  GTEST_SKIP()
      << "orocos KDL frees Eigen memory that the ASan build aligns by hand (see tests/CMakeLists.txt)";
#endif
  // With no iteration allowed to matter (target = start effector), KDL's first FK must agree with ours.
  const IkBenchChain chain = makeBenchChain(10, 4);
  std::vector<IkBenchCase> cases = makeBenchCases(chain, IkTargetSet::kReachable, 3, 2);
  for (IkBenchCase& each : cases) each.target = computeJointPositions(chain.skeleton, each.start).back();
  IkMeasureOptions options;
  options.repetitions = 1;
  Result<IkSolverStats> stats = measureKdl(KdlSolver::kLma, chain, IkTargetSet::kReachable, cases, options);
  ASSERT_TRUE(stats.ok());
  EXPECT_DOUBLE_EQ(stats->successRate, 1.0);
  EXPECT_LT(stats->meanError, 1e-5);
}

TEST(IkComparisonReport, JsonAndTableHaveEveryRow) {
#ifdef RIGFORGE_SANITIZER_BUILD
  GTEST_SKIP()
      << "orocos KDL frees Eigen memory that the ASan build aligns by hand (see tests/CMakeLists.txt)";
#endif
  IkComparisonOptions options = IkComparisonOptions::quick();
  options.chainLengths = {3};
  options.casesPerSet = 5;
  const IkComparison comparison = runIkComparison(options);
  // 3 sets × (9 solver kinds + 2 KDL solvers) on a 3-joint chain (two-bone included).
  ASSERT_EQ(comparison.rows.size(), 3u * (allSolverKinds().size() + 2));
  const nlohmann::json json = nlohmann::json::parse(ikComparisonToJson(comparison));
  ASSERT_EQ(json["rows"].size(), comparison.rows.size());
  for (const nlohmann::json& row : json["rows"]) {
    for (const char* key :
         {"solver", "set", "joints", "solves", "successRate", "meanIterations", "p95Iterations",
          "microsecondsPerSolve", "meanError", "medianError", "p95Error", "maxError", "ratioToKdlLma"}) {
      EXPECT_TRUE(row.contains(key)) << key;
    }
    EXPECT_EQ(row["joints"], 3);
    EXPECT_EQ(row["solves"], 5);
    EXPECT_GE(row["successRate"].get<double>(), 0.0);
    EXPECT_LE(row["successRate"].get<double>(), 1.0);
  }
  EXPECT_EQ(json["options"]["casesPerSet"], 5);
  const std::string table = ikComparisonToTable(comparison);
  EXPECT_NE(table.find("kdl-lma"), std::string::npos);
  EXPECT_NE(table.find("two-bone"), std::string::npos);
  EXPECT_NE(table.find("tracking"), std::string::npos);
}

}  // namespace
}  // namespace rigforge
