#include "rigforge/editor/orbit_camera.hpp"

#include <algorithm>
#include <cmath>

namespace rigforge::editor {

namespace {

constexpr float kHalfPi = 1.5707963267948966f;
constexpr float kPi = 3.14159265358979f;
constexpr float kMinDistance = 1e-3f;  // metres
constexpr float kMaxDistance = 1e4f;   // metres

// Half the height of what the camera sees at the target's distance, metres.
float halfHeightAtTarget(const OrbitCamera& camera) { return camera.distance * std::tan(0.5f * camera.fovY); }

}  // namespace

Vec3 OrbitCamera::back() const {
  return Vec3(std::sin(yaw) * std::cos(pitch), std::sin(pitch), std::cos(yaw) * std::cos(pitch));
}

Vec3 OrbitCamera::right() const { return Vec3(std::cos(yaw), 0.0f, -std::sin(yaw)); }

Vec3 OrbitCamera::up() const { return back().cross(right()); }

Vec3 OrbitCamera::eye() const { return target + distance * back(); }

Mat4 OrbitCamera::view() const {
  Mat3 rotation;
  rotation.row(0) = right();
  rotation.row(1) = up();
  rotation.row(2) = back();
  Mat4 matrix = Mat4::Identity();
  matrix.topLeftCorner<3, 3>() = rotation;
  matrix.topRightCorner<3, 1>() = -(rotation * eye());
  return matrix;
}

Mat4 OrbitCamera::projection(float aspect, float nearPlane, float farPlane) const {
  Mat4 matrix = Mat4::Zero();
  const float depth = farPlane - nearPlane;
  if (orthographic) {
    const float halfHeight = halfHeightAtTarget(*this);
    matrix(0, 0) = 1.0f / (aspect * halfHeight);
    matrix(1, 1) = 1.0f / halfHeight;
    matrix(2, 2) = -2.0f / depth;
    matrix(2, 3) = -(farPlane + nearPlane) / depth;
    matrix(3, 3) = 1.0f;
    return matrix;
  }
  const float focal = 1.0f / std::tan(0.5f * fovY);
  matrix(0, 0) = focal / aspect;
  matrix(1, 1) = focal;
  matrix(2, 2) = -(farPlane + nearPlane) / depth;
  matrix(2, 3) = -2.0f * farPlane * nearPlane / depth;
  matrix(3, 2) = -1.0f;
  return matrix;
}

void OrbitCamera::orbit(float deltaYaw, float deltaPitch) {
  yaw = std::remainder(yaw + deltaYaw, 2.0f * kPi);
  pitch = std::clamp(pitch + deltaPitch, -kHalfPi, kHalfPi);
}

void OrbitCamera::pan(float dxPixels, float dyPixels, int viewportHeight) {
  const float metresPerPixel =
      2.0f * halfHeightAtTarget(*this) / static_cast<float>(std::max(1, viewportHeight));
  target += metresPerPixel * (-dxPixels * right() + dyPixels * up());
}

void OrbitCamera::zoom(float steps) {
  distance = std::clamp(distance * std::pow(0.9f, steps), kMinDistance, kMaxDistance);
}

void OrbitCamera::snap(SnapView view, bool opposite) {
  switch (view) {
    case SnapView::kFront:
      yaw = opposite ? kPi : 0.0f;
      pitch = 0.0f;
      break;
    case SnapView::kRight:
      yaw = opposite ? -kHalfPi : kHalfPi;
      pitch = 0.0f;
      break;
    case SnapView::kTop:
      yaw = 0.0f;
      pitch = opposite ? -kHalfPi : kHalfPi;
      break;
  }
}

void OrbitCamera::frame(const Eigen::AlignedBox3f& box, float aspect) {
  if (box.isEmpty()) return;
  target = box.center();
  const float radius = std::max(0.5f * box.diagonal().norm(), kMinDistance);
  const float halfVertical = 0.5f * fovY;
  const float halfHorizontal = std::atan(std::tan(halfVertical) * aspect);
  const float halfAngle = std::min(halfVertical, halfHorizontal);
  constexpr float kMargin = 1.1f;
  // Orthographic: the sphere's radius fits the smaller half extent at the target.
  distance = orthographic ? kMargin * radius / std::tan(halfAngle) : kMargin * radius / std::sin(halfAngle);
  distance = std::clamp(distance, kMinDistance, kMaxDistance);
}

Ray OrbitCamera::rayThrough(float x, float y, int width, int height) const {
  const float aspect = static_cast<float>(width) / static_cast<float>(std::max(1, height));
  const float ndcX = 2.0f * x / static_cast<float>(width) - 1.0f;
  const float ndcY = 1.0f - 2.0f * y / static_cast<float>(height);
  const float halfHeight = std::tan(0.5f * fovY);
  Ray ray;
  if (orthographic) {
    const float h = halfHeightAtTarget(*this);
    ray.origin = eye() + ndcX * aspect * h * right() + ndcY * h * up();
    ray.direction = -back();
  } else {
    ray.origin = eye();
    ray.direction = (-back() + ndcX * aspect * halfHeight * right() + ndcY * halfHeight * up()).normalized();
  }
  return ray;
}

Vec3 OrbitCamera::project(const Vec3& point, int width, int height) const {
  const float aspect = static_cast<float>(width) / static_cast<float>(std::max(1, height));
  const float nearPlane = orthographic ? -distance * 10.0f : 0.01f;
  const Eigen::Vector4f clip = projection(aspect, nearPlane, distance * 10.0f) * view() * point.homogeneous();
  const Vec3 ndc = clip.head<3>() / clip.w();
  return Vec3((ndc.x() + 1.0f) * 0.5f * static_cast<float>(width),
              (1.0f - ndc.y()) * 0.5f * static_cast<float>(height), 0.5f * (ndc.z() + 1.0f));
}

}  // namespace rigforge::editor
