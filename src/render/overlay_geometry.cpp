#include "overlay_geometry.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <utility>

#include "rigforge/core/skeleton.hpp"

namespace rigforge::render_detail {

namespace {

const Vec4 kDefaultMeshColor(0.7f, 0.7f, 0.72f, 1.0f);
const Vec4 kGridColor(0.40f, 0.41f, 0.44f, 1.0f);
const Vec4 kAxisX(0.92f, 0.16f, 0.14f, 1.0f);
const Vec4 kAxisY(0.22f, 0.86f, 0.22f, 1.0f);
const Vec4 kAxisZ(0.18f, 0.36f, 1.0f, 1.0f);

// A unit sphere: an icosahedron with every triangle split in four, vertices pushed onto the sphere.
struct UnitSphere {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;
};

const UnitSphere& unitSphere() {
  static const UnitSphere sphere = [] {
    UnitSphere s;
    const float t = (1.0f + std::sqrt(5.0f)) / 2.0f;
    for (const Vec3& v :
         {Vec3(-1, t, 0), Vec3(1, t, 0), Vec3(-1, -t, 0), Vec3(1, -t, 0), Vec3(0, -1, t), Vec3(0, 1, t),
          Vec3(0, -1, -t), Vec3(0, 1, -t), Vec3(t, 0, -1), Vec3(t, 0, 1), Vec3(-t, 0, -1), Vec3(-t, 0, 1)}) {
      s.vertices.push_back(v.normalized());
    }
    const std::vector<std::array<int, 3>> icosahedron = {
        {0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
        {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
        {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
    std::map<std::pair<int, int>, int> midpoints;
    const auto midpoint = [&](int a, int b) {
      const std::pair<int, int> key(std::min(a, b), std::max(a, b));
      const auto found = midpoints.find(key);
      if (found != midpoints.end()) return found->second;
      s.vertices.push_back((s.vertices[a] + s.vertices[b]).normalized());
      const int index = static_cast<int>(s.vertices.size()) - 1;
      midpoints.emplace(key, index);
      return index;
    };
    for (const auto& [a, b, c] : icosahedron) {
      const int ab = midpoint(a, b);
      const int bc = midpoint(b, c);
      const int ca = midpoint(c, a);
      s.triangles.push_back({a, ab, ca});
      s.triangles.push_back({b, bc, ab});
      s.triangles.push_back({c, ca, bc});
      s.triangles.push_back({ab, bc, ca});
    }
    return s;
  }();
  return sphere;
}

void appendBall(const Vec3& centre, float radius, const Vec4& color, TriangleBatch& batch) {
  const UnitSphere& sphere = unitSphere();
  const std::uint32_t base = batch.vertexCount();
  for (const Vec3& direction : sphere.vertices)
    batch.addVertex(centre + direction * radius, direction, color);
  for (const auto& triangle : sphere.triangles) {
    for (int corner : triangle) batch.indices.push_back(base + static_cast<std::uint32_t>(corner));
  }
}

// An octahedron from `from` to `to`, widest (radius) a fifth of the way along; flat shaded.
void appendBone(const Vec3& from, const Vec3& to, float radius, const Vec4& color, TriangleBatch& batch) {
  const Vec3 axis = (to - from).normalized();
  const Vec3 helper = std::abs(axis.y()) < 0.9f ? Vec3::UnitY() : Vec3::UnitX();
  const Vec3 side = axis.cross(helper).normalized();
  const Vec3 up = side.cross(axis);
  const Vec3 bulge = from + (to - from) * 0.2f;
  const std::array<Vec3, 4> ring = {bulge + side * radius, bulge + up * radius, bulge - side * radius,
                                    bulge - up * radius};
  const std::uint32_t base = batch.vertexCount();
  batch.addVertex(from, Vec3::Zero(), color);
  batch.addVertex(to, Vec3::Zero(), color);
  for (const Vec3& corner : ring) batch.addVertex(corner, Vec3::Zero(), color);
  for (std::uint32_t i = 0; i < 4; ++i) {
    const std::uint32_t a = base + 2 + i;
    const std::uint32_t b = base + 2 + (i + 1) % 4;
    batch.indices.insert(batch.indices.end(), {base, b, a, base + 1, a, b});
  }
}

}  // namespace

void TriangleBatch::addVertex(const Vec3& position, const Vec3& normal, const Vec4& color, const Vec2& uv) {
  vertices.insert(vertices.end(), {position.x(), position.y(), position.z(), normal.x(), normal.y(),
                                   normal.z(), color.x(), color.y(), color.z(), color.w(), uv.x(), uv.y()});
}

void appendMesh(const SceneMesh& mesh, TriangleBatch& batch) {
  const std::uint32_t base = batch.vertexCount();
  const size_t count = mesh.positions.size();
  const bool hasNormals = mesh.normals.size() == count;
  const bool hasColors = mesh.colors.size() == count;
  const bool hasUvs = mesh.texcoords.size() == count;
  batch.vertices.reserve(batch.vertices.size() + count * TriangleBatch::kFloatsPerVertex);
  for (size_t v = 0; v < count; ++v) {
    batch.addVertex(mesh.positions[v], hasNormals ? mesh.normals[v] : Vec3::Zero(),
                    hasColors ? mesh.colors[v] : kDefaultMeshColor,
                    hasUvs ? mesh.texcoords[v] : Vec2::Zero());
  }
  batch.indices.reserve(batch.indices.size() + mesh.indices.size());
  for (std::uint32_t index : mesh.indices) {
    if (index < count) batch.indices.push_back(base + index);
  }
  batch.indices.resize(batch.indices.size() - batch.indices.size() % 3);
}

void appendSkeleton(const SceneSkeleton& skeleton, TriangleBatch& batch) {
  const int count = static_cast<int>(std::min(skeleton.jointPositions.size(), skeleton.parents.size()));
  if (count == 0) return;
  float radius = skeleton.jointRadius;
  if (radius <= 0.0f) {
    Eigen::AlignedBox3f box;
    for (int joint = 0; joint < count; ++joint) box.extend(skeleton.jointPositions[joint]);
    radius = std::max(0.012f * box.sizes().maxCoeff(), 1e-4f);
  }
  radius *= std::max(skeleton.thickness, 0.01f);
  const auto isHidden = [&](int joint) {
    return static_cast<size_t>(joint) < skeleton.hidden.size() && skeleton.hidden[joint] != 0;
  };
  for (int joint = 0; joint < count; ++joint) {
    const int parent = skeleton.parents[joint];
    if (parent == kNoParent || parent < 0 || parent >= count || isHidden(joint) || isHidden(parent)) continue;
    const Vec3& from = skeleton.jointPositions[parent];
    const Vec3& to = skeleton.jointPositions[joint];
    const float length = (to - from).norm();
    if (!(length > 1e-6f)) continue;
    appendBone(from, to, std::min(0.12f * length * skeleton.thickness, 1.6f * radius), skeleton.boneColor,
               batch);
  }
  for (int joint = 0; joint < count; ++joint) {
    if (!isHidden(joint)) appendBall(skeleton.jointPositions[joint], radius, skeleton.jointColor, batch);
  }
}

void appendMarker(const SceneMarker& marker, TriangleBatch& batch) {
  appendBall(marker.position, marker.radius, marker.color, batch);
}

void LineBatch::addLine(const Vec3& from, const Vec3& to, const Vec4& color) {
  for (const Vec3& point : {from, to}) {
    vertices.insert(vertices.end(),
                    {point.x(), point.y(), point.z(), color.x(), color.y(), color.z(), color.w()});
  }
}

void appendGrid(const GroundGrid& grid, LineBatch& lines, LineBatch& axes) {
  if (!grid.visible || !(grid.spacing > 0.0f) || !(grid.halfExtent > 0.0f)) return;
  const float minX = grid.centre.x() - grid.halfExtent;
  const float maxX = grid.centre.x() + grid.halfExtent;
  const float minZ = grid.centre.z() - grid.halfExtent;
  const float maxZ = grid.centre.z() + grid.halfExtent;
  const float y = grid.centre.y();
  const float step = std::max(grid.spacing, grid.halfExtent / 200.0f);
  for (int i = static_cast<int>(std::ceil(minX / step)); static_cast<float>(i) * step <= maxX; ++i) {
    const float x = static_cast<float>(i) * step;
    if (i != 0) lines.addLine(Vec3(x, y, minZ), Vec3(x, y, maxZ), kGridColor);
  }
  for (int i = static_cast<int>(std::ceil(minZ / step)); static_cast<float>(i) * step <= maxZ; ++i) {
    const float z = static_cast<float>(i) * step;
    if (i != 0) lines.addLine(Vec3(minX, y, z), Vec3(maxX, y, z), kGridColor);
  }
  axes.addLine(Vec3(minX, y, 0), Vec3(maxX, y, 0), kAxisX);
  axes.addLine(Vec3(0, y, 0), Vec3(0, y + grid.axisLength, 0), kAxisY);
  axes.addLine(Vec3(0, y, minZ), Vec3(0, y, maxZ), kAxisZ);
}

}  // namespace rigforge::render_detail
