#pragma once

#include <Eigen/Geometry>

#include "rigforge/core/math.hpp"

namespace rigforge::editor {

// A ray in model space, for picking.
struct Ray {
  Vec3 origin = Vec3::Zero();
  Vec3 direction = -Vec3::UnitZ();  // unit
};

// The views the numeric keypad snaps to, as in Blender (1 front, 3 right, 7 top; with Ctrl the opposite
// side), for a character standing on y = 0 and facing +Z.
enum class SnapView {
  kFront,  // from +Z looking along -Z: the character's front, its left (+X) on the right
  kRight,  // from +X looking along -X
  kTop,    // from +Y looking down, +X right and the character's front (+Z) towards the bottom
};

// The viewport's camera as the mouse moves it: it orbits a target point at a distance, turned by `yaw` about
// +Y and raised by `pitch` above the horizon, in perspective or orthographic projection. Screen right is
// always horizontal, so the camera never rolls, also straight from above. OpenGL conventions for the
// matrices (the eye looks down its -Z, clip z in [-1, 1]); pixels have x right and y down.
struct OrbitCamera {
  Vec3 target = Vec3(0.0f, 1.0f, 0.0f);  // model space, metres: the point orbited and zoomed to
  float distance = 4.0f;                 // metres from the target to the eye, > 0
  float yaw = 0.0f;                      // radians about +Y; 0 puts the eye on +Z (the front view)
  float pitch = 0.0f;                    // radians above the horizon, in [-π/2, π/2]
  float fovY = 0.8f;  // radians, vertical field of view (orthographic: the same size at the target)
  bool orthographic = false;

  Vec3 eye() const;
  // Unit vectors of the eye's frame, model space: `back` points from the target to the eye.
  Vec3 back() const;
  Vec3 right() const;
  Vec3 up() const;
  // Model space → eye space.
  Mat4 view() const;
  // Eye space → clip space, for a viewport of `aspect` = width / height.
  Mat4 projection(float aspect, float nearPlane, float farPlane) const;

  // Turns the camera about the target; pitch is kept within [-π/2, π/2].
  void orbit(float deltaYaw, float deltaPitch);
  // Moves the target (and the eye with it) in the view plane by a drag of (dx, dy) pixels on a viewport
  // `viewportHeight` pixels high, so that the point at the target follows the mouse.
  void pan(float dxPixels, float dyPixels, int viewportHeight);
  // Moves towards the target by `steps` wheel steps (negative: away), each 10 % of the distance.
  void zoom(float steps);
  // Snaps to a keypad view (`opposite`: the view from the other side, Ctrl in Blender).
  void snap(SnapView view, bool opposite);
  // Aims at the centre of `box` from the current direction, at the distance that shows all of it with a
  // margin on a viewport of `aspect`.
  void frame(const Eigen::AlignedBox3f& box, float aspect);

  // The ray through pixel (x, y) of a `width` × `height` viewport.
  Ray rayThrough(float x, float y, int width, int height) const;
  // Pixel coordinates (and window depth in [0, 1] as z) of a model-space point.
  Vec3 project(const Vec3& point, int width, int height) const;
};

}  // namespace rigforge::editor
