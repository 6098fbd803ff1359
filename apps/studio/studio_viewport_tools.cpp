#include "studio_viewport_tools.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>

#include "rigforge/editor/ik_edit.hpp"
#include "rigforge/editor/pose_keys.hpp"
#include "studio_actions.hpp"

namespace rigforge::studio {
namespace {

constexpr float kIkHandlePixels = 9.0f;  // radius of an IK handle on screen
constexpr int kRingSegments = 64;
const ImU32 kAxisColors[3] = {IM_COL32(235, 70, 70, 255), IM_COL32(110, 210, 60, 255),
                              IM_COL32(70, 130, 245, 255)};
const ImU32 kHoverColor = IM_COL32(255, 225, 80, 255);
const ImU32 kIkColor = IM_COL32(235, 80, 220, 255);

const editor::DocumentCharacter* toolsSelectedCharacter(const StudioSession& session) {
  return session.document.find(session.document.selection.character);
}

// The gizmo on the selected joint this frame, or nullopt when no joint is selected or the gizmo is hidden.
std::optional<editor::Gizmo> toolsGizmo(const StudioSession& session) {
  const editor::Selection& selection = session.document.selection;
  const editor::DocumentCharacter* character = toolsSelectedCharacter(session);
  if (!session.tools.gizmoShown || character == nullptr || !character->visible || selection.joint < 0 ||
      character->character.skeletons.empty() ||
      selection.joint >= character->character.skeletons[0].jointCount()) {
    return std::nullopt;
  }
  const Transform world = editor::shownJointWorld(*character, selection.joint, session.playback.time);
  // Scaling acts along the joint's own axes: that gizmo is always drawn in local space.
  const editor::GizmoSpace space = session.tools.gizmoMode == editor::GizmoMode::kScale
                                       ? editor::GizmoSpace::kLocal
                                       : session.tools.gizmoSpace;
  return editor::placeGizmo(session.camera, session.viewportHeight, world, space);
}

Vec2 toolsProject(const StudioSession& session, const Vec3& point) {
  const Vec3 pixel = session.camera.project(point, session.viewportWidth, session.viewportHeight);
  return Vec2(pixel.x(), pixel.y());
}

// The IK chain of the selected character whose handle (on its effector) is nearest `pixel` within the
// handle's radius, -1 for none.
int toolsIkHandleAt(const StudioSession& session, const Vec2& pixel) {
  const editor::DocumentCharacter* character = toolsSelectedCharacter(session);
  if (character == nullptr || !character->visible) return -1;
  int best = -1;
  float bestDistance = kIkHandlePixels + 2.0f;
  for (size_t c = 0; c < character->ik.chains.size(); ++c) {
    const int effector = character->ik.chains[c].chain.joints.back();
    const Vec3 world = editor::shownJointWorld(*character, effector, session.playback.time).translation;
    const float distance = (toolsProject(session, world) - pixel).norm();
    if (distance < bestDistance) {
      best = static_cast<int>(c);
      bestDistance = distance;
    }
  }
  return best;
}

ImVec2 toolsScreen(const ImVec2& origin, const Vec2& pixel) {
  return ImVec2(origin.x + pixel.x(), origin.y + pixel.y());
}

bool toolsHandleIs(editor::GizmoHandle hover, editor::GizmoHandle handle) { return hover == handle; }

void toolsDrawGizmo(const StudioSession& session, const editor::Gizmo& gizmo, ImDrawList& draw,
                    const ImVec2& origin) {
  using editor::GizmoHandle;
  const editor::GizmoHandle hover =
      session.tools.gizmoDrag ? session.tools.gizmoDrag->handle() : session.tools.gizmoHover;
  const auto at = [&](const Vec3& point) { return toolsScreen(origin, toolsProject(session, point)); };
  const Vec2 centre = toolsProject(session, gizmo.origin);
  switch (session.tools.gizmoMode) {
    case editor::GizmoMode::kTranslate: {
      const GizmoHandle axes[3] = {GizmoHandle::kTranslateX, GizmoHandle::kTranslateY,
                                   GizmoHandle::kTranslateZ};
      const GizmoHandle planes[3] = {GizmoHandle::kTranslateYZ, GizmoHandle::kTranslateZX,
                                     GizmoHandle::kTranslateXY};
      for (int a = 0; a < 3; ++a) {
        const ImU32 color = toolsHandleIs(hover, axes[a]) ? kHoverColor : kAxisColors[a];
        const Vec3 axis = gizmo.axis(a) * gizmo.size;
        draw.AddLine(at(gizmo.origin + 0.2f * axis), at(gizmo.origin + axis), color, 2.5f);
        draw.AddCircleFilled(at(gizmo.origin + axis), 5.0f, color);
        // The square of the plane normal to axis a, between the other two.
        const Vec3 u = gizmo.axis((a + 1) % 3) * gizmo.size;
        const Vec3 v = gizmo.axis((a + 2) % 3) * gizmo.size;
        const ImVec2 corners[4] = {
            at(gizmo.origin + 0.3f * u + 0.3f * v), at(gizmo.origin + 0.5f * u + 0.3f * v),
            at(gizmo.origin + 0.5f * u + 0.5f * v), at(gizmo.origin + 0.3f * u + 0.5f * v)};
        const ImU32 planeColor =
            toolsHandleIs(hover, planes[a]) ? kHoverColor : (kAxisColors[a] & 0x90FFFFFFu);
        draw.AddConvexPolyFilled(corners, 4, planeColor);
      }
      draw.AddCircle(
          toolsScreen(origin, centre), 7.0f,
          toolsHandleIs(hover, GizmoHandle::kTranslateView) ? kHoverColor : IM_COL32(240, 240, 240, 255), 0,
          2.0f);
      break;
    }
    case editor::GizmoMode::kRotate: {
      const GizmoHandle rings[3] = {GizmoHandle::kRotateX, GizmoHandle::kRotateY, GizmoHandle::kRotateZ};
      for (int a = 0; a < 3; ++a) {
        const Vec3 u = gizmo.axis((a + 1) % 3) * gizmo.size;
        const Vec3 v = gizmo.axis((a + 2) % 3) * gizmo.size;
        std::array<ImVec2, kRingSegments> ring;
        for (int s = 0; s < kRingSegments; ++s) {
          const float angle = 6.2831853f * static_cast<float>(s) / kRingSegments;
          ring[static_cast<size_t>(s)] = at(gizmo.origin + std::cos(angle) * u + std::sin(angle) * v);
        }
        draw.AddPolyline(ring.data(), kRingSegments,
                         toolsHandleIs(hover, rings[a]) ? kHoverColor : kAxisColors[a], ImDrawFlags_Closed,
                         2.5f);
      }
      const float screenRadius =
          (toolsProject(session, gizmo.origin + gizmo.axis(0) * gizmo.size) - centre).norm();
      const float viewRadius = 1.2f * std::max(screenRadius, editor::kGizmoPixels * 0.5f);
      draw.AddCircle(
          toolsScreen(origin, centre), viewRadius,
          toolsHandleIs(hover, GizmoHandle::kRotateView) ? kHoverColor : IM_COL32(220, 220, 220, 200), 64,
          1.5f);
      break;
    }
    case editor::GizmoMode::kScale: {
      const GizmoHandle axes[3] = {GizmoHandle::kScaleX, GizmoHandle::kScaleY, GizmoHandle::kScaleZ};
      for (int a = 0; a < 3; ++a) {
        const ImU32 color = toolsHandleIs(hover, axes[a]) ? kHoverColor : kAxisColors[a];
        const Vec3 axis = gizmo.axis(a) * gizmo.size;
        const ImVec2 tip = at(gizmo.origin + axis);
        draw.AddLine(at(gizmo.origin + 0.2f * axis), tip, color, 2.5f);
        draw.AddRectFilled(ImVec2(tip.x - 4.5f, tip.y - 4.5f), ImVec2(tip.x + 4.5f, tip.y + 4.5f), color);
      }
      draw.AddCircleFilled(
          toolsScreen(origin, centre), 7.0f,
          toolsHandleIs(hover, GizmoHandle::kScaleUniform) ? kHoverColor : IM_COL32(240, 240, 240, 220));
      break;
    }
  }
}

// The limits of one chain drawn where they act: a cone as its rim and four lines from the joint, a hinge and
// a twist as the arc of the allowed angles, all in the joint's rest frame under its posed parent.
void toolsDrawLimits(const StudioSession& session, const editor::DocumentCharacter& character,
                     const IkChain& chain, ImDrawList& draw, const ImVec2& origin) {
  const Skeleton& skeleton = character.character.skeletons[0];
  const auto at = [&](const Vec3& point) { return toolsScreen(origin, toolsProject(session, point)); };
  const ImU32 color = IM_COL32(120, 230, 230, 200);
  for (const JointConstraint& limit : chain.constraints) {
    const int joint = limit.joint;
    const int parent = skeleton.parents[static_cast<size_t>(joint)];
    const Transform world = editor::shownJointWorld(character, joint, session.playback.time);
    Quat restFrame = skeleton.restPose[static_cast<size_t>(joint)].rotation;
    if (parent != kNoParent) {
      restFrame = editor::shownJointWorld(character, parent, session.playback.time).rotation * restFrame;
    }
    // The bone: towards the chain's next joint, +Y for the effector.
    Vec3 bone = Vec3::UnitY();
    float length = 0.1f;
    const auto next = std::find(chain.joints.begin(), chain.joints.end(), joint);
    if (next != chain.joints.end() && next + 1 != chain.joints.end()) {
      const Vec3 local = skeleton.restPose[static_cast<size_t>(*(next + 1))].translation;
      if (local.norm() > 1e-6f) {
        bone = local.normalized();
        length = local.norm() * world.scale.x();
      }
    }
    const Vec3 boneWorld = (restFrame * bone).normalized();
    const auto arc = [&](const Vec3& axis, const Vec3& from, float radius, float a0, float a1) {
      std::array<ImVec2, 33> points;
      for (int k = 0; k <= 32; ++k) {
        const float angle = a0 + (a1 - a0) * static_cast<float>(k) / 32.0f;
        points[static_cast<size_t>(k)] =
            at(world.translation + Eigen::AngleAxisf(angle, axis) * from * radius);
      }
      draw.AddPolyline(points.data(), 33, color, ImDrawFlags_None, 1.5f);
      draw.AddLine(at(world.translation), points.front(), color, 1.0f);
      draw.AddLine(at(world.translation), points.back(), color, 1.0f);
    };
    switch (limit.kind) {
      case ConstraintKind::kBallSocket: {
        const Vec3 axis =
            (restFrame * (limit.axis.norm() > 1e-6f ? limit.axis.normalized() : bone)).normalized();
        const Vec3 rim = Eigen::AngleAxisf(limit.coneAngle, axis.unitOrthogonal()) * axis;
        std::array<ImVec2, 32> circle;
        for (int k = 0; k < 32; ++k) {
          const Vec3 point = Eigen::AngleAxisf(6.2831853f * static_cast<float>(k) / 32.0f, axis) * rim;
          circle[static_cast<size_t>(k)] = at(world.translation + point * length * 0.6f);
          if (k % 8 == 0) draw.AddLine(at(world.translation), circle[static_cast<size_t>(k)], color, 1.0f);
        }
        draw.AddPolyline(circle.data(), 32, color, ImDrawFlags_Closed, 1.5f);
        break;
      }
      case ConstraintKind::kHinge: {
        const Vec3 axis = (restFrame * limit.axis.normalized()).normalized();
        const Vec3 from = (boneWorld - axis * boneWorld.dot(axis)).normalized();
        arc(axis, from, length * 0.6f, limit.minAngle, limit.maxAngle);
        break;
      }
      case ConstraintKind::kTwist:
        arc(boneWorld, boneWorld.unitOrthogonal(), length * 0.3f, limit.minAngle, limit.maxAngle);
        break;
    }
  }
}

}  // namespace

bool pressTool(StudioSession& session, const Vec2& pixel) {
  ViewportTools& tools = session.tools;
  tools.dragged = false;
  const editor::DocumentCharacter* character = toolsSelectedCharacter(session);
  if (const int chain = toolsIkHandleAt(session, pixel); chain >= 0 && character != nullptr) {
    tools.ikDragChain = chain;
    tools.ikCharacter = character->id;
    const int effector = character->ik.chains[static_cast<size_t>(chain)].chain.joints.back();
    tools.ikPlanePoint = editor::shownJointWorld(*character, effector, session.playback.time).translation;
    return true;
  }
  const std::optional<editor::Gizmo> gizmo = toolsGizmo(session);
  if (!gizmo) return false;
  const editor::GizmoHandle handle = editor::hitGizmo(session.camera, session.viewportWidth,
                                                      session.viewportHeight, *gizmo, tools.gizmoMode, pixel);
  if (handle == editor::GizmoHandle::kNone) return false;
  Result<editor::JointEditStart> start =
      editor::beginJointEdit(*character, session.document.selection.joint, session.playback.time);
  if (!start) {
    session.log.error(start.error().toString());
    return false;
  }
  tools.gizmoEdit = *start;
  tools.gizmoDrag.emplace(session.camera, session.viewportWidth, session.viewportHeight, *gizmo, handle,
                          pixel);
  return true;
}

void dragTool(StudioSession& session, const Vec2& pixel) {
  ViewportTools& tools = session.tools;
  if (tools.gizmoDrag && tools.gizmoEdit) {
    submit(session, editor::jointEditCommand(*tools.gizmoEdit, tools.gizmoDrag->update(pixel)));
    tools.dragged = true;
    return;
  }
  if (tools.ikDragChain < 0) return;
  const editor::DocumentCharacter* character = session.document.find(tools.ikCharacter);
  if (character == nullptr || tools.ikDragChain >= static_cast<int>(character->ik.chains.size())) {
    releaseTool(session);
    return;
  }
  const editor::Ray ray =
      session.camera.rayThrough(pixel.x(), pixel.y(), session.viewportWidth, session.viewportHeight);
  const Vec3 normal = session.camera.back();
  const float facing = ray.direction.dot(normal);
  if (std::abs(facing) < 1e-6f) return;
  const Vec3 target = ray.origin + ray.direction * ((tools.ikPlanePoint - ray.origin).dot(normal) / facing);
  Result<std::vector<editor::JointKey>> keys =
      editor::solveIkDrag(*character, tools.ikDragChain, target, session.playback.time);
  if (!keys) {
    session.log.error(keys.error().toString());
    releaseTool(session);
    return;
  }
  submit(session, std::make_unique<editor::SetPoseKeys>(character->id, session.playback.time,
                                                        std::move(*keys), "IK drag"));
  tools.dragged = true;
}

void releaseTool(StudioSession& session) {
  session.tools.gizmoDrag.reset();
  session.tools.gizmoEdit.reset();
  session.tools.ikDragChain = -1;
}

void hoverTools(StudioSession& session, const Vec2& pixel) {
  ViewportTools& tools = session.tools;
  tools.ikHover = toolsIkHandleAt(session, pixel);
  const std::optional<editor::Gizmo> gizmo = toolsGizmo(session);
  tools.gizmoHover = gizmo && tools.ikHover < 0
                         ? editor::hitGizmo(session.camera, session.viewportWidth, session.viewportHeight,
                                            *gizmo, tools.gizmoMode, pixel)
                         : editor::GizmoHandle::kNone;
}

void drawViewportTools(const StudioSession& session, ImDrawList& draw, const ImVec2& origin) {
  if (const std::optional<editor::Gizmo> gizmo = toolsGizmo(session))
    toolsDrawGizmo(session, *gizmo, draw, origin);
  const editor::DocumentCharacter* character = toolsSelectedCharacter(session);
  if (character == nullptr || !character->visible) return;
  for (size_t c = 0; c < character->ik.chains.size(); ++c) {
    const std::vector<int>& joints = character->ik.chains[c].chain.joints;
    std::vector<ImVec2> line;
    for (int joint : joints) {
      line.push_back(toolsScreen(
          origin,
          toolsProject(session,
                       editor::shownJointWorld(*character, joint, session.playback.time).translation)));
    }
    draw.AddPolyline(line.data(), static_cast<int>(line.size()), kIkColor & 0xA0FFFFFFu, ImDrawFlags_None,
                     2.0f);
    toolsDrawLimits(session, *character, character->ik.chains[c].chain, draw, origin);
    const bool lit =
        session.tools.ikHover == static_cast<int>(c) || session.tools.ikDragChain == static_cast<int>(c);
    draw.AddCircle(line.back(), kIkHandlePixels, lit ? kHoverColor : kIkColor, 0, 2.5f);
  }
  if (const editor::DocumentCharacter* root = session.document.find(session.tools.ikChainRoot.character);
      root != nullptr && root->visible && session.tools.ikChainRoot.joint >= 0) {
    const Vec3 world =
        editor::shownJointWorld(*root, session.tools.ikChainRoot.joint, session.playback.time).translation;
    draw.AddCircle(toolsScreen(origin, toolsProject(session, world)), 7.0f, kIkColor, 4, 2.0f);
  }
}

}  // namespace rigforge::studio
