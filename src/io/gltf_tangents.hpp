#pragma once

#include "rigforge/core/mesh.hpp"

namespace rigforge::gltf {

// Fills `primitive.tangents` with per-vertex tangents (xyz unit, orthogonal to the normal; w = ±1 bitangent
// sign) from the UV gradients of its triangles in `texcoords0`, for primitives whose material needs a
// tangent space the file did not provide. Vertices without usable UVs get any unit vector perpendicular to
// the normal. Needs normals; does nothing without them.
void generateTangents(Primitive& primitive);

}  // namespace rigforge::gltf
