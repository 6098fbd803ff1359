#pragma once

#include "rigforge/rig/auto_rigger.hpp"
#include "rigforge/rig/humanoid_fitter.hpp"

namespace rigforge {

// RigForge's own humanoid rigger: fits the 23-joint humanoid skeleton inside the mesh (humanoid_fitter.hpp),
// judges how humanoid the mesh and the fit are (humanoid_check.hpp) and refuses a mesh scoring below
// kHumanoidThreshold unless AutoRigOptions::force is set (then it warns), and computes skin weights with the
// requested method (weights.hpp; bone heat by default). The report carries the confidence. Joints are named
// like Mixamo without the prefix; rigCharacter renames them (CharacterRigOptions::jointNames).
class NativeHumanoidRigger : public AutoRigger {
 public:
  explicit NativeHumanoidRigger(HumanoidFitOptions fitOptions = {});
  std::string name() const override { return "native"; }
  Result<RigResult> rig(const RigMesh& mesh, const AutoRigOptions& options) override;

 private:
  HumanoidFitOptions fitOptions_;
};

}  // namespace rigforge
