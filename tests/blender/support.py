"""Shared code of the add-on's headless Blender tests (tests/blender/test_addon_*.py).

Run as: blender -b --factory-startup --python-exit-code 1 --python tests/blender/test_addon_X.py -- ZIP MODELS OUT
(CTest's Blender.addon_X, bindings/blender/CMakeLists.txt). Each test installs the add-on from ZIP into the user
folder BLENDER_USER_SCRIPTS names, runs operators on the models in MODELS and checks the result against what the
module computes for the same input, rebuilt here from Blender's data without the add-on's conversion code.
Measured figures are printed as lines `RIGFORGE_BLENDER_FIGURE name value`.
"""

import os
import sys
import time

import numpy

# Debian's numpy has no numpy.bool, which Blender 3.4's glTF importer still uses (scripts/blender-inspect.py).
if "bool" not in numpy.__dict__:
    numpy.bool = bool

import bpy  # noqa: E402
import mathutils  # noqa: E402

np = numpy
STARTED = time.monotonic()
C = mathutils.Matrix(((1, 0, 0, 0), (0, 0, 1, 0), (0, -1, 0, 0), (0, 0, 0, 1)))  # Blender → RigForge


def arguments():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    if len(argv) < 3:
        raise SystemExit("usage: blender -b --python TEST -- ZIP MODELS_DIR OUTPUT_DIR")
    zip_path, models, output = argv[:3]
    os.makedirs(output, exist_ok=True)
    return zip_path, models, output


def check(condition, message):
    if not condition:
        raise AssertionError(message)
    print("ok:", message)


def figure(name, value):
    print(f"RIGFORGE_BLENDER_FIGURE {name} {value}")


def install_addon(zip_path):
    """Installs and enables the add-on from its zip; returns (the add-on package, the rigforge module)."""
    check(os.path.isfile(zip_path), f"the add-on zip {zip_path} exists")
    result = bpy.ops.preferences.addon_install(filepath=zip_path, overwrite=True)
    check(result == {"FINISHED"}, "addon_install finished")
    result = bpy.ops.preferences.addon_enable(module="rigforge_blender")
    check(result == {"FINISHED"}, "addon_enable finished")
    import rigforge_blender
    from rigforge_blender import module

    rigforge = module.rigforge()
    check(rigforge is not None, f"the add-on finds rigforge: {module.origin()}")
    where = os.path.dirname(rigforge_blender.__file__)
    check(where.startswith(bpy.utils.user_resource("SCRIPTS")), f"the add-on runs from the install folder {where}")
    for name in ("VIEW3D_PT_rigforge", "VIEW3D_PT_rigforge_rig", "VIEW3D_PT_rigforge_retarget",
                 "VIEW3D_PT_rigforge_chain_map", "VIEW3D_PT_rigforge_weights"):
        check(hasattr(bpy.types, name), f"panel {name} is registered")
    for name in ("auto_rig", "retarget", "match_chains", "weights"):
        check(hasattr(bpy.ops.rigforge, name), f"operator rigforge.{name} is registered")
    return rigforge_blender, rigforge


def empty_scene():
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj)
    for collection in (bpy.data.meshes, bpy.data.armatures, bpy.data.actions):
        for block in list(collection):
            collection.remove(block)


def load_human(models):
    """Appends HUMAN.blend's body (a half mesh with Mirror and Subdivision modifiers) and selects it."""
    with bpy.data.libraries.load(os.path.join(models, "BLEND", "HUMAN.blend"), link=False) as (source, target):
        target.objects = [name for name in source.objects if name == "Cube"]
    body = target.objects[0]
    bpy.context.scene.collection.objects.link(body)
    select_only(body)
    return body


def select_only(obj):
    for other in bpy.context.view_layer.objects:
        other.select_set(False)
    obj.select_set(True)
    bpy.context.view_layer.objects.active = obj


def evaluated_vertices(obj):
    """World-space vertices of an object as its modifiers (an Armature modifier included) make them."""
    depsgraph = bpy.context.evaluated_depsgraph_get()
    depsgraph.update()
    evaluated = obj.evaluated_get(depsgraph)
    mesh = evaluated.to_mesh()
    co = np.empty(len(mesh.vertices) * 3, np.float32)
    mesh.vertices.foreach_get("co", co)
    matrix = np.array(evaluated.matrix_world)
    evaluated.to_mesh_clear()
    co = co.reshape(-1, 3).astype(np.float64)
    return co @ matrix[:3, :3].T + matrix[:3, 3]


def mesh_arrays(obj, space):
    """(positions (V, 3) in RigForge's frame of `space` (a mathutils matrix, world ← space), triangles (T, 3))
    of an object's base mesh, read vertex by vertex (not with the add-on's code)."""
    to_space = C @ space.inverted() @ obj.matrix_world
    positions = np.array([list(to_space @ v.co) for v in obj.data.vertices], np.float64)
    obj.data.calc_loop_triangles()
    triangles = np.array([list(t.vertices) for t in obj.data.loop_triangles], np.int64)
    return positions, triangles


