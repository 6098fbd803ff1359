#pragma once

#include <sstream>
#include <string>

#include "rigforge/armature/armature_analysis.hpp"

namespace rigforge::testing {

// A readable dump of an armature analysis (limbs with labels and joints, frame, profile) for test failure
// messages.
inline std::string describe(const ArmatureAnalysis& analysis) {
  std::ostringstream out;
  out << "profile " << (analysis.profile.profile ? analysis.profile.profile->name : "none") << " (best "
      << analysis.profile.bestName << " " << analysis.profile.fraction << ")\n";
  const BodyFrame& f = analysis.frame;
  out << "up " << f.up.transpose() << " facing " << f.facing.transpose() << " left " << f.left.transpose()
      << " height " << f.height << "\n";
  for (size_t i = 0; i < analysis.limbs.limbs.size(); ++i) {
    const Limb& limb = analysis.limbs.limbs[i];
    out << i << " " << toString(limb.label) << " parent " << limb.parentLimb << ":";
    for (int joint : limb.joints) out << " " << analysis.jointNames[static_cast<size_t>(joint)];
    if (limb.tip >= 0) out << " (tip " << analysis.jointNames[static_cast<size_t>(limb.tip)] << ")";
    out << "\n";
  }
  return out.str();
}

}  // namespace rigforge::testing
