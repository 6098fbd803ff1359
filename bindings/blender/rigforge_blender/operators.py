"""The operators: Auto-Rig, Retarget, Match Chains (and editing the chain map), Weights.

Each reads its options from scene.rigforge (the panel), calls the module in-process and reports through
Blender: rigforge.Error and bad Blender data become an ERROR report and {'CANCELLED'} (nothing is changed),
rigforge.Warning becomes a WARNING report, progress goes to the status bar (window_manager.progress_*)."""

import json
import warnings

import bpy
import mathutils
import numpy as np

from . import convert, module

MAX_WARNING_REPORTS = 8


class UserError(Exception):
    """Input the operator cannot work on, reported to the user."""


# ---------------------------------------------------------------------------------------------------------
# Running a module call from an operator.


class Progress:
    """The module's progress callback (fraction, stage) → Blender's progress indicator and status text.
    span(a, b) gives a callback that maps one call's [0, 1] onto [a, b] of the whole operator."""

    def __init__(self, context, title):
        self.window_manager = context.window_manager
        self.workspace = getattr(context, "workspace", None)
        self.title = title
        self.stages = []

    def __enter__(self):
        self.window_manager.progress_begin(0, 1000)
        return self

    def __exit__(self, *exc):
        self.window_manager.progress_end()
        self._status(None)
        return False

    def _status(self, text):
        try:
            if self.workspace is not None:
                self.workspace.status_text_set(text)
        except (AttributeError, RuntimeError, TypeError):
            pass

    def update(self, fraction, stage=""):
        fraction = min(max(float(fraction), 0.0), 1.0)
        self.window_manager.progress_update(int(round(fraction * 1000)))
        if stage and (not self.stages or self.stages[-1] != stage):
            self.stages.append(stage)
        self._status(f"RigForge {self.title}: {stage} ({fraction:.0%})" if stage else None)
        return True

    def span(self, start, end):
        def callback(fraction, stage):
            return self.update(start + (end - start) * fraction, stage)
        return callback


def run(operator, context, title, body):
    """Runs body(rigforge, progress) → a summary sentence, turning errors and warnings into reports."""
    rigforge = module.rigforge()
    if rigforge is None:
        operator.report({"ERROR"}, "RigForge: the Python module rigforge could not be imported: " +
                        module.error())
        return {"CANCELLED"}
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", rigforge.Warning)
        try:
            with Progress(context, title) as progress:
                summary = body(rigforge, progress)
        except rigforge.Error as error:
            text = str(error)
            if "--force" in text:
                text += " (tick Force in the Auto-Rig panel)"
            operator.report({"ERROR"}, f"RigForge {title}: {text}")
            return {"CANCELLED"}
        except (UserError, convert.ConversionError) as error:
            operator.report({"ERROR"}, f"RigForge {title}: {error}")
            return {"CANCELLED"}
    seen = []
    for warning in caught:
        text = str(warning.message)
        if text not in seen:
            seen.append(text)
    for text in seen[:MAX_WARNING_REPORTS]:
        operator.report({"WARNING"}, f"RigForge: {text}")
    if len(seen) > MAX_WARNING_REPORTS:
        operator.report({"WARNING"}, f"RigForge: {len(seen) - MAX_WARNING_REPORTS} more warnings")
    operator.report({"INFO"}, f"RigForge {title}: {summary}")
    return {"FINISHED"}


def f32(array):
    return np.ascontiguousarray(array, dtype=np.float32)


# ---------------------------------------------------------------------------------------------------------
# Characters from scene data.


def armature_meshes(context, armature_object):
    """The meshes an operator works on: the selected ones deformed by the armature, or all of them."""
    meshes = convert.deformed_meshes(context.view_layer.objects, armature_object)
    selected = [m for m in meshes if m.select_get()]
    return selected or meshes


