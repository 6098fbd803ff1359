#pragma once

#include <cstdint>
#include <vector>

#include "rigforge/render/scene.hpp"

namespace rigforge::render_detail {

// Triangles in the renderer's vertex layout: per vertex a model-space position (metres), a normal (zero for
// flat shading from the face), a display RGBA colour and a texture coordinate, twelve floats in all.
struct TriangleBatch {
  static constexpr int kFloatsPerVertex = 12;
  std::vector<float> vertices;
  std::vector<std::uint32_t> indices;

  void clear() {
    vertices.clear();
    indices.clear();
  }
  std::uint32_t vertexCount() const { return static_cast<std::uint32_t>(vertices.size() / kFloatsPerVertex); }
  void addVertex(const Vec3& position, const Vec3& normal, const Vec4& color, const Vec2& uv = Vec2::Zero());
};

// Appends a mesh: its normals when it has them (flat shading otherwise), its colours (grey if it has none)
// and its texture coordinates (zero if it has none).
void appendMesh(const SceneMesh& mesh, TriangleBatch& batch);

// Appends an octahedral bone from each joint's parent to the joint and a ball on each joint.
void appendSkeleton(const SceneSkeleton& skeleton, TriangleBatch& batch);

// Appends a ball of the marker's radius and colour.
void appendMarker(const SceneMarker& marker, TriangleBatch& batch);

// Lines on the floor in the line layout: per vertex a position (metres) and a display RGBA colour, seven
// floats.
struct LineBatch {
  static constexpr int kFloatsPerVertex = 7;
  std::vector<float> vertices;

  void addLine(const Vec3& from, const Vec3& to, const Vec4& color);
  int vertexCount() const { return static_cast<int>(vertices.size() / kFloatsPerVertex); }
};

// The grey grid lines of `grid` into `lines`, the coloured X, Y and Z axes into `axes`.
void appendGrid(const GroundGrid& grid, LineBatch& lines, LineBatch& axes);

}  // namespace rigforge::render_detail
