#include "rigforge/editor/orbit_camera.hpp"

#include <gtest/gtest.h>

#include "rigforge/editor/picking.hpp"

namespace rigforge::editor {
namespace {

constexpr int kWidth = 800;
constexpr int kHeight = 600;

TEST(OrbitCamera, TheFrontViewShowsTheCharactersLeftOnTheRight) {
  OrbitCamera camera;
  camera.snap(SnapView::kFront, false);
  const Vec3 centre = camera.project(camera.target, kWidth, kHeight);
  EXPECT_NEAR(centre.x(), 400.0f, 1e-3f);
  EXPECT_NEAR(centre.y(), 300.0f, 1e-3f);
  EXPECT_GT(camera.project(camera.target + Vec3::UnitX() * 0.3f, kWidth, kHeight).x(), 400.0f);
  EXPECT_LT(camera.project(camera.target + Vec3::UnitY() * 0.3f, kWidth, kHeight).y(), 300.0f);
  EXPECT_GT(camera.eye().z(), camera.target.z());
}

TEST(OrbitCamera, KeypadSnapsLookAlongTheAxes) {
  OrbitCamera camera;
  camera.snap(SnapView::kRight, false);
  EXPECT_LT((camera.back() - Vec3::UnitX()).norm(), 1e-6f);
  camera.snap(SnapView::kRight, true);
  EXPECT_LT((camera.back() + Vec3::UnitX()).norm(), 1e-6f);
  camera.snap(SnapView::kTop, false);
  EXPECT_LT((camera.back() - Vec3::UnitY()).norm(), 1e-6f);
  // From above, +X is to the right and the character's front (+Z) towards the bottom of the screen.
  EXPECT_LT((camera.right() - Vec3::UnitX()).norm(), 1e-6f);
  EXPECT_GT(camera.project(camera.target + Vec3::UnitZ() * 0.3f, kWidth, kHeight).y(), 300.0f);
  camera.snap(SnapView::kFront, true);
  EXPECT_LT((camera.back() + Vec3::UnitZ()).norm(), 1e-6f);
}

TEST(OrbitCamera, OrbitKeepsTheDistanceAndStopsAtThePoles) {
  OrbitCamera camera;
  camera.orbit(0.7f, 0.4f);
  EXPECT_NEAR((camera.eye() - camera.target).norm(), camera.distance, 1e-5f);
  camera.orbit(0.0f, 10.0f);
  EXPECT_FLOAT_EQ(camera.pitch, 1.5707963267948966f);
  EXPECT_NEAR(camera.up().norm(), 1.0f, 1e-6f);
  EXPECT_NEAR(camera.up().dot(camera.back()), 0.0f, 1e-6f);
}

TEST(OrbitCamera, PanMovesThePointUnderTheMouseWithIt) {
  for (const bool orthographic : {false, true}) {
    OrbitCamera camera;
    camera.orthographic = orthographic;
    camera.orbit(0.3f, 0.2f);
    const Vec3 point = camera.target;
    camera.pan(40.0f, -25.0f, kHeight);
    const Vec3 moved = camera.project(point, kWidth, kHeight);
    EXPECT_NEAR(moved.x(), 440.0f, 0.05f) << orthographic;
    EXPECT_NEAR(moved.y(), 275.0f, 0.05f) << orthographic;
  }
}

TEST(OrbitCamera, FrameShowsTheWholeBox) {
  for (const bool orthographic : {false, true}) {
    for (const float aspect : {0.5f, 1.0f, 2.0f}) {
      OrbitCamera camera;
      camera.orthographic = orthographic;
      camera.orbit(0.9f, 0.5f);
      const Eigen::AlignedBox3f box(Vec3(-0.3f, 0.0f, -0.2f), Vec3(0.4f, 1.8f, 0.3f));
      camera.frame(box, aspect);
      const int height = 400, width = static_cast<int>(400 * aspect);
      for (int corner = 0; corner < 8; ++corner) {
        const Vec3 pixel =
            camera.project(box.corner(static_cast<Eigen::AlignedBox3f::CornerType>(corner)), width, height);
        EXPECT_GE(pixel.x(), 0.0f);
        EXPECT_LE(pixel.x(), static_cast<float>(width));
        EXPECT_GE(pixel.y(), 0.0f);
        EXPECT_LE(pixel.y(), static_cast<float>(height));
      }
    }
  }
}

TEST(OrbitCamera, TheRayThroughAPointsPixelPassesThroughThePoint) {
  for (const bool orthographic : {false, true}) {
    OrbitCamera camera;
    camera.orthographic = orthographic;
    camera.orbit(-0.6f, 0.3f);
    const Vec3 point(0.25f, 1.4f, -0.1f);
    const Vec3 pixel = camera.project(point, kWidth, kHeight);
    const Ray ray = camera.rayThrough(pixel.x(), pixel.y(), kWidth, kHeight);
    EXPECT_NEAR(ray.direction.norm(), 1.0f, 1e-5f);
    const Vec3 toPoint = point - ray.origin;
    EXPECT_LT((toPoint - toPoint.dot(ray.direction) * ray.direction).norm(), 1e-4f) << orthographic;
  }
}

TEST(Picking, TheNearestJointAlongTheRayIsPicked) {
  const std::vector<Vec3> joints = {Vec3(0.0f, 1.0f, 0.0f), Vec3(0.0f, 1.0f, 0.5f), Vec3(0.3f, 1.0f, 0.5f)};
  const Ray ray{Vec3(0.0f, 1.0f, 5.0f), -Vec3::UnitZ()};
  const PickHit hit = pickJointSphere(ray, joints, 0.05f);
  ASSERT_TRUE(hit.hit());
  EXPECT_EQ(hit.index, 1);
  EXPECT_NEAR(hit.distance, 4.45f, 1e-5f);
  EXPECT_FALSE(pickJointSphere(Ray{Vec3(1.0f, 1.0f, 5.0f), -Vec3::UnitZ()}, joints, 0.05f).hit());
  // Behind the origin nothing is hit; inside a sphere it is hit at 0.
  EXPECT_FALSE(pickJointSphere(Ray{Vec3(0.0f, 1.0f, -1.0f), -Vec3::UnitZ()}, joints, 0.05f).hit());
  const PickHit inside = pickJointSphere(Ray{Vec3(0.0f, 1.0f, 0.01f), -Vec3::UnitZ()}, joints, 0.05f);
  EXPECT_EQ(inside.index, 0);
  EXPECT_EQ(inside.distance, 0.0f);
  EXPECT_NEAR(jointPickRadius(joints, 0.001f), 0.015f * Vec3(0.3f, 0.0f, 0.5f).norm(), 1e-6f);
  EXPECT_EQ(jointPickRadius(joints), 0.01f);  // small skeletons keep a pickable size
}

TEST(Picking, AJointUnderTheMouseIsPickedThroughTheCamera) {
  OrbitCamera camera;
  camera.orbit(0.4f, 0.2f);
  const std::vector<Vec3> joints = {Vec3(0.1f, 0.9f, 0.0f), Vec3(-0.2f, 1.3f, 0.1f), Vec3(0.2f, 1.6f, -0.1f)};
  for (size_t j = 0; j < joints.size(); ++j) {
    const Vec3 pixel = camera.project(joints[j], kWidth, kHeight);
    const PickHit hit = pickJointSphere(camera.rayThrough(pixel.x() + 1.0f, pixel.y(), kWidth, kHeight),
                                        joints, jointPickRadius(joints));
    EXPECT_EQ(hit.index, static_cast<int>(j));
  }
}

}  // namespace
}  // namespace rigforge::editor