class SceneCharacter:
    """A RigForge Character made of an armature (its ArmatureSkeleton) and the meshes it deforms, skinned by
    their vertex groups, in the armature's object space; vertex ranges remember which mesh is which."""

    def __init__(self, rigforge, armature_skeleton, meshes, influences=8, clips=(), need_mesh=False):
        self.skeleton = armature_skeleton
        self.meshes = list(meshes)
        self.ranges = []
        self.unweighted = 0
        space = convert.numpy_matrix(armature_skeleton.object.matrix_world)
        positions, triangles, normals, joints, weights = [], [], [], [], []
        offset = 0
        for mesh_object in self.meshes:
            data = convert.MeshData(mesh_object, space, armature_skeleton.scale)
            j, w, unweighted = data.read_weights(armature_skeleton.index, influences)
            positions.append(data.positions)
            triangles.append(data.triangles + offset)
            normals.append(data.normals)
            joints.append(j)
            weights.append(w)
            self.ranges.append((offset, offset + data.vertex_count))
            self.unweighted += unweighted
            offset += data.vertex_count
        if need_mesh and not self.meshes:
            raise UserError(f"armature '{armature_skeleton.object.name}' deforms no mesh (add an Armature "
                            f"modifier to one, or parent one to it with Armature Deform)")
        arguments = dict(skeleton=armature_skeleton.skeleton, clips=list(clips),
                         name=armature_skeleton.object.name)
        if self.meshes:
            self.positions = np.concatenate(positions)
            self.triangles = np.concatenate(triangles)
            arguments.update(positions=f32(self.positions), triangles=self.triangles,
                             normals=f32(np.concatenate(normals)), joints=np.concatenate(joints),
                             weights=np.concatenate(weights))
        self.character = rigforge.make_character(**arguments)


def source_character(rigforge, context, settings, target_object):
    """(Character, clip, first frame, description) of the retarget source chosen in the panel."""
    if settings.source_type == "FILE":
        path = bpy.path.abspath(settings.source_file)
        if not settings.source_file:
            raise UserError("choose a motion file (BVH, glTF, FBX, …) as the source")
        unit = settings.source_unit.strip() or None
        if unit is not None:
            try:
                unit = float(unit)
            except ValueError:
                pass
        up = None if settings.source_up == "AUTO" else settings.source_up
        character = rigforge.load(path, unit=unit, up=up)
        clip = settings.source_clip.strip()
        if clip == "":
            clip = 0
        elif clip.isdigit():
            clip = int(clip)
        return character, clip, context.scene.frame_start, bpy.path.basename(path)
    source = settings.source_armature
    if source is None or source.type != "ARMATURE":
        raise UserError("choose the source armature")
    if source == target_object:
        raise UserError("the source armature is the selected armature itself")
    action = settings.source_action or (source.animation_data.action if source.animation_data else None)
    if action is None:
        raise UserError(f"armature '{source.name}' has no action to retarget")
    armature = convert.ArmatureSkeleton(rigforge, source)
    clip, first = action_clip(rigforge, context, armature, action)
    character = rigforge.make_character(skeleton=armature.skeleton, clips=[clip], name=source.name)
    return character, 0, first, f"{source.name} ({action.name})"


def scene_fps(scene):
    return scene.render.fps / scene.render.fps_base


# ---------------------------------------------------------------------------------------------------------
# Chain maps: panel rows ⇄ rigforge.ChainMap.


def chain_map_from_rows(rigforge, object_settings, source_name, target_name):
    if not hasattr(rigforge, "ChainMap"):
        raise UserError("this rigforge module has no ChainMap (rebuild it)")
    pairs = []
    for row in object_settings.chains:
        pairs.append(rigforge.ChainPair(row.label, row.source_root, row.source_effector, row.target_root,
                                        row.target_effector, score=min(max(row.score, 0.0), 1.0)))
    return rigforge.ChainMap(source=source_name, target=target_name, pairs=pairs)


def rows_from_chain_map(object_settings, chain_map, source_description, source_joint_names):
    object_settings.chains.clear()
    for pair in chain_map.pairs:
        row = object_settings.chains.add()
        row.label = pair.label
        row.source_root = pair.source_root
        row.source_effector = pair.source_effector
        row.target_root = pair.target_root
        row.target_effector = pair.target_effector
        row.score = min(max(pair.score, 0.0), 1.0)
    object_settings.chain_index = min(object_settings.chain_index, max(len(object_settings.chains) - 1, 0))
    object_settings.chain_source = source_description
    object_settings.source_joints.clear()
    for name in source_joint_names:
        object_settings.source_joints.add().name = name


