"""Blender data ⇄ RigForge data, through numpy and foreach_get / foreach_set (no temporary files).

Frames. Blender is Z up with characters facing −Y; RigForge is +Y up facing +Z (glTF's): a RigForge point is
TO_RIGFORGE @ (a Blender point), i.e. rigforge (x, y, z) = Blender (x, z, −y), a rotation of −90° about X.
Everything is done in the armature object's space: a mesh's vertices are moved there by
armature.matrix_world⁻¹ · mesh.matrix_world, and the armature object's (uniform) scale is baked into the
lengths so that RigForge sees world-sized metres (`ArmatureSkeleton.scale`, RigForge metres per armature unit).

Joints and bones. The skeleton made from an armature has one joint per bone whose frame IS the bone's frame
(rotated into RigForge's axes): model matrix M_j = C · Bone.matrix_local with C = TO_RIGFORGE, so the rest
local transform is L_j = Brest_parent⁻¹ · Brest_j and, for a root, L = C · Brest_root. With the usual bone
settings (inherit rotation and scale, local location) Blender poses a bone as
P_j = P_parent · L_j · matrix_basis_j, so a RigForge local transform L_j(t) of that skeleton is written as
matrix_basis_j = L_rest_j⁻¹ · L_j(t) and read back as L_j(t) = L_rest_j · matrix_basis_j.

Quaternions are stored x, y, z, w here (RigForge's order); Blender's are w, x, y, z.
"""

import math

import numpy as np

TO_RIGFORGE = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]])
TO_BLENDER = TO_RIGFORGE.T

# Blender's up and forward axes → rig()'s `up` names (the same axis in RigForge's frame).
UP_NAMES = {"AUTO": "auto", "Z": "y", "Y": "-z", "NEG_Y": "z", "X": "x"}


class ConversionError(Exception):
    """Blender data the add-on cannot hand to RigForge (reported to the user, not a bug)."""


# ---------------------------------------------------------------------------------------------------------
# Quaternions (x, y, z, w), vectorized over leading axes.


def quat_multiply(a, b):
    ax, ay, az, aw = np.moveaxis(np.asarray(a, np.float64), -1, 0)
    bx, by, bz, bw = np.moveaxis(np.asarray(b, np.float64), -1, 0)
    return np.stack([aw * bx + ax * bw + ay * bz - az * by,
                     aw * by - ax * bz + ay * bw + az * bx,
                     aw * bz + ax * by - ay * bx + az * bw,
                     aw * bw - ax * bx - ay * by - az * bz], axis=-1)


def quat_conjugate(q):
    q = np.array(q, np.float64)
    q[..., :3] *= -1.0
    return q


def quat_rotate(q, v):
    """Vectors v (..., 3) rotated by unit quaternions q (..., 4)."""
    q = np.asarray(q, np.float64)
    v = np.asarray(v, np.float64)
    u = q[..., :3]
    w = q[..., 3:4]
    t = 2.0 * np.cross(u, v)
    return v + w * t + np.cross(u, t)


def quat_normalize(q):
    q = np.asarray(q, np.float64)
    return q / np.linalg.norm(q, axis=-1, keepdims=True)


def quat_continuous(q, axis=0):
    """Flips signs along `axis` (frames) so that neighbouring quaternions lie in the same hemisphere."""
    q = np.array(q, np.float64)
    q = np.moveaxis(q, axis, 0)
    for f in range(1, q.shape[0]):
        flip = np.sum(q[f] * q[f - 1], axis=-1) < 0.0
        q[f][flip] *= -1.0
    return np.moveaxis(q, 0, axis)


