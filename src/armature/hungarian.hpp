#pragma once

#include <vector>

namespace rigforge {

// Solves the linear assignment problem with the Hungarian method (Kuhn–Munkres with potentials, O(n³) for
// n = max(rows, cols)): pairs rows with columns one to one so that the summed cost is minimal. `cost` is a
// rows × cols matrix stored row-major; it may be rectangular, in which case the surplus rows (or columns)
// stay unassigned. Returns, per row, the assigned column or -1. Costs must be finite.
std::vector<int> solveAssignment(const std::vector<double>& cost, int rows, int cols);

}  // namespace rigforge
