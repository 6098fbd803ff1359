#pragma once

#include <gtest/gtest.h>

#include <string>

#include "rigforge/io/character_file.hpp"
#include "rigforge/kinematics/stick_figure.hpp"
#include "support/test_paths.hpp"

namespace rigforge::testing {

// Mixamo's naming, where every joint name holds a ':'.
inline const std::string kMixamoPrefix = "mixamorig:";

// CMU's 01_01 walk with every joint renamed "mixamorig:<name>" (LeftArm → mixamorig:LeftArm) and a stick
// figure skinned to it, written as `dir`/mixamo_walk.glb: a character named as Mixamo names its rigs, with
// a mesh, a skin and a clip. Returns the file's path.
inline std::string writeMixamoNamedWalk(const std::string& dir) {
  Character walk = loadCharacter(modelPath("BVH/01_01.bvh")).value();
  for (std::string& name : walk.skeletons[0].jointNames) name = kMixamoPrefix + name;
  EXPECT_TRUE(addStickFigure(walk, 0).ok());
  const std::string path = dir + "/mixamo_walk.glb";
  EXPECT_TRUE(saveCharacter(walk, path).ok());
  return path;
}

}  // namespace rigforge::testing
