#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "rigforge/core/result.hpp"
#include "rigforge/eval/rig_metrics_inside.hpp"
#include "rigforge/eval/rig_metrics_joints.hpp"
#include "rigforge/eval/rig_metrics_skin.hpp"
#include "rigforge/eval/rig_metrics_symmetry.hpp"
#include "rigforge/eval/rig_metrics_topology.hpp"
#include "rigforge/rig/external_rigger.hpp"
#include "rigforge/rig/synthetic_humanoid.hpp"
#include "rigforge/rig/weights_options.hpp"

namespace rigforge {

// What one rig-evaluation run does: how many synthetic humanoids from which seed, whether the real meshes
// are added, which motion the skins play and where the rigged characters are kept.
struct RigEvaluationOptions {
  int count = 100;          // synthetic humanoids, seeds seed … seed + count − 1
  std::uint32_t seed = 1;   // first seed of randomHumanoidParams
  float voxelSize = 0.01f;  // marching-cubes spacing of the humanoids, metres
  SyntheticFingers fingers = SyntheticFingers::kNone;  // the humanoids' hands (separate ones need ≤ 5 mm)
  bool separateParts = false;  // humanoids built of separate pieces (SyntheticHumanoidParams::separateParts)
  bool real = false;                                   // also HUMAN.blend and BCN_Epileptic.X
  std::string modelsDir = "/usr/share/assimp/models";  // Debian's assimp-testmodels
  std::string motion;                            // clip for the skin checks; "" = modelsDir/BVH/01_01.bvh
  int skinFrames = 24;                           // frames of the clip the skins are compared on
  WeightsMethod weights = WeightsMethod::kHeat;  // weights of the evaluated rig
  int influences = 4;                            // per vertex, 4 or 8
  std::optional<ExternalRiggerConfig> rigger;    // an external rigger instead of the native one
  std::string keepDir;  // when set, the rigged characters are written here as <case>.glb
  std::function<void(int done, int total, const std::string& next)> progress;  // before each case
};

// Everything measured on one mesh. Percentages are of the rig's height; "has" flags say which parts apply
// (a static mesh has no reference joints).
struct RigCaseResult {
  std::string name;     // "seed 17", "HUMAN.blend", "BCN_Epileptic.X"
  std::string kind;     // "synthetic" or "real"
  std::string setup;    // what the case is: proportions and pose, or the file and its reference
  bool valid = false;   // a rig came out: valid character, humanoid topology, finite joints
  std::string error;    // why not, when not valid
  float height = 0.0f;  // metres, of the rigged mesh
  int vertices = 0;
  int triangles = 0;
  HumanoidTopology topology;
  LimbLabelCheck labels;
  bool hasReferenceJoints = false;
  JointPositionError joints;    // against the reference joints (the fingers' apart)
  bool hasFingerTruth = false;  // the reference has finger joints (a synthetic humanoid with fingers)
  int fingerJointsFitted = 0;   // finger joints in the rig
  JointPositionError
      fingers;           // the fingers' three joints each, when both the rig and the reference have them
  double chamfer = 0.0;  // CD-J2J against the reference joints, metres
  double chamferPercent = 0.0;
  JointsInside inside;
  SymmetryError symmetry;  // across x = 0
  bool hasSkin = false;
  std::string skinReference;  // what the skins were compared with
  SkinComparison skin;
  std::vector<std::string> notes;  // what the rigger reported or the evaluation noticed
  std::string kept;                // path of the written rigged character, "" when none
  double seconds = 0.0;            // rig + measurements, wall time
};

// The run's aggregate against the rigging targets: 100 % valid rigs, mean joint error ≤ 2 % and max ≤ 5 %
// of the height over the synthetic humanoids.
struct RigEvaluationSummary {
  int cases = 0;                  // synthetic
  int valid = 0;                  // synthetic with a valid rig
  double meanErrorPercent = 0.0;  // over every joint of every valid synthetic rig
  double maxErrorPercent = 0.0;   // largest single joint error
  double meanOfCaseMaxPercent = 0.0;
  std::string worstCase;        // name of the case with the largest max error
  int casesOverMax = 0;         // cases whose max joint error exceeds 5 %
  double chamferPercent = 0.0;  // mean CD-J2J
  int jointsOutside = 0;        // over all synthetic rigs
  double symmetryMeanPercent = 0.0;
  double skinMeanPercent = 0.0;   // mean over cases of the mean vertex distance
  double skinP95Percent = 0.0;    // mean over cases of the 95th percentile
  double skinMaxPercent = 0.0;    // largest
  int tornVertices = 0;           // sum over cases
  int referenceTornVertices = 0;  // the same on the ground-truth rigs
  int tornBeyondReference = 0;    // torn on the fit but not on the ground truth
  int stuckVertices = 0;
  int fingerCases = 0;             // valid cases whose reference has fingers
  int fingerCasesFitted = 0;       // … whose rig has fingers too
  double fingerMeanPercent = 0.0;  // over every paired finger joint of those
  double fingerMaxPercent = 0.0;   // largest single finger joint error
  bool validTargetMet = false;
  bool meanTargetMet = false;
  bool maxTargetMet = false;
};

struct RigEvaluation {
  RigEvaluationOptions options;
  std::vector<RigCaseResult> synthetic;
  std::vector<RigCaseResult> real;
  RigEvaluationSummary summary;
  double seconds = 0.0;
};

// Rigs synthetic humanoid `seed` with the native rigger and measures it against its ground truth: joints,
// Chamfer, inside, symmetry, topology, labels, and its skin against the ground-truth skeleton with the same
// weights method while both play `motion` (a clip file; retargeted onto the ground truth). A failed rig is
// a case with valid = false, not an error.
RigCaseResult evaluateSyntheticHumanoid(std::uint32_t seed, const RigEvaluationOptions& options);

// HUMAN.blend (static A-pose): rigged natively; topology, labels, inside, symmetry; skin while playing the
// motion retargeted onto the rig, against the same skeleton with nearest-bone weights.
RigCaseResult evaluateStaticMesh(const std::string& path, const RigEvaluationOptions& options);

// A rigged file (BCN_Epileptic.X): its skin stripped, the mesh rigged natively and compared with the file's
// own skeleton (joints by canonical name) and skin (both playing the file's first clip).
RigCaseResult evaluateAgainstOwnRig(const std::string& path, const RigEvaluationOptions& options);

// The whole run: options.count synthetic humanoids, then the real meshes when asked, and the summary. Fails
// only when the motion file cannot be loaded or the options are out of range.
Result<RigEvaluation> runRigEvaluation(const RigEvaluationOptions& options);

// The summary of a set of synthetic cases.
RigEvaluationSummary summarizeRigCases(const std::vector<RigCaseResult>& synthetic);

}  // namespace rigforge
