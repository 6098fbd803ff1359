#include "rigforge/render/renderer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>

#include "gl_test_support.hpp"
#include "rigforge/render/character_scene.hpp"
#include "rigforge/render/offscreen_target.hpp"
#include "support/test_paths.hpp"
#include "synthetic_figure.hpp"

namespace rigforge {
namespace {

using testing::pixelAt;

constexpr int kSize = 256;

class RendererTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_NE(testing::sharedContext(), nullptr);
    Result<std::unique_ptr<Renderer>> renderer = Renderer::create();
    ASSERT_TRUE(renderer.ok()) << renderer.error().toString();
    renderer_ = std::move(*renderer);
    Result<std::unique_ptr<OffscreenTarget>> target = OffscreenTarget::create(kSize, kSize);
    ASSERT_TRUE(target.ok()) << target.error().toString();
    target_ = std::move(*target);
  }

  RgbaImage render(const Scene& scene, const Camera& camera) {
    target_->bind();
    renderer_->draw(scene, camera, kSize, kSize);
    return target_->read();
  }

  Scene figureScene(float time, bool skeleton = true) {
    CharacterSceneOptions options;
    options.clip = 0;
    options.showSkeletons = skeleton;
    options.boneThickness = 1.0f;
    Result<std::unique_ptr<CharacterPoser>> poser = CharacterPoser::create(figure_, options);
    EXPECT_TRUE(poser.ok());
    Scene scene = (*poser)->pose(time);
    scene.grid.halfExtent = 1.5f;
    return scene;
  }

  Camera frontCamera() {
    return frameBounds(ViewKind::kFront,
                       Eigen::AlignedBox3f(Vec3(-0.9f, 0.0f, -0.1f), Vec3(0.9f, 1.8f, 0.1f)), 1.0f, 1.5f);
  }

  Vec2 pixelOf(const Camera& camera, const Vec3& point) {
    return projectToPixel(camera, point, kSize, kSize).head<2>();
  }

  Character figure_ = testing::syntheticFigure();
  std::unique_ptr<Renderer> renderer_;
  std::unique_ptr<OffscreenTarget> target_;
};

TEST_F(RendererTest, PictureHasTheTargetSizeAndTheBackgroundColour) {
  Scene scene;
  scene.grid.visible = false;
  scene.background = Vec4(0.2f, 0.4f, 0.6f, 1.0f);
  const RgbaImage image = render(scene, frontCamera());
  EXPECT_EQ(image.width, kSize);
  EXPECT_EQ(image.height, kSize);
  const testing::Rgb corner = pixelAt(image, 10, 10);
  EXPECT_NEAR(corner.r, 51, 1);
  EXPECT_NEAR(corner.g, 102, 1);
  EXPECT_NEAR(corner.b, 153, 1);
}

TEST_F(RendererTest, GroundAxesHaveTheirColoursAndTheGridIsGrey) {
  Scene scene;
  scene.grid.halfExtent = 2.0f;
  scene.grid.axisLength = 1.0f;
  const Camera camera = frameBounds(
      ViewKind::kPersp, Eigen::AlignedBox3f(Vec3(-1.5f, 0.0f, -1.5f), Vec3(1.5f, 1.2f, 1.5f)), 1.0f, 2.0f);
  const RgbaImage image = render(scene, camera);
  ASSERT_TRUE(savePng(image, testing::outputDir("render_axes") + "/axes.png").ok());
  const auto at = [&](const Vec3& point) {
    const Vec2 pixel = pixelOf(camera, point);
    return pixelAt(image, static_cast<int>(pixel.x()), static_cast<int>(pixel.y()));
  };
  EXPECT_TRUE(testing::isReddish(at(Vec3(1.25f, 0.0f, 0.0f))));
  EXPECT_TRUE(testing::isReddish(at(Vec3(-1.25f, 0.0f, 0.0f))));
  EXPECT_TRUE(testing::isGreenish(at(Vec3(0.0f, 0.6f, 0.0f))));
  EXPECT_TRUE(testing::isBluish(at(Vec3(0.0f, 0.0f, 1.25f))));
  const testing::Rgb grid = at(Vec3(1.0f, 0.0f, 0.75f));
  EXPECT_NEAR(grid.r, grid.g, 12);
  EXPECT_NEAR(grid.g, grid.b, 16);
  const testing::Rgb background = pixelAt(image, 2, 2);
  EXPECT_GT(grid.r, background.r + 30);
  EXPECT_FALSE(testing::isReddish(at(Vec3(1.25f, 0.0f, 0.25f))));
}

