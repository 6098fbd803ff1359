"""Blender.addon_retarget_gltf: BCN_Epileptic (loaded by rigforge, saved as GLB, imported with Blender's glTF
importer: 54 bones whose frames are the importer's, three skinned meshes, its own action) as a retarget target
and as a source armature.

Checks: the CMU walk put on BCN's armature poses the bones as rigforge.retarget() does on the same Character;
the planted feet of BCN's deformed meshes stand on the floor; BCN's own action, read back from the scene, equals
the clip rigforge.load() reads from the .X file; that action retargeted onto the auto-rigged HUMAN gives an
action with a key per frame."""

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import support  # noqa: E402
from support import bpy, check, figure, np  # noqa: E402

zip_path, models, output = support.arguments()
addon, rigforge = support.install_addon(zip_path)
from rigforge_blender import convert, operators  # noqa: E402

support.empty_scene()
scene = bpy.context.scene
settings = scene.rigforge
scene.render.fps = 30

x_file = os.path.join(models, "X", "BCN_Epileptic.X")
original = rigforge.load(x_file)
glb = os.path.join(output, "BCN_Epileptic.glb")
rigforge.save(original, glb)
check(bpy.ops.import_scene.gltf(filepath=glb) == {"FINISHED"}, "Blender's glTF importer read BCN_Epileptic.glb")
bcn = [o for o in bpy.data.objects if o.type == "ARMATURE"][0]
meshes = [o for o in bpy.data.objects if o.type == "MESH"]
own_action = bcn.animation_data.action
check(own_action is not None, f"{bcn.name} plays its own action {own_action.name}")
rolls = [b for b in bcn.data.bones if abs(b.matrix_local.to_3x3().to_quaternion().angle) > 0.1]
check(len(rolls) > len(bcn.data.bones) // 2, f"{len(rolls)} of {len(bcn.data.bones)} bones have frames "
                                              f"turned from the armature's")

# BCN's own action read back from the scene equals rigforge.load()'s clip of the .X file.
reader = convert.ArmatureSkeleton(rigforge, bcn)
first, last = convert.action_frame_range(own_action)
frames = np.arange(first, last + 1, dtype=np.float64)
translations, rotations, scales = convert.read_action(reader, own_action, frames)
clip = rigforge.clip_from_poses(reader.skeleton, ((frames - first) / 30).astype(np.float32),
                                translations.astype(np.float32), rotations.astype(np.float32))
read = rigforge.make_character(skeleton=reader.skeleton, clips=[clip])
times = list((frames[::5] - first) / 30)
read_positions = rigforge.sample_positions(read, 0, times)
skeleton = original.skeletons[original.clips[0].skeleton]
file_positions = rigforge.sample_positions(original, 0, [original.clips[0].start_time + t for t in times])
common = [n for n in reader.names if n in list(skeleton.joint_names)]
check(len(common) == len(reader.names), f"every bone is a joint of the .X file ({len(common)})")
a = read_positions[:, [reader.names.index(n) for n in common]]
b = file_positions[:, [list(skeleton.joint_names).index(n) for n in common]]
height = float(np.ptp(b[0][:, 1]))
error = float(np.max(np.linalg.norm(a - b, axis=2)))
figure("retarget_gltf.action_vs_load_max_m", f"{error:.2e}")
check(error < 1e-3 * height, f"BCN's action read back equals rigforge.load()'s clip (max {error * 1000:.3f} mm "
                             f"over {len(times)} frames)")

# The CMU walk onto BCN.
bvh = os.path.join(models, "BVH", "01_01.bvh")
settings.source_type = "FILE"
settings.source_file = bvh
support.select_only(bcn)
check(bpy.ops.rigforge.retarget() == {"FINISHED"}, "Retarget of the walk onto BCN finished")
walk = bcn.animation_data.action
check(walk != own_action, f"BCN plays the new action {walk.name}")
armature_skeleton, scene_target = operators.target_character(rigforge, bpy.context, bcn)
character, names = support.scene_character(rigforge, bcn, sorted(meshes, key=lambda m: m.name))
check(armature_skeleton.names == names, "the add-on's joints are BCN's bones")
options = rigforge.RetargetOptions()
options.bake.fps = 30
result = rigforge.retarget(rigforge.load(bvh), scene_target.character, 0, options=options)
count = result.clip.max_key_count
curve = walk.fcurves.find(f'pose.bones["{names[0]}"].rotation_quaternion', index=0)
check(len(curve.keyframe_points) == count, f"{count} keys, as the module's clip")
sample_frames = list(range(1, count + 1, 31))
module_positions = rigforge.sample_positions(result.character, result.character.find_clip(result.clip.name),
                                             [result.clip.start_time + (f - 1) / 30 for f in sample_frames])
worst = 0.0
for k, frame in enumerate(sample_frames):
    scene.frame_set(frame)
    blender = support.bone_heads_world(bcn, names)
    worst = max(worst, float(np.max(np.linalg.norm(blender - support.rigforge_to_world(module_positions[k], bcn),
                                                   axis=1))))
