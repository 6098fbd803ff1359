#include "rigforge/render/camera.hpp"

#include <gtest/gtest.h>

namespace rigforge {
namespace {

const Eigen::AlignedBox3f kFigure(Vec3(-0.8f, 0.0f, -0.2f), Vec3(0.8f, 1.8f, 0.3f));

void expectInside(const Camera& camera, const Eigen::AlignedBox3f& box, int width, int height) {
  for (int corner = 0; corner < 8; ++corner) {
    const Vec3 p = projectToPixel(camera, box.corner(static_cast<Eigen::AlignedBox3f::CornerType>(corner)),
                                  width, height);
    EXPECT_GE(p.x(), 0.0f);
    EXPECT_LE(p.x(), static_cast<float>(width));
    EXPECT_GE(p.y(), 0.0f);
    EXPECT_LE(p.y(), static_cast<float>(height));
    EXPECT_GT(p.z(), 0.0f);
    EXPECT_LT(p.z(), 1.0f);
  }
}

TEST(Camera, ParsesViewNames) {
  EXPECT_EQ(*parseViewKind("front"), ViewKind::kFront);
  EXPECT_EQ(*parseViewKind("persp"), ViewKind::kPersp);
  EXPECT_FALSE(parseViewKind("back"));
}

TEST(Camera, EveryViewShowsTheWholeBoxWithAMargin) {
  for (ViewKind view : {ViewKind::kFront, ViewKind::kSide, ViewKind::kTop, ViewKind::kPersp}) {
    SCOPED_TRACE(toString(view));
    for (auto [width, height] : {std::pair{256, 256}, std::pair{512, 200}, std::pair{200, 512}}) {
      const Camera camera = frameBounds(view, kFigure, static_cast<float>(width) / height, 2.0f);
      expectInside(camera, kFigure, width, height);
    }
  }
}

TEST(Camera, FrontViewHasTheCharactersLeftOnTheRightAndHeadUp) {
  const Camera camera = frameBounds(ViewKind::kFront, kFigure, 1.0f, 2.0f);
  EXPECT_TRUE(camera.orthographic);
  const Vec3 left = projectToPixel(camera, Vec3(0.5f, 1.0f, 0.0f), 100, 100);
  const Vec3 right = projectToPixel(camera, Vec3(-0.5f, 1.0f, 0.0f), 100, 100);
  const Vec3 head = projectToPixel(camera, Vec3(0.0f, 1.7f, 0.0f), 100, 100);
  EXPECT_GT(left.x(), right.x());
  EXPECT_LT(head.y(), left.y());
  // Nearer the camera (+Z) means smaller depth.
  EXPECT_LT(projectToPixel(camera, Vec3(0, 1, 0.2f), 100, 100).z(),
            projectToPixel(camera, Vec3(0, 1, 0), 100, 100).z());
}

TEST(Camera, SideAndTopViewsPointTheFrontWhereDocumented) {
  const Camera side = frameBounds(ViewKind::kSide, kFigure, 1.0f, 2.0f);
  EXPECT_LT(projectToPixel(side, Vec3(0, 1, 0.3f), 100, 100).x(),
            projectToPixel(side, Vec3(0, 1, 0), 100, 100).x());
  const Camera top = frameBounds(ViewKind::kTop, kFigure, 1.0f, 2.0f);
  EXPECT_GT(projectToPixel(top, Vec3(0, 1, 0.3f), 100, 100).y(),
            projectToPixel(top, Vec3(0, 1, 0), 100, 100).y());
  EXPECT_GT(projectToPixel(top, Vec3(0.5f, 1, 0), 100, 100).x(),
            projectToPixel(top, Vec3(0, 1, 0), 100, 100).x());
}

TEST(Camera, PerspectiveShrinksWithDistance) {
  const Camera camera = frameBounds(ViewKind::kPersp, kFigure, 1.0f, 2.0f);
  EXPECT_FALSE(camera.orthographic);
  const Vec3 eyeToCentre = (kFigure.center() - camera.eye).normalized();
  const auto span = [&](const Vec3& at) {
    return (projectToPixel(camera, at, 100, 100) - projectToPixel(camera, at + Vec3(0, 0.1f, 0), 100, 100))
        .norm();
  };
  EXPECT_GT(span(kFigure.center() - eyeToCentre * 0.3f), span(kFigure.center() + eyeToCentre * 0.3f));
}

TEST(Camera, EmptyBoxStillGivesAFiniteCamera) {
  const Camera camera = frameBounds(ViewKind::kFront, Eigen::AlignedBox3f(), 1.0f, 0.0f);
  EXPECT_TRUE(camera.view.allFinite());
  EXPECT_TRUE(camera.projection.allFinite());
}

}  // namespace
}  // namespace rigforge
