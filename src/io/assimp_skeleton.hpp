#pragma once

#include "assimp_context.hpp"
#include "rigforge/core/result.hpp"

namespace rigforge::assimp_detail {

// Turns the aiNode tree into one Skeleton (a joint per node, depth first so parents come before children)
// appended to context.character.skeletons, and fills context.nodes. Each node's transformation becomes the
// joint's local rest TRS; empty names are filled and duplicates made unique, with a warning. Fails on a
// non-finite node transformation.
Status buildSkeleton(ImportContext& context);

}  // namespace rigforge::assimp_detail
