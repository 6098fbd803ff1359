#include "rigforge/kinematics/skinning.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "affine.hpp"

namespace rigforge {

namespace {

Error usage(const std::string& message) { return makeError(ErrorCode::kUsage, "skinning: " + message); }

// The blended affine matrix of one vertex, kept as its four columns (the fourth is the translation).
struct Blend {
  Vec4 c0, c1, c2, c3;
};

template <int Count>
inline Blend blendMatrices(const Mat4* matrices, const std::uint16_t* joints, const float* weights,
                           int count) {
  const int n = Count > 0 ? Count : count;
  const Mat4& first = matrices[joints[0]];
  const float w0 = weights[0];
  Blend b{first.col(0) * w0, first.col(1) * w0, first.col(2) * w0, first.col(3) * w0};
  for (int i = 1; i < n; ++i) {
    const Mat4& m = matrices[joints[i]];
    const float w = weights[i];
    b.c0 += m.col(0) * w;
    b.c1 += m.col(1) * w;
    b.c2 += m.col(2) * w;
    b.c3 += m.col(3) * w;
  }
  return b;
}

// `direction` scaled to unit length, or `fallback` when it has no length.
inline Vec3 unitOr(const Vec4& direction, const Vec3& fallback) {
  const float lengthSquared =
      direction.x() * direction.x() + direction.y() * direction.y() + direction.z() * direction.z();
  if (!(lengthSquared > 0.0f) || !std::isfinite(lengthSquared)) return fallback;
  const float inverse = 1.0f / std::sqrt(lengthSquared);
  return Vec3(direction.x() * inverse, direction.y() * inverse, direction.z() * inverse);
}

// B's 3×3 part A applied to a normal by its inverse transpose, renormalized: n' ∝ cof(A)·n with the cofactor
// matrix cof(A) = det(A)·A⁻ᵀ, whose columns are the cross products c1×c2, c2×c0, c0×c1 of A's columns, signed
// by det(A) = c0·(c1×c2) so mirrored matrices keep normals outward. A degenerate blend returns `n` unchanged.
EIGEN_ALWAYS_INLINE Vec3 transformNormal(const Blend& b, const Vec3& n) {
#if defined(__SSE2__)
  // SIMD cross products (lane 3 of every column is 0, so it stays 0): cross(a, b) = (a·b.yzx − a.yzx·b).yzx.
  const auto cross = [](__m128 a, __m128 c) {
    const __m128 aYzx = _mm_shuffle_ps(a, a, _MM_SHUFFLE(3, 0, 2, 1));
    const __m128 cYzx = _mm_shuffle_ps(c, c, _MM_SHUFFLE(3, 0, 2, 1));
    const __m128 product = _mm_sub_ps(_mm_mul_ps(a, cYzx), _mm_mul_ps(aYzx, c));
    return _mm_shuffle_ps(product, product, _MM_SHUFFLE(3, 0, 2, 1));
  };
  const __m128 c0 = _mm_load_ps(b.c0.data()), c1 = _mm_load_ps(b.c1.data()), c2 = _mm_load_ps(b.c2.data());
  const __m128 k0 = cross(c1, c2), k1 = cross(c2, c0), k2 = cross(c0, c1);
  const __m128 normal =
      _mm_add_ps(_mm_add_ps(_mm_mul_ps(k0, _mm_set1_ps(n.x())), _mm_mul_ps(k1, _mm_set1_ps(n.y()))),
                 _mm_mul_ps(k2, _mm_set1_ps(n.z())));
  alignas(16) float d[4], out[4];
  _mm_store_ps(d, _mm_mul_ps(c0, k0));
  _mm_store_ps(out, normal);
  const float determinant = d[0] + d[1] + d[2];
  const float x = out[0], y = out[1], z = out[2];
#else
  const Vec3 a0 = b.c0.head<3>(), a1 = b.c1.head<3>(), a2 = b.c2.head<3>();
  const Vec3 k0 = a1.cross(a2);
  const Vec3 normal = k0 * n.x() + a2.cross(a0) * n.y() + a0.cross(a1) * n.z();
  const float determinant = a0.dot(k0);
  const float x = normal.x(), y = normal.y(), z = normal.z();
#endif
  const float lengthSquared = x * x + y * y + z * z;
  if (!(lengthSquared > 0.0f && lengthSquared < std::numeric_limits<float>::infinity())) return n;
  const float scale = (determinant < 0.0f ? -1.0f : 1.0f) / std::sqrt(lengthSquared);
  return Vec3(x * scale, y * scale, z * scale);
}

template <int Count>
void skinRange(const SkinningJob& job, int begin, int end) {
  // Local copies of the spans' pointers: the output stores cannot alias them, so they stay in registers.
  const int count = job.influencesPerVertex;
  const Mat4* matrices = job.skinMatrices.data();
  const std::uint16_t* joints = job.joints.data();
  const float* weights = job.weights.data();
  const Vec3* inPositions = job.inPositions.data();
  const Vec3* inNormals = job.inNormals.empty() ? nullptr : job.inNormals.data();
  const Vec4* inTangents = job.inTangents.empty() ? nullptr : job.inTangents.data();
  Vec3* outPositions = job.outPositions.data();
  Vec3* outNormals = job.outNormals.data();
  Vec4* outTangents = job.outTangents.data();
  for (int v = begin; v < end; ++v) {
    const size_t offset = static_cast<size_t>(v) * static_cast<size_t>(Count > 0 ? Count : count);
    const Blend b = blendMatrices<Count>(matrices, joints + offset, weights + offset, count);
    const Vec3& p = inPositions[v];
    const Vec4 position = b.c0 * p.x() + b.c1 * p.y() + b.c2 * p.z() + b.c3;
    outPositions[v] = Vec3(position.x(), position.y(), position.z());
    if (inNormals != nullptr) outNormals[v] = transformNormal(b, inNormals[v]);
    if (inTangents != nullptr) {
      const Vec4& t = inTangents[v];
      const Vec4 tangent = b.c0 * t.x() + b.c1 * t.y() + b.c2 * t.z();
      const Vec3 unit = unitOr(tangent, t.head<3>());
      outTangents[v] = Vec4(unit.x(), unit.y(), unit.z(), t.w());
    }
  }
}

}  // namespace

Status SkinningJob::validate() const {
  if (influencesPerVertex < 1 || influencesPerVertex > kMaxInfluences) {
    return usage("expected 1 to " + std::to_string(kMaxInfluences) + " influences per vertex, found " +
                 std::to_string(influencesPerVertex));
  }
  const size_t vertices = inPositions.size();
  const size_t influences = vertices * static_cast<size_t>(influencesPerVertex);
  if (joints.size() != influences || weights.size() != influences) {
    return usage("expected " + std::to_string(influences) + " joint indices and weights, found " +
                 std::to_string(joints.size()) + " and " + std::to_string(weights.size()));
  }
  if (outPositions.size() != vertices) {
    return usage("expected " + std::to_string(vertices) + " output positions, found " +
                 std::to_string(outPositions.size()));
  }
  if (!inNormals.empty() && inNormals.size() != vertices) {
    return usage("expected " + std::to_string(vertices) + " input normals, found " +
                 std::to_string(inNormals.size()));
  }
  if (outNormals.size() != inNormals.size()) {
    return usage("expected " + std::to_string(inNormals.size()) + " output normals, found " +
                 std::to_string(outNormals.size()));
  }
  if (!inTangents.empty() && inTangents.size() != vertices) {
    return usage("expected " + std::to_string(vertices) + " input tangents, found " +
                 std::to_string(inTangents.size()));
  }
  if (outTangents.size() != inTangents.size()) {
    return usage("expected " + std::to_string(inTangents.size()) + " output tangents, found " +
                 std::to_string(outTangents.size()));
  }
  for (size_t i = 0; i < influences; ++i) {
    if (joints[i] >= skinMatrices.size()) {
      return usage("expected joint indices below " + std::to_string(skinMatrices.size()) + ", found " +
                   std::to_string(joints[i]) + " at vertex " + std::to_string(i / influencesPerVertex));
    }
  }
  return {};
}

void SkinningJob::run(int begin, int end) const {
  switch (influencesPerVertex) {
    case 4:
      skinRange<4>(*this, begin, end);
      break;
    case 8:
      skinRange<8>(*this, begin, end);
      break;
    default:
      skinRange<0>(*this, begin, end);
      break;
  }
}

void computeSkinMatrices(const Skin& skin, std::span<const Mat4> modelMatrices, std::span<Mat4> out) {
  const size_t count = std::min(skin.joints.size(), out.size());
  for (size_t i = 0; i < count; ++i) {
    const int joint = skin.joints[i];
    const bool known = joint >= 0 && static_cast<size_t>(joint) < modelMatrices.size();
    const Mat4& model = known ? modelMatrices[joint] : Mat4::Identity();
    const Mat4& inverseBind = skin.inverseBindMatrices[i];
    if (inverseBind.row(3) == Eigen::RowVector4f(0, 0, 0, 1)) {
      detail::multiplyAffine(model, inverseBind, out[i]);
    } else {
      out[i].noalias() = model * inverseBind;
    }
  }
}

void runSkinningParallel(const SkinningJob& job, int threadCount) {
  const int vertices = static_cast<int>(job.inPositions.size());
  int threads = threadCount > 0 ? threadCount : static_cast<int>(std::thread::hardware_concurrency());
  // Below a few thousand vertices per thread, starting a thread costs more than it saves.
  constexpr int kMinVerticesPerThread = 4096;
  threads = std::clamp(std::min(threads, vertices / kMinVerticesPerThread), 1, 64);
  if (threads == 1) {
    job.run();
    return;
  }
  std::vector<std::thread> workers;
  workers.reserve(static_cast<size_t>(threads - 1));
  const auto rangeStart = [&](int t) {
    return static_cast<int>(static_cast<long long>(vertices) * t / threads);
  };
  for (int t = 1; t < threads; ++t) {
    const int begin = rangeStart(t), end = rangeStart(t + 1);
    try {
      workers.emplace_back([&job, begin, end] { job.run(begin, end); });
    } catch (const std::system_error&) {
      job.run(begin, end);  // no thread available: do this range here, the result is the same
    }
  }
  job.run(0, rangeStart(1));
  for (std::thread& worker : workers) worker.join();
}

Status skinPrimitive(const Primitive& primitive, std::span<const Mat4> skinMatrices, Primitive& out) {
  if (primitive.influences.empty()) return usage("expected a primitive with joint influences, found none");
  const size_t vertices = primitive.positions.size();
  std::vector<Vec3> positions(vertices);
  std::vector<Vec3> normals(primitive.normals.size());
  std::vector<Vec4> tangents(primitive.tangents.size());
  const SkinningJob job{primitive.influences.perVertex,
                        primitive.influences.joints,
                        primitive.influences.weights,
                        skinMatrices,
                        primitive.positions,
                        primitive.normals,
                        positions,
                        normals,
                        primitive.tangents,
                        tangents};
  if (Status status = job.validate(); !status) return status;
  runSkinningParallel(job, 0);
  out.positions = std::move(positions);
  out.normals = std::move(normals);
  out.tangents = std::move(tangents);
  return {};
}

}  // namespace rigforge