def skeleton_of(rigforge, armature, scale=1.0):
    """An armature's RigForge skeleton (joint frame = bone frame), built with mathutils: returns
    (skeleton, bone names in joint order)."""
    bones = []

    def visit(bone):  # depth first from each root, as the add-on orders joints
        bones.append(bone)
        for child in bone.children:
            visit(child)

    for bone in armature.data.bones:
        if bone.parent is None:
            visit(bone)
    names = [b.name for b in bones]
    skeleton = rigforge.Skeleton()
    for bone in bones:
        model = C @ bone.matrix_local
        if bone.parent is not None:
            local = (C @ bone.parent.matrix_local).inverted() @ model
        else:
            local = model
        location, rotation, _ = local.decompose()
        skeleton.add_joint(bone.name, names.index(bone.parent.name) if bone.parent else -1,
                           rigforge.Transform(translation=np.array(location, np.float32) * scale,
                                              rotation=np.array([rotation.x, rotation.y, rotation.z, rotation.w],
                                                                np.float32)))
    return skeleton, names


def scene_character(rigforge, armature, meshes, clips=()):
    """The armature and the meshes it deforms as a RigForge Character in the armature's space, built here from
    Blender's data (not with the add-on's code): returns (character, joint names)."""
    skeleton, names = skeleton_of(rigforge, armature)
    if not meshes:
        return rigforge.make_character(skeleton=skeleton, clips=list(clips)), names
    positions, triangles, dense = [], [], []
    offset = 0
    for mesh in meshes:
        p, t = mesh_arrays(mesh, armature.matrix_world)
        positions.append(p)
        triangles.append(t + offset)
        dense.append(group_weights(mesh, names))
        offset += len(p)
    dense = np.concatenate(dense)
    unweighted = dense.sum(axis=1) <= 0
    dense[unweighted, 0] = 1.0
    joints, weights = influences_of(dense)
    character = rigforge.make_character(skeleton=skeleton, positions=np.concatenate(positions).astype(np.float32),
                                        triangles=np.concatenate(triangles), joints=joints, weights=weights,
                                        clips=list(clips))
    return character, names


def bone_heads_world(armature, names):
    """(J, 3) world positions of the pose bones' heads (the current frame's pose)."""
    matrix = armature.matrix_world
    return np.array([list(matrix @ armature.pose.bones[n].head) for n in names], np.float64)


def rigforge_to_world(points, armature):
    """RigForge points of an armature's skeleton (its object space in RigForge's axes, lengths × the object's
    uniform scale, as the add-on hands them to the module) → world."""
    to_world = np.array(armature.matrix_world)
    scale = abs(np.linalg.det(to_world[:3, :3])) ** (1.0 / 3.0)
    blender = np.asarray(points, np.float64) @ np.array(C)[:3, :3] / scale
    return blender @ to_world[:3, :3].T + to_world[:3, 3]


def group_weights(obj, names):
    """Dense (V, len(names)) vertex-group weights, read vertex by vertex."""
    column = {g.index: names.index(g.name) for g in obj.vertex_groups if g.name in names}
    dense = np.zeros((len(obj.data.vertices), len(names)))
    for vertex in obj.data.vertices:
        for g in vertex.groups:
            if g.group in column:
                dense[vertex.index, column[g.group]] += g.weight
    return dense


def skin_dense(character, joint_count):
    """Dense (V, J) weights of a Character's first skinned primitive (skin joint indices resolved)."""
    instance = [i for i in character.instances if i.skin >= 0][0]
    primitive = character.meshes[instance.mesh].primitives[0]
    joints = np.asarray(character.skins[instance.skin].joints)[np.asarray(primitive.joints)]
    weights = np.asarray(primitive.weights, np.float64)
    dense = np.zeros((joints.shape[0], joint_count))
    rows = np.broadcast_to(np.arange(joints.shape[0])[:, None], joints.shape)
    np.add.at(dense, (rows, joints), weights)
    return dense


def influences_of(dense, count=8):
    """(V, J) dense weights → (V, K) joints and weights, the K largest."""
    order = np.argsort(-dense, axis=1)[:, :count]
    weights = np.take_along_axis(dense, order, axis=1)
    order[weights <= 0] = 0
    return order.astype(np.int64), weights.astype(np.float32)


def import_bvh(path, **options):
    """Blender's BVH importer. Blender 3.4's opens the file with mode 'rU', which Python 3.11 (Debian's Blender)
    refuses: its module gets an open() that drops the 'U'."""
    import builtins

    import addon_utils

    addon_utils.enable("io_anim_bvh", default_set=True)
    from io_anim_bvh import import_bvh as importer

    importer.open = lambda file, mode="r", *args, **kwargs: builtins.open(file, mode.replace("U", ""), *args, **kwargs)
    return bpy.ops.import_anim.bvh(filepath=path, **options)


def done(name):
    figure(f"{name}.seconds", f"{time.monotonic() - STARTED:.1f}")
    print(f"RIGFORGE_BLENDER_TEST {name} passed")
