#include "rigforge/render/contact_sheet.hpp"

#include <gtest/gtest.h>

#include "gl_test_support.hpp"
#include "rigforge/io/character_file.hpp"
#include "rigforge/kinematics/forward_kinematics.hpp"
#include "rigforge/kinematics/stick_figure.hpp"
#include "rigforge/render/character_scene.hpp"
#include "rigforge/render/offscreen_target.hpp"
#include "rigforge/render/renderer.hpp"
#include "support/test_paths.hpp"
#include "synthetic_figure.hpp"

namespace rigforge {
namespace {

using testing::pixelAt;

// Bone pixels: the first subject's yellow bones.
bool isBone(const testing::Rgb& c) { return c.r > 120 && c.g > 100 && c.r > 2 * c.b; }

class ContactSheetTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    Result<Character> bvh = loadCharacter(testing::modelPath("BVH/01_01.bvh"));
    ASSERT_TRUE(bvh.ok()) << bvh.error().toString();
    cmu_ = new Character(std::move(*bvh));
  }
  static void TearDownTestSuite() {
    delete cmu_;
    cmu_ = nullptr;
  }
  void SetUp() override { ASSERT_NE(testing::sharedContext(), nullptr); }

  static Character* cmu_;
};

Character* ContactSheetTest::cmu_ = nullptr;

TEST_F(ContactSheetTest, CmuSheetHasTwelveCellsWithTheFigureInsideEach) {
  const SheetSubject subject{cmu_, "", "01_01", {}};
  Result<RgbaImage> sheet = renderContactSheet({&subject, 1}, ContactSheetOptions{});
  ASSERT_TRUE(sheet.ok()) << sheet.error().toString();
  ASSERT_TRUE(savePng(*sheet, testing::outputDir("sheet_cmu") + "/01_01.png").ok());
  EXPECT_EQ(sheet->width, 4 * 256);
  EXPECT_EQ(sheet->height, 3 * 256);
  for (int cell = 0; cell < 12; ++cell) {
    SCOPED_TRACE(cell);
    const int left = (cell % 4) * 256;
    const int top = (cell / 4) * 256;
    int count = 0;
    int minX = 256;
    int maxX = -1;
    int minY = 256;
    int maxY = -1;
    for (int y = 20; y < 256; ++y) {  // below the frame label
      for (int x = 0; x < 256; ++x) {
        if (!isBone(pixelAt(*sheet, left + x, top + y))) continue;
        ++count;
        minX = std::min(minX, x);
        maxX = std::max(maxX, x);
        minY = std::min(minY, y);
        maxY = std::max(maxY, y);
      }
    }
    EXPECT_GT(count, 150);
    EXPECT_GT(minX, 2);
    EXPECT_LT(maxX, 253);
    EXPECT_LT(maxY, 253);
    EXPECT_GT(maxY - minY, 20);  // a standing figure is tall, not a dot
  }
  // The first cell's label "0" is drawn in the label colour at the top-left.
  int labelPixels = 0;
  for (int y = 4; y < 22; ++y) {
    for (int x = 4; x < 20; ++x) labelPixels += pixelAt(*sheet, x, y).r > 230 ? 1 : 0;
  }
  EXPECT_GT(labelPixels, 20);
}

TEST_F(ContactSheetTest, DifferentFramesGiveDifferentPicturesAndTheSameFrameTheSame) {
  const SheetSubject subject{cmu_, "", "", {}};
  const auto renderFrame = [&](const char* frames, ViewKind view) {
    ContactSheetOptions options;
    options.frames = frames;
    options.view = view;
    options.cellWidth = 160;
    options.cellHeight = 160;
    Result<RgbaImage> sheet = renderContactSheet({&subject, 1}, options);
    EXPECT_TRUE(sheet.ok()) << sheet.error().toString();
    return sheet.ok() ? *sheet : RgbaImage{};
  };
  for (ViewKind view : {ViewKind::kFront, ViewKind::kSide, ViewKind::kTop, ViewKind::kPersp}) {
    SCOPED_TRACE(toString(view));
    const RgbaImage first = renderFrame("100", view);
    const RgbaImage again = renderFrame("100", view);
    const RgbaImage later = renderFrame("1500", view);
    ASSERT_EQ(first.width, 160);
    EXPECT_EQ(testing::pixelDifference(first, again, 0), 0);
    EXPECT_GT(testing::pixelDifference(first, later, 30), 160 * 160 / 200);
  }
}

