#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "humanoid_landmarks.hpp"
#include "rigforge/core/math.hpp"
#include "solid_field.hpp"

namespace rigforge {

// The three joints of one arm (upper arm, forearm, hand: Mixamo's LeftArm, LeftForeArm, LeftHand) placed in
// a solid field from the arm's medial path, and how they were found. The path from the finger tip cuts into
// the torso wherever the arm touches it (an armpit fused by the voxelization), so the shoulder joint is not
// taken on the path: it is found from the body's outline at the shoulder's height (arms that hang or are
// held in an A) or where the path enters the torso (arms held out), and the chain runs along the path up to
// where it leaves the arm and then straight to that joint.
struct ArmFit {
  Vec3 shoulder = Vec3::Zero();   // upper-arm joint (head of the humerus), model space, metres
  Vec3 elbow = Vec3::Zero();      // forearm joint, model space, metres
  Vec3 wrist = Vec3::Zero();      // hand joint, model space, metres
  Vec3 extremity = Vec3::Zero();  // the arm's far end (a finger tip), model space, metres
  float length = 0.0f;            // metres along the chain from the arm's extremity to the shoulder joint
  float handLength = 0.0f;        // metres along the chain from the extremity to the wrist
  bool flatHand = false;          // a hand flatter than the forearm was found at the extremity
  std::string shoulderFrom;       // what the shoulder joint was placed from, a phrase
  std::string elbowFrom;          // what the elbow was placed from, a phrase
  std::string wristFrom;          // what the wrist was placed from, a phrase
  std::string note;               // what was found, one sentence
};

// The body's mesh (model space, metres), where the hand's cross-sections are measured exactly; empty to
// measure them on the voxels alone.
struct ArmMesh {
  std::span<const Vec3> positions;
  std::span<const std::uint32_t> indices;  // 3 × #T into positions
};

// Fits one arm. `arm` runs from the extremity inwards (HumanoidLandmarks::paths[kLeftArm or kRightArm]);
// `height` is the body's height and `shoulderY` the usual height of the shoulder joints (both metres, from
// the trunk's landmarks); `centreX` is the body's mid-plane, so the arm's side is the sign of its x from it.
// `knownHandLength` (metres, 0 for none) is used when no flat hand is found: the other arm's, for a body
// whose one hand was missed.
ArmFit fitHumanoidArm(const SolidField& field, const MedialPath& arm, const ArmMesh& mesh, float height,
                      float shoulderY, float centreX, float knownHandLength = 0.0f);

}  // namespace rigforge