def quat_from_matrix(m):
    """Unit quaternions (..., 4) of rotation matrices (..., 3, 3) (Shepperd's method, vectorized)."""
    m = np.asarray(m, np.float64)
    shape = m.shape[:-2]
    m = m.reshape(-1, 3, 3)
    q = np.empty((m.shape[0], 4))
    trace = m[:, 0, 0] + m[:, 1, 1] + m[:, 2, 2]
    for i in range(m.shape[0]):
        r = m[i]
        if trace[i] > 0.0:
            s = math.sqrt(trace[i] + 1.0) * 2.0
            q[i] = [(r[2, 1] - r[1, 2]) / s, (r[0, 2] - r[2, 0]) / s, (r[1, 0] - r[0, 1]) / s, 0.25 * s]
        elif r[0, 0] > r[1, 1] and r[0, 0] > r[2, 2]:
            s = math.sqrt(max(1.0 + r[0, 0] - r[1, 1] - r[2, 2], 1e-300)) * 2.0
            q[i] = [0.25 * s, (r[0, 1] + r[1, 0]) / s, (r[0, 2] + r[2, 0]) / s, (r[2, 1] - r[1, 2]) / s]
        elif r[1, 1] > r[2, 2]:
            s = math.sqrt(max(1.0 + r[1, 1] - r[0, 0] - r[2, 2], 1e-300)) * 2.0
            q[i] = [(r[0, 1] + r[1, 0]) / s, 0.25 * s, (r[1, 2] + r[2, 1]) / s, (r[0, 2] - r[2, 0]) / s]
        else:
            s = math.sqrt(max(1.0 + r[2, 2] - r[0, 0] - r[1, 1], 1e-300)) * 2.0
            q[i] = [(r[0, 2] + r[2, 0]) / s, (r[1, 2] + r[2, 1]) / s, 0.25 * s, (r[1, 0] - r[0, 1]) / s]
    q = quat_normalize(q)
    q[q[:, 3] < 0.0] *= -1.0
    return q.reshape(shape + (4,))


def matrix_from_quat(q):
    """Rotation matrices (..., 3, 3) of unit quaternions (..., 4)."""
    x, y, z, w = np.moveaxis(quat_normalize(q), -1, 0)
    return np.stack([np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)], -1),
                     np.stack([2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)], -1),
                     np.stack([2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)], -1)], -2)


def quat_from_euler(angles, order):
    """Quaternions (..., 4) of Blender Euler angles (..., 3) (radians, X Y Z) in rotation order `order`
    ('XYZ' applies X first, as Blender does: R = Rz · Ry · Rx)."""
    angles = np.asarray(angles, np.float64)
    q = None
    for axis_name in order:
        axis = "XYZ".index(axis_name)
        half = 0.5 * angles[..., axis]
        single = np.zeros(angles.shape[:-1] + (4,))
        single[..., axis] = np.sin(half)
        single[..., 3] = np.cos(half)
        q = single if q is None else quat_multiply(single, q)
    return q


def quat_from_axis_angle(values):
    """Quaternions (..., 4) of Blender axis-angle values (..., 4) stored (angle, x, y, z)."""
    values = np.asarray(values, np.float64)
    angle = values[..., 0]
    axis = values[..., 1:4]
    length = np.linalg.norm(axis, axis=-1, keepdims=True)
    axis = np.where(length > 1e-12, axis / np.maximum(length, 1e-12), np.array([0.0, 1.0, 0.0]))
    return np.concatenate([axis * np.sin(0.5 * angle)[..., None], np.cos(0.5 * angle)[..., None]], axis=-1)


def to_blender_quat(q):
    """x, y, z, w → Blender's w, x, y, z."""
    q = np.asarray(q)
    return np.concatenate([q[..., 3:4], q[..., :3]], axis=-1)


def from_blender_quat(q):
    """Blender's w, x, y, z → x, y, z, w."""
    q = np.asarray(q)
    return np.concatenate([q[..., 1:4], q[..., 0:1]], axis=-1)


# ---------------------------------------------------------------------------------------------------------
# Matrices.


def numpy_matrix(matrix):
    """A mathutils 4 × 4 Matrix as a float64 numpy array (rows as in mathutils)."""
    return np.array([list(row) for row in matrix], np.float64)


def uniform_scale(matrix):
    """The uniform scale of a 4 × 4 object matrix (cube root of the determinant's magnitude)."""
    det = abs(float(np.linalg.det(numpy_matrix(matrix)[:3, :3])))
    return det ** (1.0 / 3.0) if det > 0.0 else 1.0


def rigid_inverse(m):
    """Inverses of rigid 4 × 4 matrices (..., 4, 4) (rotation and translation only)."""
    out = np.zeros_like(m)
    rt = np.swapaxes(m[..., :3, :3], -1, -2)
    out[..., :3, :3] = rt
    out[..., :3, 3] = -np.einsum("...ij,...j->...i", rt, m[..., :3, 3])
    out[..., 3, 3] = 1.0
    return out


