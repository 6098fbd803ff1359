// libFuzzer target for the ik-armature JSON reader, read against a fixed 12-joint humanoid skeleton (joints
// named as in CMU BVH files, metres): any bytes give an armature or an Error, never a crash or a sanitizer
// report. An armature that parses is written back and must parse again with the same chains.
#include <cstddef>
#include <cstdint>
#include <string>

#include "rigforge/ik/armature_file.hpp"

namespace {

rigforge::Skeleton humanoid() {
  rigforge::Skeleton skeleton;
  skeleton.name = "fuzz";
  const auto add = [&](const char* name, int parent, float x, float y) {
    rigforge::Transform rest;
    rest.translation = rigforge::Vec3(x, y, 0.0f);
    return skeleton.addJoint(name, parent, rest);
  };
  const int hips = add("Hips", -1, 0.0f, 1.0f);
  const int spine = add("Spine", hips, 0.0f, 0.2f);
  const int neck = add("Neck", spine, 0.0f, 0.3f);
  add("Head", neck, 0.0f, 0.1f);
  for (const float side : {1.0f, -1.0f}) {
    const bool left = side > 0.0f;
    const int arm = add(left ? "LeftArm" : "RightArm", spine, 0.2f * side, 0.25f);
    const int foreArm = add(left ? "LeftForeArm" : "RightForeArm", arm, 0.3f * side, 0.0f);
    add(left ? "LeftHand" : "RightHand", foreArm, 0.25f * side, 0.0f);
    const int upLeg = add(left ? "LeftUpLeg" : "RightUpLeg", hips, 0.1f * side, 0.0f);
    add(left ? "LeftLeg" : "RightLeg", upLeg, 0.0f, -0.45f);
  }
  return skeleton;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const rigforge::Skeleton skeleton = humanoid();
  const std::string text(reinterpret_cast<const char*>(data), size);
  const rigforge::Result<rigforge::ArmatureFile> file = rigforge::parseArmature(text, "fuzz.json", skeleton);
  if (!file.ok()) return 0;
  const rigforge::Result<std::string> written = rigforge::armatureToText(file->armature, skeleton);
  if (!written.ok()) __builtin_trap();
  const rigforge::Result<rigforge::ArmatureFile> back =
      rigforge::parseArmature(*written, "fuzz-back.json", skeleton);
  if (!back.ok() || back->armature.chains.size() != file->armature.chains.size()) __builtin_trap();
  return 0;
}