TEST_F(ContactSheetTest, CompareDoublesTheWidthAndDrawsTheSecondSubjectBeside) {
  Result<Character> other = loadCharacter(testing::modelPath("BVH/01_03.bvh"));
  ASSERT_TRUE(other.ok()) << other.error().toString();
  ContactSheetOptions options;
  options.frames = "0:600:200";
  options.cellWidth = 128;
  options.cellHeight = 160;
  const SheetSubject single[] = {{cmu_, "", "A", {}}};
  const SheetSubject pair[] = {{cmu_, "", "A", {}}, {&*other, "", "B", {}}};
  Result<RgbaImage> alone = renderContactSheet(single, options);
  Result<RgbaImage> beside = renderContactSheet(pair, options);
  ASSERT_TRUE(alone.ok() && beside.ok());
  ASSERT_TRUE(savePng(*beside, testing::outputDir("sheet_compare") + "/compare.png").ok());
  EXPECT_EQ(alone->width, 4 * 128);
  EXPECT_EQ(beside->width, 2 * alone->width);
  EXPECT_EQ(beside->height, alone->height);
  // Left cell of each pair: the first subject's yellow bones; right cell: the second's cyan ones.
  int yellow = 0;
  int cyan = 0;
  for (int y = 20; y < 160; ++y) {
    for (int x = 0; x < 128; ++x) {
      yellow += isBone(pixelAt(*beside, x, y)) ? 1 : 0;
      const testing::Rgb c = pixelAt(*beside, 128 + x, y);
      cyan += c.b > 120 && c.g > 100 && c.b > 2 * c.r ? 1 : 0;
    }
  }
  EXPECT_GT(yellow, 80);
  EXPECT_GT(cyan, 80);
}

// Characters on different floors stand side by side on one grid: BCN_Epileptic's floor is a metre under its
// origin (its hips), CMU's walk stands on y = 0. Each is drawn with its floor on the grid, so each figure's
// lowest pixels sit just above the grid's axis (before, one grid served both and CMU stood 0.9 m above it).
TEST_F(ContactSheetTest, CompareStandsEverySubjectOnTheOneGrid) {
  Result<Character> bcn = loadCharacter(testing::modelPath("X/BCN_Epileptic.X"));
  ASSERT_TRUE(bcn.ok()) << bcn.error().toString();
  ContactSheetOptions options;
  options.frames = "0";
  options.cellWidth = 160;
  options.cellHeight = 200;
  const SheetSubject pair[] = {{&*bcn, "", "", {}}, {cmu_, "", "", {}}};
  Result<RgbaImage> sheet = renderContactSheet(pair, options);
  ASSERT_TRUE(sheet.ok()) << sheet.error().toString();
  // Per cell, the row of the red X axis on the grid and the lowest row of the figure above it: BCN's grey
  // mesh, CMU's cyan bones.
  const auto lowestAboveAxis = [&](int left, bool (*figure)(const testing::Rgb&)) {
    int axis = -1;
    for (int y = 20; y < 200; ++y) {
      for (int x = 0; x < 160; ++x) axis = testing::isReddish(pixelAt(*sheet, left + x, y)) ? y : axis;
    }
    int lowest = -1;
    for (int y = 20; y < axis - 1; ++y) {
      for (int x = 0; x < 160; ++x) lowest = figure(pixelAt(*sheet, left + x, y)) ? y : lowest;
    }
    return axis - lowest;
  };
  const int bcnGap = lowestAboveAxis(0, [](const testing::Rgb& c) {
    return c.r > 110 && c.g > 110 && c.b > 110 && std::abs(c.r - c.b) < 40;
  });
  const int cmuGap =
      lowestAboveAxis(160, [](const testing::Rgb& c) { return c.b > 120 && c.g > 100 && c.b > 2 * c.r; });
  EXPECT_LT(bcnGap, 8) << "BCN's feet on the grid";
  EXPECT_LT(cmuGap, 10) << "CMU's toes on the grid";
}