def main_joint_names(rigforge, character):
    if not character.skeletons:
        return []
    index = rigforge.main_skeleton_index(character) if hasattr(rigforge, "main_skeleton_index") else 0
    return list(character.skeletons[max(index, 0)].joint_names)


# ---------------------------------------------------------------------------------------------------------
# Armatures from a RigForge skeleton.


def bone_tails(heads, parents, frames):
    """Tails of bones whose heads (J, 3) are joints: the child most in line with the bone's direction (the
    parent-to-joint direction, up for roots), or, for leaves, along that direction by half the parent bone.
    frames (J, 3, 3): each joint's axes in armature space, used when a leaf's direction is undefined."""
    count = len(heads)
    children = [[] for _ in range(count)]
    for j, parent in enumerate(parents):
        if parent >= 0:
            children[parent].append(j)
    height = float(np.ptp(heads[:, 2])) if count > 1 else 1.0
    height = height if height > 1e-9 else max(float(np.ptp(heads)), 1.0)
    tiny = 1e-4 * height
    tails = np.empty_like(heads)
    lengths = np.zeros(count)
    for j in range(count):
        parent = parents[j]
        incoming = heads[j] - heads[parent] if parent >= 0 else np.array([0.0, 0.0, 1.0])
        if np.linalg.norm(incoming) <= tiny:
            incoming = frames[j][:, 1]
        incoming = incoming / np.linalg.norm(incoming)
        best, best_dot = None, -2.0
        for child in children[j]:
            offset = heads[child] - heads[j]
            if np.linalg.norm(offset) <= tiny:
                continue
            dot = float(np.dot(offset / np.linalg.norm(offset), incoming))
            if dot > best_dot:
                best, best_dot = child, dot
        if best is not None:
            tails[j] = heads[best]
        else:
            length = 0.5 * lengths[parent] if parent >= 0 else 0.0
            length = max(length, 0.03 * height)
            tails[j] = heads[j] + incoming * length
        lengths[j] = np.linalg.norm(tails[j] - heads[j])
    return tails


def rig_to_input(placement):
    """The 4 × 4 matrix taking rig() output positions back to its input's (rig() works and answers in metres,
    placed as RigPlacement says, whatever the input's unit)."""
    to_output = (np.asarray(placement.canonical_to_output.matrix(), np.float64) @
                 np.asarray(placement.to_canonical.matrix(), np.float64))
    return np.linalg.inv(to_output)


def create_armature(context, rigforge, name, skeleton, to_input, matrix_world, collection):
    """A new armature object whose bones are the skeleton's joints (moved by to_input into the armature's space,
    RigForge's axes): head at the joint, tail at a child (see bone_tails), roll turning the bone's Z axis
    toward the joint's forward axis."""
    model = to_input @ np.asarray(rigforge.model_matrices(skeleton, skeleton.rest_pose), np.float64)
    axes = model[:, :3, :3] / np.linalg.norm(model[:, :3, :3], axis=1, keepdims=True)
    heads = model[:, :3, 3] @ convert.TO_BLENDER.T
    frames = np.einsum("ij,njk->nik", convert.TO_BLENDER, axes)
    parents = [int(p) for p in skeleton.parents]
    tails = bone_tails(heads, parents, frames)
    data = bpy.data.armatures.new(name)
    armature_object = bpy.data.objects.new(name, data)
    collection.objects.link(armature_object)
    armature_object.matrix_world = mathutils.Matrix(matrix_world.tolist())
    data.display_type = "STICK"
    armature_object.show_in_front = True
    for obj in context.view_layer.objects:
        obj.select_set(False)
    context.view_layer.objects.active = armature_object
    armature_object.select_set(True)
    bpy.ops.object.mode_set(mode="EDIT")
    try:
        bones = []
        for j, joint_name in enumerate(skeleton.joint_names):
            bone = data.edit_bones.new(joint_name)
            bone.head = heads[j].tolist()
            bone.tail = tails[j].tolist()
            direction = tails[j] - heads[j]
            direction /= np.linalg.norm(direction)
            forward = frames[j][:, 2]  # the joint's +Z (RigForge's facing) in Blender
            if abs(float(np.dot(direction, forward))) > 0.9:
                forward = frames[j][:, 1]
            bone.align_roll(forward.tolist())
            bones.append(bone)
        for j, parent in enumerate(parents):
            if parent >= 0:
                bones[j].parent = bones[parent]
                bones[j].use_connect = False
        names = [bone.name for bone in bones]
    finally:
        bpy.ops.object.mode_set(mode="OBJECT")
    return armature_object, names


