"""Blender.addon_rig_fingers: Auto-Rig on a synthetic T-pose humanoid with spread fingers (5 mm mesh).

Checks: the armature has the 23 body bones and five fingers of four bones per hand with Mixamo's names; bending
the left index finger's first bone in Blender moves the index finger's tip and not the middle finger's or the
thumb's (each finger is weighted by its own bones)."""

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import support  # noqa: E402
from support import bpy, check, figure, np  # noqa: E402

zip_path, models, output = support.arguments()
addon, rigforge = support.install_addon(zip_path)
support.empty_scene()

params = rigforge.SyntheticHumanoidParams.t_pose()
params.voxel_size = 0.005
params.fingers = "spread"
humanoid = rigforge.generate_humanoid(params)
primitive = humanoid.character.meshes[0].primitives[0]
to_blender = np.array(support.C.inverted())[:3, :3]
mesh = bpy.data.meshes.new("hands")
mesh.from_pydata((np.asarray(primitive.positions, np.float64) @ to_blender.T).tolist(), [],
                 np.asarray(primitive.indices).reshape(-1, 3).tolist())
body = bpy.data.objects.new("hands", mesh)
bpy.context.scene.collection.objects.link(body)
support.select_only(body)

settings = bpy.context.scene.rigforge
settings.rig_weights = "heat"
settings.rig_profile = "mixamo"
check(bpy.ops.rigforge.auto_rig() == {"FINISHED"}, "Auto-Rig finished")
armature = body.parent
check(armature is not None and armature.type == "ARMATURE", "the mesh is parented to an armature")
bones = [b.name for b in armature.data.bones]
figure("rig_fingers.bones", len(bones))
check(len(bones) == 63, f"63 bones (23 and 2 × 20 finger bones), found {len(bones)}")
missing = [f"{side}Hand{finger}{joint}" for side in ("Left", "Right")
           for finger in ("Thumb", "Index", "Middle", "Ring", "Pinky") for joint in range(1, 5)
           if f"{side}Hand{finger}{joint}" not in bones]
check(not missing, f"every finger bone has Mixamo's name (missing: {missing})")

tips = np.asarray(humanoid.finger_joint_positions)[[3, 7, 11]] @ to_blender.T  # left thumb, index, middle ends
before = support.evaluated_vertices(body)
nearest = [int(np.argmin(np.linalg.norm(before - tip, axis=1))) for tip in tips]
bone = armature.pose.bones["LeftHandIndex1"]
bone.rotation_mode = "XYZ"
bone.rotation_euler = (1.0, 0.0, 0.0)
bpy.context.view_layer.update()
after = support.evaluated_vertices(body)
moved = np.linalg.norm(after[nearest] - before[nearest], axis=1)
figure("rig_fingers.index_tip_moved_m", f"{moved[1]:.4f}")
check(moved[1] > 0.03, f"bending LeftHandIndex1 by 1 rad moves the index tip {moved[1]:.3f} m")
check(moved[0] < 1e-3 and moved[2] < 1e-3,
      f"… and not the thumb's or the middle finger's tip ({moved[0]:.5f}, {moved[2]:.5f} m)")
support.done("rig_fingers")