// A marker span draws its ball on its joint in the cells whose time it covers, and nowhere else.
TEST_F(ContactSheetTest, MarkersAppearOnlyInTheFramesTheirSpanCovers) {
  ContactSheetOptions options;
  options.frames = "0:240:120";  // 0 s, 1 s, 2 s at 120 fps
  options.cellWidth = 128;
  options.cellHeight = 160;
  options.columns = 3;
  SheetSubject subject{cmu_, "", "", {}};
  const float start = cmu_->clips[0].startTime();
  subject.markers.push_back({cmu_->skeletons[0].findJoint("LeftFoot"), start + 0.5f, start + 1.5f, 0.08f,
                             Vec4(1.0f, 0.0f, 1.0f, 1.0f)});
  ASSERT_GE(subject.markers[0].joint, 0);
  Result<RgbaImage> sheet = renderContactSheet(std::span(&subject, 1), options);
  ASSERT_TRUE(sheet.ok()) << sheet.error().toString();
  const auto magentaIn = [&](int cell) {
    int count = 0;
    for (int y = 0; y < 160; ++y) {
      for (int x = 0; x < 128; ++x) {
        const testing::Rgb c = pixelAt(*sheet, cell * 128 + x, y);
        count += c.r > 200 && c.b > 200 && c.g < 80 ? 1 : 0;
      }
    }
    return count;
  };
  EXPECT_EQ(magentaIn(0), 0);
  EXPECT_GT(magentaIn(1), 20);
  EXPECT_EQ(magentaIn(2), 0);
}

TEST_F(ContactSheetTest, StickFigureGlbFromTheDemoShowsItsMeshAndWeights) {
  Character character = *cmu_;
  ASSERT_TRUE(addStickFigure(character, 0).ok());
  const std::string path = testing::outputDir("sheet_glb") + "/01_01.glb";
  ASSERT_TRUE(saveCharacter(character, path).ok());
  Result<Character> glb = loadCharacter(path);
  ASSERT_TRUE(glb.ok()) << glb.error().toString();
  ContactSheetOptions options;
  options.frames = "0:300:100";
  options.weightsJoint = "LeftUpLeg";
  options.cellWidth = 200;
  options.cellHeight = 200;
  const SheetSubject subject{&*glb, "", "GLB", {}};
  Result<RgbaImage> sheet = renderContactSheet({&subject, 1}, options);
  ASSERT_TRUE(sheet.ok()) << sheet.error().toString();
  ASSERT_TRUE(savePng(*sheet, testing::outputDir("sheet_glb") + "/weights.png").ok());
  int red = 0;
  int blue = 0;
  for (int y = 20; y < 175; ++y) {  // between the frame label and the red X axis on the floor
    for (int x = 0; x < 200; ++x) {
      red += testing::isReddish(pixelAt(*sheet, x, y)) ? 1 : 0;
      blue += testing::isBluish(pixelAt(*sheet, x, y)) ? 1 : 0;
    }
  }
  EXPECT_GT(red, 20);        // the left thigh's bone is weighted to LeftUpLeg
  EXPECT_GT(blue, 4 * red);  // everything else is not
}

// A character with a mesh stands on the floor of its rest pose, wherever that is: here its rest pose is
// raised 0.5 m, so the grid is drawn there, under its feet, and the same figure moved up by its clip floats
// visibly above it (the floor used to be y = 0 or the lowest point drawn).
TEST_F(ContactSheetTest, ACharacterIsDrawnOnTheFloorOfItsRestPose) {
  Character character = *cmu_;
  character.clips.clear();
  character.skeletons[0].restPose[0].translation = Vec3(0.0f, 1.4f, 0.0f);  // feet about 0.5 m up
  ASSERT_TRUE(addStickFigure(character, 0).ok());
  ContactSheetOptions options;
  options.cellWidth = 200;
  options.cellHeight = 200;
  options.frames = "0";
  const SheetSubject standing{&character, "", "", {}};
  Character floating = character;
  AnimationClip lift;
  lift.name = "lift";
  JointTracks root;
  root.joint = 0;
  root.translation.times = {0.0f, 1.0f};
  root.translation.values = {Vec3(0.0f, 1.7f, 0.0f), Vec3(0.0f, 1.7f, 0.0f)};  // 0.3 m above the rest pose
  lift.tracks.push_back(root);
  floating.clips.push_back(lift);
  const SheetSubject raised{&floating, "", "", {}};
  // Rows (from the top of the cell) of the lowest bone pixel and of the red X axis on the floor; the axes'
  // origin, where red and green blend to yellow, is left out.
  const auto rows = [&](const SheetSubject& subject) {
    Result<RgbaImage> sheet = renderContactSheet({&subject, 1}, options);
    EXPECT_TRUE(sheet.ok()) << sheet.error().toString();
    int greenColumn = -1, greenCount = 0;
    for (int x = 0; x < 200; ++x) {
      int count = 0;
      for (int y = 20; y < 200; ++y) count += testing::isGreenish(pixelAt(*sheet, x, y)) ? 1 : 0;
      if (count > greenCount) greenCount = count, greenColumn = x;
    }
    int lowestBone = -1, axis = -1;
    for (int y = 20; y < 200; ++y) {
      for (int x = 0; x < 200; ++x) {
        const testing::Rgb c = pixelAt(*sheet, x, y);
        if (testing::isReddish(c)) axis = std::max(axis, y);
        if (isBone(c) && std::abs(x - greenColumn) > 3) lowestBone = std::max(lowestBone, y);
      }
    }
    return std::pair<int, int>(lowestBone, axis);
  };
  const auto [feet, floor] = rows(standing);
  ASSERT_GT(feet, 0);
  ASSERT_GT(floor, 0);
  EXPECT_LT(std::abs(floor - feet), 6) << "the standing figure's feet on the grid";
  const auto [raisedFeet, raisedFloor] = rows(raised);
  EXPECT_GT(raisedFloor - raisedFeet, 15) << "the lifted figure above the grid";
}

