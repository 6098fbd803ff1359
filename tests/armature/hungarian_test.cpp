#include "hungarian.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

namespace rigforge {
namespace {

double assignmentCost(const std::vector<double>& cost, int cols, const std::vector<int>& assignment) {
  double total = 0.0;
  for (size_t row = 0; row < assignment.size(); ++row) {
    if (assignment[row] >= 0)
      total += cost[row * static_cast<size_t>(cols) + static_cast<size_t>(assignment[row])];
  }
  return total;
}

// Brute force over every injective map from rows to columns (rows <= cols).
double bruteForce(const std::vector<double>& cost, int rows, int cols) {
  std::vector<int> columns(static_cast<size_t>(cols));
  std::iota(columns.begin(), columns.end(), 0);
  double best = std::numeric_limits<double>::infinity();
  do {
    double total = 0.0;
    for (int r = 0; r < rows; ++r)
      total += cost[static_cast<size_t>(r * cols + columns[static_cast<size_t>(r)])];
    best = std::min(best, total);
  } while (std::next_permutation(columns.begin(), columns.end()));
  return best;
}

TEST(Hungarian, KnownOptimum) {
  // The greedy choice (row 0 → column 0, cost 1) is not optimal here.
  const std::vector<double> cost = {1, 2, 3,  //
                                    2, 4, 6,  //
                                    3, 6, 9};
  const std::vector<int> assignment = solveAssignment(cost, 3, 3);
  EXPECT_EQ(assignment, (std::vector<int>{2, 1, 0}));
  EXPECT_DOUBLE_EQ(assignmentCost(cost, 3, assignment), 10.0);
}

TEST(Hungarian, MatchesBruteForceOnRandomMatrices) {
  std::mt19937 random(42);
  std::uniform_real_distribution<double> value(-1.0, 5.0);
  for (int trial = 0; trial < 40; ++trial) {
    const int rows = 1 + trial % 6;
    const int cols = 6;
    std::vector<double> cost(static_cast<size_t>(rows * cols));
    for (double& c : cost) c = value(random);
    const std::vector<int> assignment = solveAssignment(cost, rows, cols);
    std::vector<int> used = assignment;
    std::sort(used.begin(), used.end());
    EXPECT_EQ(std::adjacent_find(used.begin(), used.end()), used.end());
    EXPECT_TRUE(std::all_of(assignment.begin(), assignment.end(), [](int c) { return c >= 0; }));
    EXPECT_NEAR(assignmentCost(cost, cols, assignment), bruteForce(cost, rows, cols), 1e-9) << trial;
  }
}

TEST(Hungarian, MoreRowsThanColumnsLeavesRowsUnassigned) {
  const std::vector<double> cost = {5, 1,  //
                                    1, 5,  //
                                    0, 0};
  const std::vector<int> assignment = solveAssignment(cost, 3, 2);
  EXPECT_EQ(std::count(assignment.begin(), assignment.end(), -1), 1);
  EXPECT_DOUBLE_EQ(assignmentCost(cost, 2, assignment), 1.0);
  EXPECT_EQ(solveAssignment({}, 0, 3).size(), 0u);
  EXPECT_EQ(solveAssignment({1.0}, 2, 2), (std::vector<int>{-1, -1}));
}

}  // namespace
}  // namespace rigforge