figure("retarget_gltf.walk_vs_module_max_m", f"{worst:.2e}")
check(worst < 1e-5 * height, f"BCN's bones equal rigforge.retarget()'s joints (max {worst:.1e} m)")

# The same on the armature moved, turned and scaled ×2 (object transforms of FBX imports, say): the add-on
# works in the armature's space with its scale baked into the lengths.
bcn.location = (1.0, -2.0, 0.5)
bcn.rotation_euler = (0.0, 0.0, 0.7)
bcn.scale = (2.0, 2.0, 2.0)
bpy.context.view_layer.update()
check(bpy.ops.rigforge.retarget() == {"FINISHED"}, "Retarget onto the scaled BCN finished")
scaled_walk = bcn.animation_data.action
_, scaled_target = operators.target_character(rigforge, bpy.context, bcn)
scaled_positions = np.asarray(scaled_target.character.meshes[0].primitives[0].positions)
check(abs(float(np.ptp(scaled_positions[:, 1])) / float(np.ptp(np.asarray(
    scene_target.character.meshes[0].primitives[0].positions)[:, 1])) - 2.0) < 1e-4,
      "the module sees the scaled armature's meshes twice as tall")
scaled = rigforge.retarget(rigforge.load(bvh), scaled_target.character, 0, options=options)
scaled_module = rigforge.sample_positions(scaled.character, scaled.character.find_clip(scaled.clip.name),
                                          [scaled.clip.start_time + (f - 1) / 30 for f in sample_frames])
worst = 0.0
for k, frame in enumerate(sample_frames):
    scene.frame_set(frame)
    blender = support.bone_heads_world(bcn, names)
    worst = max(worst, float(np.max(np.linalg.norm(blender - support.rigforge_to_world(scaled_module[k], bcn),
                                                   axis=1))))
figure("retarget_gltf.scaled_walk_vs_module_max_m", f"{worst:.2e}")
check(worst < 2e-5 * height, f"the scaled armature's bones equal the module's joints (max {worst:.1e} m)")
bcn.location = (0.0, 0.0, 0.0)
bcn.rotation_euler = (0.0, 0.0, 0.0)
bcn.scale = (1.0, 1.0, 1.0)
bcn.animation_data.action = walk
bpy.context.view_layer.update()


def lowest():
    return min(float(np.min(support.evaluated_vertices(m)[:, 2])) for m in meshes)


bcn.animation_data.action = None
for bone in bcn.pose.bones:
    bone.matrix_basis = support.mathutils.Matrix.Identity(4)
floor = lowest()
bcn.animation_data.action = walk
record = result.record
planted = np.zeros(record.frames, bool)
for foot in record.feet:
    planted |= np.asarray(foot.contact, bool)
indices = np.flatnonzero(planted)
gaps = []
for index in indices[::max(len(indices) // 30, 1)]:
    scene.frame_set(int(round(1 + (record.times[index] - record.times[0]) * 30)))
    gaps.append(lowest() - floor)
gaps = np.array(gaps)
figure("retarget_gltf.planted_lowest_vertex_minus_floor_median_m", f"{np.median(gaps):.4f}")
figure("retarget_gltf.planted_lowest_vertex_minus_floor_max_abs_m", f"{np.max(np.abs(gaps)):.4f}")
figure("retarget_gltf.module_planted_foot_gap_max_m", f"{result.metrics.planted_foot_gap_max:.4f}")
check(abs(np.median(gaps)) < 0.01 * height and np.max(np.abs(gaps)) <= result.metrics.planted_foot_gap_max + 1e-3,
      f"BCN's planted feet on the floor: lowest vertex − floor median {100 * np.median(gaps):.2f} cm, max "
      f"|{100 * np.max(np.abs(gaps)):.2f}| cm (the module's planted-foot gap "
      f"{100 * result.metrics.planted_foot_gap_max:.2f} cm, {len(gaps)} frames)")

# BCN's own action as the source, onto the auto-rigged HUMAN.
body = support.load_human(models)
settings.rig_weights = "nearest"
check(bpy.ops.rigforge.auto_rig() == {"FINISHED"}, "Auto-Rig of HUMAN finished")
human = body.parent
settings.source_type = "ARMATURE"
settings.source_armature = bcn
settings.source_action = own_action
support.select_only(human)
check(bpy.ops.rigforge.retarget() == {"FINISHED"}, "Retarget of BCN's action onto HUMAN finished")
moved = human.animation_data.action
keys = len(moved.fcurves.find('pose.bones["Hips"].rotation_quaternion', index=0).keyframe_points)
check(keys == len(frames), f"{keys} keys, one per frame of BCN's action ({len(frames)})")
chains = {row.label for row in human.rigforge.chains}
check({"arm.L", "arm.R", "leg.L", "leg.R"} <= chains, f"the chain map: {sorted(chains)}")
support.done("addon_retarget_gltf")
