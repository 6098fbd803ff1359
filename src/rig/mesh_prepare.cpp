#include "rigforge/rig/mesh_prepare.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <unordered_set>

namespace rigforge {

namespace {

Error invalid(std::string message, std::string location) {
  return makeError(ErrorCode::kInvalidData, std::move(message), {}, std::move(location));
}

std::string count(size_t n, const char* singular, const char* plural) {
  return std::to_string(n) + " " + (n == 1 ? singular : plural);
}

struct TripleHash {
  size_t operator()(const std::array<std::uint32_t, 3>& t) const {
    return (size_t(t[0]) * 0x9E3779B97F4A7C15ull) ^ (size_t(t[1]) * 0xC2B2AE3D27D4EB4Full) ^
           (size_t(t[2]) * 0x165667B1ull);
  }
};

}  // namespace

std::vector<Vec3> PreparedMesh::canonicalPositions() const {
  const Transform change = frame.meshToCanonical();
  std::vector<Vec3> out;
  out.reserve(positions.size());
  for (const Vec3& p : positions) out.push_back(change.apply(p));
  return out;
}

namespace {

Status checkIndices(std::span<const Vec3> positions, std::span<const std::uint32_t> indices) {
  if (positions.empty()) return invalid("expected at least 3 vertices, found 0", "positions");
  if (indices.empty() || indices.size() % 3 != 0) {
    return invalid(
        "expected a non-zero multiple of 3 triangle indices, found " + std::to_string(indices.size()),
        "indices");
  }
  for (size_t i = 0; i < indices.size(); ++i) {
    if (indices[i] >= positions.size()) {
      return invalid("expected a vertex index below " + std::to_string(positions.size()) + ", found " +
                         std::to_string(indices[i]),
                     "indices[" + std::to_string(i) + "]");
    }
  }
  return {};
}

// The input's triangles on the welded vertices, without the ones welding collapsed or repeated.
Status keepDistinctTriangles(std::span<const std::uint32_t> indices, float tolerance,
                             PreparedMesh& prepared) {
  const size_t inputTriangles = indices.size() / 3;
  std::unordered_set<std::array<std::uint32_t, 3>, TripleHash> seen;
  seen.reserve(inputTriangles);
  double area = 0.0;
  for (size_t t = 0; t < inputTriangles; ++t) {
    std::array<std::uint32_t, 3> v{prepared.weld.originalToWelded[indices[3 * t]],
                                   prepared.weld.originalToWelded[indices[3 * t + 1]],
                                   prepared.weld.originalToWelded[indices[3 * t + 2]]};
    if (v[0] == v[1] || v[1] == v[2] || v[2] == v[0]) {
      ++prepared.collapsedTriangles;
      continue;
    }
    std::array<std::uint32_t, 3> key = v;
    std::sort(key.begin(), key.end());
    if (!seen.insert(key).second) {
      ++prepared.repeatedTriangles;
      continue;
    }
    prepared.indices.insert(prepared.indices.end(), v.begin(), v.end());
    const Vec3& a = prepared.positions[v[0]];
    area += 0.5 * (prepared.positions[v[1]] - a).cross(prepared.positions[v[2]] - a).norm();
  }
  if (prepared.indices.empty()) {
    return invalid("expected triangles with three distinct vertices, found all " +
                       std::to_string(inputTriangles) + " collapsed by welding (tolerance " +
                       std::to_string(tolerance) + ")",
                   "indices");
  }
  if (!(area > 0.0)) return invalid("expected triangles with a non-zero total area, found 0", "indices");
  return {};
}

// Edge use counts from sorted undirected edge keys: boundary (one triangle) and non-manifold (three or more).
void countOpenEdges(PreparedMesh& prepared) {
  std::vector<std::uint64_t> edges;
  edges.reserve(prepared.indices.size());
  for (size_t t = 0; t < prepared.indices.size(); t += 3) {
    for (int c = 0; c < 3; ++c) {
      const std::uint32_t a = prepared.indices[t + c], b = prepared.indices[t + (c + 1) % 3];
      edges.push_back((std::uint64_t(std::min(a, b)) << 32) | std::max(a, b));
    }
  }
  std::sort(edges.begin(), edges.end());
  for (size_t i = 0; i < edges.size();) {
    size_t j = i;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    prepared.boundaryEdges += j - i == 1;
    prepared.nonManifoldEdges += j - i > 2;
    i = j;
  }
}

void reportCleanUp(size_t inputVertices, float tolerance, PreparedMesh& prepared) {
  std::vector<std::string>& report = prepared.report;
  const MeshComponents& components = prepared.components;
  report.push_back("Welded " + count(inputVertices, "vertex", "vertices") + " into " +
                   std::to_string(prepared.positions.size()) + " (tolerance " + std::to_string(tolerance) +
                   " units).");
  if (prepared.collapsedTriangles > 0 || prepared.repeatedTriangles > 0) {
    report.push_back(
        "Removed " + count(prepared.collapsedTriangles, "collapsed triangle", "collapsed triangles") +
        " and " + count(prepared.repeatedTriangles, "repeated triangle", "repeated triangles") + ".");
  }
  if (prepared.boundaryEdges > 0 || prepared.nonManifoldEdges > 0) {
    report.push_back(
        "The mesh is not closed: " + count(prepared.boundaryEdges, "boundary edge", "boundary edges") + ", " +
        count(prepared.nonManifoldEdges, "non-manifold edge", "non-manifold edges") + ".");
  }
  report.push_back("Found " + count(components.count(), "connected component", "connected components") +
                   ", " + std::to_string(components.main.size()) + " of them body (the largest has " +
                   std::to_string(components.components[0].triangles) + " triangles).");
}

// The body triangles of the analysis mesh (decimated when the welded mesh is large), with their vertices
// gathered into a mesh of their own: all frame detection sees.
struct BodyMesh {
  std::vector<Vec3> positions;
  std::vector<std::uint32_t> indices;
};

Result<BodyMesh> analysisBody(const MeshPrepareOptions& options, PreparedMesh& prepared) {
  const MeshComponents& components = prepared.components;
  std::span<const Vec3> analysisPositions = prepared.positions;
  BodyMesh body;
  const int weldedTriangles = int(prepared.indices.size() / 3);
  if (weldedTriangles > options.decimateAbove) {
    Result<DecimatedMesh> decimated = decimateMesh(prepared.positions, prepared.indices, options.decimation);
    if (!decimated) return decimated.error();
    prepared.analysis = std::move(*decimated);
    analysisPositions = prepared.analysis->positions;
    const DecimatedMesh& a = *prepared.analysis;
    for (size_t t = 0; t < a.indices.size(); t += 3) {
      if (components.isMain(components.vertexComponent[a.decimatedToSource[a.indices[t]]])) {
        body.indices.insert(body.indices.end(), a.indices.begin() + t, a.indices.begin() + t + 3);
      }
    }
    prepared.report.push_back("Decimated " + std::to_string(weldedTriangles) + " triangles to " +
                              std::to_string(a.indices.size() / 3) + " for analysis (deviation " +
                              std::to_string(a.error) + " units).");
  } else {
    for (size_t t = 0; t < prepared.indices.size(); t += 3) {
      if (components.isMain(components.triangleComponent[t / 3])) {
        body.indices.insert(body.indices.end(), prepared.indices.begin() + t,
                            prepared.indices.begin() + t + 3);
      }
    }
  }
  std::vector<std::uint32_t> remap(analysisPositions.size(), std::uint32_t(-1));
  for (std::uint32_t& v : body.indices) {
    if (remap[v] == std::uint32_t(-1)) {
      remap[v] = std::uint32_t(body.positions.size());
      body.positions.push_back(analysisPositions[v]);
    }
    v = remap[v];
  }
  return body;
}

void reportFrame(PreparedMesh& prepared) {
  const MeshBodyFrame& frame = prepared.frame;
  char line[256];
  std::snprintf(
      line, sizeof line,
      "Detected up (%.3f %.3f %.3f), facing (%.3f %.3f %.3f), height %.4g units = %.3g m; confidence: up "
      "%.2f, facing %.2f.",
      frame.up.x(), frame.up.y(), frame.up.z(), frame.facing.x(), frame.facing.y(), frame.facing.z(),
      frame.height, frame.heightMetres(), frame.upConfidence, frame.facingConfidence);
  prepared.report.push_back(line);
  prepared.report.insert(prepared.report.end(), frame.notes.begin(), frame.notes.end());
}

}  // namespace

Result<PreparedMesh> prepareMesh(std::span<const Vec3> positions, std::span<const std::uint32_t> indices,
                                 const MeshPrepareOptions& options) {
  if (Status status = checkIndices(positions, indices); !status) return status.error();
  Result<WeldResult> welded = weldVertices(positions, options.weld);
  if (!welded) return welded.error();
  PreparedMesh prepared;
  prepared.positions = std::move(welded->positions);
  prepared.weld = std::move(welded->map);
  if (Status status = keepDistinctTriangles(indices, welded->tolerance, prepared); !status)
    return status.error();
  countOpenEdges(prepared);
  prepared.components = findComponents(prepared.positions, prepared.indices, options.mainComponentFraction);
  reportCleanUp(positions.size(), welded->tolerance, prepared);
  Result<BodyMesh> body = analysisBody(options, prepared);
  if (!body) return body.error();
  Result<MeshBodyFrame> frame = detectMeshBodyFrame(body->positions, body->indices, options.frame);
  if (!frame) return frame.error();
  prepared.frame = std::move(*frame);
  reportFrame(prepared);
  return prepared;
}

}  // namespace rigforge
