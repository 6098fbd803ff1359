#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "rigforge/core/character.hpp"
#include "rigforge/core/humanoid_joint.hpp"
#include "rigforge/core/result.hpp"
#include "rigforge/eval/rig_metrics_skin.hpp"
#include "rigforge/rig/weights_options.hpp"

namespace rigforge {

// The parts of a body a skin comparison is broken down by, left and right together. A vertex belongs to the
// region of the joint that moves it most in the reference skin (face bones count as the head, finger bones as
// the hand); kOther holds vertices of joints no name profile knows.
enum class BodyRegion {
  kHead,
  kTorso,
  kShoulders,
  kUpperArms,
  kForearms,
  kHands,
  kThighs,
  kShins,
  kFeet,
  kOther
};

inline constexpr int kBodyRegionCount = static_cast<int>(BodyRegion::kOther) + 1;

// Text form ("upper arms").
const char* toString(BodyRegion region);
BodyRegion bodyRegionOf(CanonicalJoint joint);

// One weights method to try against a reference skin: a name for the report and the options.
struct ReferenceSkinMethod {
  std::string name;
  WeightsOptions weights;
};

// Bone heat, voxel binding and nearest bone, each with 4 influences and no smoothing.
std::vector<ReferenceSkinMethod> defaultReferenceSkinMethods();

struct ReferenceSkinOptions {
  std::vector<ReferenceSkinMethod> methods;  // empty: defaultReferenceSkinMethods()
  int framesPerClip = 24;                    // sample times per clip, spread evenly, ends excluded
  SkinComparisonOptions comparison;
};

// One method's skin against the reference: the whole mesh and each region (percentages of the height).
struct ReferenceSkinMethodResult {
  std::string method;
  std::string error;     // why the weights could not be computed; empty when they were
  double seconds = 0.0;  // wall-clock time of the weights computation
  SkinComparison whole;
  std::array<SkinComparison, kBodyRegionCount> regions;
  std::vector<std::string> notes;  // the weights report's sentences (fallbacks, warnings)
};

// A skinned character's own skin as the reference: its mesh re-weighted on its own skeleton (at the bind
// pose, with the skin's own deforming joints) by each method, both skins playing every clip of that skeleton.
struct ReferenceSkinEvaluation {
  std::string name;         // the character's name or file
  int skeleton = 0;         // the skinned skeleton
  int joints = 0;           // its joints
  int deformingJoints = 0;  // joints the reference skin uses
  int vertices = 0;
  int triangles = 0;
  float height = 0.0f;  // metres, of the mesh at bind time
  std::vector<std::string> clips;
  int frames = 0;  // poses compared: framesPerClip × clips
  std::array<int, kBodyRegionCount> regionVertices{};
  std::vector<ReferenceSkinMethodResult> methods;
};

// Measures each method against `character`'s own skin. Fails when the character has no skinned mesh, no clip
// for the skinned skeleton, or its skin cannot be posed; a method whose weights fail is a result with its
// error.
Result<ReferenceSkinEvaluation> evaluateAgainstReferenceSkin(const Character& character,
                                                             const ReferenceSkinOptions& options = {});

// A synthetic humanoid (randomHumanoidParams(seed, voxelSize)) with the skin its generator designs as the
// reference (SyntheticHumanoid::referenceSkin), playing `motionPath` (a clip file; "" = CMU 01_01 in
// `modelsDir`) retargeted onto it in place at 10 fps. Named "seed S".
Result<ReferenceSkinEvaluation> evaluateSyntheticReferenceSkin(std::uint32_t seed, float voxelSize,
                                                               const std::string& motionPath,
                                                               const std::string& modelsDir,
                                                               const ReferenceSkinOptions& options = {});

// Issue 14's targets for a skin against an artist's: mean ≤ 0.1 %, p95 ≤ 0.5 %, max ≤ 3 % of the height, at
// most 1 % of the vertices beyond 2 % of it, and no more torn vertices than the artist's skin.
struct ReferenceSkinTargets {
  double meanPercent = 0.1;
  double p95Percent = 0.5;
  double maxPercent = 3.0;
  double verticesBeyondPercent = 1.0;
};

// One line per target for one method: "mean 0.21 % (target ≤ 0.1 %): not met".
std::vector<std::string> referenceSkinTargetLines(const ReferenceSkinMethodResult& result,
                                                  const ReferenceSkinTargets& targets = {});

}  // namespace rigforge
