#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "rigforge/core/math.hpp"
#include "rigforge/render/image.hpp"

namespace rigforge {

// One triangle mesh ready to draw: positions already posed (skinned on the CPU) in model space, one display
// colour per vertex (the material's colour, or a heat-map colour) and, for a textured material, its decoded
// base-colour texture with the UVs to read it at. Normals may be empty: the renderer
// then shades each triangle flat from its face normal.
struct SceneMesh {
  std::vector<Vec3> positions;         // #V model space, metres
  std::vector<Vec3> normals;           // #V unit vectors in model space, or empty
  std::vector<Vec4> colors;            // #V display RGBA in [0, 1]
  std::vector<std::uint32_t> indices;  // 3 × #triangles, counter-clockwise front faces
  std::vector<Vec2> texcoords;  // #V UV of `baseColorTexture` (glTF's: (0, 0) the image's top left), or empty
  std::shared_ptr<const RgbaImage> baseColorTexture;  // multiplies `colors`, or null
};

// A posed skeleton to draw over the meshes: one octahedral bone from each joint's parent to the joint,
// pointing at the child, and a small sphere on each joint. Drawn after the meshes with the depth buffer
// cleared, so the bones stay visible inside a skinned body. Hidden joints (helpers above a skin's joints,
// such as Assimp's "$dummy_root") get no ball and no bone from their parent or to their children.
struct SceneSkeleton {
  std::vector<Vec3> jointPositions;                   // #J model space, metres
  std::vector<int> parents;                           // #J parent index or kNoParent
  std::vector<std::uint8_t> hidden;                   // #J 1 = not drawn, or empty: every joint drawn
  Vec4 boneColor = Vec4(0.95f, 0.85f, 0.35f, 1.0f);   // display RGBA
  Vec4 jointColor = Vec4(0.95f, 0.95f, 0.95f, 1.0f);  // display RGBA
  float jointRadius = 0.0f;  // metres; 0 picks 1.2 % of the skeleton's largest extent
  float thickness = 1.0f;    // scales the default joint and bone sizes (thinner inside a mesh)
};

// A coloured ball drawn over everything (a foot contact, an IK target).
struct SceneMarker {
  Vec3 position = Vec3::Zero();               // model space, metres
  float radius = 0.03f;                       // metres
  Vec4 color = Vec4(1.0f, 0.2f, 0.8f, 1.0f);  // display RGBA
};

// Line segments of one colour and width drawn after the meshes, depth-tested against them (a wireframe box
// around a character, a joint limit's outline).
struct SceneLines {
  std::vector<Vec3> segments;                 // 2 × #segments model space, metres: start and end of each
  Vec4 color = Vec4(1.0f, 1.0f, 1.0f, 1.0f);  // display RGBA
  float width = 1.0f;                         // pixels
};

// The floor: grey lines on the plane y = centre.y every `spacing` metres (multiples of it in x and z) around
// `centre`, with the world axes through the point (0, centre.y, 0) drawn thicker in colour: X red and Z blue
// along the floor, Y green upwards.
struct GroundGrid {
  bool visible = true;
  Vec3 centre = Vec3::Zero();  // model space, metres; y is the floor's height (0 for a character on y = 0)
  float halfExtent = 2.0f;     // metres from the centre to the grid's edge
  float spacing = 0.5f;        // metres between lines
  float axisLength = 1.0f;     // metres: length of the green +Y axis
};

// Everything one picture shows: what the Renderer draws into the current framebuffer.
struct Scene {
  std::vector<SceneMesh> meshes;
  std::vector<SceneSkeleton> skeletons;
  std::vector<SceneMarker> markers;
  std::vector<SceneLines> lines;
  GroundGrid grid;
  Vec4 background = Vec4(0.16f, 0.17f, 0.19f, 1.0f);  // display RGBA
};

}  // namespace rigforge
