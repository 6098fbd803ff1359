#pragma once

#include <string>
#include <vector>

#include "rigforge/core/math.hpp"
#include "rigforge/core/result.hpp"
#include "rigforge/core/skeleton.hpp"

namespace rigforge {

// Builds a rest skeleton from joint names, parents and model-space positions (what riggers produce), with
// bone axes oriented as Blender and Mixamo do: each joint's +Y points at its child (the first child when it
// has several, the one `primaryChild` names when given), its roll chosen so that +Z stays as close as
// possible to the model's +Z (forward); a leaf keeps its parent's orientation. Parents may come in any order:
// joints are reordered parent-before-child (breadth first) unless they already are. Errors: sizes differ,
// non-finite positions, duplicate or empty names, parents out of range or forming a cycle.
struct SkeletonFromPositions {
  Skeleton skeleton;
  std::vector<int> newIndexOf;  // per input joint, its index in `skeleton`
};
Result<SkeletonFromPositions> skeletonFromPositions(const std::vector<std::string>& names,
                                                    const std::vector<int>& parents,
                                                    const std::vector<Vec3>& positions,
                                                    const std::vector<int>& primaryChild = {});

}  // namespace rigforge