def ensure_armature_modifier(mesh_object, armature_object):
    for modifier in mesh_object.modifiers:
        if modifier.type == "ARMATURE" and modifier.object == armature_object:
            return modifier
    modifier = mesh_object.modifiers.new(name="RigForge Armature", type="ARMATURE")
    modifier.object = armature_object
    modifier.use_vertex_groups = True
    modifier.use_deform_preserve_volume = False
    # First in the stack: the armature deforms the vertices the groups are on.
    if mesh_object.modifiers[0] != modifier:
        with bpy.context.temp_override(object=mesh_object, active_object=mesh_object):
            bpy.ops.object.modifier_move_to_index(modifier=modifier.name, index=0)
    return modifier


def evaluated_mesh(context, mesh_object):
    """A new mesh datablock of what the object's modifiers (other than Armature ones, which are switched off
    meanwhile) make of its mesh."""
    switched = [m for m in mesh_object.modifiers if m.type == "ARMATURE" and m.show_viewport]
    for modifier in switched:
        modifier.show_viewport = False
    try:
        depsgraph = context.evaluated_depsgraph_get()
        depsgraph.update()
        evaluated = mesh_object.evaluated_get(depsgraph)
        return bpy.data.meshes.new_from_object(evaluated, preserve_all_data_layers=True, depsgraph=depsgraph)
    finally:
        for modifier in switched:
            modifier.show_viewport = True


def check_bone_names(names):
    seen = set()
    for name in names:
        if len(name.encode("utf-8")) > 63:
            raise UserError(f"joint name '{name}' is longer than Blender's 63 bytes")
        if name in seen:
            raise UserError(f"joint name '{name}' appears twice")
        seen.add(name)


# ---------------------------------------------------------------------------------------------------------
# Auto-rig.


