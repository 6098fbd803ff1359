"""Blender.addon_retarget: Retarget the CMU walk (BVH/01_01.bvh) onto the auto-rigged HUMAN.blend, from the file
and from the action of an armature Blender's BVH importer made.

Checks: a new action on the armature with one linear key per frame on every bone's rotation and on the root's
location; the chain map in the panel (and that editing it changes the result); the bones Blender poses equal
rigforge.retarget()'s joints for the same input; the planted feet of the deformed mesh stand on the floor; the
importer's action read back equals rigforge.load()'s clip; retargeting that action gives the same motion."""

import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import support  # noqa: E402
from support import bpy, check, figure, np  # noqa: E402

zip_path, models, output = support.arguments()
addon, rigforge = support.install_addon(zip_path)
from rigforge_blender import convert  # noqa: E402

support.empty_scene()
body = support.load_human(models)
scene = bpy.context.scene
settings = scene.rigforge
settings.rig_weights = "nearest"
check(bpy.ops.rigforge.auto_rig() == {"FINISHED"}, "Auto-Rig finished")
armature = body.parent
height = float(np.ptp(support.evaluated_vertices(body)[:, 2]))
floor = float(np.min(support.evaluated_vertices(body)[:, 2]))
figure("retarget.target_height_units", f"{height:.3f}")

# ---- From the file.
bvh = os.path.join(models, "BVH", "01_01.bvh")
scene.render.fps = 24
scene.render.fps_base = 1.0
settings.source_type = "FILE"
settings.source_file = bvh
support.select_only(armature)
check(bpy.ops.rigforge.retarget() == {"FINISHED"}, "Retarget from the BVH file finished")
action = armature.animation_data.action
check(action is not None, f"the armature plays the new action '{action.name}'")
source = rigforge.load(bvh)
clip = source.clips[0]
# The module's bake: a key every 1/24 s from the start, and one at the end (here at frame 551.2).
frames = 1 + int(np.ceil(clip.duration * 24 - 1e-4))
check((scene.frame_start, scene.frame_end) == (1, frames),
      f"the scene's frame range is {scene.frame_start}–{scene.frame_end}, expected 1–{frames}")
names = [b.name for b in armature.data.bones]
for name in names:
    curves = [action.fcurves.find(f'pose.bones["{name}"].rotation_quaternion', index=i) for i in range(4)]
    if any(c is None for c in curves):
        raise AssertionError(f"bone {name} has no rotation curves")
    if any(len(c.keyframe_points) != frames for c in curves):
        raise AssertionError(f"bone {name}: {len(curves[0].keyframe_points)} keys, expected {frames}")
    if any(k.interpolation != "LINEAR" for c in curves for k in c.keyframe_points):
        raise AssertionError(f"bone {name} has keys that are not linear")
check(True, f"every bone has {frames} linear rotation keys")
root = [b.name for b in armature.data.bones if b.parent is None][0]
check(action.fcurves.find(f'pose.bones["{root}"].location', index=0) is not None, "the root's location is keyed")
report = json.loads(armature.rigforge.retarget_report)
check(report["frames"] == frames and report["metrics"]["frames"] == frames, "the panel's report has the run")
check(len(report["stages"]) >= 2, f"the module's progress reached Blender's: {report['stages']}")
chains = {row.label: row for row in armature.rigforge.chains}
check({"arm.L", "arm.R", "leg.L", "leg.R", "spine"} <= set(chains),
      f"the chain map shows {len(chains)} pairs: {sorted(chains)}")
source_names = list(rigforge.load(bvh).skeletons[0].joint_names)
check(chains["leg.L"].target_effector in names and chains["leg.L"].source_effector in source_names
      and chains["leg.L"].source_effector.startswith("Left") and chains["leg.L"].target_effector.startswith("Left"),
      f"leg.L: {chains['leg.L'].source_root}→{chains['leg.L'].source_effector} drives "
      f"{chains['leg.L'].target_root}→{chains['leg.L'].target_effector}")