def without_scale(matrix):
    """A mathutils object matrix with its scale removed (translation and rotation kept), as numpy."""
    loc, rot, _ = matrix.decompose()
    out = numpy_matrix(rot.to_matrix().to_4x4())
    out[:3, 3] = list(loc)
    return out


# ---------------------------------------------------------------------------------------------------------
# Armatures.


def bone_order(armature_data):
    """Bone names parent before child (depth first from each root, in Blender's bone order)."""
    order = []

    def visit(bone):
        order.append(bone.name)
        for child in bone.children:
            visit(child)

    for bone in armature_data.bones:
        if bone.parent is None:
            visit(bone)
    return order


class ArmatureSkeleton:
    """The RigForge skeleton of an armature object, one joint per bone (see the module's docstring), and the
    conversions between RigForge local transforms of that skeleton and pose-bone channels."""

    def __init__(self, rigforge, armature_object):
        data = armature_object.data
        if len(data.bones) == 0:
            raise ConversionError(f"armature '{armature_object.name}' has no bones")
        self.object = armature_object
        self.names = bone_order(data)
        self.index = {name: i for i, name in enumerate(self.names)}
        bones = data.bones
        self.parents = [self.index[bones[n].parent.name] if bones[n].parent else -1 for n in self.names]
        self.scale = uniform_scale(armature_object.matrix_world)
        count = len(bones)
        flat = np.empty(count * 16, np.float32)
        bones.foreach_get("matrix_local", flat)
        # foreach_get gives each matrix column by column.
        by_bone = np.swapaxes(flat.reshape(count, 4, 4), 1, 2).astype(np.float64)
        blender_order = {bone.name: i for i, bone in enumerate(bones)}
        rest = by_bone[[blender_order[n] for n in self.names]]
        model = np.zeros_like(rest)
        model[:, :3, :3] = TO_RIGFORGE @ rest[:, :3, :3]
        model[:, :3, 3] = self.scale * (rest[:, :3, 3] @ TO_RIGFORGE.T)
        model[:, 3, 3] = 1.0
        # Bones' rest matrices are orthonormal; re-orthonormalize the float32 round trip.
        model[:, :3, :3] = matrix_from_quat(quat_from_matrix(model[:, :3, :3]))
        self.model_rest = model
        local = model.copy()
        for j, parent in enumerate(self.parents):
            if parent >= 0:
                local[j] = rigid_inverse(model[parent]) @ model[j]
        self.rest_translations = local[:, :3, 3].copy()
        self.rest_rotations = quat_from_matrix(local[:, :3, :3])
        self.connected = np.array([bones[n].use_connect for n in self.names])
        self.deform = np.array([bones[n].use_deform for n in self.names])
        self.unusual = [n for n in self.names
                        if not bones[n].use_inherit_rotation or bones[n].inherit_scale != "FULL"
                        or not bones[n].use_local_location]
        skeleton = rigforge.Skeleton()
        skeleton.name = armature_object.name
        for j, name in enumerate(self.names):
            rest_transform = rigforge.Transform(translation=self.rest_translations[j].astype(np.float32),
                                                rotation=self.rest_rotations[j].astype(np.float32))
            skeleton.add_joint(name, self.parents[j], rest_transform)
        self.skeleton = skeleton

    def __len__(self):
        return len(self.names)

    def to_armature_space(self, rigforge_points):
        """RigForge model-space points (..., 3) → the armature object's space (Blender units)."""
        return np.asarray(rigforge_points, np.float64) @ TO_BLENDER.T / self.scale

    def to_basis(self, translations, rotations, scales=None):
        """RigForge local transforms (F, J, 3), (F, J, 4) x y z w, (F, J, 3) → pose-bone channels: location
        (F, J, 3) in bone space and armature units, rotation (F, J, 4) x y z w, scale (F, J, 3)."""
        inverse_rest = quat_conjugate(self.rest_rotations)[None]
        location = quat_rotate(inverse_rest, np.asarray(translations, np.float64) - self.rest_translations[None])
        location /= self.scale
        rotation = quat_normalize(quat_multiply(inverse_rest, rotations))
        scale = np.ones_like(location) if scales is None else np.asarray(scales, np.float64)
        return location, rotation, scale

    def from_basis(self, location, rotation, scale=None):
        """The inverse of to_basis: pose-bone channels → RigForge local transforms (translations,
        rotations x y z w, scales). Connected bones' locations are ignored, as Blender does."""
        location = np.where(self.connected[None, :, None], 0.0, np.asarray(location, np.float64))
        rest = self.rest_rotations[None]
        translations = self.rest_translations[None] + quat_rotate(rest, self.scale * location)
        rotations = quat_normalize(quat_multiply(rest, rotation))
        scales = np.ones_like(translations) if scale is None else np.asarray(scale, np.float64)
        return translations, rotations, scales


