#include "rigforge/editor/ik_edit.hpp"

#include <gtest/gtest.h>

#include <memory>

#include "document_fixtures.hpp"
#include "rigforge/editor/document_commands.hpp"
#include "rigforge/editor/history.hpp"
#include "rigforge/editor/joint_edit.hpp"
#include "rigforge/kinematics/forward_kinematics.hpp"

namespace rigforge::editor {
namespace {

struct IkFixture {
  Document document;
  History history;
  CharacterId id = kNoCharacter;

  explicit IkFixture(int clips = 0) {
    DocumentCharacter each = testing::humanoidCharacter("hero", clips);
    each.placement = Vec3(1.5f, 0.0f, 0.0f);
    auto add = std::make_unique<AddCharacter>(std::move(each));
    AddCharacter& adding = *add;
    EXPECT_TRUE(history.execute(document, std::move(add)));
    id = adding.id();
  }
  DocumentCharacter& character() { return *document.find(id); }
  Vec3 worldJoint(const std::string& name, float time = 0.0f) {
    const Skeleton& skeleton = character().character.skeletons[0];
    return computeJointPositions(skeleton, shownPose(character(), time))[skeleton.findJoint(name)] +
           character().placement;
  }
};

TEST(IkEdit, ChainsAreAddedCheckedAndUndone) {
  IkFixture fixture;
  Result<IkChain> leg =
      makeEditorChain(fixture.character(), "mixamorig:LeftUpLeg", "mixamorig:LeftFoot", SolverKind::kTwoBone);
  ASSERT_TRUE(leg) << leg.error().toString();
  EXPECT_EQ(leg->joints.size(), 3u);
  EXPECT_FALSE(
      makeEditorChain(fixture.character(), "mixamorig:LeftFoot", "mixamorig:Head", SolverKind::kFabrik));
  ASSERT_TRUE(fixture.history.execute(fixture.document, std::make_unique<AddIkChain>(fixture.id, *leg)));
  EXPECT_FALSE(fixture.history.execute(fixture.document, std::make_unique<AddIkChain>(fixture.id, *leg)))
      << "the same chain twice";
  ASSERT_EQ(fixture.character().ik.chains.size(), 1u);
  IkChain changed = *leg;
  changed.solver = SolverKind::kDampedLeastSquares;
  ASSERT_TRUE(fixture.history.execute(fixture.document,
                                      std::make_unique<SetIkChain>(fixture.id, 0, changed, "Solver")));
  EXPECT_EQ(fixture.character().ik.chains[0].chain.solver, SolverKind::kDampedLeastSquares);
  ASSERT_TRUE(fixture.history.undo(fixture.document));
  EXPECT_EQ(fixture.character().ik.chains[0].chain.solver, SolverKind::kTwoBone);
  ASSERT_TRUE(fixture.history.undo(fixture.document));
  EXPECT_TRUE(fixture.character().ik.chains.empty());
}

TEST(IkEdit, DraggingAFootMovesItToTheTargetKeysThePoseAndUndoesAtOnce) {
  IkFixture fixture;
  Result<IkChain> leg =
      makeEditorChain(fixture.character(), "mixamorig:LeftUpLeg", "mixamorig:LeftFoot", SolverKind::kTwoBone);
  Result<IkChain> arm =
      makeEditorChain(fixture.character(), "mixamorig:RightArm", "mixamorig:RightHand", SolverKind::kFabrik);
  ASSERT_TRUE(leg && arm);
  ASSERT_TRUE(fixture.history.execute(fixture.document, std::make_unique<AddIkChain>(fixture.id, *leg)));
  ASSERT_TRUE(fixture.history.execute(fixture.document, std::make_unique<AddIkChain>(fixture.id, *arm)));
  const Vec3 foot = fixture.worldJoint("mixamorig:LeftFoot");
  const Vec3 hand = fixture.worldJoint("mixamorig:RightHand");
  const size_t steps = fixture.history.undoCount();
  // A drag in ten steps, raising the foot 20 cm and bringing it 10 cm forward.
  Vec3 reached = Vec3::Zero();
  for (int step = 1; step <= 10; ++step) {
    const Vec3 target = foot + Vec3(0.0f, 0.2f, 0.1f) * (static_cast<float>(step) / 10.0f);
    Result<std::vector<JointKey>> keys = solveIkDrag(fixture.character(), 0, target, 0.0f, &reached);
    ASSERT_TRUE(keys) << keys.error().toString();
    ASSERT_TRUE(fixture.history.execute(fixture.document,
                                        std::make_unique<SetPoseKeys>(fixture.id, 0.0f, *keys, "IK drag")));
  }
  EXPECT_LT((reached - (foot + Vec3(0.0f, 0.2f, 0.1f))).norm(), 1e-3f);
  // The rest pose was shown: a "pose" clip now holds the keys, and the shown pose has the foot there.
  ASSERT_EQ(fixture.character().character.clips.size(), 1u);
  EXPECT_EQ(fixture.character().character.clips[0].name, "pose");
  EXPECT_LT((fixture.worldJoint("mixamorig:LeftFoot") - reached).norm(), 1e-4f);
  // The other chain was held.
  EXPECT_LT((fixture.worldJoint("mixamorig:RightHand") - hand).norm(), 1e-3f);
  EXPECT_TRUE(fixture.character().character.validate());
  // One undo step for the whole drag.
  EXPECT_EQ(fixture.history.undoCount(), steps + 1);
  ASSERT_TRUE(fixture.history.undo(fixture.document));
  EXPECT_TRUE(fixture.character().character.clips.empty());
  EXPECT_EQ(fixture.character().clip, -1);
  EXPECT_LT((fixture.worldJoint("mixamorig:LeftFoot") - foot).norm(), 1e-6f);
}

TEST(IkEdit, KeysGoIntoTheShownClipAtTheTimeAndRevertExactly) {
  IkFixture fixture(1);
  AnimationClip& clip = fixture.character().character.clips[0];
  const int knee = fixture.character().character.skeletons[0].findJoint("mixamorig:LeftLeg");
  JointTracks& tracks = clip.tracksFor(knee);
  tracks.rotation.times = {0.0f, 1.0f};
  tracks.rotation.values = {Quat::Identity(), Quat(Eigen::AngleAxisf(0.5f, Vec3::UnitX()))};
  ASSERT_TRUE(fixture.history.execute(fixture.document, std::make_unique<ShowClip>(fixture.id, 0)));
  const JointTracks before = *fixture.character().character.clips[0].findTracks(knee);
  Transform bent = fixture.character().character.skeletons[0].restPose[knee];
  bent.rotation = Quat(Eigen::AngleAxisf(1.0f, Vec3::UnitX()));
  ASSERT_TRUE(fixture.history.execute(
      fixture.document,
      std::make_unique<SetPoseKeys>(fixture.id, 0.5f, std::vector<JointKey>{{knee, bent}})));
  const JointTracks& after = *fixture.character().character.clips[0].findTracks(knee);
  ASSERT_EQ(after.rotation.times, (std::vector<float>{0.0f, 0.5f, 1.0f}));
  EXPECT_TRUE(after.rotation.values[1].isApprox(bent.rotation));
  ASSERT_EQ(after.translation.times, (std::vector<float>{0.5f}));
  // Keying the same time again replaces the key.
  ASSERT_TRUE(fixture.history.execute(
      fixture.document,
      std::make_unique<SetPoseKeys>(fixture.id, 0.5002f, std::vector<JointKey>{{knee, bent}}, "Other")));
  EXPECT_EQ(fixture.character().character.clips[0].findTracks(knee)->rotation.keyCount(), 3);
  ASSERT_TRUE(fixture.history.undo(fixture.document));
  ASSERT_TRUE(fixture.history.undo(fixture.document));
  const JointTracks& reverted = *fixture.character().character.clips[0].findTracks(knee);
  EXPECT_EQ(reverted.rotation.times, before.rotation.times);
  EXPECT_TRUE(reverted.translation.empty());
  // Deleting the key at 1 s leaves the key at 0; deleting where there is none is an error that changes
  // nothing.
  ASSERT_TRUE(fixture.history.execute(
      fixture.document, std::make_unique<DeleteKeys>(fixture.id, 1.0f, std::vector<int>{knee})));
  EXPECT_EQ(fixture.character().character.clips[0].findTracks(knee)->rotation.keyCount(), 1);
  EXPECT_FALSE(fixture.history.execute(
      fixture.document, std::make_unique<DeleteKeys>(fixture.id, 0.7f, std::vector<int>{knee})));
  EXPECT_EQ(fixture.character().character.clips[0].findTracks(knee)->rotation.keyCount(), 1);
  ASSERT_TRUE(fixture.history.undo(fixture.document));
  EXPECT_EQ(fixture.character().character.clips[0].findTracks(knee)->rotation.keyCount(), 2);
}

TEST(IkEdit, TrackKeysKeepCubicSplineTripletsInStep) {
  Track<Vec3> track;
  track.interpolation = Interpolation::kCubicSpline;
  track.times = {0.0f, 1.0f};
  track.values = {Vec3::Zero(), Vec3::UnitX(), Vec3::Zero(), Vec3::Zero(), Vec3::UnitY(), Vec3::Zero()};
  EXPECT_EQ(setTrackKey(track, 0.5f, Vec3(Vec3::UnitZ())), 1);
  ASSERT_EQ(track.values.size(), 9u);
  EXPECT_EQ(track.keyValue(1), Vec3(Vec3::UnitZ()));
  EXPECT_EQ(track.keyValue(2), Vec3(Vec3::UnitY()));
  EXPECT_TRUE(eraseTrackKey(track, 0.0f));
  EXPECT_EQ(track.keyValue(0), Vec3(Vec3::UnitZ()));
  EXPECT_FALSE(eraseTrackKey(track, 0.25f));
}

TEST(IkEdit, AnUnreachableTargetStretchesTowardsItWithoutNaN) {
  IkFixture fixture;
  Result<IkChain> leg =
      makeEditorChain(fixture.character(), "mixamorig:LeftUpLeg", "mixamorig:LeftFoot", SolverKind::kTwoBone);
  ASSERT_TRUE(leg);
  ASSERT_TRUE(fixture.history.execute(fixture.document, std::make_unique<AddIkChain>(fixture.id, *leg)));
  Vec3 reached;
  Result<std::vector<JointKey>> keys =
      solveIkDrag(fixture.character(), 0, fixture.worldJoint("mixamorig:LeftUpLeg") + Vec3(0.0f, -5.0f, 0.0f),
                  0.0f, &reached);
  ASSERT_TRUE(keys) << keys.error().toString();
  for (const JointKey& key : *keys) EXPECT_TRUE(isFinite(key.local));
  EXPECT_TRUE(reached.allFinite());
  EXPECT_FALSE(solveIkDrag(fixture.character(), 3, Vec3::Zero(), 0.0f));
}

}  // namespace
}  // namespace rigforge::editor

