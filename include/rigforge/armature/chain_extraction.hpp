#pragma once

#include "rigforge/armature/joint_usage.hpp"
#include "rigforge/armature/limb.hpp"
#include "rigforge/core/skeleton.hpp"

namespace rigforge {

// Choices of chain extraction; the defaults suit retargeting humanoids.
struct ChainExtractionOptions {
  bool keepStubs = false;  // facial bones and other leaf stubs become limbs of their own
  bool keepHelpers =
      false;  // helper and control bones are not set aside (they split limbs, as in the thesis)
  bool endSitesInChains = false;  // an end site that is a limb's only continuation becomes its effector
  bool trimRootHelpers = true;    // skip helper joints above the first real joint of a root chain
};

// Listing 3.19 improved. Walks every root of `skeleton`; a joint with two or more significant children ends
// the current chain and starts one per child. The root-to-first-branch segment is a limb of its own (the
// pelvis/spine chain). Not significant, hence set aside instead of splitting a limb: helper subtrees (every
// joint named like a control bone — IK, pole, ctrl, control, twist, roll, helper, target, locator, aux — or,
// when `usage` has a skin, unskinned and unanimated), end sites (leaves named …End, …Nub, …Tip), and stub
// subtrees (facial bones: eye, brow, lid, lip, jaw, mouth, cheek, tongue, teeth, nose, ear, chin; a stub
// makes no limb but ends the chain it hangs from, so the neck stops where the face begins). Key joints
// (knee, elbow, ankle, wrist by name pattern or by any name profile) are never helpers, so a pole bone at the
// knee does not end the leg there. `usage` may be empty (no evidence). Labels are left kOther: see
// labelLimbs.
LimbSet extractLimbs(const Skeleton& skeleton, const JointUsage& usage = {},
                     const ChainExtractionOptions& options = {});

}  // namespace rigforge