# ---------------------------------------------------------------------------------------------------------
# Meshes.


def deformed_meshes(scene_objects, armature_object):
    """Mesh objects deformed by the armature (an Armature modifier on it, or an armature parent)."""
    found = []
    for obj in scene_objects:
        if obj.type != "MESH":
            continue
        uses = any(m.type == "ARMATURE" and m.object == armature_object for m in obj.modifiers)
        if not uses and obj.parent == armature_object and obj.parent_type == "ARMATURE":
            uses = True
        if uses:
            found.append(obj)
    return found


class MeshData:
    """One mesh object's base vertices and triangles in RigForge's frame of a given space (the armature's)."""

    def __init__(self, mesh_object, space_to_world, metres_per_unit=1.0, mesh=None):
        mesh = mesh if mesh is not None else mesh_object.data
        self.object = mesh_object
        self.vertex_count = len(mesh.vertices)
        if self.vertex_count == 0:
            raise ConversionError(f"mesh '{mesh_object.name}' has no vertices")
        co = np.empty(self.vertex_count * 3, np.float32)
        mesh.vertices.foreach_get("co", co)
        normals = np.empty(self.vertex_count * 3, np.float32)
        mesh.vertices.foreach_get("normal", normals)
        mesh.calc_loop_triangles()
        triangles = np.empty(len(mesh.loop_triangles) * 3, np.int32)
        mesh.loop_triangles.foreach_get("vertices", triangles)
        self.triangles = triangles.reshape(-1, 3).astype(np.int64)
        if len(self.triangles) == 0:
            raise ConversionError(f"mesh '{mesh_object.name}' has no faces")
        # Object space → the given space (e.g. the armature's), then RigForge's axes and metres.
        to_space = np.linalg.inv(space_to_world) @ numpy_matrix(mesh_object.matrix_world)
        self.object_to_space = to_space
        linear = TO_RIGFORGE @ to_space[:3, :3]
        self.positions = metres_per_unit * (co.reshape(-1, 3).astype(np.float64) @ linear.T +
                                            TO_RIGFORGE @ to_space[:3, 3])
        normal_matrix = np.linalg.inv(linear).T
        n = normals.reshape(-1, 3).astype(np.float64) @ normal_matrix.T
        length = np.linalg.norm(n, axis=1, keepdims=True)
        self.normals = np.where(length > 1e-12, n / np.maximum(length, 1e-12), np.array([0.0, 1.0, 0.0]))
        if np.linalg.det(linear) < 0.0:
            # A mirroring object matrix turns the faces inside out: keep them counter-clockwise.
            self.triangles = self.triangles[:, [0, 2, 1]]

    def read_weights(self, joint_of_name, influences):
        """Vertex-group weights (V, K) of the joints named in joint_of_name (a dict name → joint), the K
        largest per vertex, normalized; unweighted vertices get (joint 0, 1). Also returns the count of
        vertices that had no weight."""
        groups = {g.index: joint_of_name[g.name] for g in self.object.vertex_groups if g.name in joint_of_name}
        joints = np.zeros((self.vertex_count, influences), np.int64)
        weights = np.zeros((self.vertex_count, influences), np.float32)
        unweighted = 0
        for vertex in self.object.data.vertices:
            pairs = [(g.weight, groups[g.group]) for g in vertex.groups if g.group in groups and g.weight > 0.0]
            if not pairs:
                weights[vertex.index, 0] = 1.0
                unweighted += 1
                continue
            pairs.sort(reverse=True)
            pairs = pairs[:influences]
            total = sum(w for w, _ in pairs)
            for k, (w, j) in enumerate(pairs):
                joints[vertex.index, k] = j
                weights[vertex.index, k] = w / total
        return joints, weights, unweighted