def auto_rig(context, rigforge, progress):
    settings = context.scene.rigforge
    mesh_object = context.active_object
    notes = []
    # Nothing in the scene changes until the rig is computed: a failure leaves the mesh as it was.
    generative = [m.name for m in mesh_object.modifiers if m.type != "ARMATURE"]
    applied = evaluated_mesh(context, mesh_object) if generative and settings.rig_apply_modifiers else None
    try:
        # The new armature stands where the mesh stands (its location and rotation, not its scale): the
        # mesh's vertices, scale included, are rigged in the armature's space.
        placement = convert.without_scale(mesh_object.matrix_world)
        data = convert.MeshData(mesh_object, placement, mesh=applied)
        character = rigforge.make_character(positions=f32(data.positions), triangles=data.triangles,
                                            normals=f32(data.normals), name=mesh_object.name)
        config = bpy.path.abspath(settings.rig_config) if settings.rig_config else None
        rigged = rigforge.rig(character, profile=settings.rig_profile, weights=settings.rig_weights,
                              influences=int(settings.rig_influences), up=convert.UP_NAMES[settings.rig_up],
                              force=settings.rig_force, rigger=settings.rig_rigger.strip() or "native",
                              config=config, progress=progress.span(0.0, 0.9))
        out = rigged.character
        if not out.skeletons or not out.skins or not out.meshes:
            raise UserError("the rigger returned no skeleton or no skin")
        skeleton = out.skeletons[0]
        instance = out.instances[0]
        primitive = out.meshes[instance.mesh].primitives[0]
        if primitive.vertex_count != data.vertex_count:
            raise UserError(f"the rig has {primitive.vertex_count} vertices, the mesh {data.vertex_count}")
        check_bone_names(skeleton.joint_names)
        to_input = rig_to_input(rigged.placement)
        back = np.asarray(primitive.positions, np.float64) @ to_input[:3, :3].T + to_input[:3, 3]
        extent = float(np.max(np.ptp(data.positions, axis=0)))
        if float(np.max(np.abs(back - data.positions))) > 1e-4 * extent:
            raise UserError("the rig's vertices do not correspond to the mesh's (the rigger reordered them)")
    except BaseException:
        if applied is not None:
            bpy.data.meshes.remove(applied)
        raise
    skin = out.skins[instance.skin]
    joints = np.asarray(skin.joints)[np.asarray(primitive.joints)]
    weights = np.asarray(primitive.weights)
    if applied is not None:
        old = mesh_object.data
        mesh_object.data = applied
        applied.name = old.name
        if old.users == 0:
            bpy.data.meshes.remove(old)
        mesh_object.modifiers.clear()
        notes.append("applied the modifiers " + ", ".join(generative))
    for modifier in list(mesh_object.modifiers):
        if modifier.type == "ARMATURE":
            mesh_object.modifiers.remove(modifier)
    collection = mesh_object.users_collection[0] if mesh_object.users_collection else context.collection
    progress.update(0.92, "armature")
    armature_object, bone_names = create_armature(context, rigforge, mesh_object.name + "_rig", skeleton,
                                                  to_input, placement, collection)
    progress.update(0.95, "vertex groups")
    convert.write_weights(mesh_object, bone_names, joints, weights)
    ensure_armature_modifier(mesh_object, armature_object)
    world = mesh_object.matrix_world.copy()
    mesh_object.parent = armature_object
    mesh_object.parent_type = "OBJECT"
    mesh_object.matrix_parent_inverse = armature_object.matrix_world.inverted()
    mesh_object.matrix_world = world
    report = rigged.to_dict()
    report["blender"] = {"mesh": mesh_object.name, "vertices": data.vertex_count,
                         "weightedVertices": int(np.count_nonzero(weights.sum(axis=1) > 0)), "notes": notes,
                         "stages": progress.stages}
    armature_object.rigforge.rig_report = json.dumps(report)
    armature_object.rigforge.chains.clear()
    armature_object.select_set(True)
    mesh_object.select_set(True)
    context.view_layer.objects.active = armature_object
    humanoid = rigged.humanoid
    score = f", humanoid {humanoid.score:.2f}" if humanoid is not None else ""
    return (f"{mesh_object.name} rigged by {rigged.rigger}: {len(bone_names)} bones, {data.vertex_count} "
            f"vertices weighted{score} ({rigged.seconds:.1f} s)")


class RIGFORGE_OT_auto_rig(bpy.types.Operator):
    """Rig the selected mesh with RigForge: a new armature, vertex groups and an Armature modifier"""

    bl_idname = "rigforge.auto_rig"
    bl_label = "Auto-Rig"
    bl_options = {"REGISTER", "UNDO"}

    @classmethod
    def poll(cls, context):
        obj = context.active_object
        return context.mode == "OBJECT" and obj is not None and obj.type == "MESH"

    def execute(self, context):
        return run(self, context, "auto-rig", lambda rigforge, progress: auto_rig(context, rigforge, progress))


# ---------------------------------------------------------------------------------------------------------
# Retarget and the chain map.


def retarget_options(rigforge, settings, fps):
    options = rigforge.RetargetOptions()
    options.indexing = settings.indexing
    options.limb_scale = settings.limb_scale
    options.root.root_scale = settings.root_scale
    options.root.in_place = settings.in_place
    options.contacts.enabled = settings.contacts
    options.smoothing.enabled = settings.smooth
    if settings.solver != "AUTO":
        options.ik.solver = settings.solver
    options.bake.fps = fps
    return options


def action_clip(rigforge, context, armature, action):
    """(AnimationClip of an armature's action at the scene's frame rate, its first frame)."""
    first, last = convert.action_frame_range(action)
    if last <= first:
        raise UserError(f"action '{action.name}' has fewer than two frames")
    frames = np.arange(first, last + 1, dtype=np.float64)
    translations, rotations, scales = convert.read_action(armature, action, frames)
    scales_or_none = None if np.allclose(scales, 1.0, atol=1e-6) else f32(scales)
    clip = rigforge.clip_from_poses(armature.skeleton, f32((frames - first) / scene_fps(context.scene)),
                                    f32(translations), f32(rotations), scales_or_none, name=action.name)
    return clip, first


