#pragma once

#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "rigforge/core/skeleton.hpp"

// The one synthetic humanoid skeleton of the tests and benchmarks: Mixamo-style joints in a T-pose (+Y up,
// facing +Z, left +X, toes about 2 cm above y = 0), bone lengths jittered per seed (the same for both
// sides), with options for the variations matching and retargeting must survive: spine joint count, forearm
// twist joints, hip-offset joints, a split pelvis, a missing arm, a tail, fingers, end sites, longer legs,
// another up axis or facing, a mirror image, swapped or meaningless names. (Meshes with ground truth come
// from the rig layer's generateHumanoid.)
namespace rigforge::testing {

enum class Naming {
  kMixamo,       // "mixamorig:LeftArm", …
  kSwapped,      // Mixamo names with Left and Right exchanged
  kMeaningless,  // "bone7": no name profile can help; humanoidJoint() finds a joint by its Mixamo name
};

struct HumanoidSpec {
  unsigned seed = 1;
  float jitter = 0.1f;     // each bone's length varies by up to this fraction with the seed (0: exact)
  int spineJoints = 3;     // joints between the hips and the neck
  int armTwistJoints = 0;  // joints between the forearm and the hand ("LeftForeArmTwist1", …)
  bool hipJoints = false;  // a hip-offset joint above each upper leg ("LeftHipJoint", as CMU files have)
  // The hips split as 3ds Max's Biped splits them (BCN_Epileptic): the legs hang from "LowerPelvis", about 7
  // cm below the hips, and the spine from "UpperPelvis", at the hips; every other joint stays where it was.
  bool splitPelvis = false;
  bool leftArm = true;
  bool rightArm = true;
  bool fingers = true;                  // five three-joint fingers per hand
  bool tail = false;                    // a five-joint tail leaving the hips backwards
  bool endSites = true;                 // "HeadTop_End" and toe "_End" leaves
  bool mirrored = false;                // every offset's x negated (left and right geometry exchanged)
  Quat orientation = Quat::Identity();  // applied to the whole body (e.g. Z-up, facing -X)
  float scale = 1.0f;                   // overall size factor
  float legLength = 1.0f;               // extra factor on the thighs and shins
  Naming naming = Naming::kMixamo;
};

class HumanoidBuilder {
 public:
  explicit HumanoidBuilder(const HumanoidSpec& spec) : spec_(spec), random_(spec.seed) {}

  Skeleton build() {
    if (spec_.jitter > 0.0f) {
      std::uniform_real_distribution<float> jitter(1.0f - spec_.jitter, 1.0f + spec_.jitter);
      for (float& j : jitter_) j = jitter(random_);
    }
    skeleton_.name = "humanoid";
    const float hipsHeight = 1.0f + 0.87f * (spec_.legLength - 1.0f);
    const Vec3 hipsPosition = spec_.orientation * Vec3(0.0f, hipsHeight * spec_.scale, 0.0f);
    const int hips =
        skeleton_.addJoint(nameOf("Hips"), kNoParent, Transform{hipsPosition, spec_.orientation});
    int spine = hips;
    int legs = hips;
    if (spec_.splitPelvis) {
      legs = add("LowerPelvis", hips, Vec3(0.0f, -0.07f, 0.0f), 0);
      spine = add("UpperPelvis", hips, Vec3::Zero(), 0);
    }
    for (int s = 0; s < spec_.spineJoints; ++s) {
      const std::string name = s == 0 ? "Spine" : "Spine" + std::to_string(s);
      spine = add(name, spine, Vec3(0.0f, (s == 0 ? 0.1f : 0.0f) + 0.4f / spec_.spineJoints, -0.005f), 0);
    }
    const int neck = add("Neck", spine, Vec3(0.0f, 0.1f, 0.0f), 1);
    const int head = add("Head", neck, Vec3(0.0f, 0.1f, 0.02f), 2);
    if (spec_.endSites) add("HeadTop_End", head, Vec3(0.0f, 0.17f, 0.0f), 3);
    for (const char* side : {"Left", "Right"}) {
      const float x = side[0] == 'L' ? 1.0f : -1.0f;
      if ((x > 0 && spec_.leftArm) || (x < 0 && spec_.rightArm)) addArm(side, x, spine);
    }
    for (const char* side : {"Left", "Right"}) addLeg(side, side[0] == 'L' ? 1.0f : -1.0f, hips, legs);
    if (spec_.tail) {
      int tail = add("Tail", hips, Vec3(0.0f, 0.0f, -0.1f), 4);
      for (int t = 1; t < 5; ++t) tail = add("Tail" + std::to_string(t), tail, Vec3(0.0f, -0.04f, -0.12f), 4);
    }
    return skeleton_;
  }