def write_weights(mesh_object, group_names, joints, weights):
    """Replaces the vertex groups named group_names[j] by the influences (V, K) joints / weights (weights of
    0 are skipped). Other vertex groups are kept. Vertices sharing one weight in a group are added in one
    call."""
    groups = mesh_object.vertex_groups
    for name in set(group_names):
        existing = groups.get(name)
        if existing is not None:
            groups.remove(existing)
    created = {}
    for name in group_names:
        if name not in created:
            created[name] = groups.new(name=name)
    joints = np.asarray(joints)
    weights = np.asarray(weights, np.float32)
    vertex_ids = np.broadcast_to(np.arange(joints.shape[0])[:, None], joints.shape)
    keep = weights > 0.0
    flat_joints = joints[keep]
    flat_weights = weights[keep]
    flat_vertices = vertex_ids[keep]
    order = np.lexsort((flat_weights, flat_joints))
    flat_joints, flat_weights, flat_vertices = flat_joints[order], flat_weights[order], flat_vertices[order]
    if len(flat_joints) == 0:
        return
    cuts = np.flatnonzero((np.diff(flat_joints) != 0) | (np.diff(flat_weights) != 0)) + 1
    starts = np.concatenate([[0], cuts])
    ends = np.concatenate([cuts, [len(flat_joints)]])
    for start, end in zip(starts, ends):
        group = created[group_names[int(flat_joints[start])]]
        group.add(flat_vertices[start:end].tolist(), float(flat_weights[start]), "REPLACE")


def read_group_weights(mesh_object, names):
    """Dense (V, len(names)) weights of the vertex groups `names` (0 where a vertex is not in a group)."""
    column = {g.index: names.index(g.name) for g in mesh_object.vertex_groups if g.name in names}
    dense = np.zeros((len(mesh_object.data.vertices), len(names)), np.float32)
    for vertex in mesh_object.data.vertices:
        for g in vertex.groups:
            if g.group in column:
                dense[vertex.index, column[g.group]] = g.weight
    return dense


def dense_weights(joints, weights, joint_count):
    """(V, K) influences → dense (V, joint_count) weights."""
    dense = np.zeros((joints.shape[0], joint_count), np.float32)
    rows = np.broadcast_to(np.arange(joints.shape[0])[:, None], joints.shape)
    np.add.at(dense, (rows, joints), weights)
    return dense


# ---------------------------------------------------------------------------------------------------------
# Actions.

_CHANNELS = ("location", "rotation_quaternion", "rotation_euler", "rotation_axis_angle", "scale")


def _bone_curves(action):
    """{(bone name, channel): {index: fcurve}} of an action's pose-bone curves."""
    curves = {}
    for fcurve in action.fcurves:
        path = fcurve.data_path
        if not path.startswith('pose.bones["'):
            continue
        end = path.find('"]', 12)
        if end < 0:
            continue
        bone = path[12:end].replace('\\"', '"')
        channel = path[end + 3:]
        if channel in _CHANNELS:
            curves.setdefault((bone, channel), {})[fcurve.array_index] = fcurve
    return curves


def _sample_curve(fcurve, frames):
    """An F-curve's values at `frames`: its key values where every frame is a key, evaluate() otherwise."""
    count = len(fcurve.keyframe_points)
    if count:
        co = np.empty(count * 2, np.float32)
        fcurve.keyframe_points.foreach_get("co", co)
        co = co.reshape(-1, 2)
        at = np.searchsorted(co[:, 0], frames - 1e-3)
        at = np.minimum(at, count - 1)
        if np.all(np.abs(co[at, 0] - frames) < 1e-3) and len(fcurve.modifiers) == 0:
            return co[at, 1].astype(np.float64)
    return np.array([fcurve.evaluate(float(f)) for f in frames], np.float64)


def action_frame_range(action):
    start, end = action.frame_range
    return int(math.floor(start + 1e-6)), int(math.ceil(end - 1e-6))


