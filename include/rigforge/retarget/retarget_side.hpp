#pragma once

#include "rigforge/core/character.hpp"
#include "rigforge/core/result.hpp"
#include "rigforge/retarget/body_hull.hpp"
#include "rigforge/retarget/reference_pose.hpp"

namespace rigforge {

// One side of a retarget, made from a character: which of its skeletons takes part and the reference pose
// the retargeter builds its tables from. The CLI, the editor and the bindings all prepare sides this way.
struct RetargetSide {
  int skeleton = -1;        // index into Character::skeletons
  ReferencePose reference;  // see chooseReferencePose
  BodyHull hull;  // the character's body in the reference pose (its floor, the points kept above it)
};

// Prepares `character`'s side `role` ("source" or "target"): skeleton `skeletonIndex` (-1: the one its
// clips and skins use, mainSkeletonIndex), its analysis with the character's joint usage, and the
// reference pose by `choice`, looked for in `clip`, and the body hull in that pose (makeBodyHull) (a clip of
// that skeleton, or null; a target without clips has only its rest pose). Fails with kInvalidData, naming the
// file, when the character has no skeleton ("rig it first with `rigforge rig`" for a mesh without one), or
// when the skeleton lacks what retargeting needs: two legs and a spine.
Result<RetargetSide> prepareRetargetSide(const Character& character, int skeletonIndex,
                                         const AnimationClip* clip, const ReferencePoseChoice& choice,
                                         const char* role);

}  // namespace rigforge
