#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "rigforge/core/mesh.hpp"
#include "rigforge/core/progress.hpp"
#include "rigforge/core/result.hpp"
#include "rigforge/core/skeleton.hpp"
#include "rigforge/rig/humanoid_check.hpp"
#include "rigforge/rig/weights_options.hpp"

namespace rigforge {

// The mesh an auto-rigger works on: the analysis mesh after preparation (welded, one vertex per position),
// in model space with +Y up and the character facing +Z, metres.
struct RigMesh {
  std::span<const Vec3> positions;         // #V model space, metres
  std::span<const std::uint32_t> indices;  // 3 × #T into positions
};

// Choices common to every auto-rigger; each method reads what applies to it. The thesis's
// IAutoRigger<Options> took a per-method type; one struct lets the CLI and files set any method's options
// by name and compare methods on the same settings.
struct AutoRigOptions {
  WeightsOptions weights;  // how skin weights are computed when the rigger does not supply them
  bool force = false;  // rig a mesh the humanoid check refuses (confidence below kHumanoidThreshold), warning
  ProgressCallback progress;  // the rigger's stages ("fitting the skeleton", then the weights'); when set it
                              // also drives the weights, in place of weights.progress
};

// What a rigger detected, assumed and warned about, in sentences a person reads, plus what an external tool
// printed on its error stream.
struct RigReport {
  std::string rigger;                          // name of the method that produced the rig
  std::vector<std::string> detected;           // e.g. "arms at 42° from the body (A-pose)"
  std::vector<std::string> assumptions;        // e.g. "facing +Z (no feet found)"
  std::vector<std::string> warnings;           // e.g. "312 vertices had no skin weights: nearest joint used"
  std::vector<std::string> jointSources;       // per skeleton joint: what it was placed from; empty if unsaid
  std::string toolStderr;                      // an external tool's stderr, empty for native riggers
  std::optional<HumanoidConfidence> humanoid;  // the humanoid check, when the rigger made it (native)
  double seconds = 0.0;                        // wall time of the rig call
};

// A rig for a RigMesh: the skeleton at its rest pose in the mesh's model space and, per mesh vertex, its
// influences (joints are skeleton joint indices, sorted and normalized).
struct RigResult {
  Skeleton skeleton;
  VertexInfluences influences;  // #V × perVertex
  RigReport report;
};

// The interface every automatic rigging method implements (the native humanoid fitter, external tools such
// as RigNet), so that methods can be swapped and compared on the same mesh.
class AutoRigger {
 public:
  virtual ~AutoRigger() = default;
  virtual std::string name() const = 0;
  // Rigs `mesh`. Errors name what failed (an external tool's exit status and stderr, a malformed result).
  virtual Result<RigResult> rig(const RigMesh& mesh, const AutoRigOptions& options) = 0;
};

}  // namespace rigforge
