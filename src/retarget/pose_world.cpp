#include "rigforge/retarget/pose_world.hpp"

namespace rigforge {

void computeWorldTransforms(std::span<const int> parents, std::span<const Transform> local,
                            std::span<Transform> world) {
  for (size_t j = 0; j < parents.size(); ++j) {
    const int parent = parents[j];
    world[j] = parent == kNoParent ? local[j] : world[static_cast<size_t>(parent)] * local[j];
  }
}

}  // namespace rigforge
