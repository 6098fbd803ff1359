#include "rigforge/editor/gizmo.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace rigforge::editor {

namespace {

constexpr float kGizmoTwoPi = 6.28318530717958648f;
// The drawn shapes, as fractions of the gizmo's size.
constexpr float kGizmoArrowStart = 0.2f;  // the arrows run from here to 1
constexpr float kGizmoSquareNear = 0.3f;  // the plane squares span [near, far] along both of their axes
constexpr float kGizmoSquareFar = 0.5f;
constexpr float kGizmoCentreRadius = 0.15f;
constexpr float kGizmoViewRingRadius = 1.2f;
constexpr int kGizmoRingSegments = 64;
// |cos| of the angle between an axis and the view direction above which the axis cannot be grabbed (11.5°).
constexpr float kGizmoAxisFacing = 0.98f;
// |cos| of the angle between a plane's normal and the view direction below which the plane cannot be grabbed.
constexpr float kGizmoPlaneEdgeOn = 0.2f;
// |cos| between a ring's axis and the view direction below which the ring is dragged along its tangent.
constexpr float kGizmoRingEdgeOn = 0.1f;
// |cos| between a ray and a plane's normal below which the two count as parallel.
constexpr float kGizmoParallel = 1e-4f;
constexpr float kGizmoNearDepth = 1e-4f;  // metres in front of the eye a drawn point must be

// The unit direction from the eye towards `point`, model space (the view direction when orthographic).
Vec3 gizmoViewDirection(const OrbitCamera& camera, const Vec3& point) {
  if (camera.orthographic) return -camera.back();
  const Vec3 toPoint = point - camera.eye();
  const float length = toPoint.norm();
  return length > kGizmoNearDepth && std::isfinite(length) ? Vec3(toPoint / length) : Vec3(-camera.back());
}

// The pixel of a model-space point; false when it is behind the eye or the projection is not finite.
bool gizmoToPixel(const OrbitCamera& camera, int width, int height, const Vec3& point, Vec2& pixel) {
  if (!camera.orthographic && !((point - camera.eye()).dot(-camera.back()) > kGizmoNearDepth)) return false;
  pixel = camera.project(point, width, height).head<2>();
  return pixel.allFinite();
}

float gizmoSegmentDistance(const Vec2& pixel, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const float length2 = ab.squaredNorm();
  const float t = length2 > 0.0f ? std::clamp((pixel - a).dot(ab) / length2, 0.0f, 1.0f) : 0.0f;
  return (a + t * ab - pixel).norm();
}

// Pixels from `pixel` to the drawn polyline through `points` (closed when `closed`); infinity when no segment
// is in front of the camera.
template <size_t N>
float gizmoPolylineDistance(const OrbitCamera& camera, int width, int height,
                            const std::array<Vec3, N>& points, bool closed, const Vec2& pixel) {
  float nearest = std::numeric_limits<float>::infinity();
  std::array<Vec2, N> drawn;
  std::array<bool, N> shown{};
  for (size_t i = 0; i < N; ++i) shown[i] = gizmoToPixel(camera, width, height, points[i], drawn[i]);
  const size_t segments = closed ? N : N - 1;
  for (size_t i = 0; i < segments; ++i) {
    const size_t j = (i + 1) % N;
    if (shown[i] && shown[j]) nearest = std::min(nearest, gizmoSegmentDistance(pixel, drawn[i], drawn[j]));
  }
  return nearest;
}

// Pixels from `pixel` to a drawn convex quad, 0 inside it.
float gizmoQuadDistance(const OrbitCamera& camera, int width, int height, const std::array<Vec3, 4>& corners,
                        const Vec2& pixel) {
  std::array<Vec2, 4> drawn;
  for (size_t i = 0; i < 4; ++i) {
    if (!gizmoToPixel(camera, width, height, corners[i], drawn[i]))
      return std::numeric_limits<float>::infinity();
  }
  int positive = 0, negative = 0;
  for (size_t i = 0; i < 4; ++i) {
    const Vec2 edge = drawn[(i + 1) % 4] - drawn[i];
    const Vec2 toPixel = pixel - drawn[i];
    const float side = edge.x() * toPixel.y() - edge.y() * toPixel.x();
    positive += side > 0.0f ? 1 : 0;
    negative += side < 0.0f ? 1 : 0;
  }
  if (positive == 0 || negative == 0) return 0.0f;
  return gizmoPolylineDistance(camera, width, height, corners, true, pixel);
}

// The gizmo's radius on screen, pixels (0 when it cannot be drawn).
float gizmoScreenRadius(const OrbitCamera& camera, int width, int height, const Gizmo& gizmo) {
  Vec2 centre, rim;
  if (!gizmoToPixel(camera, width, height, gizmo.origin, centre) ||
      !gizmoToPixel(camera, width, height, gizmo.origin + gizmo.size * camera.up(), rim)) {
    return 0.0f;
  }
  return (rim - centre).norm();
}

bool gizmoUsable(const Gizmo& gizmo) {
  return gizmo.origin.allFinite() && gizmo.orientation.coeffs().allFinite() &&
         gizmo.orientation.coeffs().squaredNorm() > 0.0f && gizmo.size > 0.0f && std::isfinite(gizmo.size);
}

GizmoHandle gizmoHandleAt(GizmoHandle first, int offset) {
  return static_cast<GizmoHandle>(static_cast<int>(first) + offset);
}

float gizmoSnap(float value, float step) { return step > 0.0f ? std::round(value / step) * step : value; }

// The ring of radius `radius` about `axis` through `centre`, model space.
std::array<Vec3, kGizmoRingSegments> gizmoRing(const Vec3& centre, const Vec3& axis, float radius) {
  const Vec3 u = axis.unitOrthogonal();
  const Vec3 w = axis.cross(u);
  std::array<Vec3, kGizmoRingSegments> ring;
  for (int i = 0; i < kGizmoRingSegments; ++i) {
    const float angle = kGizmoTwoPi * static_cast<float>(i) / kGizmoRingSegments;
    ring[static_cast<size_t>(i)] = centre + radius * (std::cos(angle) * u + std::sin(angle) * w);
  }
  return ring;
}

}  // namespace

