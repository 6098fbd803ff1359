#pragma once

#include "rigforge/core/math.hpp"
#include "rigforge/editor/orbit_camera.hpp"

namespace rigforge::editor {

// What the viewport's gizmo does to the selected joint.
enum class GizmoMode { kTranslate, kRotate, kScale };

// Whether the gizmo's axes are the model's or the selected joint's own (its world rotation).
enum class GizmoSpace { kWorld, kLocal };

// The part of the gizmo under the mouse, which also says what a drag of it does.
enum class GizmoHandle {
  kNone,
  // The axis arrows: move along one axis.
  kTranslateX,
  kTranslateY,
  kTranslateZ,
  // The small squares between two arrows: move in their plane.
  kTranslateXY,
  kTranslateYZ,
  kTranslateZX,
  // The centre: move in the view plane.
  kTranslateView,
  // The rings: turn about one axis.
  kRotateX,
  kRotateY,
  kRotateZ,
  // The outer ring: turn about the view direction.
  kRotateView,
  // The axis handles: scale along one of the joint's own axes.
  kScaleX,
  kScaleY,
  kScaleZ,
  // The centre: scale all three alike.
  kScaleUniform,
};

// Where the gizmo stands and how big it is, for one frame: the app places it on the selected joint each frame
// (`placeGizmo`), so that it keeps its size on screen however far the camera is.
struct Gizmo {
  Vec3 origin = Vec3::Zero();           // model space, metres: the joint's world position
  Quat orientation = Quat::Identity();  // model space: its axes are the columns of this rotation
  float size = 1.0f;                    // metres: the arrows' length and the rings' radius

  // Unit axis 0, 1 or 2 (x, y, z), model space.
  Vec3 axis(int index) const { return orientation * Vec3::Unit(index); }
};

// The gizmo's radius on screen unless the caller asks otherwise, pixels.
inline constexpr float kGizmoPixels = 90.0f;
// How far from a handle the mouse may be and still grab it, pixels.
inline constexpr float kGizmoTolerance = 8.0f;

// The size in metres that `pixels` pixels span at `origin` (model space) on a viewport `viewportHeight`
// pixels high; positive and finite for any input.
float gizmoScale(const OrbitCamera& camera, const Vec3& origin, int viewportHeight,
                 float pixels = kGizmoPixels);

// The gizmo on a joint whose world transform is `jointWorld`: at its position, along the model's axes or the
// joint's own (`space`), `pixels` pixels in radius on screen.
Gizmo placeGizmo(const OrbitCamera& camera, int viewportHeight, const Transform& jointWorld, GizmoSpace space,
                 float pixels = kGizmoPixels);

// The handle of `mode` nearest to `pixel` (x right, y down) on a `width` × `height` viewport, within
// `tolerance` pixels of its drawn shape (axis segments, plane squares, ring polylines, the centre disc), or
// kNone. Axes pointing almost at the camera and planes seen almost edge-on cannot be grabbed: their drawing
// collapses and a drag along them would be unstable.
GizmoHandle hitGizmo(const OrbitCamera& camera, int width, int height, const Gizmo& gizmo, GizmoMode mode,
                     const Vec2& pixel, float tolerance = kGizmoTolerance);

// The change a drag asks for so far, in the model's space. Only the part of the dragged handle differs from
// the identity; `applyWorldDelta` turns it into the joint's new local transform.
struct GizmoDelta {
  Vec3 translation = Vec3::Zero();   // model space, metres
  Quat rotation = Quat::Identity();  // model space, about the joint's own origin
  Vec3 scale = Vec3::Ones();  // factors along the joint's own axes (the scale gizmo is drawn in local space)
};

// Scale factors a drag gives never fall below this (no collapse, no mirroring).
inline constexpr float kGizmoMinScale = 1e-3f;

// One drag of a gizmo handle, from the mouse press to its release. It keeps the gizmo as it was at the press
// and gives, for each mouse position, the whole change from the press (not from the last position), so the
// app applies it to the joint's transform at the press and a drag is one undoable command.
//   translate: along an axis, the closest point of the mouse ray to the axis line; in a plane or the view
//              plane, where the ray meets it;
//   rotate:    the signed angle between where the press and the mouse ray meet the plane of the ring, summed
//              over the drag so that it can turn more than half a turn; a ring seen edge-on turns by the
//              mouse's travel along the ring's tangent on screen (one ring radius a radian);
//   scale:     the ratio of the distances along the axis from the origin; uniform: one plus the change in
//              screen distance from the centre over the gizmo's radius on screen. Never below kGizmoMinScale.
// A drag that cannot be measured (zero-size viewport, an axis along the view, a ray parallel to its plane,
// NaN input) gives the identity at the press and the last good change afterwards: never NaN.
class GizmoDrag {
 public:
  GizmoDrag(const OrbitCamera& camera, int width, int height, const Gizmo& gizmo, GizmoHandle handle,
            const Vec2& pressPixel);

  // The change from the press with the mouse at `pixel`. `snap` > 0 rounds it to steps: metres for a
  // translation (each of the gizmo's axes), radians for a rotation, a ratio for a scale factor.
  GizmoDelta update(const Vec2& pixel, float snap = 0.0f);

  GizmoHandle handle() const { return handle_; }

 private:
  enum class Kind { kInert, kAlongAxis, kInPlane, kAboutAxis, kAboutAxisOnScreen, kScaleAxis, kScaleUniform };

  Ray rayAt(const Vec2& pixel) const;
  bool planePoint(const Vec2& pixel, Vec3& point) const;
  bool axisParameter(const Vec2& pixel, float& parameter) const;
  GizmoDelta measure(const Vec2& pixel, float snap);

  OrbitCamera camera_;
  int width_;
  int height_;
  Gizmo gizmo_;
  GizmoHandle handle_;
  Kind kind_ = Kind::kInert;
  int axis_ = 0;                       // the gizmo axis (0, 1, 2) a scale drag scales along
  Vec3 direction_ = Vec3::UnitX();     // model space, unit: the axis, or the plane's normal
  Vec2 pressPixel_;                    // pixels
  Vec3 pressPoint_ = Vec3::Zero();     // model space, metres: where the press met the plane or axis
  float pressParameter_ = 0.0f;        // metres along the axis from the origin at the press
  Vec2 screenOrigin_ = Vec2::Zero();   // pixels: the gizmo's origin on screen
  Vec2 screenTangent_ = Vec2::Zero();  // pixels per radian: an edge-on ring's motion on screen
  float screenRadius_ = 1.0f;          // pixels: the gizmo's radius on screen
  Vec3 lastRadial_ =
      Vec3::Zero();     // model space: the mouse's last point on the ring's plane, from the origin
  float angle_ = 0.0f;  // radians turned so far, before snapping
  GizmoDelta last_;
};

// The new local transform of a joint whose parent's world transform is `parentWorld` and whose local
// transform is `local`, after the gizmo's `delta`: the joint's world transform scaled along its own axes,
// turned by `delta.rotation` about its own origin and moved by `delta.translation`, expressed again in its
// parent's space. Exact for parents with uniform scale; a parent with non-uniform scale (which TRS cannot
// carry through a rotation) keeps the position exact and the rotation as close as TRS allows.
Transform applyWorldDelta(const Transform& parentWorld, const Transform& local, const GizmoDelta& delta);

}  // namespace rigforge::editor
