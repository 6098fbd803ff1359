#include "marching_cubes.hpp"

#include <algorithm>
#include <array>
#include <string>

namespace rigforge {

namespace {

// Corner c of a unit cube sits at (c & 1, (c >> 1) & 1, (c >> 2) & 1).
Vec3 cornerPosition(int corner) {
  return Vec3(float(corner & 1), float((corner >> 1) & 1), float((corner >> 2) & 1));
}

// A cube edge: its lower corner (the one with a 0 on the edge's axis) and the other end.
struct CubeEdge {
  int low = 0;
  int high = 0;
  int axis = 0;  // 0 x, 1 y, 2 z
};

// The twelve edges and, for each of the 256 inside/outside corner patterns, the surface polygons: each as
// triangles over edge indices, where kCentre stands for a vertex added at the mean of the polygon's points
// (used when no fan from a polygon corner avoids a diagonal lying on a cube face, which would be shared
// with the neighbouring cube and make the mesh non-manifold).
constexpr std::uint8_t kCentre = 12;

struct CasePolygon {
  std::vector<std::uint8_t> loop;       // crossed edges in order
  std::vector<std::uint8_t> triangles;  // 3 entries per triangle: edge indices or kCentre
};

struct CaseTable {
  std::array<CubeEdge, 12> edges{};
  std::array<std::vector<CasePolygon>, 256> polygons;
};

bool shareFace(const CubeEdge& a, const CubeEdge& b) {
  for (int axis = 0; axis < 3; ++axis) {
    if (axis == a.axis || axis == b.axis) continue;
    if (((a.low >> axis) & 1) == ((b.low >> axis) & 1)) return true;
  }
  return false;
}

int edgeBetween(const std::array<CubeEdge, 12>& edges, int a, int b) {
  for (int e = 0; e < 12; ++e) {
    if ((edges[e].low == a && edges[e].high == b) || (edges[e].low == b && edges[e].high == a)) return e;
  }
  return -1;
}

// Loops of crossed edges for one case: face by face, crossings are joined so that inside corners stay
// separate; each crossed edge lies on two faces, so the segments chain into closed loops.
std::vector<std::vector<int>> caseLoops(const std::array<CubeEdge, 12>& edges, int caseIndex) {
  const auto inside = [caseIndex](int corner) { return (caseIndex >> corner) & 1; };
  std::array<std::array<int, 2>, 12> links;
  for (auto& link : links) link = {-1, -1};
  const auto connect = [&links](int a, int b) {
    links[a][links[a][0] < 0 ? 0 : 1] = b;
    links[b][links[b][0] < 0 ? 0 : 1] = a;
  };
  for (int axis = 0; axis < 3; ++axis) {
    const int b = 1 << ((axis + 1) % 3);
    const int c = 1 << ((axis + 2) % 3);
    for (int side = 0; side < 2; ++side) {
      const int base = side << axis;
      const std::array<int, 4> corners{base, base | b, base | b | c, base | c};
      std::array<int, 4> faceEdges{};
      int crossings = 0;
      for (int q = 0; q < 4; ++q) {
        faceEdges[q] = edgeBetween(edges, corners[q], corners[(q + 1) % 4]);
        crossings += inside(corners[q]) != inside(corners[(q + 1) % 4]);
      }
      if (crossings == 2) {
        std::array<int, 2> ends{};
        int n = 0;
        for (int q = 0; q < 4; ++q) {
          if (inside(corners[q]) != inside(corners[(q + 1) % 4])) ends[n++] = faceEdges[q];
        }
        connect(ends[0], ends[1]);
      } else if (crossings == 4) {
        for (int q = 0; q < 4; ++q) {
          if (inside(corners[q])) connect(faceEdges[(q + 3) % 4], faceEdges[q]);
        }
      }
    }
  }
  std::vector<std::vector<int>> loops;
  std::array<bool, 12> used{};
  for (int start = 0; start < 12; ++start) {
    if (links[start][0] < 0 || used[start]) continue;
    std::vector<int> loop;
    int previous = -1;
    int current = start;
    while (!used[current]) {
      used[current] = true;
      loop.push_back(current);
      const int next = links[current][0] != previous ? links[current][0] : links[current][1];
      previous = current;
      current = next;
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

CaseTable buildCaseTable() {
  CaseTable table;
  int count = 0;
  for (int a = 0; a < 8; ++a) {
    for (int axis = 0; axis < 3; ++axis) {
      if (a & (1 << axis)) continue;
      table.edges[count++] = CubeEdge{a, a | (1 << axis), axis};
    }
  }
  for (int caseIndex = 1; caseIndex < 255; ++caseIndex) {
    for (std::vector<int>& loop : caseLoops(table.edges, caseIndex)) {
      // Orient the loop so its normal points from inside corners to outside corners.
      Vec3 normal = Vec3::Zero();
      std::vector<Vec3> points;
      for (int e : loop) {
        points.push_back(0.5f * (cornerPosition(table.edges[e].low) + cornerPosition(table.edges[e].high)));
      }
      for (size_t i = 0; i < points.size(); ++i) normal += points[i].cross(points[(i + 1) % points.size()]);
      float outward = 0.0f;
      for (int e : loop) {
        const CubeEdge& edge = table.edges[e];
        const bool lowInside = (caseIndex >> edge.low) & 1;
        const Vec3 toOutside = cornerPosition(lowInside ? edge.high : edge.low) -
                               cornerPosition(lowInside ? edge.low : edge.high);
        outward += normal.dot(toOutside);
      }
      if (outward < 0.0f) std::reverse(loop.begin(), loop.end());
      CasePolygon polygon;
      polygon.loop.assign(loop.begin(), loop.end());
      const size_t n = loop.size();
      int start = -1;
      for (size_t s0 = 0; s0 < n && start < 0; ++s0) {
        bool clean = true;
        for (size_t i = 2; i + 1 < n; ++i) {
          clean = clean && !shareFace(table.edges[loop[s0]], table.edges[loop[(s0 + i) % n]]);
        }
        if (clean) start = static_cast<int>(s0);
      }
      if (start >= 0) {
        for (size_t i = 1; i + 1 < n; ++i) {
          polygon.triangles.insert(polygon.triangles.end(),
                                   {std::uint8_t(loop[start]), std::uint8_t(loop[(start + i) % n]),
                                    std::uint8_t(loop[(start + i + 1) % n])});
        }
      } else {
        for (size_t i = 0; i < n; ++i) {
          polygon.triangles.insert(polygon.triangles.end(),
                                   {kCentre, std::uint8_t(loop[i]), std::uint8_t(loop[(i + 1) % n])});
        }
      }
      table.polygons[caseIndex].push_back(std::move(polygon));
    }
  }
  return table;
}

const CaseTable& caseTable() {
  static const CaseTable table = buildCaseTable();
  return table;
}

}  // namespace

Result<IsoSurface> marchingCubes(const ScalarGrid& grid, float isoLevel) {
  if (grid.nx < 2 || grid.ny < 2 || grid.nz < 2) {
    return makeError(ErrorCode::kInvalidData,
                     "expected at least 2 samples per axis, found " + std::to_string(grid.nx) + " x " +
                         std::to_string(grid.ny) + " x " + std::to_string(grid.nz),
                     {}, "grid");
  }
  const size_t expected = size_t(grid.nx) * size_t(grid.ny) * size_t(grid.nz);
  if (grid.values.size() != expected) {
    return makeError(
        ErrorCode::kInvalidData,
        "expected " + std::to_string(expected) + " grid values, found " + std::to_string(grid.values.size()),
        {}, "grid.values");
  }
  const CaseTable& table = caseTable();
  IsoSurface surface;
  const size_t layerSize = size_t(grid.nx) * size_t(grid.ny);
  // Vertex ids of crossed edges: x and y edges on the cube's lower and upper layer, z edges in the slab.
  std::array<std::vector<std::int32_t>, 2> xEdges{std::vector<std::int32_t>(layerSize, -1),
                                                  std::vector<std::int32_t>(layerSize, -1)};
  std::array<std::vector<std::int32_t>, 2> yEdges = xEdges;
  std::vector<std::int32_t> zEdges(layerSize, -1);
  for (int k = 0; k + 1 < grid.nz; ++k) {
    if (k > 0) {
      std::swap(xEdges[0], xEdges[1]);
      std::swap(yEdges[0], yEdges[1]);
      std::fill(xEdges[1].begin(), xEdges[1].end(), -1);
      std::fill(yEdges[1].begin(), yEdges[1].end(), -1);
      std::fill(zEdges.begin(), zEdges.end(), -1);
    }
    for (int j = 0; j + 1 < grid.ny; ++j) {
      for (int i = 0; i + 1 < grid.nx; ++i) {
        std::array<float, 8> value{};
        int caseIndex = 0;
        for (int c = 0; c < 8; ++c) {
          value[c] = grid.at(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
          if (value[c] < isoLevel) caseIndex |= 1 << c;
        }
        if (caseIndex == 0 || caseIndex == 255) continue;
        const auto vertexOf = [&](int e) {
          const CubeEdge& edge = table.edges[e];
          const int li = i + (edge.low & 1), lj = j + ((edge.low >> 1) & 1), lk = (edge.low >> 2) & 1;
          const size_t slot = size_t(li) + size_t(grid.nx) * size_t(lj);
          std::int32_t& id = edge.axis == 0   ? xEdges[lk][slot]
                             : edge.axis == 1 ? yEdges[lk][slot]
                                              : zEdges[slot];
          if (id < 0) {
            const float a = value[edge.low], b = value[edge.high];
            const float t = std::clamp((isoLevel - a) / (b - a), 0.01f, 0.99f);
            const Vec3 p = grid.position(li, lj, k + lk);
            Vec3 q = p;
            q[edge.axis] += grid.voxelSize;
            id = static_cast<std::int32_t>(surface.positions.size());
            surface.positions.push_back(p + t * (q - p));
          }
          return static_cast<std::uint32_t>(id);
        };
        for (const CasePolygon& polygon : table.polygons[caseIndex]) {
          std::uint32_t centre = 0;
          if (polygon.triangles[0] == kCentre) {
            Vec3 sum = Vec3::Zero();
            for (std::uint8_t e : polygon.loop) sum += surface.positions[vertexOf(e)];
            centre = static_cast<std::uint32_t>(surface.positions.size());
            surface.positions.push_back(sum / float(polygon.loop.size()));
          }
          for (std::uint8_t e : polygon.triangles)
            surface.indices.push_back(e == kCentre ? centre : vertexOf(e));
        }
      }
    }
  }
  return surface;
}

}  // namespace rigforge
