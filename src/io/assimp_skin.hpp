#pragma once

#include <unordered_map>
#include <vector>

#include "assimp_context.hpp"

struct aiMesh;

namespace rigforge::assimp_detail {

// The joints and inverse bind matrices shared by the skinned aiMeshes of one mesh instance: the union of
// their bones, each bone node once, in order of first appearance. Assimp's aiBone::mOffsetMatrix maps the
// mesh node's space to the bone's space at bind time, which is exactly glTF's inverse bind matrix when
// vertices stay in the mesh node's space; the skinned result, model(joint)·IBM·v, then lands in model space
// with the mesh node's own transform already folded in (so glTF's rule of ignoring a skinned node's transform
// holds).
struct SkinBinding {
  std::vector<int> joints;                   // skeleton joint of each skin slot
  std::vector<Mat4> inverseBindMatrices;     // per slot: mesh-node space → joint space (file units)
  std::unordered_map<int, int> slotOfJoint;  // skeleton joint → slot
};

// Weight repairs summed over an import, each reported once.
struct InfluenceRepairs {
  int droppedInfluenceVertices = 0;  // vertices with more than kMaxInfluences weights (the smallest dropped)
  int unnormalizedVertices = 0;      // vertices whose weights did not sum to one (before dropping)
  int unweightedVertices = 0;        // vertices no bone weighs, bound rigidly to the mesh node
  int missingBones = 0;              // bones naming no node, ignored
  int outOfRangeWeights = 0;         // weights naming a vertex the mesh does not have, ignored
};

// True when every bone of `mesh` that names a joint already in `binding` has the same offset matrix there, so
// the mesh can share the binding (one Skin) with the aiMeshes already in it.
bool bonesAgree(const ImportContext& context, const aiMesh& mesh, const SkinBinding& binding);

// Adds the bones of `mesh` to `binding` (new joints get a slot; missing bone nodes are counted).
void addBones(const ImportContext& context, const aiMesh& mesh, SkinBinding& binding,
              InfluenceRepairs& repairs);

// Per-vertex influences of `mesh` as slots of `binding`: at most kMaxInfluences per vertex, sorted and
// normalized (4 per vertex when no vertex needs more). A vertex no bone weighs is bound fully to
// `meshNodeJoint`, added to the binding with an identity inverse bind matrix if it is not there yet.
VertexInfluences buildInfluences(const ImportContext& context, const aiMesh& mesh, int meshNodeJoint,
                                 SkinBinding& binding, InfluenceRepairs& repairs);

}  // namespace rigforge::assimp_detail