TEST_F(ContactSheetTest, HeatMapOfARealSkinIsRedOnTheBoneAndBlueFarAway) {
  Result<Character> character = loadCharacter(testing::modelPath("X/BCN_Epileptic.X"));
  ASSERT_TRUE(character.ok()) << character.error().toString();
  CharacterSceneOptions sceneOptions;
  sceneOptions.weightsJoint = "B_Knee_Left";
  sceneOptions.showSkeletons = false;
  Result<std::unique_ptr<CharacterPoser>> poser = CharacterPoser::create(*character, sceneOptions);
  ASSERT_TRUE(poser.ok()) << poser.error().toString();
  const Scene scene = (*poser)->pose(0.0f);
  Eigen::AlignedBox3f bounds;
  for (const SceneMesh& mesh : scene.meshes) {
    for (const Vec3& p : mesh.positions) bounds.extend(p);
  }
  constexpr int kSize = 256;
  const Camera camera = frameBounds(ViewKind::kFront, bounds, 1.0f, 1.0f);
  Result<std::unique_ptr<Renderer>> renderer = Renderer::create();
  Result<std::unique_ptr<OffscreenTarget>> target = OffscreenTarget::create(kSize, kSize);
  ASSERT_TRUE(renderer.ok() && target.ok());
  (*target)->bind();
  (*renderer)->draw(scene, camera, kSize, kSize);
  const RgbaImage image = (*target)->read();
  ASSERT_TRUE(savePng(image, testing::outputDir("sheet_heat") + "/bcn_knee_left.png").ok());

  const Skeleton& skeleton = character->skeletons[0];
  const std::vector<Vec3> joints = computeJointPositions(skeleton, Pose::rest(skeleton));
  const auto shin = [&](const char* knee, const char* ankle) {
    const Vec3 middle = 0.5f * (joints[skeleton.findJoint(knee)] + joints[skeleton.findJoint(ankle)]);
    const Vec3 pixel = projectToPixel(camera, middle, kSize, kSize);
    return pixelAt(image, static_cast<int>(pixel.x()), static_cast<int>(pixel.y()));
  };
  const testing::Rgb weighted = shin("B_Knee_Left", "B_Ankle_Left");
  const testing::Rgb other = shin("B_Knee_Right", "B_Ankle_Right");
  EXPECT_TRUE(testing::isReddish(weighted)) << weighted.r << "," << weighted.g << "," << weighted.b;
  EXPECT_TRUE(testing::isBluish(other)) << other.r << "," << other.g << "," << other.b;
}

TEST_F(ContactSheetTest, BadRequestsFailWithClearErrors) {
  const SheetSubject subject{cmu_, "", "", {}};
  ContactSheetOptions options;
  options.frames = "0:99999";
  Result<RgbaImage> frames = renderContactSheet({&subject, 1}, options);
  ASSERT_FALSE(frames.ok());
  EXPECT_EQ(frames.error().code, ErrorCode::kUsage);
  EXPECT_NE(frames.error().message.find("2751"), std::string::npos) << frames.error().message;

  const SheetSubject badClip{cmu_, "walk", "", {}};
  Result<RgbaImage> clip = renderContactSheet({&badClip, 1}, ContactSheetOptions{});
  ASSERT_FALSE(clip.ok());
  EXPECT_NE(clip.error().toString().find("01_01.bvh"), std::string::npos);
  EXPECT_NE(clip.error().message.find("\"walk\""), std::string::npos);

  options.frames = "";
  options.cellWidth = 8;
  EXPECT_FALSE(renderContactSheet({&subject, 1}, options).ok());
}

}  // namespace
}  // namespace rigforge