float gizmoScale(const OrbitCamera& camera, const Vec3& origin, int viewportHeight, float pixels) {
  const float depth = camera.orthographic ? camera.distance : (origin - camera.eye()).dot(-camera.back());
  const float metresPerPixel = 2.0f * std::max(depth, kGizmoNearDepth) * std::tan(0.5f * camera.fovY) /
                               static_cast<float>(std::max(1, viewportHeight));
  const float size = metresPerPixel * pixels;
  return size > 0.0f && std::isfinite(size) ? size : 1.0f;
}

Gizmo placeGizmo(const OrbitCamera& camera, int viewportHeight, const Transform& jointWorld, GizmoSpace space,
                 float pixels) {
  Gizmo gizmo;
  gizmo.origin = jointWorld.translation;
  if (space == GizmoSpace::kLocal && jointWorld.rotation.coeffs().squaredNorm() > 0.0f) {
    gizmo.orientation = jointWorld.rotation.normalized();
  }
  gizmo.size = gizmoScale(camera, gizmo.origin, viewportHeight, pixels);
  return gizmo;
}

GizmoHandle hitGizmo(const OrbitCamera& camera, int width, int height, const Gizmo& gizmo, GizmoMode mode,
                     const Vec2& pixel, float tolerance) {
  Vec2 centre;
  if (width <= 0 || height <= 0 || !pixel.allFinite() || !gizmoUsable(gizmo) ||
      !gizmoToPixel(camera, width, height, gizmo.origin, centre)) {
    return GizmoHandle::kNone;
  }
  const float radius = gizmoScreenRadius(camera, width, height, gizmo);
  const Vec3 view = gizmoViewDirection(camera, gizmo.origin);
  const Quat orientation = gizmo.orientation.normalized();
  const auto axis = [&](int index) { return Vec3(orientation * Vec3::Unit(index)); };

  GizmoHandle best = GizmoHandle::kNone;
  float bestDistance = tolerance;
  const auto consider = [&](GizmoHandle handle, float distance) {
    if (distance <= bestDistance) {
      best = handle;
      bestDistance = distance;
    }
  };
  const auto considerArrows = [&](GizmoHandle first) {
    for (int i = 0; i < 3; ++i) {
      if (std::abs(axis(i).dot(view)) > kGizmoAxisFacing) continue;
      const std::array<Vec3, 2> arrow = {gizmo.origin + kGizmoArrowStart * gizmo.size * axis(i),
                                         gizmo.origin + gizmo.size * axis(i)};
      consider(gizmoHandleAt(first, i), gizmoPolylineDistance(camera, width, height, arrow, false, pixel));
    }
  };
  const float centreDistance = std::max(0.0f, (pixel - centre).norm() - kGizmoCentreRadius * radius);

  switch (mode) {
    case GizmoMode::kTranslate:
      considerArrows(GizmoHandle::kTranslateX);
      for (int i = 0; i < 3; ++i) {  // XY, YZ, ZX: the plane of axes i and i + 1, normal to i + 2
        const Vec3 a = axis(i), b = axis((i + 1) % 3);
        if (std::abs(axis((i + 2) % 3).dot(view)) < kGizmoPlaneEdgeOn) continue;
        const float nearSide = kGizmoSquareNear * gizmo.size, farSide = kGizmoSquareFar * gizmo.size;
        const std::array<Vec3, 4> square = {
            gizmo.origin + nearSide * a + nearSide * b, gizmo.origin + farSide * a + nearSide * b,
            gizmo.origin + farSide * a + farSide * b, gizmo.origin + nearSide * a + farSide * b};
        consider(gizmoHandleAt(GizmoHandle::kTranslateXY, i),
                 gizmoQuadDistance(camera, width, height, square, pixel));
      }
      consider(GizmoHandle::kTranslateView, centreDistance);
      break;
    case GizmoMode::kRotate:
      for (int i = 0; i < 3; ++i) {
        consider(gizmoHandleAt(GizmoHandle::kRotateX, i),
                 gizmoPolylineDistance(camera, width, height, gizmoRing(gizmo.origin, axis(i), gizmo.size),
                                       true, pixel));
      }
      consider(GizmoHandle::kRotateView, std::abs((pixel - centre).norm() - kGizmoViewRingRadius * radius));
      break;
    case GizmoMode::kScale:
      considerArrows(GizmoHandle::kScaleX);
      consider(GizmoHandle::kScaleUniform, centreDistance);
      break;
  }
  return best;
}

