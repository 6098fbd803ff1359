#include "rigforge/render/camera.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace rigforge {

namespace {

constexpr float kMargin = 1.08f;                // free space around the framed box, as a factor
constexpr float kVerticalFovRadians = 0.6109f;  // 35° for the perspective view

// Looks from `eye` along `direction` with `up` towards the image's top (gluLookAt).
Mat4 lookAlong(const Vec3& eye, const Vec3& direction, const Vec3& up) {
  const Vec3 forward = direction.normalized();
  const Vec3 right = forward.cross(up).normalized();
  const Vec3 trueUp = right.cross(forward);
  Mat4 view = Mat4::Identity();
  view.block<1, 3>(0, 0) = right.transpose();
  view.block<1, 3>(1, 0) = trueUp.transpose();
  view.block<1, 3>(2, 0) = -forward.transpose();
  view(0, 3) = -right.dot(eye);
  view(1, 3) = -trueUp.dot(eye);
  view(2, 3) = forward.dot(eye);
  return view;
}

Mat4 orthographic(float halfWidth, float halfHeight, float nearPlane, float farPlane) {
  Mat4 projection = Mat4::Identity();
  projection(0, 0) = 1.0f / halfWidth;
  projection(1, 1) = 1.0f / halfHeight;
  projection(2, 2) = -2.0f / (farPlane - nearPlane);
  projection(2, 3) = -(farPlane + nearPlane) / (farPlane - nearPlane);
  return projection;
}

Mat4 perspective(float tanHalfFovY, float aspect, float nearPlane, float farPlane) {
  Mat4 projection = Mat4::Zero();
  projection(0, 0) = 1.0f / (tanHalfFovY * aspect);
  projection(1, 1) = 1.0f / tanHalfFovY;
  projection(2, 2) = -(farPlane + nearPlane) / (farPlane - nearPlane);
  projection(2, 3) = -2.0f * farPlane * nearPlane / (farPlane - nearPlane);
  projection(3, 2) = -1.0f;
  return projection;
}

struct ViewAxes {
  Vec3 direction;  // from the eye towards the target
  Vec3 up;         // towards the image's top
};

ViewAxes axesOf(ViewKind view) {
  switch (view) {
    case ViewKind::kFront:
      return {Vec3(0.0f, 0.0f, -1.0f), Vec3::UnitY()};
    case ViewKind::kSide:
      return {Vec3(-1.0f, 0.0f, 0.0f), Vec3::UnitY()};
    case ViewKind::kTop:
      return {Vec3(0.0f, -1.0f, 0.0f), Vec3(0.0f, 0.0f, -1.0f)};
    case ViewKind::kPersp:
      break;
  }
  return {-Vec3(0.55f, 0.4f, 1.0f).normalized(), Vec3::UnitY()};
}

}  // namespace

const char* toString(ViewKind view) {
  switch (view) {
    case ViewKind::kFront:
      return "front";
    case ViewKind::kSide:
      return "side";
    case ViewKind::kTop:
      return "top";
    case ViewKind::kPersp:
      return "persp";
  }
  return "?";
}

std::optional<ViewKind> parseViewKind(std::string_view name) {
  for (ViewKind view : {ViewKind::kFront, ViewKind::kSide, ViewKind::kTop, ViewKind::kPersp}) {
    if (name == toString(view)) return view;
  }
  return std::nullopt;
}

Camera frameBounds(ViewKind view, const Eigen::AlignedBox3f& bounds, float aspect, float groundHalfExtent) {
  const Eigen::AlignedBox3f box =
      bounds.isEmpty() ? Eigen::AlignedBox3f(Vec3::Constant(-0.5f), Vec3::Constant(0.5f)) : bounds;
  const Vec3 centre = box.center();
  const ViewAxes axes = axesOf(view);
  const Vec3 right = axes.direction.cross(axes.up).normalized();
  const Vec3 up = right.cross(axes.direction);
  const float sceneRadius =
      std::max({0.5f * box.diagonal().norm(), groundHalfExtent * 1.5f, 0.1f}) + std::abs(centre.y());
  const float safeAspect = aspect > 0.0f && std::isfinite(aspect) ? aspect : 1.0f;

  Camera camera;
  if (view != ViewKind::kPersp) {
    float halfWidth = 0.05f;
    float halfHeight = 0.05f;
    for (int corner = 0; corner < 8; ++corner) {
      const Vec3 offset = box.corner(static_cast<Eigen::AlignedBox3f::CornerType>(corner)) - centre;
      halfWidth = std::max(halfWidth, std::abs(offset.dot(right)));
      halfHeight = std::max(halfHeight, std::abs(offset.dot(up)));
    }
    halfWidth *= kMargin;
    halfHeight *= kMargin;
    if (halfWidth < halfHeight * safeAspect) {
      halfWidth = halfHeight * safeAspect;
    } else {
      halfHeight = halfWidth / safeAspect;
    }
    camera.eye = centre - axes.direction * (2.0f * sceneRadius);
    camera.view = lookAlong(camera.eye, axes.direction, axes.up);
    camera.projection = orthographic(halfWidth, halfHeight, 0.01f * sceneRadius, 4.0f * sceneRadius);
    camera.orthographic = true;
    return camera;
  }

  // Perspective: the nearest distance at which every corner of the box lies inside the field of view.
  const float tanY = std::tan(0.5f * kVerticalFovRadians) / kMargin;
  const float tanX = tanY * safeAspect;
  float distance = 0.1f;
  for (int corner = 0; corner < 8; ++corner) {
    const Vec3 offset = box.corner(static_cast<Eigen::AlignedBox3f::CornerType>(corner)) - centre;
    const float towardsEye = -offset.dot(axes.direction);
    distance = std::max(distance, std::abs(offset.dot(right)) / tanX + towardsEye);
    distance = std::max(distance, std::abs(offset.dot(up)) / tanY + towardsEye);
  }
  camera.eye = centre - axes.direction * distance;
  camera.view = lookAlong(camera.eye, axes.direction, axes.up);
  const float nearPlane = std::max(0.01f, 0.02f * distance);
  camera.projection =
      perspective(std::tan(0.5f * kVerticalFovRadians), safeAspect, nearPlane, distance + 2.0f * sceneRadius);
  camera.orthographic = false;
  return camera;
}

Vec3 projectToPixel(const Camera& camera, const Vec3& point, int width, int height) {
  const Vec4 clip = camera.projection * camera.view * Vec4(point.x(), point.y(), point.z(), 1.0f);
  const Vec3 ndc = clip.head<3>() / clip.w();
  return Vec3((ndc.x() * 0.5f + 0.5f) * static_cast<float>(width),
              (0.5f - ndc.y() * 0.5f) * static_cast<float>(height), ndc.z() * 0.5f + 0.5f);
}

}  // namespace rigforge
