#include "rigforge/core/math.hpp"

#include <gtest/gtest.h>

#include <random>

namespace rigforge {
namespace {

constexpr float kHalfPi = 1.57079632679489661923f;

Transform randomTransform(std::mt19937& random, bool uniformScale) {
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  Transform transform;
  transform.translation = Vec3(unit(random), unit(random), unit(random)) * 2.0f;
  transform.rotation =
      Quat(Eigen::AngleAxisf(3.0f * unit(random), Vec3(unit(random), unit(random), 1.0f).normalized()));
  const float s = 1.2f + 0.5f * unit(random);
  transform.scale =
      uniformScale ? Vec3::Constant(s) : Vec3(s, 1.0f + 0.3f * unit(random), 0.8f + 0.3f * unit(random));
  return transform;
}

TEST(Math, MatrixIsTranslationRotationScale) {
  const Transform transform{Vec3(1, 2, 3), Quat(Eigen::AngleAxisf(kHalfPi, Vec3::UnitZ())), Vec3(2, 3, 4)};
  const Mat4 m = transform.matrix();
  // x axis scaled by 2 then turned to +y.
  EXPECT_LT((m.col(0).head<3>() - Vec3(0, 2, 0)).norm(), 1e-6f);
  EXPECT_LT((m.col(1).head<3>() - Vec3(-3, 0, 0)).norm(), 1e-6f);
  EXPECT_LT((m.col(2).head<3>() - Vec3(0, 0, 4)).norm(), 1e-6f);
  EXPECT_EQ(m.col(3), Vec4(1, 2, 3, 1));
  EXPECT_EQ(m.row(3), Eigen::RowVector4f(0, 0, 0, 1));
  const Vec3 p(0.5f, -1.0f, 2.0f);
  EXPECT_LT((transform.apply(p) - (m * p.homogeneous()).head<3>()).norm(), 1e-6f);
}

TEST(Math, FromMatrixRoundTrip) {
  std::mt19937 random(42);
  for (int trial = 0; trial < 100; ++trial) {
    const Transform original = randomTransform(random, trial % 2 == 0);
    float shear = -1.0f;
    const Transform back = Transform::fromMatrix(original.matrix(), &shear);
    EXPECT_LT(shear, 1e-5f);
    EXPECT_LT((back.translation - original.translation).norm(), 1e-5f);
    EXPECT_LT(back.rotation.angularDistance(original.rotation), 1e-3f);
    EXPECT_LT((back.scale - original.scale).norm(), 1e-5f);
    EXPECT_LT((back.matrix() - original.matrix()).cwiseAbs().maxCoeff(), 1e-5f);
  }
}

TEST(Math, FromMatrixOfNearlyUniformScalesGivesTheSvdPolarRotation) {
  // Parents whose scales are uniform but for float noise, as Assimp's decompositions give them, make composed
  // matrices that are orthogonal within 10⁻⁶ after their column scales are divided out: the rotation must be
  // the polar factor of the double-precision SVD, to float precision, and the shear reported near zero.
  std::mt19937 random(21);
  std::uniform_real_distribution<float> noise(-1e-6f, 1e-6f);
  for (int trial = 0; trial < 200; ++trial) {
    Transform parent = randomTransform(random, true);
    parent.scale += Vec3(noise(random), noise(random), noise(random));
    const Transform child = randomTransform(random, true);
    const Mat4 product = parent.matrix() * child.matrix();
    float shear = -1.0f;
    const Transform composed = Transform::fromMatrix(product, &shear);
    EXPECT_LT(shear, 1e-5f);
    Eigen::Matrix3d linear = product.topLeftCorner<3, 3>().cast<double>();
    for (int axis = 0; axis < 3; ++axis) linear.col(axis).normalize();
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(linear, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::Quaterniond polar(Eigen::Matrix3d(svd.matrixU() * svd.matrixV().transpose()));
    EXPECT_LT(composed.rotation.cast<double>().angularDistance(polar), 1e-6) << "trial " << trial;
  }
}

TEST(Math, FromMatrixReportsShear) {
  Mat4 sheared = Mat4::Identity();
  sheared(0, 1) = 0.5f;
  float shear = 0.0f;
  Transform::fromMatrix(sheared, &shear);
  EXPECT_GT(shear, 0.1f);
}

TEST(Math, FromMatrixKeepsAMirror) {
  Transform mirrored;
  mirrored.scale = Vec3(-1, 1, 1);
  const Transform back = Transform::fromMatrix(mirrored.matrix());
  EXPECT_LT((back.matrix() - mirrored.matrix()).cwiseAbs().maxCoeff(), 1e-6f);
}

TEST(Math, CompositionMatchesMatrixProductForUniformParentScale) {
  std::mt19937 random(7);
  for (int trial = 0; trial < 100; ++trial) {
    const Transform parent = randomTransform(random, true);
    const Transform child = randomTransform(random, trial % 2 == 0);
    const Mat4 composed = (parent * child).matrix();
    EXPECT_LT((composed - parent.matrix() * child.matrix()).cwiseAbs().maxCoeff(), 1e-4f)
        << "trial " << trial;
  }
}

TEST(Math, CompositionWithAParentScaleUniformButForFloatNoiseMatchesTheMatrixProduct) {
  std::mt19937 random(9);
  std::uniform_real_distribution<float> noise(-1e-6f, 1e-6f);
  for (int trial = 0; trial < 100; ++trial) {
    Transform parent = randomTransform(random, true);
    parent.scale += Vec3(noise(random), noise(random), noise(random));
    const Transform child = randomTransform(random, trial % 2 == 0);
    const Mat4 composed = (parent * child).matrix();
    EXPECT_LT((composed - parent.matrix() * child.matrix()).cwiseAbs().maxCoeff(), 1e-4f)
        << "trial " << trial;
  }
}

TEST(Math, CompositionWithNonUniformParentScaleKeepsPositions) {
  std::mt19937 random(8);
  for (int trial = 0; trial < 50; ++trial) {
    const Transform parent = randomTransform(random, false);
    const Transform child = randomTransform(random, true);
    const Transform composed = parent * child;
    // Only the closest TRS is promised, but the child's origin lands exactly where the matrices put it.
    EXPECT_LT((composed.translation - parent.apply(child.translation)).norm(), 1e-4f);
    EXPECT_NEAR(composed.rotation.norm(), 1.0f, 1e-5f);
  }
}

TEST(Math, LerpAndSlerpEndpoints) {
  EXPECT_EQ(lerp(Vec3(0, 0, 0), Vec3(2, 4, 6), 0.25f), Vec3(0.5f, 1.0f, 1.5f));
  const Quat a = Quat::Identity();
  const Quat b(Eigen::AngleAxisf(1.0f, Vec3::UnitX()));
  EXPECT_LT(slerpShortest(a, b, 0.0f).angularDistance(a), 1e-5f);
  EXPECT_LT(slerpShortest(a, b, 1.0f).angularDistance(b), 1e-5f);
  EXPECT_LT(slerpShortest(a, b, 0.5f).angularDistance(Quat(Eigen::AngleAxisf(0.5f, Vec3::UnitX()))), 1e-5f);
}

TEST(Math, SlerpAndNlerpTakeTheShortestPath) {
  const Quat a = Quat::Identity();
  const Quat b(Eigen::AngleAxisf(2.0f, Vec3::UnitY()));
  const Quat negated(-b.coeffs());
  const Quat expected(Eigen::AngleAxisf(1.0f, Vec3::UnitY()));
  for (const Quat& target : {b, negated}) {
    EXPECT_LT(slerpShortest(a, target, 0.5f).angularDistance(expected), 1e-5f);
    // nlerp follows the same great arc at the midpoint (by symmetry) but not at other parameters.
    EXPECT_LT(nlerpShortest(a, target, 0.5f).angularDistance(expected), 1e-5f);
    EXPECT_NEAR(nlerpShortest(a, target, 0.3f).norm(), 1.0f, 1e-6f);
    // Along the short way the path never leaves the plane of the 2 rad turn.
    EXPECT_LT(slerpShortest(a, target, 0.25f).angularDistance(Quat(Eigen::AngleAxisf(0.5f, Vec3::UnitY()))),
              1e-5f);
  }
}

TEST(Math, SlerpOfNearlyEqualRotationsIsFinite) {
  const Quat a(Eigen::AngleAxisf(0.3f, Vec3::UnitZ()));
  const Quat b(Eigen::AngleAxisf(0.3f + 1e-6f, Vec3::UnitZ()));
  const Quat mid = slerpShortest(a, b, 0.5f);
  EXPECT_TRUE(mid.coeffs().allFinite());
  EXPECT_NEAR(mid.norm(), 1.0f, 1e-6f);
  EXPECT_TRUE(slerpShortest(a, a, 0.7f).coeffs().allFinite());
}

TEST(Math, IsFiniteDetectsNaN) {
  Transform transform;
  EXPECT_TRUE(isFinite(transform));
  transform.scale.y() = std::numeric_limits<float>::infinity();
  EXPECT_FALSE(isFinite(transform));
  transform = Transform{};
  transform.rotation.w() = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(isFinite(transform));
}

}  // namespace
}  // namespace rigforge
