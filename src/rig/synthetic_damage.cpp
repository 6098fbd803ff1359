#include "rigforge/rig/synthetic_damage.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <unordered_map>

#include "rigforge/rig/synthetic_humanoid.hpp"

namespace rigforge {

namespace {

// Deterministic draws from a Mersenne twister (the same on every standard library).
class Draw {
 public:
  explicit Draw(std::uint32_t seed) : rng_(seed) {}
  float uniform() { return float(rng_() / 4294967296.0); }
  float uniform(float lo, float hi) { return lo + (hi - lo) * uniform(); }
  std::uint32_t below(std::uint32_t n) { return n == 0 ? 0 : rng_() % n; }
  float gaussian() {
    const float u = std::max(uniform(), 1e-7f), v = uniform();
    return std::sqrt(-2.0f * std::log(u)) * std::cos(6.28318530718f * v);
  }

 private:
  std::mt19937 rng_;
};

void addBlob(Primitive& mesh, const Vec3& centre, float radius) {
  // An octahedron subdivided twice and pushed onto a sphere.
  Primitive blob;
  blob.positions = {Vec3::UnitX(),  -Vec3::UnitX(), Vec3::UnitY(),
                    -Vec3::UnitY(), Vec3::UnitZ(),  -Vec3::UnitZ()};
  blob.indices = {0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5};
  blob = subdivide(subdivide(blob));
  const std::uint32_t base = std::uint32_t(mesh.positions.size());
  for (const Vec3& p : blob.positions) mesh.positions.push_back(centre + radius * p.normalized());
  for (std::uint32_t i : blob.indices) mesh.indices.push_back(base + i);
}

}  // namespace

Primitive subdivide(const Primitive& mesh) {
  Primitive out;
  out.positions = mesh.positions;
  std::unordered_map<std::uint64_t, std::uint32_t> midpoints;
  const auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
    const std::uint64_t key = (std::uint64_t(std::min(a, b)) << 32) | std::max(a, b);
    const auto [it, inserted] = midpoints.try_emplace(key, std::uint32_t(out.positions.size()));
    if (inserted) out.positions.push_back(0.5f * (mesh.positions[a] + mesh.positions[b]));
    return it->second;
  };
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
    const std::uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
    out.indices.insert(out.indices.end(), {a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca});
  }
  out.normals = computeVertexNormals(out.positions, out.indices);
  return out;
}

Primitive applyScanDamage(const Primitive& mesh, const ScanDamage& damage,
                          std::vector<std::string>* applied) {
  Draw draw(damage.seed);
  const auto note = [applied](std::string sentence) {
    if (applied) applied->push_back(std::move(sentence));
  };
  Primitive out;
  out.positions = mesh.positions;
  out.indices = mesh.indices;
  for (int pass = 0; pass < damage.subdivisions; ++pass) out = subdivide(out);
  if (damage.subdivisions > 0) {
    note("Subdivided " + std::to_string(damage.subdivisions) + " times to " +
         std::to_string(out.triangleCount()) + " triangles.");
  }
  if (damage.noiseSigma > 0.0f) {
    for (Vec3& p : out.positions)
      p += damage.noiseSigma * Vec3(draw.gaussian(), draw.gaussian(), draw.gaussian());
    note("Added Gaussian noise of " + std::to_string(damage.noiseSigma) + " m to every vertex.");
  }
  if (damage.holes > 0 && out.triangleCount() > 0) {
    std::vector<Vec3> centres;
    for (int h = 0; h < damage.holes; ++h) {
      const std::uint32_t t = draw.below(std::uint32_t(out.triangleCount()));
      centres.push_back(out.positions[out.indices[3 * t]]);
    }
    std::vector<std::uint32_t> kept;
    const float r2 = damage.holeRadius * damage.holeRadius;
    for (size_t t = 0; t + 2 < out.indices.size(); t += 3) {
      const Vec3 centroid = (out.positions[out.indices[t]] + out.positions[out.indices[t + 1]] +
                             out.positions[out.indices[t + 2]]) /
                            3.0f;
      const bool inHole = std::any_of(centres.begin(), centres.end(),
                                      [&](const Vec3& c) { return (centroid - c).squaredNorm() < r2; });
      if (!inHole) kept.insert(kept.end(), out.indices.begin() + t, out.indices.begin() + t + 3);
    }
    note("Cut " + std::to_string(damage.holes) + " holes, removing " +
         std::to_string((out.indices.size() - kept.size()) / 3) + " faces.");
    out.indices = std::move(kept);
  }
  if (damage.fins > 0 && out.triangleCount() > 0) {
    const std::vector<Vec3> normals = computeVertexNormals(out.positions, out.indices);
    for (int f = 0; f < damage.fins; ++f) {
      const std::uint32_t t = draw.below(std::uint32_t(out.triangleCount()));
      const std::uint32_t a = out.indices[3 * t], b = out.indices[3 * t + 1];
      const float length = (out.positions[a] - out.positions[b]).norm();
      const Vec3 tip = 0.5f * (out.positions[a] + out.positions[b]) + 2.0f * length * normals[a];
      out.indices.insert(out.indices.end(), {a, b, std::uint32_t(out.positions.size())});
      out.positions.push_back(tip);
    }
    note("Added " + std::to_string(damage.fins) + " non-manifold fins.");
  }
  if (damage.flipFraction > 0.0f) {
    int flipped = 0;
    for (size_t t = 0; t + 2 < out.indices.size(); t += 3) {
      if (draw.uniform() < damage.flipFraction) {
        std::swap(out.indices[t + 1], out.indices[t + 2]);
        ++flipped;
      }
    }
    note("Flipped " + std::to_string(flipped) + " faces.");
  }
  if (damage.loosePieces > 0 && !out.positions.empty()) {
    Vec3 lo = out.positions[0], hi = lo;
    for (const Vec3& p : out.positions) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    for (int b = 0; b < damage.loosePieces; ++b) {
      const Vec3 centre(draw.uniform(lo.x(), hi.x()), draw.uniform(lo.y(), hi.y()),
                        draw.uniform(lo.z(), hi.z()));
      addBlob(out, centre + Vec3(0, 0, 0.3f * (hi.z() - lo.z()) + 3.0f * damage.looseRadius),
              damage.looseRadius);
    }
    note("Added " + std::to_string(damage.loosePieces) + " loose blobs.");
  }
  if (damage.duplicateFraction > 0.0f) {
    int split = 0;
    for (size_t t = 0; t + 2 < out.indices.size(); t += 3) {
      if (draw.uniform() >= damage.duplicateFraction) continue;
      for (int c = 0; c < 3; ++c) {
        out.positions.push_back(out.positions[out.indices[t + c]]);
        out.indices[t + c] = std::uint32_t(out.positions.size() - 1);
      }
      ++split;
    }
    note("Gave " + std::to_string(split) + " faces their own duplicated vertices.");
  }
  out.normals = computeVertexNormals(out.positions, out.indices);
  return out;
}

}  // namespace rigforge
