"""Blender.addon_rig: Auto-Rig on HUMAN.blend (a half body with Mirror and Subdivision modifiers).

Checks: the armature, one vertex group per bone, the Armature modifier, every vertex weighted (weights sum to 1);
bone heads and vertex weights equal rigforge.rig() on the same mesh; a posed arm deforms the mesh in Blender as
rigforge.posed_vertices() does; the fit report is stored for the panel; the operators register undo steps."""

import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import support  # noqa: E402
from support import bpy, check, figure, np  # noqa: E402

zip_path, models, output = support.arguments()
addon, rigforge = support.install_addon(zip_path)
support.empty_scene()
body = support.load_human(models)

# The input as the add-on should see it: the mesh with its modifiers applied, in RigForge's frame.
depsgraph = bpy.context.evaluated_depsgraph_get()
evaluated_mesh = bpy.data.meshes.new_from_object(body.evaluated_get(depsgraph))
probe = bpy.data.objects.new("probe", evaluated_mesh)
probe.matrix_world = body.matrix_world
positions, triangles = support.mesh_arrays(probe, body.matrix_world)
bpy.data.objects.remove(probe)
check(len(positions) == 1072, f"HUMAN evaluates to {len(positions)} vertices (Mirror + Subdivision)")

settings = bpy.context.scene.rigforge
settings.rig_weights = "heat"
settings.rig_profile = "mixamo"
result = bpy.ops.rigforge.auto_rig()
check(result == {"FINISHED"}, "Auto-Rig finished")

armature = body.parent
check(armature is not None and armature.type == "ARMATURE", f"the mesh is parented to armature {armature.name}")
check(bpy.context.view_layer.objects.active == armature, "the new armature is active")
modifiers = [m for m in body.modifiers]
check(len(modifiers) == 1 and modifiers[0].type == "ARMATURE" and modifiers[0].object == armature,
      "the mesh has one Armature modifier on the armature (Mirror and Subdivision applied)")
bones = [b.name for b in armature.data.bones]
groups = [g.name for g in body.vertex_groups]
check(sorted(groups) == sorted(bones), f"one vertex group per bone ({len(bones)} bones)")
check(len(body.data.vertices) == len(positions), "the mesh keeps the evaluated vertices")
dense = support.group_weights(body, bones)
sums = dense.sum(axis=1)
figure("rig.unweighted_vertices", int(np.count_nonzero(sums <= 0)))
check(np.all(sums > 0), "every vertex is weighted")
check(np.max(np.abs(sums - 1.0)) < 1e-4, f"weights sum to 1 (max error {np.max(np.abs(sums - 1.0)):.2e})")
check(len(bones) >= 20, f"{len(bones)} bones")
check("Hips" in bones and "LeftArm" in bones and "RightUpLeg" in bones, "Mixamo names (Hips, LeftArm, …)")

# The module on the same input.
character = rigforge.make_character(positions=positions.astype(np.float32), triangles=triangles)
rigged = rigforge.rig(character, weights="heat", profile="mixamo")
skeleton = rigged.character.skeletons[0]
joints = rigforge.joint_positions(skeleton, skeleton.rest_pose)
C = np.array(support.C)[:3, :3]
heads = {b.name: np.array(armature.matrix_world @ b.head_local) for b in armature.data.bones}
# rig() answers in metres placed as its RigPlacement says (here the 10.7-unit body is taken for centimetre-like
# units); the armature is in the mesh's units, in the armature's space (the mesh's placement).
placement = rigged.placement
figure("rig.module_metres_per_unit", f"{placement.metres_per_unit:.4f}")
to_output = np.asarray(placement.canonical_to_output.matrix(), np.float64) @ np.asarray(
    placement.to_canonical.matrix(), np.float64)
to_input = np.linalg.inv(to_output)
to_world = np.array(armature.matrix_world)
head_error = 0.0
for j, name in enumerate(skeleton.joint_names):
    blender = C.T @ (to_input[:3, :3] @ joints[j] + to_input[:3, 3])
    world = to_world[:3, :3] @ blender + to_world[:3, 3]
    head_error = max(head_error, float(np.linalg.norm(world - heads[name])))
height = float(np.ptp(positions[:, 1]))
figure("rig.bone_head_vs_module_max", f"{head_error:.3e}")
check(head_error < 1e-5 * height, f"bone heads equal rig()'s joints (max {head_error:.2e} units)")
module_dense = support.skin_dense(rigged.character, len(skeleton.joint_names))
columns = [bones.index(name) for name in skeleton.joint_names]
weight_error = float(np.max(np.abs(module_dense - dense[:, columns])))
figure("rig.weights_vs_module_max", f"{weight_error:.3e}")
check(weight_error < 1e-6, f"vertex groups equal rig()'s weights (max difference {weight_error:.2e})")

# The report the panel shows.
report = json.loads(armature.rigforge.rig_report)
check(report["rigger"] == "native" and report["humanoid"]["score"] >= report["humanoid"]["threshold"],
      f"fit report stored: humanoid {report['humanoid']['score']:.2f}")
