// The native rigger on real meshes: BLEND/HUMAN.blend (a mannequin with arms hanging about 30° from the body
// and stumps for hands) and the mesh of X/BCN_Epileptic.X (arms hanging, the left hand's fingers resting on
// the thigh, so the voxels merge them): joints where an animator would put them, and heat weights on their
// own side. Checked after rigCharacter, in metres, in RigForge's frame (+Y up, facing +Z, left = +X).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "mesh_inside.hpp"
#include "rigforge/io/character_file.hpp"
#include "rigforge/kinematics/forward_kinematics.hpp"
#include "rigforge/rig/character_rigging.hpp"
#include "rigforge/rig/mesh_gather.hpp"
#include "rigforge/rig/mesh_prepare.hpp"
#include "rigforge/rig/native_rigger.hpp"
#include "solid_field.hpp"
#include "support/test_paths.hpp"

namespace rigforge {
namespace {

// One rig of HUMAN.blend shared by the tests (rigging takes most of a second).
struct RiggedHuman {
  Character character;
  std::vector<Vec3> joints;     // model space, metres, per skeleton joint
  std::vector<Vec3> positions;  // every vertex of every primitive, metres
  float height = 0.0f;
  std::string error;
};

const RiggedHuman& riggedHuman() {
  static const RiggedHuman rigged = [] {
    RiggedHuman out;
    Result<Character> loaded = loadCharacter(testing::modelPath("BLEND/HUMAN.blend"));
    if (!loaded) {
      out.error = loaded.error().toString();
      return out;
    }
    NativeHumanoidRigger rigger;
    CharacterRigOptions options;
    options.normalize = true;  // checked in RigForge's frame
    Result<CharacterRig> rig = rigCharacter(*loaded, rigger, options);
    if (!rig) {
      out.error = rig.error().toString();
      return out;
    }
    out.character = std::move(rig->character);
    const Skeleton& skeleton = out.character.skeletons.front();
    out.joints = computeJointPositions(skeleton, Pose::rest(skeleton));
    float low = INFINITY, high = -INFINITY;
    for (const Mesh& mesh : out.character.meshes) {
      for (const Primitive& primitive : mesh.primitives) {
        for (const Vec3& p : primitive.positions) {
          out.positions.push_back(p);
          low = std::min(low, p.y());
          high = std::max(high, p.y());
        }
      }
    }
    out.height = high - low;
    return out;
  }();
  return rigged;
}

Vec3 joint(const RiggedHuman& rigged, const std::string& name) {
  const int index = rigged.character.skeletons.front().findJoint(name);
  EXPECT_GE(index, 0) << name;
  return index >= 0 ? rigged.joints[index] : Vec3::Zero();
}

TEST(RealMeshFit, HumanBlendShouldersSitUnderTheShoulderSurfaceInsideTheMesh) {
  const RiggedHuman& rigged = riggedHuman();
  ASSERT_TRUE(rigged.error.empty()) << rigged.error;
  const Skeleton& skeleton = rigged.character.skeletons.front();
  std::vector<std::uint32_t> indices;
  std::uint32_t base = 0;
  for (const Mesh& mesh : rigged.character.meshes) {
    for (const Primitive& primitive : mesh.primitives) {
      for (const std::uint32_t i : primitive.indices) indices.push_back(base + i);
      base += static_cast<std::uint32_t>(primitive.positions.size());
    }
  }
  Result<SolidField> field = buildSolidField(rigged.positions, indices, 128, 2);
  ASSERT_TRUE(field) << field.error().toString();
  for (int j = 0; j < skeleton.jointCount(); ++j) {
    EXPECT_GT(field->depthAt(rigged.joints[j]), 0.0f) << skeleton.jointNames[j] << " lies outside the mesh";
  }
  for (const char* name : {"LeftArm", "RightArm"}) {
    const Vec3 shoulder = joint(rigged, name);
    // The top of the shoulder: the highest vertex within 3 cm (in x and z) of the joint.
    float top = -INFINITY;
    for (const Vec3& p : rigged.positions) {
      if (std::abs(p.x() - shoulder.x()) < 0.03f && std::abs(p.z() - shoulder.z()) < 0.03f)
        top = std::max(top, p.y());
    }
    EXPECT_GT(top - shoulder.y(), 0.01f) << name << " at or above the shoulder's surface";
    EXPECT_LT(top - shoulder.y(), 0.09f) << name << " too far below the shoulder's surface (armpit)";
  }
}

TEST(RealMeshFit, HumanBlendArmChainsReachTheirExtremitiesOnTheirOwnSide) {
  const RiggedHuman& rigged = riggedHuman();
  ASSERT_TRUE(rigged.error.empty()) << rigged.error;
  for (const std::string side : {"Left", "Right"}) {
    const float sign = side == "Left" ? 1.0f : -1.0f;
    const Vec3 clavicle = joint(rigged, side + "Shoulder");
    const Vec3 shoulder = joint(rigged, side + "Arm");
    const Vec3 elbow = joint(rigged, side + "ForeArm");
    const Vec3 wrist = joint(rigged, side + "Hand");
    const Vec3 hip = joint(rigged, side + "UpLeg");
    EXPECT_GT(sign * clavicle.x(), 0.0f) << side << "Shoulder starts on the other side";
    EXPECT_GT(sign * shoulder.x(), 0.0f) << side << "Arm on the other side";
    // The arm's extremity: the vertex farthest from the shoulder joint among those well outside the hips.
    float reach = 0.0f;
    Vec3 extremity = shoulder;
    for (const Vec3& p : rigged.positions) {
      if (sign * p.x() < sign * hip.x() + 0.1f) continue;
      const float d = (p - shoulder).norm();
      if (d > reach) {
        reach = d;
        extremity = p;
      }
    }
    // The wrist where HUMAN's flat mitten of a hand begins: 5.9 % of the height from the finger tips (a
    // human hand is about 11 %); before the hand's sections were measured on the mesh it was missed and the
    // wrist put 3.5 % from the tips.
    EXPECT_GT((wrist - extremity).norm(), 0.03f * rigged.height) << side << "Hand at the arm's very end";
    EXPECT_LT((wrist - extremity).norm(), 0.12f * rigged.height) << side << "Hand far from the arm's end";
    const float upper = (elbow - shoulder).norm();
    const float fore = (wrist - elbow).norm();
    EXPECT_GT(upper / (upper + fore), 0.4f) << side << " elbow too near the shoulder";
    EXPECT_LT(upper / (upper + fore), 0.65f) << side << " elbow too near the wrist";
  }
}

// Every Left* joint's weighted vertices average on +X, every Right* joint's on -X.
void expectWeightsOnTheirOwnSide(const RiggedHuman& rigged) {
  const Skeleton& skeleton = rigged.character.skeletons.front();
  const Skin& skin = rigged.character.skins.front();
  std::vector<Vec3> weighted(skeleton.jointCount(), Vec3::Zero());
  std::vector<double> total(skeleton.jointCount(), 0.0);
  for (const Mesh& mesh : rigged.character.meshes) {
    for (const Primitive& primitive : mesh.primitives) {
      const VertexInfluences& influences = primitive.influences;
      for (int v = 0; v < influences.vertexCount(); ++v) {
        for (int k = 0; k < influences.perVertex; ++k) {
          const float w = influences.weights[v * influences.perVertex + k];
          const int j = skin.joints[influences.joints[v * influences.perVertex + k]];
          weighted[j] += w * primitive.positions[v];
          total[j] += w;
        }
      }
    }
  }
  for (int j = 0; j < skeleton.jointCount(); ++j) {
    const std::string& name = skeleton.jointNames[j];
    if (total[j] <= 0.0) continue;
    const float x = weighted[j].x() / static_cast<float>(total[j]);
    if (name.rfind("Left", 0) == 0) {
      EXPECT_GT(x, 0.0f) << name << "'s weights lean to the right";
    }
    if (name.rfind("Right", 0) == 0) {
      EXPECT_LT(x, 0.0f) << name << "'s weights lean to the left";
    }
  }
}

TEST(RealMeshFit, HumanBlendHeatWeightsStayOnTheirOwnSide) {
  const RiggedHuman& rigged = riggedHuman();
  ASSERT_TRUE(rigged.error.empty()) << rigged.error;
  expectWeightsOnTheirOwnSide(rigged);
}

// One rig of BCN_Epileptic's mesh, with the file's own joints (its bind pose) in the same frame.
struct RiggedBcn {
  RiggedHuman rigged;
  std::vector<std::pair<std::string, Vec3>> reference;  // file joint name, RigForge's frame, metres
};

const RiggedBcn& riggedBcn() {
  static const RiggedBcn out = [] {
    RiggedBcn bcn;
    Result<Character> loaded = loadCharacter(testing::modelPath("X/BCN_Epileptic.X"));
    if (!loaded) {
      bcn.rigged.error = loaded.error().toString();
      return bcn;
    }
    const GatheredMesh gathered = gatherCharacterMesh(*loaded);
    Result<PreparedMesh> prepared = prepareMesh(gathered.positions, gathered.indices);
    if (!prepared) {
      bcn.rigged.error = prepared.error().toString();
      return bcn;
    }
    const Transform toRig = prepared->frame.meshToCanonical();
    for (const Skin& skin : loaded->skins) {
      const Skeleton& skeleton = loaded->skeletons[skin.skeleton];
      for (size_t i = 0; i < skin.joints.size(); ++i) {
        const Mat4 bind = skin.inverseBindMatrices[i].inverse();
        bcn.reference.push_back(
            {skeleton.jointNames[skin.joints[i]], toRig.apply(Vec3(bind.topRightCorner<3, 1>()))});
      }
    }
    NativeHumanoidRigger rigger;
    CharacterRigOptions options;
    options.normalize = true;  // checked in RigForge's frame
    Result<CharacterRig> rig = rigCharacter(*loaded, rigger, options);
    if (!rig) {
      bcn.rigged.error = rig.error().toString();
      return bcn;
    }
    RiggedHuman& r = bcn.rigged;
    r.character = std::move(rig->character);
    const Skeleton& skeleton = r.character.skeletons.front();
    r.joints = computeJointPositions(skeleton, Pose::rest(skeleton));
    float low = INFINITY, high = -INFINITY;
    for (const Mesh& mesh : r.character.meshes) {
      for (const Primitive& primitive : mesh.primitives) {
        for (const Vec3& p : primitive.positions) {
          r.positions.push_back(p);
          low = std::min(low, p.y());
          high = std::max(high, p.y());
        }
      }
    }
    r.height = high - low;
    return bcn;
  }();
  return out;
}

// Inside by ray parity against the triangles, not only the voxels (a flat hand is a voxel or two thick);
// HeadTop_End is the end point on the top of the head, not a joint.
TEST(RealMeshFit, BcnEpilepticGetsAHumanoidWithEveryJointInside) {
  const RiggedBcn& bcn = riggedBcn();
  ASSERT_TRUE(bcn.rigged.error.empty()) << bcn.rigged.error;
  const Skeleton& skeleton = bcn.rigged.character.skeletons.front();
  EXPECT_EQ(skeleton.jointCount(), 23);
  std::vector<std::uint32_t> indices;
  std::uint32_t base = 0;
  for (const Mesh& mesh : bcn.rigged.character.meshes) {
    for (const Primitive& primitive : mesh.primitives) {
      for (const std::uint32_t i : primitive.indices) indices.push_back(base + i);
      base += static_cast<std::uint32_t>(primitive.positions.size());
    }
  }
  for (int j = 0; j < skeleton.jointCount(); ++j) {
    if (skeleton.jointNames[j] == "HeadTop_End") continue;
    EXPECT_TRUE(insideMeshByRays(bcn.rigged.joints[j], bcn.rigged.positions, indices))
        << skeleton.jointNames[j] << " lies outside the mesh";
  }
}

// Each joint within 4% of the height (7 cm) of the file's own: joints placed by different riggers differ by
// a few centimetres, while a joint on the wrong segment is a bone length away (the left hand found at the
// elbow, before the seam cut, was 31 cm from B_Hand_Left).
TEST(RealMeshFit, BcnEpilepticJointsNearTheFilesOwnRig) {
  const RiggedBcn& bcn = riggedBcn();
  ASSERT_TRUE(bcn.rigged.error.empty()) << bcn.rigged.error;
  const auto reference = [&](const std::string& name) {
    for (const auto& [file, p] : bcn.reference) {
      if (file == name) return p;
    }
    ADD_FAILURE() << "no " << name << " in the file";
    return Vec3(Vec3::Zero());
  };
  const std::pair<const char*, const char*> pairs[] = {{"LeftHand", "B_Hand_Left"},
                                                       {"RightHand", "B_Hand_Right"},
                                                       {"LeftForeArm", "B_ForeArm_Left"},
                                                       {"RightForeArm", "B_ForeArm_Right"},
                                                       {"LeftArm", "B_UpperArm_Left"},
                                                       {"RightArm", "B_UpperArm_Right"},
                                                       {"LeftLeg", "B_Knee_Left"},
                                                       {"RightLeg", "B_Knee_Right"},
                                                       {"LeftFoot", "B_Ankle_Left"},
                                                       {"RightFoot", "B_Ankle_Right"},
                                                       {"Neck", "B_Neck"}};
  for (const auto& [ours, theirs] : pairs) {
    const float distance = (joint(bcn.rigged, ours) - reference(theirs)).norm();
    EXPECT_LT(distance, 0.04f * bcn.rigged.height) << ours << " " << distance << " m from " << theirs;
  }
}

TEST(RealMeshFit, BcnEpilepticHeatWeightsStayOnTheirOwnSide) {
  const RiggedBcn& bcn = riggedBcn();
  ASSERT_TRUE(bcn.rigged.error.empty()) << bcn.rigged.error;
  expectWeightsOnTheirOwnSide(bcn.rigged);
}

}  // namespace
}  // namespace rigforge
