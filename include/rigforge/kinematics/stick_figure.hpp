#pragma once

#include "rigforge/core/character.hpp"

namespace rigforge {

// Shape of the bone mesh that makes a bare skeleton visible in any viewer.
struct StickFigureOptions {
  float thicknessRatio = 0.12f;  // widest bone radius as a fraction of the bone length
  float minRadius = 0.008f;      // metres: floor for very short bones
  float maxRadius = 0.04f;       // metres: cap for long bones
  float bulgeAt = 0.2f;          // where along the bone (0 parent, 1 child) the bone is widest
  Vec4 color = Vec4(0.75f, 0.55f, 0.25f, 1.0f);  // linear RGBA base colour
};

// Gives skeleton `skeletonIndex` a visible body: one octahedral "bone" per parent→child segment of its rest
// pose, each rigidly skinned to the parent joint, as a new skinned mesh, skin, instance and material of
// `character`. Zero-length segments are skipped. Fails on an empty skeleton.
Status addStickFigure(Character& character, int skeletonIndex, const StickFigureOptions& options = {});

}  // namespace rigforge