namespace rigforge::editor {
namespace {

TEST(JointEdit, AGizmoMoveOfTheRestPoseMovesTheJointByTheDelta) {
  IkFixture fixture;
  const int hand = fixture.character().character.skeletons[0].findJoint("mixamorig:LeftHand");
  Result<JointEditStart> start = beginJointEdit(fixture.character(), hand, 0.0f);
  ASSERT_TRUE(start) << start.error().toString();
  EXPECT_FALSE(start->keyed);
  GizmoDelta delta;
  for (int step = 1; step <= 5; ++step) {
    delta.translation = Vec3(0.0f, 0.02f * static_cast<float>(step), 0.0f);
    ASSERT_TRUE(fixture.history.execute(fixture.document, jointEditCommand(*start, delta)));
  }
  const Vec3 moved = shownJointWorld(fixture.character(), hand, 0.0f).translation;
  EXPECT_LT((moved - (start->worldAtPress.translation + Vec3(0.0f, 0.1f, 0.0f))).norm(), 1e-5f);
  const size_t steps = fixture.history.undoCount();
  ASSERT_TRUE(fixture.history.undo(fixture.document));
  EXPECT_EQ(fixture.history.undoCount(), steps - 1);
  EXPECT_LT(
      (shownJointWorld(fixture.character(), hand, 0.0f).translation - start->worldAtPress.translation).norm(),
      1e-6f);
  EXPECT_FALSE(beginJointEdit(fixture.character(), 999, 0.0f));
}

TEST(JointEdit, AGizmoTurnOnAShownClipKeysThePoseAtTheTime) {
  IkFixture fixture(1);
  fixture.character().character.clips[0].name = "walk";
  ASSERT_TRUE(fixture.history.execute(fixture.document, std::make_unique<ShowClip>(fixture.id, 0)));
  const int elbow = fixture.character().character.skeletons[0].findJoint("mixamorig:LeftForeArm");
  Result<JointEditStart> start = beginJointEdit(fixture.character(), elbow, 0.25f);
  ASSERT_TRUE(start);
  EXPECT_TRUE(start->keyed);
  GizmoDelta delta;
  delta.rotation = Quat(Eigen::AngleAxisf(0.6f, Vec3::UnitY()));
  ASSERT_TRUE(fixture.history.execute(fixture.document, jointEditCommand(*start, delta)));
  const Transform turned = shownJointWorld(fixture.character(), elbow, 0.25f);
  EXPECT_LT(turned.rotation.angularDistance(delta.rotation * start->worldAtPress.rotation), 1e-4f);
  EXPECT_LT((turned.translation - start->worldAtPress.translation).norm(), 1e-5f);  // turned about itself
  EXPECT_EQ(fixture.character().character.clips[0].findTracks(elbow)->rotation.times,
            (std::vector<float>{0.25f}));
}

}  // namespace
}  // namespace rigforge::editor
