#pragma once

#include <string_view>
#include <vector>

#include "ik_cleanup.hpp"
#include "joint_imitation.hpp"
#include "limb_floor_guard.hpp"
#include "rigforge/core/progress.hpp"
#include "rigforge/kinematics/pose_frames.hpp"
#include "rigforge/retarget/body_hull.hpp"
#include "rigforge/retarget/retargeter.hpp"

namespace rigforge {

// The scratch and per-clip state of one Retargeter::run, sized once by startRun: nothing in the frame loops
// allocates. Per-frame tables are frames × chains, frames × feet or frames × hands, frame-major.
struct Retargeter::RunContext {
  std::vector<float> times;  // seconds, the frames the clip is sampled and baked at
  size_t frames = 0;
  size_t ns = 0;                  // source joints
  size_t nt = 0;                  // target joints
  size_t nc = 0;                  // chains
  size_t nf = 0;                  // feet
  size_t nh = 0;                  // hands
  Vec3 sourceUp = Vec3::UnitY();  // source model space
  Vec3 targetUp = Vec3::UnitY();  // target model space

  Pose sourcePose;
  std::vector<Transform> sourceWorld;
  std::vector<Quat> sourceModel;
  std::vector<Quat> sourceDelta;
  Pose targetPose;      // rest translations and scales, but the pelvis's: frames load into it
  PoseFrames imitated;  // per frame, after steps 1-3 (and the floor's lift of step 6)
  PoseFrames baked;     // per frame, what is baked: the imitated poses after steps 5 and 7
  std::vector<Transform> targetWorld;
  std::vector<Quat> targetModel;
  HullHeights heights;               // of the current target pose (targetWorld) along targetUp
  ImitationJob imitation;            // steps 1-2, bound to the poses above
  std::vector<Vec3> sourceVectors;   // frames × chains: source limb vectors in target model space
  std::vector<float> clearance;      // frames × feet: ankle height over the foot's lowest hull point, metres
  std::vector<float> handClearance;  // frames × hands: wrist height over the hand's lowest hull point
  std::vector<float> sourceLowest;   // per frame: lowest source foot joint along the source's up
  std::vector<float> sourceFootLowest;  // frames × feet: each source foot's lowest joint along up
  std::vector<Vec3> sourceHandLowest;   // frames × hands: source wrist moved down to its hand's lowest joint
  std::vector<float> bodyLowest;        // per frame: lowest hull point of the target's body joints (imitated)
  std::vector<Vec3> restingPoints;  // per frame: the pelvis moved down to its resting joints' lowest point
  std::vector<Vec3> sourceAnkles;   // frames × feet, source model space
  std::vector<Vec3> chainRoots;     // frames × chains: target chain root positions after imitation
  std::vector<Vec3> handPins;       // frames × hands: where a hand resting on the floor is held
  float sourceFloor = 0.0f;         // source floor height along the source's up, metres
  float floorOffset = 0.0f;         // metres along the target's up that mapFloor moved the imitated body by
  IkCleanup ik;
  std::vector<LimbFloorGuard> guards;          // per chain: bound for arms and legs, unused for the others
  const ProgressCallback* progress = nullptr;  // the run's callback, never null once the run started

  // Reports frame `f` of a pass that covers `begin`–`end` of the run, on every 64th frame only (the frame
  // loops take 10–40 µs a frame); false when the caller cancelled.
  bool reportFrame(size_t f, float begin, float end, std::string_view stage) const {
    if (f % 64 != 0) return true;
    return reportProgress(*progress,
                          begin + (end - begin) * static_cast<float>(f) / static_cast<float>(frames), stage);
  }
};

}  // namespace rigforge