def target_character(rigforge, context, target_object, target_pose="auto"):
    """The retarget target: the armature with every mesh it deforms (their soles are its floor), and its
    current action as its clip when the target pose names one of its frames ('first' or a number)."""
    armature = convert.ArmatureSkeleton(rigforge, target_object)
    meshes = convert.deformed_meshes(context.view_layer.objects, target_object)
    clips = []
    if target_pose.strip() not in ("", "auto", "rest"):
        action = target_object.animation_data.action if target_object.animation_data else None
        if action is None:
            raise UserError(f"target pose '{target_pose}' is a frame of the armature's action, and "
                            f"'{target_object.name}' has none")
        clips.append(action_clip(rigforge, context, armature, action)[0])
    return armature, SceneCharacter(rigforge, armature, meshes, clips=clips)


def retarget(context, rigforge, progress):
    settings = context.scene.rigforge
    target_object = context.active_object
    progress.update(0.0, "reading the scene")
    target, scene_target = target_character(rigforge, context, target_object, settings.target_pose)
    source, clip, first_frame, description = source_character(rigforge, context, settings, target_object)
    progress.update(0.1, "retargeting")
    fps = settings.fps if settings.fps > 0.0 else scene_fps(context.scene)
    options = retarget_options(rigforge, settings, fps)
    object_settings = target_object.rigforge
    chain_map = None
    if settings.use_chain_map and len(object_settings.chains):
        chain_map = chain_map_from_rows(rigforge, object_settings, description, target_object.name)
    result = rigforge.retarget(source, scene_target.character, clip, options=options, chain_map=chain_map,
                               source_pose=settings.source_pose.strip() or "auto",
                               target_pose=settings.target_pose.strip() or "auto",
                               progress=progress.span(0.1, 0.9))
    progress.update(0.9, "writing the action")
    out_clip = result.clip
    out_skeleton = result.character.skeletons[out_clip.skeleton]
    if list(out_skeleton.joint_names) != target.names:
        raise UserError("the retargeted skeleton's joints differ from the armature's bones")
    times = baked_times(out_clip, fps)
    count = len(times)
    translations = np.empty((count, len(target), 3))
    rotations = np.empty((count, len(target), 4))
    scales = np.empty((count, len(target), 3))
    for f, t in enumerate(times):
        pose = rigforge.sample(out_skeleton, out_clip, float(t))
        translations[f] = pose.translations
        rotations[f] = pose.rotations
        scales[f] = pose.scales
    # Keys at the scene frames of their times (every frame when the keys are at the scene's rate).
    frames = first_frame + (times - times[0]) * scene_fps(context.scene)
    nearest = np.round(frames)
    frames = np.where(np.abs(frames - nearest) < 1e-3, nearest, frames)
    action = bpy.data.actions.new(f"{out_clip.name or 'clip'} → {target_object.name}")
    action.id_root = "OBJECT"
    convert.write_action(target, action, frames, translations, rotations, scales)
    if target_object.animation_data is None:
        target_object.animation_data_create()
    target_object.animation_data.action = action
    if settings.set_frame_range:
        context.scene.frame_start = int(round(frames[0]))
        context.scene.frame_end = int(np.ceil(frames[-1] - 1e-3))
    if hasattr(result, "chain_map"):
        rows_from_chain_map(object_settings, result.chain_map, description, main_joint_names(rigforge, source))
    metrics = result.metrics.as_dict()
    object_settings.retarget_report = json.dumps({
        "source": description, "action": action.name, "frames": count, "fps": fps,
        "firstFrame": int(round(frames[0])), "metrics": metrics,
        "sourceReference": result.source_reference.reason, "targetReference": result.target_reference.reason,
        "rootScale": result.root_scale, "floorHeight": result.record.floor_height,
        "targetHeight": result.record.target_height,
        "chains": [{"label": c.label, "solver": c.solver} for c in result.chains],
        "unweightedVertices": scene_target.unweighted,
        "stages": progress.stages})
    context.scene.frame_set(int(round(frames[0])))
    return (f"'{action.name}': {count} frames from {description}, foot sliding "
            f"{result.metrics.foot_sliding_after_cm:.1f} cm, floor penetration "
            f"{100 * result.metrics.floor_penetration_max:.1f} cm")