TEST_F(RendererTest, FrontViewOfASymmetricFigureIsMirrorSymmetric) {
  const RgbaImage rest = render(figureScene(0.0f), frontCamera());
  const RgbaImage waving = render(figureScene(1.0f), frontCamera());
  const std::string folder = testing::outputDir("render_symmetry");
  ASSERT_TRUE(savePng(rest, folder + "/rest.png").ok());
  ASSERT_TRUE(savePng(waving, folder + "/waving.png").ok());
  const RgbaImage empty = render(Scene{}, frontCamera());
  const int figurePixels = testing::pixelDifference(rest, empty, 10);
  EXPECT_GT(figurePixels, kSize * kSize / 20);
  EXPECT_LT(testing::mirrorMismatch(rest, rest, 40), figurePixels / 200);
  // The raised left arm breaks the symmetry, which the same measure sees.
  EXPECT_GT(testing::mirrorMismatch(waving, waving, 40), figurePixels / 8);
  // The raised arm is on the image's right (the character's left faces the viewer's right).
  const Vec2 hand = pixelOf(frontCamera(), Vec3(0.3f, 1.95f, 0.0f));
  EXPECT_GT(hand.x(), kSize / 2.0f);
  EXPECT_EQ(testing::pixelDifference(rest, render(figureScene(0.0f), frontCamera()), 0), 0);
}

TEST_F(RendererTest, BonesShowThroughTheMesh) {
  const Camera camera = frontCamera();
  const Vec2 spine = pixelOf(camera, Vec3(0.0f, 1.15f, 0.0f));
  const RgbaImage withBones = render(figureScene(0.0f), camera);
  const RgbaImage meshOnly = render(figureScene(0.0f, false), camera);
  const testing::Rgb bone = pixelAt(withBones, static_cast<int>(spine.x()), static_cast<int>(spine.y()));
  const testing::Rgb body = pixelAt(meshOnly, static_cast<int>(spine.x()), static_cast<int>(spine.y()));
  EXPECT_GT(bone.r, 150);  // the yellow bone
  EXPECT_GT(bone.g, 120);
  EXPECT_GT(bone.r, 2 * bone.b);
  EXPECT_NEAR(body.r, body.b, 25);  // the grey body
  EXPECT_GT(body.r, 60);
}

TEST_F(RendererTest, MarkersAreDrawnInTheirColourOverTheMesh) {
  Scene scene = figureScene(0.0f, false);
  SceneMarker marker;
  marker.position = Vec3(0.12f, 0.3f, 0.0f);  // inside the left shin's box
  marker.radius = 0.06f;
  marker.color = Vec4(1.0f, 0.0f, 1.0f, 1.0f);
  scene.markers.push_back(marker);
  const Camera camera = frontCamera();
  const Vec2 centre = pixelOf(camera, marker.position);
  const testing::Rgb pixel =
      pixelAt(render(scene, camera), static_cast<int>(centre.x()), static_cast<int>(centre.y()));
  EXPECT_GT(pixel.r, 150);
  EXPECT_GT(pixel.b, 150);
  EXPECT_LT(pixel.g, 60);
}