GizmoDrag::GizmoDrag(const OrbitCamera& camera, int width, int height, const Gizmo& gizmo, GizmoHandle handle,
                     const Vec2& pressPixel)
    : camera_(camera),
      width_(width),
      height_(height),
      gizmo_(gizmo),
      handle_(handle),
      pressPixel_(pressPixel) {
  if (width <= 0 || height <= 0 || !pressPixel.allFinite() || !gizmoUsable(gizmo)) return;
  gizmo_.orientation.normalize();
  const Vec3 view = gizmoViewDirection(camera, gizmo.origin);
  const int offset = static_cast<int>(handle);
  switch (handle) {
    case GizmoHandle::kNone:
      return;
    case GizmoHandle::kTranslateX:
    case GizmoHandle::kTranslateY:
    case GizmoHandle::kTranslateZ:
      direction_ = gizmo_.axis(offset - static_cast<int>(GizmoHandle::kTranslateX));
      if (std::abs(direction_.dot(view)) > kGizmoAxisFacing || !axisParameter(pressPixel, pressParameter_))
        return;
      kind_ = Kind::kAlongAxis;
      return;
    case GizmoHandle::kTranslateXY:
    case GizmoHandle::kTranslateYZ:
    case GizmoHandle::kTranslateZX:
      direction_ = gizmo_.axis((offset - static_cast<int>(GizmoHandle::kTranslateXY) + 2) % 3);
      if (std::abs(direction_.dot(view)) < kGizmoPlaneEdgeOn || !planePoint(pressPixel, pressPoint_)) return;
      kind_ = Kind::kInPlane;
      return;
    case GizmoHandle::kTranslateView:
      direction_ = -view;
      if (!planePoint(pressPixel, pressPoint_)) return;
      kind_ = Kind::kInPlane;
      return;
    case GizmoHandle::kRotateX:
    case GizmoHandle::kRotateY:
    case GizmoHandle::kRotateZ:
    case GizmoHandle::kRotateView: {
      direction_ = handle == GizmoHandle::kRotateView
                       ? Vec3(-view)
                       : gizmo_.axis(offset - static_cast<int>(GizmoHandle::kRotateX));
      if (std::abs(direction_.dot(view)) < kGizmoRingEdgeOn) {
        // Edge-on: the ring's point nearest the eye moves along n × r on screen as the ring turns.
        const Vec3 towardsEye = -view - direction_.dot(-view) * direction_;
        const Vec3 tangent = direction_.cross(towardsEye.normalized()) * gizmo_.size;
        Vec2 origin, moved;
        if (!gizmoToPixel(camera, width, height, gizmo_.origin, origin) ||
            !gizmoToPixel(camera, width, height, gizmo_.origin + tangent, moved) ||
            !((moved - origin).norm() >= 1.0f)) {
          return;
        }
        screenTangent_ = moved - origin;
        kind_ = Kind::kAboutAxisOnScreen;
        return;
      }
      Vec3 point;
      if (!planePoint(pressPixel, point) || !((point - gizmo_.origin).norm() > 1e-4f * gizmo_.size)) return;
      lastRadial_ = point - gizmo_.origin;
      kind_ = Kind::kAboutAxis;
      return;
    }
    case GizmoHandle::kScaleX:
    case GizmoHandle::kScaleY:
    case GizmoHandle::kScaleZ:
      axis_ = offset - static_cast<int>(GizmoHandle::kScaleX);
      direction_ = gizmo_.axis(axis_);
      if (std::abs(direction_.dot(view)) > kGizmoAxisFacing || !axisParameter(pressPixel, pressParameter_) ||
          !(std::abs(pressParameter_) > 1e-3f * gizmo_.size)) {
        return;
      }
      kind_ = Kind::kScaleAxis;
      return;
    case GizmoHandle::kScaleUniform:
      screenRadius_ = gizmoScreenRadius(camera, width, height, gizmo_);
      if (!(screenRadius_ >= 1.0f) || !gizmoToPixel(camera, width, height, gizmo_.origin, screenOrigin_))
        return;
      kind_ = Kind::kScaleUniform;
      return;
  }
}