def baked_times(clip, fps):
    """The key times of a baked clip (every track of one has the same keys), seconds."""
    for tracks in clip.tracks:
        for track in (tracks.rotation, tracks.translation):
            if track is not None and track.key_count == clip.max_key_count and track.key_count > 0:
                return np.asarray(track.times, np.float64)
    count = max(int(round(clip.duration * fps)) + 1, 1)
    return clip.start_time + np.arange(count) / fps


def match_chains(context, rigforge, progress):
    settings = context.scene.rigforge
    target_object = context.active_object
    if not hasattr(rigforge, "match"):
        raise UserError("this rigforge module has no match() (rebuild it)")
    _, scene_target = target_character(rigforge, context, target_object)
    source, _, _, description = source_character(rigforge, context, settings, target_object)
    chain_map = rigforge.match(source, scene_target.character)
    rows_from_chain_map(target_object.rigforge, chain_map, description, main_joint_names(rigforge, source))
    settings.use_chain_map = True
    unmatched = len(chain_map.unmatched_target)
    return f"{len(chain_map.pairs)} chains matched with {description}, {unmatched} target chains unmatched"


def is_armature(context):
    obj = context.active_object
    return context.mode in {"OBJECT", "POSE"} and obj is not None and obj.type == "ARMATURE"


class RIGFORGE_OT_retarget(bpy.types.Operator):
    """Retarget a motion file or another armature's action onto the selected armature, as a new action"""

    bl_idname = "rigforge.retarget"
    bl_label = "Retarget"
    bl_options = {"REGISTER", "UNDO"}

    @classmethod
    def poll(cls, context):
        return is_armature(context)

    def execute(self, context):
        return run(self, context, "retarget", lambda rigforge, progress: retarget(context, rigforge, progress))


class RIGFORGE_OT_match_chains(bpy.types.Operator):
    """Match the source's limbs with the selected armature's (the chain map, editable below)"""

    bl_idname = "rigforge.match_chains"
    bl_label = "Match Chains"
    bl_options = {"REGISTER", "UNDO"}

    @classmethod
    def poll(cls, context):
        return is_armature(context)

    def execute(self, context):
        return run(self, context, "match", lambda rigforge, progress: match_chains(context, rigforge, progress))


class RIGFORGE_OT_chain_add(bpy.types.Operator):
    """Add a chain pair to the chain map"""

    bl_idname = "rigforge.chain_add"
    bl_label = "Add Chain Pair"
    bl_options = {"REGISTER", "UNDO"}

    @classmethod
    def poll(cls, context):
        return is_armature(context)

    def execute(self, context):
        object_settings = context.active_object.rigforge
        row = object_settings.chains.add()
        row.label = "other"
        object_settings.chain_index = len(object_settings.chains) - 1
        return {"FINISHED"}


class RIGFORGE_OT_chain_remove(bpy.types.Operator):
    """Remove the selected chain pair (its target chain then keeps its rest pose)"""

    bl_idname = "rigforge.chain_remove"
    bl_label = "Remove Chain Pair"
    bl_options = {"REGISTER", "UNDO"}

    @classmethod
    def poll(cls, context):
        return is_armature(context) and len(context.active_object.rigforge.chains) > 0

    def execute(self, context):
        object_settings = context.active_object.rigforge
        index = object_settings.chain_index
        if 0 <= index < len(object_settings.chains):
            object_settings.chains.remove(index)
        object_settings.chain_index = min(index, max(len(object_settings.chains) - 1, 0))
        return {"FINISHED"}


class RIGFORGE_OT_chain_clear(bpy.types.Operator):
    """Forget the chain map (the next retarget matches the skeletons again)"""

    bl_idname = "rigforge.chain_clear"
    bl_label = "Clear Chain Map"
    bl_options = {"REGISTER", "UNDO"}

    @classmethod
    def poll(cls, context):
        return is_armature(context)

    def execute(self, context):
        context.active_object.rigforge.chains.clear()
        context.scene.rigforge.use_chain_map = False
        return {"FINISHED"}


# ---------------------------------------------------------------------------------------------------------
# Weights.


