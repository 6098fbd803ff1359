"""Blender.addon_errors: bad input is reported, never a traceback, and changes nothing.

Each operator is run on input it cannot use: Blender turns the add-on's ERROR report into a RuntimeError for a
Python caller ("Error: RigForge …"), the operator returns {'CANCELLED'}, and the scene is as before (no armature,
no action, the mesh's modifiers and groups untouched). Also: the add-on disables and enables cleanly, and a
missing module is reported."""

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import support  # noqa: E402
from support import bpy, check, np  # noqa: E402

zip_path, models, output = support.arguments()
addon, rigforge = support.install_addon(zip_path)
source_dir = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
bad_dir = os.path.join(source_dir, "tests", "data", "bad")
support.empty_scene()
scene = bpy.context.scene
settings = scene.rigforge


def refused(operator, expected, what):
    """Runs operator(); it must fail with a RigForge report containing `expected` (not a Python traceback)."""
    try:
        result = operator()
    except RuntimeError as error:
        message = str(error)
        if "Traceback" in message:
            raise AssertionError(f"{what}: a traceback instead of a report:\n{message}")
        check(message.startswith("Error: RigForge") and expected.lower() in message.lower(),
              f"{what}: reported '{message.strip()[:160]}'")
        return
    raise AssertionError(f"{what}: expected an error report, the operator returned {result}")


def scene_state():
    return (sorted(o.name for o in bpy.data.objects), sorted(a.name for a in bpy.data.actions),
            sorted(m.name for m in bpy.data.meshes), sorted(a.name for a in bpy.data.armatures))


# ---- Auto-Rig: a cube is no humanoid; an unknown external rigger.
bpy.ops.mesh.primitive_cube_add(size=2.0)
cube = bpy.context.active_object
cube.modifiers.new("Subdivision", "SUBSURF")
state = scene_state()
refused(bpy.ops.rigforge.auto_rig, "humanoid", "Auto-Rig of a cube")
check(scene_state() == state and len(cube.modifiers) == 1 and len(cube.data.vertices) == 8
      and not cube.vertex_groups, "the cube, its modifier and the scene are unchanged")
settings.rig_force = False
settings.rig_rigger = "rignet"
refused(bpy.ops.rigforge.auto_rig, "rignet", "Auto-Rig with an external rigger and no config")
settings.rig_config = os.path.join(bad_dir, "does-not-exist.json")
refused(bpy.ops.rigforge.auto_rig, "does-not-exist", "Auto-Rig with a missing config file")
failing = os.path.join(source_dir, "tests", "data", "riggers", "failing_rigger.py")
config = os.path.join(output, "riggers.json")
with open(config, "w") as f:
    f.write('{"rigforge": "config", "version": 1, "riggers": [{"name": "failing", "command": ["/usr/bin/python3", '
            f'"{failing}", "{{mesh}}", "{{output}}"], "timeoutSeconds": 30}}]}}')
settings.rig_config = config
settings.rig_rigger = "failing"
refused(bpy.ops.rigforge.auto_rig, "CUDA out of memory", "Auto-Rig with an external rigger that fails")
settings.rig_rigger = "native"
settings.rig_config = ""
check(scene_state() == state, "nothing was added")

# ---- Retarget and Match Chains onto an auto-rigged HUMAN.
body = support.load_human(models)
settings.rig_weights = "nearest"
check(bpy.ops.rigforge.auto_rig() == {"FINISHED"}, "Auto-Rig of HUMAN finished")
armature = body.parent
support.select_only(armature)
state = scene_state()
settings.source_type = "FILE"
settings.source_file = ""
refused(bpy.ops.rigforge.retarget, "choose a motion file", "Retarget without a source file")
settings.source_file = os.path.join(models, "BVH", "missing.bvh")
refused(bpy.ops.rigforge.retarget, "missing.bvh", "Retarget from a missing file")
refused(bpy.ops.rigforge.match_chains, "missing.bvh", "Match Chains with a missing file")
for name in ("bvh_truncated_in_hierarchy.bvh", "bvh_nan_channel_value.bvh", "bvh_all_bones_zero_length.bvh"):
    settings.source_file = os.path.join(bad_dir, name)
    refused(bpy.ops.rigforge.retarget, name, f"Retarget from the broken {name}")
