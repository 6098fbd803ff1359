#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "rigforge/core/math.hpp"
#include "rigforge/core/result.hpp"
#include "rigforge/core/skeleton.hpp"

namespace rigforge::bvh {

// What one value of a frame line drives.
enum class Channel : std::uint8_t { kXposition, kYposition, kZposition, kXrotation, kYrotation, kZrotation };

constexpr int kMaxChannelsPerJoint = 6;

inline bool isPosition(Channel channel) { return channel <= Channel::kZposition; }
inline int axisOf(Channel channel) { return static_cast<int>(channel) % 3; }

// A ROOT, JOINT or End Site block as written in the HIERARCHY section.
struct ParsedJoint {
  std::string name;                                      // empty for an End Site until it is named
  int parent = kNoParent;                                // index into the parsed joints
  Vec3 offset = Vec3::Zero();                            // file units, in the parent's space
  std::array<Channel, kMaxChannelsPerJoint> channels{};  // in file order; the first channelCount are used
  int channelCount = 0;                                  // 0 to 6
  int firstValue = 0;                                    // index of its first value within a frame line
  bool endSite = false;                                  // an End Site block: no channels, no children
  int line = 0;                                          // where the block starts
};

// The HIERARCHY and MOTION sections as read, before they become a Character.
struct ParsedFile {
  std::vector<ParsedJoint> joints;
  int valuesPerFrame = 0;
  int frameCount = 0;
  float frameTime = 0.0f;     // seconds
  std::vector<float> values;  // frameCount × valuesPerFrame, file units and degrees
  int extraFrames = 0;        // well-formed frame lines after the declared frameCount, ignored
  int firstExtraLine = 0;     // line of the first of them
};

// Parses BVH text into its HIERARCHY and MOTION sections, without interpreting them. `file` names the file
// in errors, which give the line ("walk.bvh:812: expected 96 channel values, found 95").
Result<ParsedFile> parseBvhText(std::string_view text, const std::string& file);

}  // namespace rigforge::bvh
