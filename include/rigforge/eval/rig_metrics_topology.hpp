#pragma once

#include <string>
#include <vector>

#include "rigforge/armature/armature_analysis.hpp"
#include "rigforge/armature/limb_label.hpp"
#include "rigforge/core/skeleton.hpp"

namespace rigforge {

// Whether a skeleton has the 23-joint humanoid topology of RigForge's fitter (HumanoidJoint): every joint
// present by name (any built-in profile) and each one's nearest named ancestor the expected parent.
struct HumanoidTopology {
  bool ok = false;
  int expected = 0;                       // joints of the humanoid template
  int found = 0;                          // of those, present in the skeleton
  std::vector<std::string> missing;       // canonical text of template joints not found ("lowerArm.L")
  std::vector<std::string> wrongParents;  // "LeftHand: parent LeftArm, expected lowerArm.L"
};

HumanoidTopology checkHumanoidTopology(const Skeleton& skeleton);

// Whether the armature layer labels a rig's limbs as a humanoid: spine, neck, arm.L/R and leg.L/R each
// found, and every named joint of a sided limb on the side its name says.
struct LimbLabelCheck {
  bool ok = false;
  std::vector<std::string> limbs;     // "arm.L: LeftShoulder … LeftHand (4)", in limb order
  std::vector<std::string> problems;  // "no leg.R limb", "LeftHand in arm.R"
};

LimbLabelCheck checkLimbLabels(const ArmatureAnalysis& analysis);

}  // namespace rigforge
