#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string_view>

#include "rigforge/core/math.hpp"
#include "rigforge/core/result.hpp"

namespace rigforge {

// The standard viewpoints of a contact sheet, for a character that stands on y = 0 and faces +Z.
enum class ViewKind {
  kFront,  // orthographic, looking along -Z at the character's front (its left side on the image's right)
  kSide,   // orthographic, looking along -X at the character's left side (it faces the image's left)
  kTop,    // orthographic, looking down -Y, +X to the right, the character's front (+Z) towards the bottom
  kPersp,  // perspective from the front, to the character's left and above
};

const char* toString(ViewKind view);
// Parses a name given by `toString` ("front", "side", "top" or "persp"); nullopt when unknown.
std::optional<ViewKind> parseViewKind(std::string_view name);

// Where the renderer looks from: a view matrix (model space → eye space) and a projection (eye space → clip
// space), OpenGL conventions (eye looks down its -Z, clip z in [-1, 1]).
struct Camera {
  Mat4 view = Mat4::Identity();
  Mat4 projection = Mat4::Identity();
  Vec3 eye = Vec3(0.0f, 0.0f, 1.0f);  // model space, metres: for headlight shading
  bool orthographic = true;
};

// A camera of kind `view` that shows the whole of `bounds` (model space, metres) with a margin, on an image
// of aspect `width / height`. The near and far planes also hold a ground grid up to `groundHalfExtent` metres
// from the box's centre.
Camera frameBounds(ViewKind view, const Eigen::AlignedBox3f& bounds, float aspect, float groundHalfExtent);

// Pixel coordinates (x right, y down from the top-left corner, pixel centres at +0.5) of a model-space point
// on an image of `width` × `height`; z is the window depth in [0, 1].
Vec3 projectToPixel(const Camera& camera, const Vec3& point, int width, int height);

}  // namespace rigforge