def read_action(armature_skeleton, action, frames):
    """The pose-bone channels an action gives the armature's bones at `frames` (F,), as RigForge local
    transforms (translations (F, J, 3), rotations (F, J, 4), scales (F, J, 3)). A channel without a curve
    keeps the pose bone's current value (what Blender shows)."""
    frames = np.asarray(frames, np.float64)
    count = len(frames)
    joints = len(armature_skeleton)
    pose_bones = armature_skeleton.object.pose.bones
    curves = _bone_curves(action)
    location = np.zeros((count, joints, 3))
    rotation = np.zeros((count, joints, 4))
    scale = np.ones((count, joints, 3))
    for j, name in enumerate(armature_skeleton.names):
        bone = pose_bones[name]

        def channel(channel_name, size, current):
            values = np.tile(np.asarray(current, np.float64), (count, 1))
            for index, fcurve in curves.get((name, channel_name), {}).items():
                if index < size:
                    values[:, index] = _sample_curve(fcurve, frames)
            return values

        location[:, j] = channel("location", 3, bone.location)
        scale[:, j] = channel("scale", 3, bone.scale)
        mode = bone.rotation_mode
        if mode == "QUATERNION":
            rotation[:, j] = quat_normalize(from_blender_quat(channel("rotation_quaternion", 4,
                                                                      bone.rotation_quaternion)))
        elif mode == "AXIS_ANGLE":
            rotation[:, j] = quat_from_axis_angle(channel("rotation_axis_angle", 4, bone.rotation_axis_angle))
        else:
            rotation[:, j] = quat_from_euler(channel("rotation_euler", 3, bone.rotation_euler), mode)
    return armature_skeleton.from_basis(location, rotation, scale)


def write_action(armature_skeleton, action, frames, translations, rotations, scales=None):
    """Keys RigForge local transforms (F, J, …) of the armature's skeleton into `action` at `frames` (F,), one
    linear key per frame: rotations in each pose bone's rotation mode (axis-angle bones are switched to
    quaternions), locations where they leave the rest position, scales where they are not 1."""
    import mathutils

    location, rotation, scale = armature_skeleton.to_basis(translations, rotations, scales)
    rotation = quat_continuous(rotation, axis=0)
    frames = np.asarray(frames, np.float64)
    pose_bones = armature_skeleton.object.pose.bones
    keyed = 0
    for j, name in enumerate(armature_skeleton.names):
        bone = pose_bones[name]
        path = f'pose.bones["{name}"]'
        if bone.rotation_mode == "AXIS_ANGLE":
            bone.rotation_mode = "QUATERNION"
        if bone.rotation_mode == "QUATERNION":
            _key(action, name, path + ".rotation_quaternion", frames, to_blender_quat(rotation[:, j]))
        else:
            euler = np.empty((len(frames), 3))
            previous = None
            for f in range(len(frames)):
                x, y, z, w = rotation[f, j]
                quaternion = mathutils.Quaternion((w, x, y, z))
                # Each Euler triple is the one nearest the previous frame's (no 360° jumps).
                if previous is None:
                    previous = quaternion.to_euler(bone.rotation_mode)
                else:
                    previous = quaternion.to_euler(bone.rotation_mode, previous)
                euler[f] = previous
            _key(action, name, path + ".rotation_euler", frames, euler)
        keyed += 1
        if not armature_skeleton.connected[j] and np.max(np.abs(location[:, j])) > 1e-6:
            _key(action, name, path + ".location", frames, location[:, j])
        if np.max(np.abs(scale[:, j] - 1.0)) > 1e-6:
            _key(action, name, path + ".scale", frames, scale[:, j])
    return keyed


def _key(action, group, data_path, frames, values):
    values = np.asarray(values, np.float64)
    co = np.empty((len(frames), 2), np.float32)
    co[:, 0] = frames
    linear = [1] * len(frames)  # 'LINEAR' in the keyframe interpolation enum
    for index in range(values.shape[1]):
        fcurve = action.fcurves.find(data_path, index=index)
        if fcurve is not None:
            action.fcurves.remove(fcurve)
        fcurve = action.fcurves.new(data_path, index=index, action_group=group)
        fcurve.keyframe_points.add(len(frames))
        co[:, 1] = values[:, index]
        fcurve.keyframe_points.foreach_set("co", co.ravel())
        fcurve.keyframe_points.foreach_set("interpolation", linear)
        fcurve.update()
