#pragma once

namespace rigforge {

// Stopping rules shared by every solver. Iterative solvers stop at whichever comes first: the effector within
// `tolerance` of the target (and within `orientationTolerance` when the target has an orientation), the
// iteration budget spent, or progress stalled (the error shrank by less than `minProgress` in one iteration).
struct SolveParameters {
  int maxIterations = 50;              // iterations at most (one iteration = one sweep over the chain)
  double tolerance = 1e-4;             // effector position error to accept, metres
  double orientationTolerance = 1e-3;  // effector orientation error to accept, radians
  double minProgress = 1e-9;           // error decrease per iteration below which the solve stops, metres
};

// What a solve achieved. Errors are measured after the final pose was written.
struct SolveResult {
  int iterations = 0;             // iterations run (0 when the pose already met the target)
  double positionError = 0.0;     // distance from the effector to the target position, metres
  double orientationError = 0.0;  // angle between effector and target orientations, radians (0 when none)
  bool converged = false;         // both errors within their tolerances
  bool reachable = false;         // the target position lies within the chain's reach from its root
};

}  // namespace rigforge
