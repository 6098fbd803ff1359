#pragma once

#include <string>
#include <vector>

#include "rigforge/armature/limb_label.hpp"

namespace rigforge {

// A kinematic chain of one skeleton, the unit that matching pairs and retargeting drives: joints listed from
// the chain root to its end effector, each the parent of the next. Limbs form a tree through `parentLimb`
// (the limb holding the parent of the first joint); root segments have parentLimb -1.
struct Limb {
  std::string name;                     // first joint's name (the thesis's convention); free to rename
  LimbLabel label = LimbLabel::kOther;  // what the limb is (spine, arm.L, …), see labelLimbs
  std::vector<int> joints;  // skeleton joint indices, root → effector, each the parent of the next
  int parentLimb = -1;      // index of the limb holding the parent of joints.front(), -1 for a root
  int tip = -1;             // end-site joint just past the effector ("Head_End"), -1 when none

  int root() const { return joints.front(); }
  int effector() const { return joints.back(); }
  int jointCount() const { return static_cast<int>(joints.size()); }
};

// What chain extraction decided about each joint.
enum class JointRole {
  kChain,    // member of exactly one limb
  kHelper,   // control/helper bone (by name, or unskinned and unanimated) with nothing but helpers below it
  kEndSite,  // leaf end marker (BVH End Site "…_End", "…Nub", Mixamo "HeadTop_End")
  kStub,     // facial bone or other small leaf stub (eyes, jaw, lips, ears) with only stubs below it
  kRootHelper,  // helper above the real root (Assimp's "$dummy_root"), skipped at the top of a root chain
};

const char* toString(JointRole role);

// The limbs of one skeleton and the role of every joint.
struct LimbSet {
  std::vector<Limb> limbs;       // ordered by the index of their first joint
  std::vector<JointRole> roles;  // per skeleton joint
  std::vector<int> limbOfJoint;  // per skeleton joint: index into `limbs`, -1 when not a chain member

  // Index of the first limb labelled `label`, or -1.
  int find(LimbLabel label) const;
};

}  // namespace rigforge