# The module on the same input. The add-on's Character of the armature (its conversion) equals the one built
# here from Blender's data with mathutils, to float rounding.
from rigforge_blender import operators  # noqa: E402

target, joint_names = support.scene_character(rigforge, armature, [body])
armature_skeleton, scene_target = operators.target_character(rigforge, bpy.context, armature)
check(armature_skeleton.names == joint_names, "the add-on orders the joints as the bones, parents first")
rest_error = max(float(np.max(np.abs(armature_skeleton.skeleton.rest_translations -
                                     target.skeletons[0].rest_translations))),
                 float(np.max(np.abs(armature_skeleton.skeleton.rest_rotations -
                                     target.skeletons[0].rest_rotations))))
ours, theirs = scene_target.character.meshes[0].primitives[0], target.meshes[0].primitives[0]
position_error = float(np.max(np.abs(np.asarray(ours.positions) - np.asarray(theirs.positions))))
skin_error = float(np.max(np.abs(support.skin_dense(scene_target.character, len(joint_names)) -
                                 support.skin_dense(target, len(joint_names)))))
figure("retarget.target_character_rest_max", f"{rest_error:.2e}")
figure("retarget.target_character_weights_max", f"{skin_error:.2e}")
check(rest_error < 1e-5 and position_error < 1e-5 * height and skin_error < 1e-5,
      f"the add-on's target Character equals Blender's data (rest {rest_error:.1e}, positions "
      f"{position_error:.1e}, weights {skin_error:.1e})")
options = rigforge.RetargetOptions()
options.bake.fps = 24
sample_frames = list(range(1, frames + 1, 23)) + [frames]
worst = {}
results = {}
for name, character in (("addon_input", scene_target.character), ("mathutils_input", target)):
    result = results[name] = rigforge.retarget(source, character, 0, options=options)
    check(result.clip.max_key_count == frames, f"the module's clip has {frames} keys too")
    times = [result.clip.start_time + (f - 1) / 24 for f in sample_frames]
    module_positions = rigforge.sample_positions(result.character, result.character.find_clip(result.clip.name),
                                                 times)
    worst[name] = 0.0
    for k, frame in enumerate(sample_frames):
        scene.frame_set(frame)
        blender = support.bone_heads_world(armature, joint_names)
        error = np.linalg.norm(blender - support.rigforge_to_world(module_positions[k], armature), axis=1)
        worst[name] = max(worst[name], float(np.max(error)))
    figure(f"retarget.file_vs_module_{name}_max_units", f"{worst[name]:.3e}")
check(worst["addon_input"] < 1e-5 * height,
      f"Blender's bones equal rigforge.retarget()'s joints on the add-on's Character (max {worst['addon_input']:.2e} "
      f"units over {len(sample_frames)} frames)")
# Not asserted: the module's retarget is sensitive to float rounding of its input (the rest rotations differ by
# ~5e-7 and tied influences come in another order); the figure above measures it.

# Planted feet on the floor: the lowest vertex of the deformed mesh at frames where the module holds a foot.
result = results["addon_input"]
record = result.record
planted = np.zeros(record.frames, bool)
for foot in record.feet:
    planted |= np.asarray(foot.contact, bool)