Ray GizmoDrag::rayAt(const Vec2& pixel) const {
  return camera_.rayThrough(pixel.x(), pixel.y(), width_, height_);
}

bool GizmoDrag::planePoint(const Vec2& pixel, Vec3& point) const {
  const Ray ray = rayAt(pixel);
  const float facing = ray.direction.dot(direction_);
  if (!(std::abs(facing) > kGizmoParallel)) return false;
  const float along = (gizmo_.origin - ray.origin).dot(direction_) / facing;
  if (!(along > 0.0f)) return false;
  point = ray.origin + along * ray.direction;
  return point.allFinite();
}

bool GizmoDrag::axisParameter(const Vec2& pixel, float& parameter) const {
  // The closest points of the axis line origin + s·a and the ray o + t·d (Sunday's form with |a| = |d| = 1).
  const Ray ray = rayAt(pixel);
  const Vec3 between = gizmo_.origin - ray.origin;
  const float cosine = direction_.dot(ray.direction);
  const float denominator = 1.0f - cosine * cosine;
  if (!(denominator > 1e-6f)) return false;
  const float onAxis = direction_.dot(between);
  const float onRay = ray.direction.dot(between);
  const float s = (cosine * onRay - onAxis) / denominator;
  const float t = (onRay - cosine * onAxis) / denominator;
  if (!(t > 0.0f) || !std::isfinite(s)) return false;
  parameter = s;
  return true;
}

