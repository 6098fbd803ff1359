#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstring>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "../../src/io/bvh_tokenizer.hpp"
#include "bvh_test_util.hpp"
#include "rigforge/io/bvh.hpp"
#include "support/test_paths.hpp"

namespace rigforge {
namespace {

using testing::asWritten;
using testing::modelPath;

struct RealFile {
  const char* path;
  int joints;    // ROOT + JOINT entries
  int endSites;  // End Site entries (extra leaf joints)
  int frames;
  float frameTime;  // seconds
  const char* unit;
  float headUpFraction;  // least share of frames with the head above the hips
  float floorFraction;   // least share of frames with the lowest joint within 15 cm of the floor
};

class RealBvh : public ::testing::TestWithParam<RealFile> {};

TEST_P(RealBvh, LoadsWithTheFilesCountsUnitsAndSaneMotion) {
  const RealFile& file = GetParam();
  const Result<Character> loaded = loadBvh(modelPath(file.path));
  ASSERT_TRUE(loaded.ok()) << loaded.error().toString();
  const Character& character = *loaded;
  ASSERT_EQ(character.skeletons.size(), 1u);
  ASSERT_EQ(character.clips.size(), 1u);
  EXPECT_TRUE(character.meshes.empty());
  const Skeleton& skeleton = character.skeletons[0];
  int endJoints = 0;
  for (const std::string& name : skeleton.jointNames) endJoints += name.ends_with("_End") ? 1 : 0;
  EXPECT_EQ(skeleton.jointCount() - endJoints, file.joints);
  EXPECT_EQ(endJoints, file.endSites);

  const AnimationClip& clip = character.clips[0];
  const std::string stem = std::string(file.path).substr(4, std::string(file.path).size() - 8);
  EXPECT_EQ(clip.name, stem);
  EXPECT_EQ(clip.maxKeyCount(), file.frames);
  EXPECT_EQ(clip.tracks.size(), static_cast<size_t>(file.joints));  // every ROOT/JOINT has channels
  EXPECT_NEAR(clip.endTime(), (file.frames - 1) * file.frameTime, 1e-3);
  for (const JointTracks& tracks : clip.tracks) {
    EXPECT_EQ(tracks.rotation.interpolation, Interpolation::kLinear);
    EXPECT_TRUE(tracks.scale.empty());
    EXPECT_EQ(tracks.translation.empty(), skeleton.parents[tracks.joint] != kNoParent);
  }

  EXPECT_EQ(character.source.format, "BVH");
  EXPECT_EQ(character.source.detectedUnit, file.unit) << character.source.conversions[0];
  EXPECT_EQ(character.source.detectedUp, "+Y");

  // Sanity of the motion in metres: standing on the floor, head above the hips, human sized, every frame.
  const int hips = skeleton.findJoint("Hips");
  const int head = skeleton.findJoint("Head");
  ASSERT_GE(hips, 0);
  ASSERT_GE(head, 0);
  int frames = 0, headAbove = 0, onFloor = 0;
  float lowestOverall = 1e9f;
  for (int f = 0; f < file.frames; f += 3, ++frames) {
    const float t = clip.tracks[0].rotation.times[f];
    const std::vector<Vec3> p = computeJointPositions(skeleton, samplePose(skeleton, clip, t));
    float lowest = 1e9f, highest = -1e9f;
    for (const Vec3& q : p) {
      lowest = std::min(lowest, q.y());
      highest = std::max(highest, q.y());
    }
    lowestOverall = std::min(lowestOverall, lowest);
    headAbove += p[head].y() > p[hips].y() + 0.2f ? 1 : 0;
    onFloor += std::abs(lowest) < 0.15f ? 1 : 0;
    ASSERT_LT(highest - lowest, 2.3f) << "frame " << f;  // a human, not an exploded one
  }
  EXPECT_NEAR(lowestOverall, 0.0f, 0.1f);
  EXPECT_GE(headAbove, file.headUpFraction * frames) << headAbove << " of " << frames;
  EXPECT_GE(onFloor, file.floorFraction * frames) << onFloor << " of " << frames;
}

INSTANTIATE_TEST_SUITE_P(
    Assimp, RealBvh,
    ::testing::Values(RealFile{"BVH/01_01.bvh", 31, 7, 2752, 0.0083333f, "cmu", 1.0f,
                               0.85f},  // forward jumps
                                        // 01_03 climbs and swings on a playground frame.
                      RealFile{"BVH/01_03.bvh", 31, 7, 4511, 0.0083333f, "cmu", 0.5f, 0.3f},
                      RealFile{"BVH/Boxing_Toes.bvh", 21, 5, 3069, 0.01f, "cm", 1.0f, 1.0f}));

TEST(BvhReader, BoxingToesExtraFrameLineIsIgnoredWithAWarning) {
  // The file declares 3069 frames and has 3070 frame lines (130-3199).
  const Result<Character> loaded = loadBvh(modelPath("BVH/Boxing_Toes.bvh"));
  ASSERT_TRUE(loaded.ok()) << loaded.error().toString();
  ASSERT_EQ(loaded->source.warnings.size(), 1u);
  EXPECT_NE(loaded->source.warnings[0].find("line 3199"), std::string::npos) << loaded->source.warnings[0];
}

TEST(BvhReader, CmuUnitIs0564AndConversionIsRecorded) {
  const Result<Character> loaded = loadBvh(modelPath("BVH/01_01.bvh"));
  ASSERT_TRUE(loaded.ok()) << loaded.error().toString();
  EXPECT_NEAR(loaded->source.metresPerUnit, 0.0564f, 1e-4f);
  ASSERT_GE(loaded->source.conversions.size(), 2u);
  EXPECT_NE(loaded->source.conversions[0].find("cmu"), std::string::npos);
  // LeftUpLeg's OFFSET is 1.36306 -1.79463 0.83929 CMU units.
  const Skeleton& skeleton = loaded->skeletons[0];
  const Vec3 offset = skeleton.restPose[skeleton.findJoint("LeftUpLeg")].translation;
  EXPECT_NEAR(offset.x(), 1.36306f * 0.0254f / 0.45f, 1e-5f);
  EXPECT_NEAR(offset.y(), -1.79463f * 0.0254f / 0.45f, 1e-5f);
}

TEST(BvhReader, KeepsFileUnitsWhenConversionIsOff) {
  ImportOptions options;
  options.convertToMetresYUp = false;
  const Result<Character> loaded = loadBvh(modelPath("BVH/01_01.bvh"), options);
  ASSERT_TRUE(loaded.ok()) << loaded.error().toString();
  const Skeleton& skeleton = loaded->skeletons[0];
  EXPECT_FLOAT_EQ(skeleton.restPose[skeleton.findJoint("LeftUpLeg")].translation.x(), 1.36306f);
  EXPECT_EQ(loaded->source.detectedUnit, "cmu");
  EXPECT_FALSE(loaded->source.warnings.empty());
}

constexpr const char* kTwoJoints =
    "HIERARCHY\n"
    "ROOT Hips\n"
    "{\n"
    "  OFFSET 0 0 0\n"
    "  CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n"
    "  JOINT Spine\n"
    "  {\n"
    "    OFFSET 0 1 0\n"
    "    CHANNELS 3 Xrotation Yrotation Zrotation\n"
    "    End Site\n"
    "    {\n"
    "      OFFSET 0 0 2\n"
    "    }\n"
    "  }\n"
    "}\n"
    "MOTION\n"
    "Frames: 2\n"
    "Frame Time: 0.5\n"
    "1 2 3 90 0 90 0 0 0\n"
    "0 0 0 0 0 0 0 90 0\n";

TEST(BvhReader, AppliesRotationChannelsInTheOrderWritten) {
  const Result<Character> loaded = parseBvh(kTwoJoints, "two.bvh", asWritten());
  ASSERT_TRUE(loaded.ok()) << loaded.error().toString();
  const Skeleton& skeleton = loaded->skeletons[0];
  ASSERT_EQ(skeleton.jointCount(), 3);
  EXPECT_EQ(skeleton.jointNames[2], "Spine_End");
  EXPECT_EQ(skeleton.parents[2], 1);
  const AnimationClip& clip = loaded->clips[0];
  EXPECT_EQ(clip.name, "two");
  // Frame 0: R = Rz(90)·Ry(0)·Rx(90) maps the Spine offset (0,1,0) to (0,0,1); root at (1,2,3).
  const std::vector<Vec3> p0 = computeJointPositions(skeleton, samplePose(skeleton, clip, 0.0f));
  EXPECT_TRUE(p0[0].isApprox(Vec3(1, 2, 3), 1e-5f));
  EXPECT_LT((p0[1] - Vec3(1, 2, 4)).norm(), 1e-5f) << p0[1].transpose();
  // Frame 1 (t = 0.5 s): Spine Yrotation 90 turns its End Site offset (0,0,2) to (2,0,0).
  const std::vector<Vec3> p1 = computeJointPositions(skeleton, samplePose(skeleton, clip, 0.5f));
  EXPECT_LT((p1[2] - Vec3(2, 1, 0)).norm(), 1e-5f) << p1[2].transpose();
  EXPECT_FLOAT_EQ(clip.endTime(), 0.5f);
}

TEST(BvhReader, PositionChannelsReplaceTheOffset) {
  const std::string text =
      "HIERARCHY\nROOT A\n{\n OFFSET 5 5 5\n CHANNELS 3 Xposition Yposition Zposition\n"
      " JOINT B\n {\n  OFFSET 1 2 3\n  CHANNELS 2 Yposition Xrotation\n }\n}\n"
      "MOTION\nFrames: 1\nFrame Time: 0.1\n7 8 9 10 0\n";
  const Result<Character> loaded = parseBvh(text, "pos.bvh", asWritten());
  ASSERT_TRUE(loaded.ok()) << loaded.error().toString();
  const AnimationClip& clip = loaded->clips[0];
  ASSERT_NE(clip.findTracks(0), nullptr);
  EXPECT_TRUE(clip.findTracks(0)->translation.values[0].isApprox(Vec3(7, 8, 9)));
  EXPECT_TRUE(clip.findTracks(0)->rotation.empty());
  // Only Yposition: x and z keep the offset's components.
  EXPECT_TRUE(clip.findTracks(1)->translation.values[0].isApprox(Vec3(1, 10, 3)));
  EXPECT_FALSE(clip.findTracks(1)->rotation.empty());
}

TEST(BvhReader, AcceptsCrlfTabsCommentsAndSeveralRoots) {
  const std::string text =
      "# exported by hand\r\nHIERARCHY\r\n// two figures\r\nROOT\tLeft Root\t{\r\n\tOFFSET\t1\t0\t0 # one\r\n"
      "\tCHANNELS 3 Zrotation Xrotation Yrotation\r\n\tEnd Site\r\n\t{\r\n\t\tOFFSET 0 1 0\r\n\t}\r\n}\r\n"
      "ROOT B\r\n{\r\nOFFSET -1 0 0\r\nCHANNELS 0\r\nJOINT B_End\r\n{\r\nOFFSET 0 1 0\r\nEnd Site\r\n{\r\n"
      "OFFSET 0 1 0\r\n}\r\n}\r\n}\r\nMOTION\r\nFrames:\t3\r\nFrame Time:\t.25\r\n"
      "0 0 0\r\n\r\n# a comment between frames\r\n\t10\t20\t30 // trailing\r\n+1e1 -2.5E0 .5\r\n";
  const Result<Character> loaded = parseBvh(text, "multi.bvh", asWritten());
  ASSERT_TRUE(loaded.ok()) << loaded.error().toString();
  const Skeleton& skeleton = loaded->skeletons[0];
  ASSERT_EQ(skeleton.jointCount(), 5);
  EXPECT_EQ(skeleton.jointNames[0], "Left Root");
  EXPECT_EQ(skeleton.jointNames[1], "Left Root_End");
  EXPECT_EQ(skeleton.jointNames[2], "B");
  EXPECT_EQ(skeleton.parents[2], kNoParent);
  EXPECT_EQ(skeleton.jointNames[3], "B_End");
  EXPECT_EQ(skeleton.jointNames[4], "B_End_End");
  EXPECT_EQ(loaded->clips[0].maxKeyCount(), 3);
  EXPECT_FLOAT_EQ(loaded->clips[0].endTime(), 0.5f);
  const Quat last = loaded->clips[0].findTracks(0)->rotation.values[2];
  const Quat expected = Quat(Eigen::AngleAxisf(10 * M_PI / 180, Vec3::UnitZ())) *
                        Quat(Eigen::AngleAxisf(-2.5 * M_PI / 180, Vec3::UnitX())) *
                        Quat(Eigen::AngleAxisf(0.5 * M_PI / 180, Vec3::UnitY()));
  EXPECT_NEAR(std::abs(last.dot(expected)), 1.0f, 1e-6f);
}

TEST(BvhReader, DetectsAndConvertsZUpCentimetres) {
  const std::string text =
      "HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation "
      "Xrotation\n"
      "JOINT LeftUpLeg\n{\nOFFSET 10 0 -5\nCHANNELS 3 Zrotation Yrotation Xrotation\n"
      "JOINT LeftLeg\n{\nOFFSET 0 0 -45\nCHANNELS 3 Zrotation Yrotation Xrotation\n"
      "End Site\n{\nOFFSET 0 0 -45\n}\n}\n}\n"
      "JOINT Spine\n{\nOFFSET 0 0 20\nCHANNELS 3 Zrotation Yrotation Xrotation\n"
      "JOINT Head\n{\nOFFSET 0 0 45\nCHANNELS 3 Zrotation Yrotation Xrotation\n"
      "End Site\n{\nOFFSET 0 0 15\n}\n}\n}\n}\n"
      "MOTION\nFrames: 1\nFrame Time: 0.04\n0 0 95 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0\n";
  const Result<Character> loaded = parseBvh(text, "zup.bvh");
  ASSERT_TRUE(loaded.ok()) << loaded.error().toString();
  EXPECT_EQ(loaded->source.detectedUp, "+Z");
  EXPECT_EQ(loaded->source.detectedUnit, "cm");
  const Skeleton& skeleton = loaded->skeletons[0];
  const std::vector<Vec3> p = computeJointPositions(skeleton, samplePose(skeleton, loaded->clips[0], 0.0f));
  EXPECT_NEAR(p[skeleton.findJoint("Hips")].y(), 0.95f, 1e-4f);
  EXPECT_NEAR(p[skeleton.findJoint("Head_End")].y(), 1.75f, 1e-4f);
  EXPECT_NEAR(p[skeleton.findJoint("LeftLeg_End")].y(), 0.0f, 1e-4f);
  EXPECT_NEAR(p[skeleton.findJoint("LeftLeg_End")].x(), 0.1f, 1e-4f);
}

TEST(BvhReader, EndSiteNamesAreMadeUnique) {
  const std::string text =
      "HIERARCHY\nROOT Head\n{\nOFFSET 0 0 0\nCHANNELS 0\nJOINT Head_End\n{\nOFFSET 0 1 0\n}\n"
      "End Site\n{\nOFFSET 0 2 0\n}\n}\nMOTION\nFrames: 0\nFrame Time: 0.1\n";
  const Result<Character> loaded = parseBvh(text, "x.bvh", asWritten());
  ASSERT_TRUE(loaded.ok()) << loaded.error().toString();
  EXPECT_EQ(loaded->skeletons[0].jointNames[2], "Head_End2");
  EXPECT_TRUE(loaded->clips[0].tracks.empty());
}

// Synthetic files: random hierarchies, channel orders and subsets, formatting; checked against an
// independent evaluation of the BVH convention in double precision.
struct SyntheticJoint {
  int parent;
  Eigen::Vector3d offset;
  std::vector<int> channels;  // 0-2 position X/Y/Z, 3-5 rotation X/Y/Z
  bool endSite;
};

TEST(BvhReader, SyntheticFilesMatchAReferenceEvaluation) {
  static const char* kChannelNames[6] = {"Xposition", "Yposition", "Zposition",
                                         "Xrotation", "Yrotation", "Zrotation"};
  std::mt19937 rng(20240611);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int trial = 0; trial < 60; ++trial) {
    const int count = 1 + static_cast<int>(rng() % 12);
    std::vector<SyntheticJoint> joints;
    for (int j = 0; j < count; ++j) {
      SyntheticJoint joint;
      joint.parent = j == 0 ? -1 : static_cast<int>(rng() % j);
      joint.offset = Eigen::Vector3d(unit(rng), unit(rng), unit(rng)) * 10.0;
      std::vector<int> all = {0, 1, 2, 3, 4, 5};
      std::shuffle(all.begin(), all.end(), rng);
      all.resize(rng() % 7);
      joint.channels = all;
      joint.endSite = false;
      joints.push_back(joint);
    }
    // Nest in DFS order: a joint's block is written inside its parent's, so list children per parent.
    std::vector<std::vector<int>> children(count);
    for (int j = 1; j < count; ++j) children[joints[j].parent].push_back(j);
    const bool crlf = rng() % 2 == 0;
    const std::string nl = crlf ? "\r\n" : "\n";
    const std::string ws = rng() % 2 == 0 ? "\t" : "   ";
    std::string text = "HIERARCHY" + nl;
    std::vector<int> fileOrder;  // joints in file order (DFS)
    std::vector<std::string> names;
    const auto indent = [&](int depth) {
      std::string s;
      for (int d = 0; d < depth; ++d) s += ws;
      return s;
    };
    std::function<void(int, int)> emit = [&](int j, int depth) {
      fileOrder.push_back(j);
      text += indent(depth) + (j == 0 ? "ROOT" : "JOINT") + ws + "J" + std::to_string(j) + nl;
      text += indent(depth) + "{" + (rng() % 3 == 0 ? " # open" + std::to_string(j) : "") + nl;
      char offset[128];
      std::snprintf(offset, sizeof offset, "OFFSET%s%.6f %.6f%s%.6f", ws.c_str(), joints[j].offset.x(),
                    joints[j].offset.y(), ws.c_str(), joints[j].offset.z());
      text += indent(depth + 1) + offset + nl;
      if (!joints[j].channels.empty() || rng() % 2 == 0) {
        text += indent(depth + 1) + "CHANNELS " + std::to_string(joints[j].channels.size());
        for (int c : joints[j].channels) text += ws + kChannelNames[c];
        text += (rng() % 4 == 0 ? " // channels" : "") + nl;
      }
      for (int child : children[j]) emit(child, depth + 1);
      if (children[j].empty() && rng() % 2 == 0) {
        text += indent(depth + 1) + "End Site" + nl + indent(depth + 1) + "{" + nl + indent(depth + 2) +
                "OFFSET 0 0.5 0" + nl + indent(depth + 1) + "}" + nl;
      }
      text += indent(depth) + "}" + nl;
    };
    emit(0, 0);
    const int frames = 1 + static_cast<int>(rng() % 5);
    text += "MOTION" + nl + "Frames: " + std::to_string(frames) + nl + "Frame Time: 0.04" + nl;
    std::vector<std::vector<double>> values(frames);
    for (int f = 0; f < frames; ++f) {
      if (rng() % 4 == 0) text += "# frame " + std::to_string(f) + nl;
      for (int j : fileOrder) {
        for (int c : joints[j].channels) {
          const double v = c < 3 ? unit(rng) * 50.0 : unit(rng) * 180.0;
          char number[64];
          std::snprintf(number, sizeof number, "%.6f", v);
          values[f].push_back(std::strtod(number, nullptr));
          text += std::string(number) + ws;
        }
      }
      text += nl;
    }
    const Result<Character> loaded = parseBvh(text, "synthetic.bvh", asWritten());
    ASSERT_TRUE(loaded.ok()) << "trial " << trial << ": " << loaded.error().toString() << "\n" << text;
    const Skeleton& skeleton = loaded->skeletons[0];
    for (int f = 0; f < frames; ++f) {
      const Pose pose = samplePose(skeleton, loaded->clips[0], 0.04f * f);
      size_t v = 0;
      for (int j : fileOrder) {
        Eigen::Vector3d t = joints[j].offset;
        Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
        for (int c : joints[j].channels) {
          const double value = values[f][v++];
          if (c < 3) {
            t[c] = value;
          } else {
            r = r * Eigen::AngleAxisd(value * M_PI / 180.0, Eigen::Vector3d::Unit(c - 3)).toRotationMatrix();
          }
        }
        const int joint = skeleton.findJoint("J" + std::to_string(j));
        ASSERT_GE(joint, 0);
        if (joints[j].parent >= 0) {
          EXPECT_EQ(skeleton.parents[joint], skeleton.findJoint("J" + std::to_string(joints[j].parent)));
        }
        const Transform& local = pose.local[joint];
        EXPECT_LT((local.translation.cast<double>() - t).norm(), 1e-4) << "trial " << trial << " joint " << j;
        EXPECT_LT((local.rotation.toRotationMatrix().cast<double>() - r).norm(), 1e-5)
            << "trial " << trial << " joint " << j << " frame " << f;
      }
    }
  }
}

}  // namespace
}  // namespace rigforge