TEST_F(RendererTest, MeshWithoutNormalsIsShadedFlatAndNotBlack) {
  SceneMesh mesh;
  mesh.positions = {Vec3(-0.5f, 0.2f, 0.0f), Vec3(0.5f, 0.2f, 0.0f), Vec3(0.0f, 1.2f, 0.0f)};
  mesh.indices = {0, 1, 2};
  mesh.colors.assign(3, Vec4(0.0f, 1.0f, 0.0f, 1.0f));
  Scene scene;
  scene.grid.visible = false;
  scene.meshes.push_back(mesh);
  const Camera camera = frontCamera();
  const Vec2 centre = pixelOf(camera, Vec3(0.0f, 0.5f, 0.0f));
  const testing::Rgb pixel =
      pixelAt(render(scene, camera), static_cast<int>(centre.x()), static_cast<int>(centre.y()));
  EXPECT_GT(pixel.g, 200);
  EXPECT_LT(pixel.r, 30);
}

}  // namespace
}  // namespace rigforge

namespace rigforge {
namespace {

// A quad facing the front camera, with UVs spanning a 2 × 2 texture: red, green on top; blue, white below.
Character texturedQuadCharacter() {
  Character character;
  Mesh& mesh = character.meshes.emplace_back();
  Primitive& quad = mesh.primitives.emplace_back();
  quad.positions = {Vec3(-0.8f, 0.1f, 0.0f), Vec3(0.8f, 0.1f, 0.0f), Vec3(0.8f, 1.7f, 0.0f),
                    Vec3(-0.8f, 1.7f, 0.0f)};
  quad.texcoords0 = {Vec2(0.0f, 1.0f), Vec2(1.0f, 1.0f), Vec2(1.0f, 0.0f), Vec2(0.0f, 0.0f)};
  quad.indices = {0, 1, 2, 0, 2, 3};
  quad.material = 0;
  RgbaImage pixels;
  pixels.width = 2;
  pixels.height = 2;
  pixels.pixels = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255};
  Image& image = character.images.emplace_back();
  image.name = "checker.png";
  image.mimeType = "image/png";
  const std::string path = testing::outputDir("render_texture") + "/checker.png";
  EXPECT_TRUE(savePng(pixels, path).ok());
  std::ifstream file(path, std::ios::binary);
  image.bytes.assign(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
  character.textures.push_back(Texture{"checker", 0, -1});
  Material& material = character.materials.emplace_back();
  material.baseColorTexture.texture = 0;
  return character;
}

TEST_F(RendererTest, ABaseColourTextureIsDrawnWhereItsUvsPutIt) {
  const Character quad = texturedQuadCharacter();
  Result<std::unique_ptr<CharacterPoser>> poser = CharacterPoser::create(quad, {});
  ASSERT_TRUE(poser.ok()) << poser.error().toString();
  Scene scene = (*poser)->pose(0.0f);
  scene.grid.visible = false;
  ASSERT_EQ(scene.meshes.size(), 1u);
  ASSERT_TRUE(scene.meshes[0].baseColorTexture);
  const Camera camera = frontCamera();
  const RgbaImage image = render(scene, camera);
  ASSERT_TRUE(savePng(image, testing::outputDir("render_texture") + "/quad.png").ok());
  const auto at = [&](float x, float y) {
    const Vec2 pixel = pixelOf(camera, Vec3(x, y, 0.0f));
    return pixelAt(image, static_cast<int>(pixel.x()), static_cast<int>(pixel.y()));
  };
  // The image's top row is at the top of the quad: red on the left, green on the right.
  EXPECT_TRUE(testing::isReddish(at(-0.5f, 1.5f)));
  EXPECT_TRUE(testing::isGreenish(at(0.5f, 1.5f)));
  EXPECT_TRUE(testing::isBluish(at(-0.5f, 0.3f)));
  const testing::Rgb white = at(0.5f, 0.3f);
  EXPECT_GT(std::min({white.r, white.g, white.b}), 150);
}

}  // namespace
}  // namespace rigforge
