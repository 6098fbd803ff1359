#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "rigforge/core/math.hpp"

namespace rigforge {

// How the inside-mesh test votes: rays from the point along `directions` fixed, well-spread directions; a ray
// crossing the surface an odd number of times says "inside"; the point is inside when more than half of the
// rays say so. A hole, a loose piece or a flipped face fools only the few rays that pass through it, and
// face orientation does not matter.
struct InsideTestOptions {
  int directions = 9;  // rays per point, 1–32
};

// The fraction of rays from `point` that cross the triangle mesh (#V positions, 3 × #T indices) an odd
// number of times, in [0, 1].
double insideVoteFraction(const Vec3& point, std::span<const Vec3> positions,
                          std::span<const std::uint32_t> indices, const InsideTestOptions& options = {});

// Whether every joint lies inside the mesh.
struct JointsInside {
  int inside = 0;
  int outside = 0;
  std::vector<std::string> outsideNames;  // joints the vote puts outside, in joint order
  std::vector<double> votes;              // per joint, insideVoteFraction
};

// Runs the inside test for every joint (`names` and `joints` of equal length, model space, metres) against
// the mesh in the same space.
JointsInside jointsInsideMesh(std::span<const std::string> names, std::span<const Vec3> joints,
                              std::span<const Vec3> positions, std::span<const std::uint32_t> indices,
                              const InsideTestOptions& options = {});

}  // namespace rigforge