namespace rigforge {
namespace {

TEST(BvhTokenizer, NumbersParseExactlyLikeFromChars) {
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const char* formats[] = {"%.6f", "%.3f", "%.17g", "%.9e", "%.0f", "%.12f"};
  for (int i = 0; i < 20000; ++i) {
    char text[64];
    const double v = unit(rng) * std::pow(10.0, static_cast<int>(rng() % 12) - 4);
    std::snprintf(text, sizeof text, formats[i % 6], v);
    float parsed = 0.0f;
    const char* problem = nullptr;
    ASSERT_TRUE(bvh::parseFloat(text, &parsed, &problem)) << text;
    double reference = 0.0;
    std::from_chars(text, text + std::strlen(text), reference);
    ASSERT_EQ(parsed, static_cast<float>(reference)) << text;
  }
  float value = 0.0f;
  const char* problem = nullptr;
  for (const char* bad : {"", "-", ".", "-.", "1..2", "1-", "0x10", "1e", "--1", "1,5"}) {
    EXPECT_FALSE(bvh::parseFloat(bad, &value, &problem)) << bad;
  }
  EXPECT_TRUE(bvh::parseFloat("+.5", &value, &problem));
  EXPECT_EQ(value, 0.5f);
  EXPECT_TRUE(bvh::parseFloat("-0.0000000000000000000000001", &value, &problem));
  EXPECT_TRUE(bvh::parseFloat("123456789012345", &value, &problem));
  EXPECT_EQ(value, 123456789012345.0f);
  // Beyond kMaxCoordinate (1e15) a number is refused, even one that float holds.
  EXPECT_FALSE(bvh::parseFloat("1234567890123456789", &value, &problem));
  EXPECT_STREQ(problem, "a number within ±1e15");
}

}  // namespace
}  // namespace rigforge
