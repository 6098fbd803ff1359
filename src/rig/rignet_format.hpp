#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "rigforge/core/math.hpp"
#include "rigforge/core/result.hpp"

namespace rigforge {

// A rig as external tools describe it: named joints at model-space positions, a hierarchy, and sparse skin
// weights per vertex of the mesh the tool was given. RigNet's text format is one line per fact:
// `joints NAME x y z`, `root NAME`, `hier PARENT CHILD`, `skin VERTEX JOINT WEIGHT [JOINT WEIGHT …]`.
struct ExternalRig {
  std::vector<std::string> jointNames;
  std::vector<Vec3> positions;  // per joint, model space of the given mesh, its units
  std::vector<int> parents;     // per joint, kNoParent (-1) for the root
  // Per mesh vertex: (joint index, weight) pairs as the tool wrote them (weights ≥ 0, not necessarily
  // normalized); empty for a vertex the tool gave no weights.
  std::vector<std::vector<std::pair<int, float>>> skin;
};

// Parses RigNet's rig text for a mesh of `vertexCount` vertices. Errors name the file and line: unknown
// record, wrong field count, non-finite numbers, duplicate or unknown joint names, a vertex index out of
// range, negative weights, no root or several, a hierarchy that is not one tree under the root.
Result<ExternalRig> parseRigNetRig(std::string_view text, const std::string& fileName, int vertexCount);

// The rig as RigNet text (joints, root, hier, skin lines), readable by parseRigNetRig.
Result<std::string> rigNetRigToText(const ExternalRig& rig);

}  // namespace rigforge