figure("rig.humanoid_score", f"{report['humanoid']['score']:.3f}")

# Pose the left arm and forearm: Blender's Armature modifier and RigForge's skinning agree.
pose_bones = armature.pose.bones
rotations = {"LeftArm": (0.9, 0.3, 0.0, 0.3), "LeftForeArm": (0.8, 0.0, 0.6, 0.0), "Spine": (0.95, 0.1, 0.2, 0.0)}
for name, quaternion in rotations.items():
    pose_bones[name].rotation_mode = "QUATERNION"
    pose_bones[name].rotation_quaternion = quaternion
    pose_bones[name].rotation_quaternion.normalize()
pose_bones["Hips"].location = (0.1, 0.2, -0.3)
deformed = support.evaluated_vertices(body)
bone_skeleton, names = support.skeleton_of(rigforge, armature)
pose = bone_skeleton.rest_pose
translations = pose.translations
quats = pose.rotations
for j, name in enumerate(names):
    basis = pose_bones[name].matrix_basis
    rest = support.mathutils.Matrix.LocRotScale(translations[j], support.mathutils.Quaternion(
        (quats[j][3], quats[j][0], quats[j][1], quats[j][2])), None)
    location, rotation, _ = (rest @ basis).decompose()
    translations[j] = list(location)
    quats[j] = [rotation.x, rotation.y, rotation.z, rotation.w]
pose.translations = translations
pose.rotations = quats
skin_joints, skin_weights = support.influences_of(support.group_weights(body, names))
skinned = rigforge.make_character(skeleton=bone_skeleton, positions=support.mesh_arrays(body, armature.matrix_world)[0]
                                  .astype(np.float32), triangles=triangles, joints=skin_joints, weights=skin_weights)
posed = np.asarray(rigforge.posed_vertices(skinned, pose)[0], np.float64)
posed_world = (posed @ C) @ to_world[:3, :3].T + to_world[:3, 3]
moved = float(np.max(np.linalg.norm(deformed - np.array([list(body.matrix_world @ v.co) for v in body.data.vertices]),
                                    axis=1)))
deform_error = float(np.max(np.linalg.norm(deformed - posed_world, axis=1)))
figure("rig.posed_vs_module_max", f"{deform_error:.3e}")
check(moved > 0.05 * height, f"the pose moves the mesh ({moved:.2f} units)")
check(deform_error < 1e-4 * height, f"Blender's deformation equals rigforge.posed_vertices (max {deform_error:.2e})")
for name in rotations:
    pose_bones[name].rotation_quaternion = (1, 0, 0, 0)
pose_bones["Hips"].location = (0, 0, 0)

# An external rigger from a RigForge config file (the tests' stand-in for RigNet).
rigger_script = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "data", "riggers",
                             "fake_rignet.py")
config = os.path.join(output, "riggers.json")
with open(config, "w") as f:
    json.dump({"rigforge": "config", "version": 1,
               "riggers": [{"name": "fake-rignet", "command": [sys.executable if os.path.basename(sys.executable)
                                                               .startswith("python") else "/usr/bin/python3",
                                                               rigger_script, "{mesh}", "{output}"],
                            "timeoutSeconds": 60}]}, f)
second = support.load_human(models)
settings.rig_rigger = "fake-rignet"
settings.rig_config = config
check(bpy.ops.rigforge.auto_rig() == {"FINISHED"}, "Auto-Rig with the external rigger fake-rignet finished")
external = second.parent
check(sorted(b.name for b in external.data.bones) == ["chest", "head", "hips"], "the external rig's three bones")
dense = support.group_weights(second, [b.name for b in external.data.bones])
check(np.all(np.abs(dense.sum(axis=1) - 1) < 1e-4), "every vertex weighted by the external rigger")
external_report = json.loads(external.rigforge.rig_report)
check(external_report["rigger"] == "fake-rignet" and "fake_rignet: rigged" in external_report["toolStderr"],
      "the report names the external rigger and keeps its stderr")
expected = rigforge.rig(character, rigger="fake-rignet", config=config)
names = [b.name for b in external.data.bones]
module_dense = support.skin_dense(expected.character, len(expected.character.skeletons[0].joint_names))
columns = [names.index(n) for n in expected.character.skeletons[0].joint_names]
external_error = float(np.max(np.abs(module_dense - dense[:, columns])))
figure("rig.external_weights_vs_module_max", f"{external_error:.2e}")
check(external_error < 1e-6, f"the external rig's weights equal rig(rigger=…)'s (max {external_error:.1e})")
check(report["blender"]["stages"], f"the module's progress reached Blender: {report['blender']['stages']}")
settings.rig_rigger = "native"
settings.rig_config = ""

# Undo: background Blender has no undo stack (ed.undo's poll fails without a window), so check that each
# operator registers an undo step.
for name in ("auto_rig", "retarget", "match_chains", "weights", "chain_add", "chain_remove", "chain_clear"):
    options = getattr(bpy.types, "RIGFORGE_OT_" + name).bl_options
    check("UNDO" in options and "REGISTER" in options, f"rigforge.{name} has undo support")
support.done("addon_rig")
