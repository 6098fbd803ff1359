#include "hungarian.hpp"

#include <algorithm>
#include <limits>

namespace rigforge {

std::vector<int> solveAssignment(const std::vector<double>& cost, int rows, int cols) {
  std::vector<int> assignment(static_cast<size_t>(std::max(rows, 0)), -1);
  if (rows <= 0 || cols <= 0 || cost.size() != static_cast<size_t>(rows) * static_cast<size_t>(cols)) {
    return assignment;
  }
  // Square problem of size n padded with zero-cost dummy rows/columns; 1-based arrays as in the classic
  // formulation, column 0 being the virtual start.
  const int n = std::max(rows, cols);
  const auto c = [&](int i, int j) -> double {
    if (i > rows || j > cols) return 0.0;
    return cost[static_cast<size_t>(i - 1) * static_cast<size_t>(cols) + static_cast<size_t>(j - 1)];
  };
  const double infinity = std::numeric_limits<double>::infinity();
  std::vector<double> u(static_cast<size_t>(n) + 1, 0.0), v(static_cast<size_t>(n) + 1, 0.0);
  std::vector<int> rowOfColumn(static_cast<size_t>(n) + 1, 0), way(static_cast<size_t>(n) + 1, 0);
  std::vector<double> minimum(static_cast<size_t>(n) + 1);
  std::vector<bool> used(static_cast<size_t>(n) + 1);
  for (int i = 1; i <= n; ++i) {
    rowOfColumn[0] = i;
    int column = 0;
    std::fill(minimum.begin(), minimum.end(), infinity);
    std::fill(used.begin(), used.end(), false);
    do {
      used[static_cast<size_t>(column)] = true;
      const int row = rowOfColumn[static_cast<size_t>(column)];
      double delta = infinity;
      int next = 0;
      for (int j = 1; j <= n; ++j) {
        if (used[static_cast<size_t>(j)]) continue;
        const double reduced = c(row, j) - u[static_cast<size_t>(row)] - v[static_cast<size_t>(j)];
        if (reduced < minimum[static_cast<size_t>(j)]) {
          minimum[static_cast<size_t>(j)] = reduced;
          way[static_cast<size_t>(j)] = column;
        }
        if (minimum[static_cast<size_t>(j)] < delta) {
          delta = minimum[static_cast<size_t>(j)];
          next = j;
        }
      }
      for (int j = 0; j <= n; ++j) {
        if (used[static_cast<size_t>(j)]) {
          u[static_cast<size_t>(rowOfColumn[static_cast<size_t>(j)])] += delta;
          v[static_cast<size_t>(j)] -= delta;
        } else {
          minimum[static_cast<size_t>(j)] -= delta;
        }
      }
      column = next;
    } while (rowOfColumn[static_cast<size_t>(column)] != 0);
    do {
      const int previous = way[static_cast<size_t>(column)];
      rowOfColumn[static_cast<size_t>(column)] = rowOfColumn[static_cast<size_t>(previous)];
      column = previous;
    } while (column != 0);
  }
  for (int j = 1; j <= cols; ++j) {
    const int row = rowOfColumn[static_cast<size_t>(j)];
    if (row >= 1 && row <= rows) assignment[static_cast<size_t>(row - 1)] = j - 1;
  }
  return assignment;
}

}  // namespace rigforge
