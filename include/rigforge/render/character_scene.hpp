#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "rigforge/core/character.hpp"
#include "rigforge/core/result.hpp"
#include "rigforge/render/scene.hpp"

namespace rigforge {

// What of a character a picture shows.
struct CharacterSceneOptions {
  int clip = -1;             // index into Character::clips, -1 for the rest pose
  std::string weightsJoint;  // name of a joint whose skin weights colour the meshes as a heat map, or empty
  bool showMeshes = true;
  bool showSkeletons = true;
  Vec4 boneColor = Vec4(0.95f, 0.85f, 0.35f, 1.0f);  // display RGBA
  float boneThickness = 0.0f;  // SceneSkeleton::thickness; 0 picks 1 for a bare skeleton, 0.4 with meshes
};

// Turns a Character at any time of one of its clips into a Scene: samples the clip, runs forward kinematics,
// skins every skinned mesh instance on the CPU (rigid instances follow their joint), and colours vertices by
// their material's base colour (and its base-colour texture, decoded once) or, with `weightsJoint`, by that
// joint's weight (heatColor). Meshes no
// instance places are drawn at the origin. Joints above a skin's joints that no skin uses (Assimp's
// "$dummy_root", an armature node) are hidden. It keeps a pointer to the character, which must outlive it.
class CharacterPoser {
 public:
  // Fails (kUsage, naming the character's file) on a clip index out of range or a `weightsJoint` that no
  // skeleton has or that weights no vertex; on an invalid character (Character::validate).
  static Result<std::unique_ptr<CharacterPoser>> create(const Character& character,
                                                        const CharacterSceneOptions& options);

  // The scene at `timeSeconds` of the clip (clamped to its range; ignored for the rest pose).
  Scene pose(float timeSeconds);
  // How many meshes (one per drawn primitive) and skeletons `poseInto` fills.
  int meshCount() const;
  int skeletonCount() const;
  // Poses into caller-owned slots, `meshCount()` meshes and `skeletonCount()` skeletons (fewer are filled as
  // far as they go), reusing their buffers: a mesh this poser filled before keeps its triangles and colours
  // and only gets new vertices, so playing a clip allocates nothing per frame. Slots filled by another poser
  // must be cleared first.
  void poseInto(float timeSeconds, std::span<SceneMesh> meshes, std::span<SceneSkeleton> skeletons);

 private:
  CharacterPoser() = default;

  const Character* character_ = nullptr;
  CharacterSceneOptions options_;
  // Per drawn mesh (instances in order, then meshes without an instance), per primitive: the per-vertex
  // weight of `weightsJoint` in [0, 1]; empty without `weightsJoint`.
  std::vector<std::vector<std::vector<float>>> weightField_;
  std::vector<int> unplacedMeshes_;                      // meshes that no instance places
  std::vector<std::vector<std::uint8_t>> hiddenJoints_;  // per skeleton, SceneSkeleton::hidden
  std::vector<std::vector<Mat4>> model_;                 // scratch: per skeleton, model matrices of the pose
  std::vector<Mat4> skinMatrices_;                       // scratch: one skin's matrices
  std::vector<std::shared_ptr<const RgbaImage>>
      materialTextures_;  // per material: decoded base colour, or null
};

}  // namespace rigforge