 private:
  void addArm(const std::string& side, float x, int chest) {
    const int shoulder = add(side + "Shoulder", chest, Vec3(0.06f * x, 0.05f, 0.0f), 5);
    const int arm = add(side + "Arm", shoulder, Vec3(0.12f * x, 0.0f, 0.0f), 6);
    int foreArm = add(side + "ForeArm", arm, Vec3(0.28f * x, 0.0f, 0.0f), 7);
    const float toHand = 0.25f / static_cast<float>(spec_.armTwistJoints + 1);
    for (int t = 1; t <= spec_.armTwistJoints; ++t)
      foreArm = add(side + "ForeArmTwist" + std::to_string(t), foreArm, Vec3(toHand * x, 0.0f, 0.0f), 8);
    const int hand = add(side + "Hand", foreArm, Vec3(toHand * x, 0.0f, 0.0f), 8);
    if (!spec_.fingers) return;
    const char* names[] = {"Thumb", "Index", "Middle", "Ring", "Pinky"};
    const Vec3 bases[] = {Vec3(0.03f * x, -0.01f, 0.04f), Vec3(0.09f * x, 0.0f, 0.03f),
                          Vec3(0.095f * x, 0.0f, 0.01f), Vec3(0.09f * x, 0.0f, -0.01f),
                          Vec3(0.08f * x, 0.0f, -0.03f)};
    for (int f = 0; f < 5; ++f) {
      int joint = add(side + "Hand" + names[f] + "1", hand, bases[f], 9);
      const Vec3 step = f == 0 ? Vec3(0.02f * x, 0.0f, 0.02f) : Vec3(0.03f * x, 0.0f, 0.0f);
      for (int k = 2; k <= 3; ++k) joint = add(side + "Hand" + names[f] + std::to_string(k), joint, step, 9);
    }
  }

  // A leg hanging from `legs`, placed as if it hung from `hips` (they differ for a split pelvis).
  void addLeg(const std::string& side, float x, int hips, int legs) {
    const Vec3 below =
        legs == hips ? Vec3::Zero() : skeleton_.restPose[static_cast<size_t>(legs)].translation;
    int top = legs;
    Vec3 toUpLeg(0.09f * x, -0.05f, 0.0f);
    if (spec_.hipJoints) {
      top = add(side + "HipJoint", legs, Vec3(0.02f * x, -0.02f, 0.0f), 10, below);
      toUpLeg = Vec3(0.07f * x, -0.03f, 0.0f);
    }
    const int upLeg = add(side + "UpLeg", top, toUpLeg, 10, top == legs ? below : Vec3::Zero());
    const int leg = add(side + "Leg", upLeg, Vec3(0.0f, -0.45f * spec_.legLength, 0.0f), 11);
    const int foot = add(side + "Foot", leg, Vec3(0.0f, -0.42f * spec_.legLength, 0.0f), 12);
    const int toe = add(side + "ToeBase", foot, Vec3(0.0f, -0.06f, 0.12f), 13);
    if (spec_.endSites) add(side + "Toe_End", toe, Vec3(0.0f, 0.0f, 0.06f), 14);
  }

  // Adds a joint with a jittered offset (`bone` selects the jitter, shared by both sides), less `shift` (an
  // offset already jittered, scaled and mirrored).
  int add(const std::string& name, int parent, Vec3 offset, int bone, const Vec3& shift = Vec3::Zero()) {
    offset *= jitter_[static_cast<size_t>(bone)] * spec_.scale;
    if (spec_.mirrored) offset.x() = -offset.x();
    return skeleton_.addJoint(nameOf(name), parent, Transform{Vec3(offset - shift)});
  }

  std::string nameOf(std::string name) const {
    switch (spec_.naming) {
      case Naming::kMeaningless:
        return "bone" + std::to_string(skeleton_.jointCount());
      case Naming::kSwapped:
        if (name.rfind("Left", 0) == 0) {
          name = "Right" + name.substr(4);
        } else if (name.rfind("Right", 0) == 0) {
          name = "Left" + name.substr(5);
        }
        break;
      case Naming::kMixamo:
        break;
    }
    return "mixamorig:" + name;
  }

  HumanoidSpec spec_;
  std::mt19937 random_;
  float jitter_[15] = {1.0f, 1.0f, 1.0f, 1.0f, 1.0f, 1.0f, 1.0f, 1.0f,
                       1.0f, 1.0f, 1.0f, 1.0f, 1.0f, 1.0f, 1.0f};
  Skeleton skeleton_;
};

inline Skeleton makeHumanoid(const HumanoidSpec& spec = {}) { return HumanoidBuilder(spec).build(); }

// The index of the joint Mixamo would call `mixamoName` ("LeftForeArm", without the prefix) in the skeleton
// `spec` builds, whatever its naming; -1 when it has no such joint.
inline int humanoidJoint(HumanoidSpec spec, std::string_view mixamoName) {
  spec.naming = Naming::kMixamo;
  return makeHumanoid(spec).findJoint("mixamorig:" + std::string(mixamoName));
}

// Rotation taking +Y up to +Z up (a Z-up file's body).
inline Quat zUpOrientation() {
  return Quat(Eigen::AngleAxisf(static_cast<float>(M_PI) / 2.0f, Vec3::UnitX()));
}
// Rotation turning the facing from +Z to -X.
inline Quat facingMinusX() {
  return Quat(Eigen::AngleAxisf(-static_cast<float>(M_PI) / 2.0f, Vec3::UnitY()));
}

}  // namespace rigforge::testing