settings.source_file = os.path.join(models, "BVH", "01_01.bvh")
settings.source_unit = "parsec"
refused(bpy.ops.rigforge.retarget, "parsec", "Retarget with an unknown source unit")
settings.source_unit = ""
settings.source_clip = "no such clip"
refused(bpy.ops.rigforge.retarget, "no such clip", "Retarget of a clip the file does not have")
settings.source_clip = ""
settings.source_pose = "sideways"
refused(bpy.ops.rigforge.retarget, "sideways", "Retarget with a bad source pose")
settings.source_pose = "auto"
settings.target_pose = "first"
refused(bpy.ops.rigforge.retarget, "has none", "Retarget with the target pose 'first' and no target action")
settings.target_pose = "auto"
settings.source_type = "ARMATURE"
settings.source_armature = None
refused(bpy.ops.rigforge.retarget, "source armature", "Retarget without a source armature")
still = bpy.data.objects.new("Still", bpy.data.armatures.new("Still"))
scene.collection.objects.link(still)
support.select_only(still)
bpy.ops.object.mode_set(mode="EDIT")
bone = still.data.edit_bones.new("Bone")
bone.tail = (0, 0, 1)
bpy.ops.object.mode_set(mode="OBJECT")
support.select_only(armature)
settings.source_armature = still
refused(bpy.ops.rigforge.retarget, "no action", "Retarget from an armature without an action")
state = scene_state()
# A chain map naming a bone the armature does not have.
settings.source_type = "FILE"
check(bpy.ops.rigforge.match_chains() == {"FINISHED"}, "Match Chains finished")
rows = armature.rigforge.chains
rows[0].target_effector = "NoSuchBone"
settings.use_chain_map = True
refused(bpy.ops.rigforge.retarget, "NoSuchBone", "Retarget with a chain map naming a missing bone")
rows[0].label = "wing.L"
refused(bpy.ops.rigforge.retarget, "wing.L", "Retarget with a chain map with an unknown label")
settings.use_chain_map = False
check(sorted(a.name for a in bpy.data.actions) == state[1], "no action was added")

# ---- Weights: an armature deforming no mesh.
support.select_only(still)
refused(bpy.ops.rigforge.weights, "deforms no mesh", "Recompute Weights on an armature without a mesh")
support.select_only(armature)
before = support.group_weights(body, [b.name for b in armature.data.bones])
for bone in armature.data.bones:
    bone.use_deform = False
refused(bpy.ops.rigforge.weights, "no deforming bone", "Recompute Weights with no deforming bone")
check(np.array_equal(before, support.group_weights(body, [b.name for b in armature.data.bones])),
      "the weights are unchanged")
for bone in armature.data.bones:
    bone.use_deform = True

# ---- The add-on disables and enables; without the module, the operators say so.
check(bpy.ops.preferences.addon_disable(module="rigforge_blender") == {"FINISHED"}, "the add-on disables")
check(not hasattr(bpy.types, "VIEW3D_PT_rigforge_rig") and not hasattr(bpy.types.Scene, "rigforge"),
      "its panels and settings are gone")
check(bpy.ops.preferences.addon_enable(module="rigforge_blender") == {"FINISHED"}, "the add-on enables again")
check(hasattr(bpy.types, "VIEW3D_PT_rigforge_rig") and len(armature.rigforge.chains) > 0,
      "the panels are back and the armature kept its chain map")
from rigforge_blender import module  # noqa: E402

found = module.rigforge
module.rigforge = lambda: None
module._error = "no module named rigforge (simulated)"
support.select_only(armature)
try:
    refused(bpy.ops.rigforge.weights, "could not be imported", "Recompute Weights without the module")
finally:
    module.rigforge = found
support.done("addon_errors")