def recompute_weights(context, rigforge, progress):
    settings = context.scene.rigforge
    armature_object = context.active_object
    armature = convert.ArmatureSkeleton(rigforge, armature_object)
    meshes = armature_meshes(context, armature_object)
    scene_character = SceneCharacter(rigforge, armature, meshes, need_mesh=True)
    influences = int(settings.weights_influences)
    deforming = [j for j in range(len(armature)) if armature.deform[j]]
    if not deforming:
        raise UserError(f"armature '{armature_object.name}' has no deforming bone")
    callback = progress.span(0.0, 0.95)
    if len(deforming) == len(armature):
        # Every bone deforms: `rigforge weights` exactly (welded by position, per component, with fallbacks).
        out, report = rigforge.compute_weights(scene_character.character, method=settings.weights_method,
                                               influences=influences, fallback=settings.weights_fallback,
                                               smooth=settings.weights_smooth,
                                               voxel_resolution=settings.weights_voxel_resolution,
                                               progress=callback)
        instance = out.instances[0]
        primitive = out.meshes[instance.mesh].primitives[0]
        joints = np.asarray(out.skins[instance.skin].joints)[np.asarray(primitive.joints)]
        weights = np.asarray(primitive.weights)
        summary = report.to_dict()
    else:
        # Some bones do not deform: the bare-mesh call, which takes the deforming joints, on the mesh welded
        # by position as compute_weights does.
        options = rigforge.WeightsOptions(settings.weights_method, influences)
        options.heat_fallback = settings.weights_fallback
        options.smooth_iterations = settings.weights_smooth
        options.voxel.resolution = settings.weights_voxel_resolution
        options.joints = deforming
        welded, inverse = np.unique(scene_character.positions, axis=0, return_inverse=True)
        triangles = inverse.reshape(-1)[scene_character.triangles]
        keep = ((triangles[:, 0] != triangles[:, 1]) & (triangles[:, 1] != triangles[:, 2]) &
                (triangles[:, 0] != triangles[:, 2]))
        joints, weights, weights_report = rigforge.compute_skin_weights(
            f32(welded), triangles[keep], armature.skeleton, method=settings.weights_method,
            influences=influences, options=options, progress=callback)
        joints = np.asarray(joints)[inverse.reshape(-1)]
        weights = np.asarray(weights)[inverse.reshape(-1)]
        summary = {"warnings": list(weights_report.warnings), "deformingBones": len(deforming),
                   "fallbacks": weights_report.fallback_count}
    progress.update(0.96, "vertex groups")
    for mesh_object, (start, end) in zip(scene_character.meshes, scene_character.ranges):
        convert.write_weights(mesh_object, armature.names, joints[start:end], weights[start:end])
        ensure_armature_modifier(mesh_object, armature_object)
    weighted = int(np.count_nonzero(weights.sum(axis=1) > 0.0))
    summary["blender"] = {"meshes": [m.name for m in meshes], "vertices": int(len(weights)),
                          "weightedVertices": weighted, "method": settings.weights_method,
                          "stages": progress.stages}
    armature_object.rigforge.weights_report = json.dumps(summary)
    names = ", ".join(m.name for m in meshes)
    return f"{settings.weights_method} weights on {names}: {weighted} of {len(weights)} vertices weighted"


class RIGFORGE_OT_weights(bpy.types.Operator):
    """Recompute the skin weights of the meshes the selected armature deforms with RigForge"""

    bl_idname = "rigforge.weights"
    bl_label = "Recompute Weights"
    bl_options = {"REGISTER", "UNDO"}

    @classmethod
    def poll(cls, context):
        return is_armature(context)

    def execute(self, context):
        return run(self, context, "weights",
                   lambda rigforge, progress: recompute_weights(context, rigforge, progress))


CLASSES = (RIGFORGE_OT_auto_rig, RIGFORGE_OT_retarget, RIGFORGE_OT_match_chains, RIGFORGE_OT_chain_add,
           RIGFORGE_OT_chain_remove, RIGFORGE_OT_chain_clear, RIGFORGE_OT_weights)


def register():
    for cls in CLASSES:
        bpy.utils.register_class(cls)


def unregister():
    for cls in reversed(CLASSES):
        bpy.utils.unregister_class(cls)