GizmoDelta GizmoDrag::update(const Vec2& pixel, float snap) {
  if (!std::isfinite(snap)) snap = 0.0f;
  const GizmoDelta delta = measure(pixel, snap);
  if (delta.translation.allFinite() && delta.rotation.coeffs().allFinite() && delta.scale.allFinite()) {
    last_ = delta;
  }
  return last_;
}

GizmoDelta GizmoDrag::measure(const Vec2& pixel, float snap) {
  GizmoDelta delta;
  switch (kind_) {
    case Kind::kInert:
      return delta;
    case Kind::kAlongAxis: {
      float parameter = 0.0f;
      if (!axisParameter(pixel, parameter)) return last_;
      delta.translation = gizmoSnap(parameter - pressParameter_, snap) * direction_;
      return delta;
    }
    case Kind::kInPlane: {
      Vec3 point;
      if (!planePoint(pixel, point)) return last_;
      Vec3 moved = gizmo_.orientation.conjugate() * (point - pressPoint_);
      for (int k = 0; k < 3; ++k) moved[k] = gizmoSnap(moved[k], snap);
      delta.translation = gizmo_.orientation * moved;
      return delta;
    }
    case Kind::kAboutAxis: {
      Vec3 point;
      if (!planePoint(pixel, point)) return last_;
      const Vec3 radial = point - gizmo_.origin;
      if (!(radial.norm() > 1e-4f * gizmo_.size)) return last_;
      angle_ += std::atan2(direction_.dot(lastRadial_.cross(radial)), lastRadial_.dot(radial));
      lastRadial_ = radial;
      delta.rotation = Quat(Eigen::AngleAxisf(gizmoSnap(angle_, snap), direction_));
      return delta;
    }
    case Kind::kAboutAxisOnScreen: {
      const float angle = (pixel - pressPixel_).dot(screenTangent_) / screenTangent_.squaredNorm();
      delta.rotation = Quat(Eigen::AngleAxisf(gizmoSnap(angle, snap), direction_));
      return delta;
    }
    case Kind::kScaleAxis: {
      float parameter = 0.0f;
      if (!axisParameter(pixel, parameter)) return last_;
      delta.scale[axis_] = std::max(kGizmoMinScale, gizmoSnap(parameter / pressParameter_, snap));
      return delta;
    }
    case Kind::kScaleUniform: {
      const float grown =
          ((pixel - screenOrigin_).norm() - (pressPixel_ - screenOrigin_).norm()) / screenRadius_;
      delta.scale = Vec3::Constant(std::max(kGizmoMinScale, gizmoSnap(1.0f + grown, snap)));
      return delta;
    }
  }
  return delta;
}

Transform applyWorldDelta(const Transform& parentWorld, const Transform& local, const GizmoDelta& delta) {
  const Quat parentRotation = parentWorld.rotation.normalized();
  const Vec3 worldPosition = parentWorld.apply(local.translation) + delta.translation;
  // The parent's inverse applied to the new position; a collapsed parent axis keeps the old coordinate.
  const Vec3 unrotated = parentRotation.conjugate() * (worldPosition - parentWorld.translation);
  Transform result = local;
  for (int k = 0; k < 3; ++k) {
    const float scale = parentWorld.scale[k];
    if (std::abs(scale) > 1e-12f) result.translation[k] = unrotated[k] / scale;
  }
  result.rotation =
      (parentRotation.conjugate() * delta.rotation.normalized() * parentRotation * local.rotation)
          .normalized();
  result.scale = local.scale.cwiseProduct(delta.scale);
  return result;
}

}  // namespace rigforge::editor
