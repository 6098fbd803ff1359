#pragma once

#include <cstdint>
#include <limits>
#include <span>

#include "rigforge/core/math.hpp"
#include "rigforge/editor/orbit_camera.hpp"

namespace rigforge::editor {

// What a pick ray met first.
struct PickHit {
  int index = -1;                                           // the joint (or other item) hit, -1 for none
  float distance = std::numeric_limits<float>::infinity();  // along the ray from its origin, metres
  bool hit() const { return index >= 0; }
};

// The first joint whose sphere of `radius` metres around its model-space position (`joints`) the ray meets
// in front of its origin; a ray starting inside a sphere meets it at 0. Joints whose entry in `skipped` is
// non-zero (helpers the viewport does not draw) are never hit; `skipped` is empty or one entry per joint.
PickHit pickJointSphere(const Ray& ray, std::span<const Vec3> joints, float radius,
                        std::span<const std::uint8_t> skipped = {});

// The sphere radius that makes joints easy to hit but keeps neighbours apart: a fraction of the skeleton's
// extent, at least `minimum` metres.
float jointPickRadius(std::span<const Vec3> joints, float minimum = 0.01f);

}  // namespace rigforge::editor