planted_frames = np.flatnonzero(planted)
check(len(planted_frames) > 0.5 * record.frames, f"{len(planted_frames)} of {record.frames} frames have a foot planted")
gaps = []
for index in planted_frames[::max(len(planted_frames) // 40, 1)]:
    scene.frame_set(int(round(1 + (record.times[index] - record.times[0]) * 24)))
    gaps.append(float(np.min(support.evaluated_vertices(body)[:, 2])) - floor)
gaps = np.array(gaps)
figure("retarget.planted_lowest_vertex_minus_floor_median_units", f"{np.median(gaps):.4f}")
figure("retarget.planted_lowest_vertex_minus_floor_max_abs_units", f"{np.max(np.abs(gaps)):.4f}")
figure("retarget.planted_lowest_vertex_minus_floor_median_percent_height", f"{100 * np.median(gaps) / height:.3f}")
module_gap = result.metrics.planted_foot_gap_max
figure("retarget.module_planted_foot_gap_max_units", f"{module_gap:.4f}")
check(abs(np.median(gaps)) < 0.005 * height,
      f"planted feet stand on the floor: lowest vertex − floor median {np.median(gaps):.4f} units "
      f"({100 * np.median(gaps) / height:.3f} % of the height {height:.2f}, {len(gaps)} planted frames)")
check(np.max(np.abs(gaps)) <= module_gap + 1e-3 * height,
      f"and at most the module's planted-foot gap: max |{np.max(np.abs(gaps)):.4f}| ≤ {module_gap:.4f} units")

# Editing the chain map: drop the left arm's pair, retarget again with the map, the left arm keeps its rest pose.
check(bpy.ops.rigforge.match_chains() == {"FINISHED"}, "Match Chains finished")
rows = armature.rigforge.chains
labels = [row.label for row in rows]
armature.rigforge.chain_index = labels.index("arm.L")
check(bpy.ops.rigforge.chain_remove() == {"FINISHED"}, "the arm.L pair is removed from the chain map")
settings.use_chain_map = True
check(bpy.ops.rigforge.retarget() == {"FINISHED"}, "Retarget with the edited chain map finished")
edited = armature.animation_data.action
check(edited != action, f"a second action '{edited.name}'")
forearm = chains_target = [row for row in armature.rigforge.chains if row.label == "arm.R"][0].target_effector
left_hand = forearm.replace("Right", "Left")
scene.frame_set(200)
pose = armature.pose.bones[left_hand].matrix
rest = armature.data.bones[left_hand].matrix_local
parent = armature.pose.bones[left_hand].parent
relative = (parent.matrix.inverted() @ pose) if parent else pose
rest_relative = (armature.data.bones[left_hand].parent.matrix_local.inverted() @ rest) if parent else rest
angle = relative.to_quaternion().rotation_difference(rest_relative.to_quaternion()).angle
check(angle < 1e-3, f"without its pair, {left_hand} keeps its rest rotation ({angle:.2e} rad)")
check("arm.L" not in [row.label for row in armature.rigforge.chains], "the panel shows the map the run used")
settings.use_chain_map = False
armature.animation_data.action = action

# The target pose from the armature's own action (the CLI's --target-pose 40: its frame 40).
settings.target_pose = "40"
check(bpy.ops.rigforge.retarget() == {"FINISHED"}, "Retarget with the target pose at frame 40 of its action")
reference = json.loads(armature.rigforge.retarget_report)["targetReference"]
check("40" in reference, f"the target's reference pose: {reference}")
settings.target_pose = "auto"
armature.animation_data.action = action

# ---- From an armature in the scene: Blender's BVH importer, keys at the file's 120 fps.
scene.render.fps = 120
check(support.import_bvh(bvh, update_scene_fps=False, use_fps_scale=False, frame_start=1) == {"FINISHED"},
      "Blender's BVH importer read 01_01.bvh")
imported = [o for o in bpy.data.objects if o.type == "ARMATURE" and o != armature][0]
imported_action = imported.animation_data.action
check(imported_action is not None, f"the BVH importer made armature {imported.name} with action {imported_action.name}")
modes = {imported.pose.bones[n].rotation_mode for n in imported.pose.bones.keys()}
figure("retarget.importer_rotation_modes", ",".join(sorted(modes)))

# The action read back (the add-on's conversion) equals the file loaded by the module, joint by joint.
reader = convert.ArmatureSkeleton(rigforge, imported)
first, last = convert.action_frame_range(imported_action)
keyed = np.arange(first, last + 1, dtype=np.float64)
translations, rotations, scales = convert.read_action(reader, imported_action, keyed)
read_clip = rigforge.clip_from_poses(reader.skeleton, ((keyed - first) / 120).astype(np.float32),
                                     translations.astype(np.float32), rotations.astype(np.float32))
read_character = rigforge.make_character(skeleton=reader.skeleton, clips=[read_clip])
check_times = [t / 120 for t in range(0, int(last - first), 97)]
read_positions = rigforge.sample_positions(read_character, 0, check_times)
file_positions = rigforge.sample_positions(source, 0, check_times)
file_names = list(source.skeletons[0].joint_names)
common = [n for n in reader.names if n in file_names]
check(len(common) >= 25, f"{len(common)} joints in both")
a = read_positions[:, [reader.names.index(n) for n in common]] * source.source.metres_per_unit
b = file_positions[:, [file_names.index(n) for n in common]]
read_error = float(np.max(np.linalg.norm(a - b, axis=2)))
figure("retarget.importer_action_vs_load_max_m", f"{read_error:.3e}")
check(read_error < 1e-3,
      f"the importer's action read back equals rigforge.load()'s clip (max {read_error * 1000:.3f} mm)")

# Retargeting that action: the same walk as from the file (keys at 120 fps, compared at the 24 fps frames).
settings.source_type = "ARMATURE"
settings.source_armature = imported
settings.source_action = None
settings.fps = 24
support.select_only(armature)
check(bpy.ops.rigforge.retarget() == {"FINISHED"}, "Retarget from the scene armature finished")
from_scene = armature.animation_data.action
check(from_scene not in (action, edited), f"a new action '{from_scene.name}'")
curve = from_scene.fcurves.find(f'pose.bones["{root}"].rotation_quaternion', index=0)
check(len(curve.keyframe_points) == frames, f"{len(curve.keyframe_points)} keys at 24 keys per second")
keys = np.empty(frames * 2, np.float32)
curve.keyframe_points.foreach_get("co", keys)
check(np.allclose(keys[0:-2:2], 1 + 5 * np.arange(frames - 1)) and abs(keys[-2] - last) < 1e-2,
      f"keyed every 5 frames of the 120 fps scene, the last at the clip's end (frame {keys[-2]:.2f})")


def difference(scene_action, file_action):
    """Largest bone-head distance between two actions at the file action's sampled frames: time (frame − 1) / 24
    is frame `frame` of the file's action (keyed at 24 fps) and 1 + 5 (frame − 1) of the scene's (120 fps)."""
    worst = 0.0
    for frame in sample_frames:
        armature.animation_data.action = scene_action
        scene.frame_set(1 + 5 * (frame - 1))
        now = support.bone_heads_world(armature, joint_names)
        armature.animation_data.action = file_action
        scene.frame_set(frame)
        worst = max(worst, float(np.max(np.linalg.norm(now - support.bone_heads_world(armature, joint_names), axis=1))))
    return worst


# The two sources are not the same skeleton: Blender's importer drops the BVH's End Sites and lengthens its
# zero-length bones (Spine1, the hands), which changes the rest directions the retarget aligns, the chain ends
# and the foot pinning. So this is a loose check (a wrong time base, axis or unit would move the walk by a
# stride); the source motion itself was compared joint by joint above.
worst = difference(from_scene, action)
figure("retarget.scene_source_vs_file_source_max_percent_height", f"{100 * worst / height:.3f}")
check(worst < 0.06 * height, f"from the scene armature as from the file (max {worst:.4f} units, "
                             f"{100 * worst / height:.2f} % of the height)")
settings.contacts = False
check(bpy.ops.rigforge.retarget() == {"FINISHED"}, "Retarget from the scene armature without contacts finished")
scene_unpinned = armature.animation_data.action
settings.source_type = "FILE"
scene.render.fps = 24
check(bpy.ops.rigforge.retarget() == {"FINISHED"}, "Retarget from the file without contacts finished")
file_unpinned = armature.animation_data.action
scene.render.fps = 120
worst = difference(scene_unpinned, file_unpinned)
figure("retarget.scene_source_vs_file_source_no_contacts_max_percent_height", f"{100 * worst / height:.3f}")
check(worst < 0.06 * height, f"without contacts too (max {100 * worst / height:.2f} % of the height)")
support.done("addon_retarget")
