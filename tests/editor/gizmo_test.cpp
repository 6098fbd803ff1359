#include "rigforge/editor/gizmo.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace rigforge::editor {
namespace {

constexpr int kGizmoTestWidth = 800;
constexpr int kGizmoTestHeight = 600;
constexpr float kGizmoTestDegree = 0.01745329252f;  // radians

// The default camera in the front view (from +Z, 4 m from (0, 1, 0)) and a world-space gizmo on `origin`.
struct GizmoFrontView {
  OrbitCamera camera;
  Gizmo gizmo;

  explicit GizmoFrontView(const Vec3& origin = Vec3(0.0f, 1.0f, 0.0f), bool orthographic = false) {
    camera.orthographic = orthographic;
    camera.snap(SnapView::kFront, false);
    Transform joint;
    joint.translation = origin;
    gizmo = placeGizmo(camera, kGizmoTestHeight, joint, GizmoSpace::kWorld);
  }

  // The pixel of a point given in the gizmo's frame, in units of its size.
  Vec2 pixelOf(const Vec3& inGizmo) const {
    return camera
        .project(gizmo.origin + gizmo.size * (gizmo.orientation * inGizmo), kGizmoTestWidth, kGizmoTestHeight)
        .head<2>();
  }
  GizmoHandle hit(GizmoMode mode, const Vec2& pixel) const {
    return hitGizmo(camera, kGizmoTestWidth, kGizmoTestHeight, gizmo, mode, pixel);
  }
  GizmoDrag drag(GizmoHandle handle, const Vec2& press) const {
    return GizmoDrag(camera, kGizmoTestWidth, kGizmoTestHeight, gizmo, handle, press);
  }
  // Where the ray through `pixel` meets the plane z = the gizmo's z, model space.
  Vec3 onFacingPlane(const Vec2& pixel) const {
    const Ray ray = camera.rayThrough(pixel.x(), pixel.y(), kGizmoTestWidth, kGizmoTestHeight);
    return ray.origin + (gizmo.origin.z() - ray.origin.z()) / ray.direction.z() * ray.direction;
  }
};

Quat gizmoRandomRotation(std::mt19937& random) {
  std::normal_distribution<float> normal;
  return Quat(normal(random), normal(random), normal(random), normal(random)).normalized();
}

Vec3 gizmoRandomVector(std::mt19937& random, float lower, float upper) {
  std::uniform_real_distribution<float> uniform(lower, upper);
  return Vec3(uniform(random), uniform(random), uniform(random));
}

bool gizmoFinite(const GizmoDelta& delta) {
  return delta.translation.allFinite() && delta.rotation.coeffs().allFinite() && delta.scale.allFinite();
}

void gizmoExpectIdentity(const GizmoDelta& delta) {
  EXPECT_EQ(delta.translation, Vec3::Zero());
  EXPECT_EQ(delta.rotation.coeffs(), Quat::Identity().coeffs());
  EXPECT_EQ(delta.scale, Vec3::Ones());
}

TEST(GizmoPlacement, KeepsItsRadiusOnScreenAtAnyDistance) {
  for (const bool orthographic : {false, true}) {
    for (const float distance : {0.5f, 4.0f, 60.0f}) {
      OrbitCamera camera;
      camera.orthographic = orthographic;
      camera.distance = distance;
      camera.orbit(0.6f, 0.3f);
      const Vec3 origin = camera.target + Vec3(0.2f, -0.1f, 0.15f) * distance;
      const float size = gizmoScale(camera, origin, kGizmoTestHeight, 90.0f);
      const Vec3 centre = camera.project(origin, kGizmoTestWidth, kGizmoTestHeight);
      const Vec3 rim = camera.project(origin + size * camera.up(), kGizmoTestWidth, kGizmoTestHeight);
      EXPECT_NEAR((rim - centre).head<2>().norm(), 90.0f, 0.5f) << orthographic << " " << distance;
    }
  }
  OrbitCamera camera;
  EXPECT_GT(gizmoScale(camera, camera.eye(), 0), 0.0f);  // at the eye, no viewport: still positive and finite
  EXPECT_TRUE(std::isfinite(gizmoScale(camera, camera.eye(), 0)));

  Transform joint;
  joint.rotation = Quat(Eigen::AngleAxisf(0.5f, Vec3::UnitY()));
  EXPECT_TRUE(
      placeGizmo(camera, kGizmoTestHeight, joint, GizmoSpace::kLocal).orientation.isApprox(joint.rotation));
  EXPECT_TRUE(
      placeGizmo(camera, kGizmoTestHeight, joint, GizmoSpace::kWorld).orientation.isApprox(Quat::Identity()));
}

TEST(GizmoHitTest, FrontViewHandlesAreWhereTheyAreDrawn) {
  const GizmoFrontView front(Vec3(0.2f, 1.0f, 0.1f));
  EXPECT_EQ(front.hit(GizmoMode::kTranslate, front.pixelOf(Vec3::UnitX())), GizmoHandle::kTranslateX);
  EXPECT_EQ(front.hit(GizmoMode::kTranslate, front.pixelOf(Vec3::UnitX()) + Vec2(0.0f, 6.0f)),
            GizmoHandle::kTranslateX);
  EXPECT_EQ(front.hit(GizmoMode::kTranslate, front.pixelOf(0.6f * Vec3::UnitY())), GizmoHandle::kTranslateY);
  EXPECT_EQ(front.hit(GizmoMode::kTranslate, front.pixelOf(Vec3(0.4f, 0.4f, 0.0f))),
            GizmoHandle::kTranslateXY);
  EXPECT_EQ(front.hit(GizmoMode::kTranslate, front.pixelOf(Vec3::Zero())), GizmoHandle::kTranslateView);
  EXPECT_EQ(front.hit(GizmoMode::kTranslate, Vec2(10.0f, 10.0f)), GizmoHandle::kNone);
  EXPECT_EQ(front.hit(GizmoMode::kTranslate, front.pixelOf(Vec3::UnitX()) + Vec2(0.0f, 12.0f)),
            GizmoHandle::kNone);
  // Z points at the camera and the YZ and ZX squares are seen edge-on: none of them can be grabbed.
  for (float along = 0.0f; along <= 1.0f; along += 0.05f) {
    EXPECT_NE(front.hit(GizmoMode::kTranslate, front.pixelOf(along * Vec3::UnitZ())),
              GizmoHandle::kTranslateZ);
  }
  EXPECT_NE(front.hit(GizmoMode::kTranslate, front.pixelOf(Vec3(0.0f, 0.4f, 0.4f))),
            GizmoHandle::kTranslateYZ);
  EXPECT_NE(front.hit(GizmoMode::kTranslate, front.pixelOf(Vec3(0.4f, 0.0f, 0.4f))),
            GizmoHandle::kTranslateZX);

  const float diagonal = std::sqrt(0.5f);
  EXPECT_EQ(front.hit(GizmoMode::kRotate, front.pixelOf(Vec3(diagonal, diagonal, 0.0f))),
            GizmoHandle::kRotateZ);
  EXPECT_EQ(front.hit(GizmoMode::kRotate, front.pixelOf(Vec3(0.0f, 0.7f, 0.0f))), GizmoHandle::kRotateX);
  EXPECT_EQ(front.hit(GizmoMode::kRotate, front.pixelOf(Vec3(-0.7f, 0.0f, 0.0f))), GizmoHandle::kRotateY);
  EXPECT_EQ(front.hit(GizmoMode::kRotate, front.pixelOf(Vec3(0.0f, -1.2f, 0.0f))), GizmoHandle::kRotateView);
  EXPECT_EQ(front.hit(GizmoMode::kRotate, front.pixelOf(Vec3(0.4f, 0.4f, 0.0f))), GizmoHandle::kNone);

  EXPECT_EQ(front.hit(GizmoMode::kScale, front.pixelOf(Vec3::UnitX())), GizmoHandle::kScaleX);
  EXPECT_EQ(front.hit(GizmoMode::kScale, front.pixelOf(Vec3::Zero()) + Vec2(3.0f, 2.0f)),
            GizmoHandle::kScaleUniform);
}

TEST(GizmoHitTest, LocalAxesFollowTheJoint) {
  GizmoFrontView front;
  front.gizmo.orientation = Quat(Eigen::AngleAxisf(0.5f * 3.14159265f, Vec3::UnitZ()));  // X → +Y, Y → -X
  const auto worldPixel = [&](const Vec3& direction) -> Vec2 {
    return front.camera
        .project(front.gizmo.origin + front.gizmo.size * direction, kGizmoTestWidth, kGizmoTestHeight)
        .head<2>();
  };
  EXPECT_EQ(front.hit(GizmoMode::kTranslate, worldPixel(Vec3::UnitY())), GizmoHandle::kTranslateX);
  EXPECT_EQ(front.hit(GizmoMode::kTranslate, worldPixel(-Vec3::UnitX())), GizmoHandle::kTranslateY);
  EXPECT_EQ(front.hit(GizmoMode::kTranslate, worldPixel(Vec3::UnitX())), GizmoHandle::kNone);
}

TEST(GizmoDrag, TranslatingAlongXFollowsTheMouseExactly) {
  for (const bool orthographic : {false, true}) {
    const GizmoFrontView front(Vec3(0.0f, 1.0f, 0.0f), orthographic);
    const Vec2 press = front.pixelOf(0.6f * Vec3::UnitX());
    GizmoDrag drag = front.drag(GizmoHandle::kTranslateX, press);
    EXPECT_EQ(drag.handle(), GizmoHandle::kTranslateX);
    const Vec2 release = press + Vec2(100.0f, 0.0f);
    const GizmoDelta delta = drag.update(release);
    const float expected = front.onFacingPlane(release).x() - front.onFacingPlane(press).x();
    EXPECT_NEAR(delta.translation.x(), expected, 1e-5f) << orthographic;
    EXPECT_NEAR(delta.translation.x(), 100.0f * front.gizmo.size / kGizmoPixels, 1e-4f) << orthographic;
    EXPECT_NEAR(delta.translation.y(), 0.0f, 1e-6f);
    EXPECT_NEAR(delta.translation.z(), 0.0f, 1e-6f);
    // Moving the mouse across the axis hardly moves along it (not at all in orthographic).
    EXPECT_NEAR(drag.update(release + Vec2(0.0f, 40.0f)).translation.x(), expected,
                orthographic ? 1e-5f : 0.01f * expected);
    gizmoExpectIdentity(drag.update(press));
  }
}

TEST(GizmoDrag, TranslatingInAPlaneOrTheViewPlaneFollowsTheMouse) {
  const GizmoFrontView front;
  const Vec2 press = front.pixelOf(Vec3(0.4f, 0.4f, 0.0f));
  const Vec2 release = press + Vec2(30.0f, -50.0f);
  const Vec3 expected = front.onFacingPlane(release) - front.onFacingPlane(press);
  for (const GizmoHandle handle : {GizmoHandle::kTranslateXY, GizmoHandle::kTranslateView}) {
    GizmoDrag drag = front.drag(handle, press);
    EXPECT_LT((drag.update(release).translation - expected).norm(), 1e-5f);
  }
}

TEST(GizmoDrag, AQuarterOfTheFacingRingTurnsNinetyDegrees) {
  const GizmoFrontView front;
  GizmoDrag drag = front.drag(GizmoHandle::kRotateZ, front.pixelOf(Vec3::UnitX()));
  GizmoDelta delta;
  for (int step = 1; step <= 10; ++step) {
    const float angle = 0.25f * 6.2831853f * static_cast<float>(step) / 10.0f;
    delta = drag.update(front.pixelOf(Vec3(std::cos(angle), std::sin(angle), 0.0f)));
  }
  const Eigen::AngleAxisf turned(delta.rotation);
  EXPECT_NEAR(turned.angle(), 90.0f * kGizmoTestDegree, 0.5f * kGizmoTestDegree);
  EXPECT_GT(turned.axis().z(), 0.999f);
  // Going on to three quarters: more than half a turn is kept.
  for (int step = 11; step <= 30; ++step) {
    const float angle = 0.25f * 6.2831853f * static_cast<float>(step) / 10.0f;
    delta = drag.update(front.pixelOf(Vec3(std::cos(angle), std::sin(angle), 0.0f)));
  }
  EXPECT_LT((delta.rotation * Vec3::UnitX() + Vec3::UnitY()).norm(), 0.01f);

  // The outer ring turns about the direction towards the eye: counterclockwise on screen is positive.
  GizmoDrag view = front.drag(GizmoHandle::kRotateView, front.pixelOf(Vec3(1.2f, 0.0f, 0.0f)));
  const Eigen::AngleAxisf aboutView(view.update(front.pixelOf(Vec3(0.0f, 1.2f, 0.0f))).rotation);
  EXPECT_NEAR(aboutView.angle(), 90.0f * kGizmoTestDegree, 0.5f * kGizmoTestDegree);
  EXPECT_GT(aboutView.axis().z(), 0.99f);
}

TEST(GizmoDrag, ARingSeenEdgeOnTurnsByTheDragAlongItsTangent) {
  const GizmoFrontView front;
  // The X ring is edge-on from the front; its point nearest the eye moves down the screen as it turns.
  const Vec2 press = front.pixelOf(Vec3(0.0f, 0.5f, 0.0f));
  GizmoDrag drag = front.drag(GizmoHandle::kRotateX, press);
  const GizmoDelta delta = drag.update(press + Vec2(0.0f, kGizmoPixels));
  const Eigen::AngleAxisf turned(delta.rotation);
  EXPECT_NEAR(turned.angle(), 1.0f, 1e-3f);
  EXPECT_GT(turned.axis().x(), 0.999f);
  EXPECT_NEAR(Eigen::AngleAxisf(drag.update(press + Vec2(40.0f, 0.0f)).rotation).angle(), 0.0f, 1e-3f);
}

TEST(GizmoDrag, DoublingTheDistanceAlongAnAxisScalesByTwo) {
  const GizmoFrontView front;
  GizmoDrag drag = front.drag(GizmoHandle::kScaleX, front.pixelOf(0.5f * Vec3::UnitX()));
  const GizmoDelta delta = drag.update(front.pixelOf(Vec3::UnitX()));
  EXPECT_NEAR(delta.scale.x(), 2.0f, 1e-4f);
  EXPECT_EQ(delta.scale.y(), 1.0f);
  EXPECT_EQ(delta.scale.z(), 1.0f);
  EXPECT_EQ(delta.translation, Vec3::Zero());
  // Past the origin the factor stops at the minimum instead of mirroring.
  EXPECT_EQ(drag.update(front.pixelOf(-0.5f * Vec3::UnitX())).scale.x(), kGizmoMinScale);

  const Vec2 centre = front.pixelOf(Vec3::Zero());
  GizmoDrag uniform = front.drag(GizmoHandle::kScaleUniform, centre + Vec2(5.0f, 0.0f));
  const GizmoDelta grown = uniform.update(centre + Vec2(5.0f + kGizmoPixels, 0.0f));
  EXPECT_LT((grown.scale - Vec3::Constant(2.0f)).norm(), 1e-2f);
}

TEST(GizmoDrag, SnappingRoundsToSteps) {
  const GizmoFrontView front;
  const Vec2 press = front.pixelOf(0.6f * Vec3::UnitX());
  GizmoDrag move = front.drag(GizmoHandle::kTranslateX, press);
  const float free = move.update(press + Vec2(100.0f, 0.0f)).translation.x();
  const float snapped = move.update(press + Vec2(100.0f, 0.0f), 0.05f).translation.x();
  EXPECT_NEAR(std::remainder(snapped, 0.05f), 0.0f, 1e-6f);
  EXPECT_LE(std::abs(snapped - free), 0.025f + 1e-6f);

  GizmoDrag turn = front.drag(GizmoHandle::kRotateZ, front.pixelOf(Vec3::UnitX()));
  const float eighty = 80.0f * kGizmoTestDegree;
  const GizmoDelta turned =
      turn.update(front.pixelOf(Vec3(std::cos(eighty), std::sin(eighty), 0.0f)), 15.0f * kGizmoTestDegree);
  EXPECT_NEAR(Eigen::AngleAxisf(turned.rotation).angle(), 75.0f * kGizmoTestDegree, 1e-4f);

  GizmoDrag scale = front.drag(GizmoHandle::kScaleX, front.pixelOf(0.5f * Vec3::UnitX()));
  EXPECT_NEAR(scale.update(front.pixelOf(1.05f * Vec3::UnitX()), 0.25f).scale.x(), 2.0f, 1e-6f);
}

TEST(GizmoDrag, DegenerateDragsGiveTheIdentity) {
  const GizmoFrontView front;
  // An axis along the view direction: not grabbed, and a drag of it changes nothing.
  GizmoDrag alongView = front.drag(GizmoHandle::kTranslateZ, front.pixelOf(Vec3::Zero()));
  gizmoExpectIdentity(alongView.update(front.pixelOf(Vec3(0.3f, 0.2f, 0.0f))));
  GizmoDrag scaleAlongView = front.drag(GizmoHandle::kScaleZ, front.pixelOf(Vec3::Zero()));
  gizmoExpectIdentity(scaleAlongView.update(front.pixelOf(Vec3(0.3f, 0.2f, 0.0f))));
  GizmoFrontView right;
  right.camera.snap(SnapView::kRight, false);
  EXPECT_NE(right.hit(GizmoMode::kTranslate, right.pixelOf(Vec3::UnitX())), GizmoHandle::kTranslateX);
  EXPECT_NE(right.hit(GizmoMode::kScale, right.pixelOf(Vec3::UnitX())), GizmoHandle::kScaleX);

  // A zero-size viewport.
  EXPECT_EQ(hitGizmo(front.camera, 0, 0, front.gizmo, GizmoMode::kTranslate, Vec2::Zero()),
            GizmoHandle::kNone);
  GizmoDrag noViewport(front.camera, 0, 0, front.gizmo, GizmoHandle::kTranslateX, Vec2::Zero());
  gizmoExpectIdentity(noViewport.update(Vec2(10.0f, 10.0f)));

  // NaN: never grabbed, never NaN; a drag keeps its last good change.
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(front.hit(GizmoMode::kRotate, Vec2(nan, 1.0f)), GizmoHandle::kNone);
  Gizmo broken = front.gizmo;
  broken.origin.x() = nan;
  EXPECT_EQ(
      hitGizmo(front.camera, kGizmoTestWidth, kGizmoTestHeight, broken, GizmoMode::kTranslate, Vec2::Zero()),
      GizmoHandle::kNone);
  GizmoDrag brokenDrag(front.camera, kGizmoTestWidth, kGizmoTestHeight, broken, GizmoHandle::kRotateZ,
                       Vec2::Zero());
  gizmoExpectIdentity(brokenDrag.update(Vec2(10.0f, 10.0f)));
  const Vec2 press = front.pixelOf(0.6f * Vec3::UnitX());
  GizmoDrag move = front.drag(GizmoHandle::kTranslateX, press);
  const GizmoDelta moved = move.update(press + Vec2(20.0f, 0.0f));
  EXPECT_EQ(move.update(Vec2(nan, nan)).translation, moved.translation);
  EXPECT_EQ(move.update(press + Vec2(20.0f, 0.0f), nan).translation, moved.translation);
  GizmoDrag none = front.drag(GizmoHandle::kNone, press);
  gizmoExpectIdentity(none.update(press + Vec2(20.0f, 0.0f)));
}

TEST(GizmoDrag, NoInputGivesNaN) {
  std::mt19937 random(17);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (int trial = 0; trial < 400; ++trial) {
    OrbitCamera camera;
    camera.orthographic = trial % 3 == 0;
    camera.orbit(6.3f * unit(random), 3.2f * unit(random) - 1.6f);
    camera.distance = 0.05f + 20.0f * unit(random);
    const int width = trial % 17 == 0 ? 0 : 1 + static_cast<int>(1200.0f * unit(random));
    const int height = trial % 19 == 0 ? 0 : 1 + static_cast<int>(900.0f * unit(random));
    Transform joint;
    joint.translation = gizmoRandomVector(random, -3.0f, 3.0f);
    joint.rotation = gizmoRandomRotation(random);
    const Gizmo gizmo =
        placeGizmo(camera, height, joint, trial % 2 == 0 ? GizmoSpace::kLocal : GizmoSpace::kWorld);
    const auto pixel = [&] { return Vec2(1400.0f * unit(random) - 100.0f, 1100.0f * unit(random) - 100.0f); };
    const GizmoMode mode = static_cast<GizmoMode>(trial % 3);
    const GizmoHandle hit = hitGizmo(camera, width, height, gizmo, mode, pixel());
    EXPECT_GE(static_cast<int>(hit), static_cast<int>(GizmoHandle::kNone));
    const auto handle = static_cast<GizmoHandle>(trial % (static_cast<int>(GizmoHandle::kScaleUniform) + 1));
    GizmoDrag drag(camera, width, height, gizmo, handle, pixel());
    for (int move = 0; move < 5; ++move) {
      const GizmoDelta delta = drag.update(pixel(), move % 2 == 0 ? 0.0f : 0.1f);
      ASSERT_TRUE(gizmoFinite(delta)) << "trial " << trial;
      EXPECT_NEAR(delta.rotation.norm(), 1.0f, 1e-4f);
      EXPECT_GE(delta.scale.minCoeff(), kGizmoMinScale);
    }
  }
}

TEST(GizmoDecomposition, TheNewLocalTransformGivesTheWorldChange) {
  std::mt19937 random(23);
  std::uniform_real_distribution<float> uniformScale(0.3f, 3.0f);
  for (int trial = 0; trial < 500; ++trial) {
    Transform parent;
    parent.translation = gizmoRandomVector(random, -1.0f, 1.0f);
    parent.rotation = gizmoRandomRotation(random);
    parent.scale = Vec3::Constant(uniformScale(random));
    Transform local;
    local.translation = gizmoRandomVector(random, -0.5f, 0.5f);
    local.rotation = gizmoRandomRotation(random);
    local.scale = gizmoRandomVector(random, 0.5f, 2.0f);
    GizmoDelta delta;
    delta.translation = gizmoRandomVector(random, -0.5f, 0.5f);
    delta.rotation = gizmoRandomRotation(random);
    delta.scale = gizmoRandomVector(random, 0.5f, 2.0f);

    // The world transform before, and the change made in the world: scaled along the joint's own axes,
    // turned about its own origin, moved.
    const Mat4 before = parent.matrix() * local.matrix();
    Mat4 expected = Mat4::Identity();
    expected.topLeftCorner<3, 3>() =
        delta.rotation.toRotationMatrix() * before.topLeftCorner<3, 3>() * delta.scale.asDiagonal();
    expected.topRightCorner<3, 1>() = before.topRightCorner<3, 1>() + delta.translation;

    const Mat4 after = parent.matrix() * applyWorldDelta(parent, local, delta).matrix();
    EXPECT_LT((after - expected).cwiseAbs().maxCoeff(), 1e-5f) << "trial " << trial;
  }
}

TEST(GizmoDecomposition, EachPartAloneChangesOnlyItself) {
  Transform parent;
  parent.translation = Vec3(0.1f, 1.0f, -0.2f);
  parent.rotation = Quat(Eigen::AngleAxisf(0.7f, Vec3(1.0f, 2.0f, 3.0f).normalized()));
  parent.scale = Vec3::Constant(0.01f);  // a centimetre rig
  Transform local;
  local.translation = Vec3(10.0f, 20.0f, 5.0f);
  local.rotation = Quat(Eigen::AngleAxisf(0.3f, Vec3::UnitX()));
  const Vec3 position = parent.apply(local.translation);

  GizmoDelta turn;
  turn.rotation = Quat(Eigen::AngleAxisf(1.0f, Vec3::UnitY()));
  const Transform turned = applyWorldDelta(parent, local, turn);
  EXPECT_LT((parent.apply(turned.translation) - position).norm(), 1e-6f);  // about its own origin
  EXPECT_EQ(turned.scale, local.scale);

  GizmoDelta move;
  move.translation = Vec3(0.0f, 0.0f, 0.25f);
  const Transform moved = applyWorldDelta(parent, local, move);
  EXPECT_LT((parent.apply(moved.translation) - position - move.translation).norm(), 1e-5f);
  EXPECT_TRUE(moved.rotation.isApprox(local.rotation));

  const Transform same = applyWorldDelta(parent, local, GizmoDelta{});
  EXPECT_LT((same.translation - local.translation).norm(), 1e-4f);
  EXPECT_TRUE(same.rotation.isApprox(local.rotation));
}

}  // namespace
}  // namespace rigforge::editor
