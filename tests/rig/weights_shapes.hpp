#pragma once

// Small meshes and skeletons generated in code for the skin-weights tests and benchmark: closed cylinders
// along +Y, spheres, and the damage that makes Blender's bone heat fail (loose pieces, holes, fins).

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "rigforge/core/skeleton.hpp"

namespace rigforge::testing {

// A triangle mesh: positions in metres and counter-clockwise triangles.
struct ShapeMesh {
  std::vector<Vec3> positions;
  std::vector<std::uint32_t> indices;

  void append(const ShapeMesh& other) {
    const auto base = static_cast<std::uint32_t>(positions.size());
    positions.insert(positions.end(), other.positions.begin(), other.positions.end());
    for (std::uint32_t index : other.indices) indices.push_back(base + index);
  }
  int triangleCount() const { return static_cast<int>(indices.size() / 3); }
};

// A closed cylinder around the +Y axis through (centreX, *, centreZ) from y0 to y1: `rings` + 1 rings of
// `segments` vertices (vertex k of ring r at angle 2πk/segments from +X towards +Z), capped by a centre
// vertex at each end. Mirror-symmetric in x, in z and, about the middle height, in y.
inline ShapeMesh makeCylinder(float radius, float y0, float y1, int rings, int segments, float centreX = 0.0f,
                              float centreZ = 0.0f) {
  ShapeMesh mesh;
  for (int r = 0; r <= rings; ++r) {
    const float y = y0 + (y1 - y0) * static_cast<float>(r) / rings;
    for (int k = 0; k < segments; ++k) {
      const float angle = 2.0f * std::numbers::pi_v<float> * static_cast<float>(k) / segments;
      mesh.positions.emplace_back(centreX + radius * std::cos(angle), y, centreZ + radius * std::sin(angle));
    }
  }
  const auto at = [&](int r, int k) { return static_cast<std::uint32_t>(r * segments + (k % segments)); };
  for (int r = 0; r < rings; ++r) {
    for (int k = 0; k < segments; ++k) {
      // Outward winding: looking from outside, (r, k) → (r + 1, k) → (r, k + 1) is counter-clockwise.
      mesh.indices.insert(mesh.indices.end(), {at(r, k), at(r + 1, k), at(r, k + 1)});
      mesh.indices.insert(mesh.indices.end(), {at(r, k + 1), at(r + 1, k), at(r + 1, k + 1)});
    }
  }
  const auto bottom = static_cast<std::uint32_t>(mesh.positions.size());
  mesh.positions.emplace_back(centreX, y0, centreZ);
  const auto top = static_cast<std::uint32_t>(mesh.positions.size());
  mesh.positions.emplace_back(centreX, y1, centreZ);
  for (int k = 0; k < segments; ++k) {
    mesh.indices.insert(mesh.indices.end(), {bottom, at(0, k), at(0, k + 1)});
    mesh.indices.insert(mesh.indices.end(), {top, at(rings, k + 1), at(rings, k)});
  }
  return mesh;
}

// A UV sphere of `stacks` × `slices` quads around `centre`.
inline ShapeMesh makeSphere(const Vec3& centre, float radius, int stacks, int slices) {
  ShapeMesh mesh;
  for (int i = 0; i <= stacks; ++i) {
    const float polar = std::numbers::pi_v<float> * static_cast<float>(i) / stacks;
    for (int j = 0; j < slices; ++j) {
      const float azimuth = 2.0f * std::numbers::pi_v<float> * static_cast<float>(j) / slices;
      mesh.positions.push_back(centre + radius * Vec3(std::sin(polar) * std::cos(azimuth), std::cos(polar),
                                                      std::sin(polar) * std::sin(azimuth)));
    }
  }
  const auto at = [&](int i, int j) { return static_cast<std::uint32_t>(i * slices + (j % slices)); };
  for (int i = 0; i < stacks; ++i) {
    for (int j = 0; j < slices; ++j) {
      mesh.indices.insert(mesh.indices.end(), {at(i, j), at(i, j + 1), at(i + 1, j)});
      mesh.indices.insert(mesh.indices.end(), {at(i, j + 1), at(i + 1, j + 1), at(i + 1, j)});
    }
  }
  return mesh;
}

// A chain of `bones` joints along +Y from y = 0, each `length` long, plus an end joint: joints 0 .. bones − 1
// are the deforming bones, joint `bones` is the tip.
inline Skeleton makeChain(int bones, float length) {
  Skeleton skeleton;
  skeleton.name = "chain";
  int parent = kNoParent;
  for (int j = 0; j <= bones; ++j) {
    Transform rest;
    rest.translation = j == 0 ? Vec3::Zero() : Vec3(0.0f, length, 0.0f);
    parent = skeleton.addJoint("joint" + std::to_string(j), parent, rest);
  }
  return skeleton;
}

// Removes the triangles whose centroid lies within `radius` of `centre`: a hole.
inline ShapeMesh punchHole(const ShapeMesh& mesh, const Vec3& centre, float radius) {
  ShapeMesh out;
  out.positions = mesh.positions;
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const Vec3 centroid = (mesh.positions[mesh.indices[t]] + mesh.positions[mesh.indices[t + 1]] +
                           mesh.positions[mesh.indices[t + 2]]) /
                          3.0f;
    if ((centroid - centre).norm() < radius) continue;
    out.indices.insert(out.indices.end(), mesh.indices.begin() + t, mesh.indices.begin() + t + 3);
  }
  return out;
}

// Adds a fin on the edge ab of the mesh's first triangle: a triangle pointing `outward`, plus a zero-area
// triangle through the edge's midpoint and one with a repeated index, so edge ab is shared by four triangles
// (non-manifold) and the Laplacian meets degenerate triangles.
inline ShapeMesh addFin(const ShapeMesh& mesh, const Vec3& outward) {
  ShapeMesh out = mesh;
  const std::uint32_t a = mesh.indices[0], b = mesh.indices[1], c = mesh.indices[2];
  const Vec3 middle = 0.5f * (mesh.positions[a] + mesh.positions[b]);
  const auto tip = static_cast<std::uint32_t>(out.positions.size());
  out.positions.push_back(middle + outward);
  const auto flat = static_cast<std::uint32_t>(out.positions.size());
  out.positions.push_back(middle);
  out.indices.insert(out.indices.end(), {a, b, tip, a, b, flat, a, c, a});
  return out;
}

}  // namespace rigforge::testing
