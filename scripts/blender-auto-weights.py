# Blender's automatic weights (bone heat, Baran & Popović 2007) on a given mesh and skeleton, timed, for the
# comparison with RigForge's own heat weights (bench/rig/blender_weights_bench.cpp). Builds the mesh from a
# binary little-endian PLY (float x y z per vertex, then one uchar 3 + three int32 indices per face; metres,
# any frame: bone heat does not care which way is up) and an armature from a skeleton JSON
# ({"joints": [{"name", "parent" (-1 for the root), "position" [x, y, z] in the mesh's space, metres}]},
# parents before children), one bone per joint from it to its first child (a leaf gets half its parent's
# bone length, as RigForge's leaf segments). Then parents the mesh to the armature with
# bpy.ops.object.parent_set(type='ARMATURE_AUTO'), times that call alone, and prints one JSON line prefixed
# with "RIGFORGE_BLENDER ": wall and CPU seconds, whether Blender reported "Bone Heat Weighting: failed to
# find solution for one or more bones" (read from its stdout while the call runs), bones whose vertex group
# is missing or empty, and vertices left with no weight at all.
# Usage: blender -b --factory-startup -t 1 --python scripts/blender-auto-weights.py -- MESH.ply SKELETON.json
import json
import os
import sys
import tempfile
import time

import bpy
import numpy

HEAT_FAILURE = "Bone Heat Weighting: failed to find solution"


def read_binary_ply(path):
    with open(path, "rb") as stream:
        data = stream.read()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    vertex_count = face_count = 0
    for line in data[:end].decode("ascii").splitlines():
        words = line.split()
        if words[:2] == ["element", "vertex"]:
            vertex_count = int(words[2])
        elif words[:2] == ["element", "face"]:
            face_count = int(words[2])
    vertices = numpy.frombuffer(data, dtype="<f4", count=3 * vertex_count, offset=end).reshape(-1, 3)
    face_type = numpy.dtype([("n", "u1"), ("v", "<i4", (3,))])
    faces = numpy.frombuffer(data, dtype=face_type, count=face_count, offset=end + 12 * vertex_count)
    if face_count and not numpy.all(faces["n"] == 3):
        raise ValueError(f"{path}: expected triangles only, found a face with another vertex count")
    return vertices, faces["v"]


def make_mesh_object(vertices, triangles):
    mesh = bpy.data.meshes.new("scan")
    mesh.vertices.add(len(vertices))
    mesh.vertices.foreach_set("co", vertices.astype(numpy.float32).ravel())
    mesh.loops.add(3 * len(triangles))
    mesh.loops.foreach_set("vertex_index", triangles.astype(numpy.int32).ravel())
    mesh.polygons.add(len(triangles))
    mesh.polygons.foreach_set("loop_start", numpy.arange(0, 3 * len(triangles), 3, dtype=numpy.int32))
    mesh.polygons.foreach_set("loop_total", numpy.full(len(triangles), 3, dtype=numpy.int32))
    mesh.update()
    mesh.validate(verbose=False)
    obj = bpy.data.objects.new("scan", mesh)
    bpy.context.scene.collection.objects.link(obj)
    return obj


def make_armature_object(joints):
    armature = bpy.data.armatures.new("rig")
    obj = bpy.data.objects.new("rig", armature)
    bpy.context.scene.collection.objects.link(obj)
    bpy.context.view_layer.objects.active = obj
    bpy.ops.object.mode_set(mode="EDIT")
    children = {index: [] for index in range(len(joints))}
    for index, joint in enumerate(joints):
        if joint["parent"] >= 0:
            children[joint["parent"]].append(index)
    bones = []
    for index, joint in enumerate(joints):
        head = numpy.array(joint["position"], dtype=float)
        if children[index]:
            tail = numpy.array(joints[children[index][0]]["position"], dtype=float)
        elif joint["parent"] >= 0:
            tail = head + 0.5 * (head - numpy.array(joints[joint["parent"]]["position"], dtype=float))
        else:
            tail = head + numpy.array([0.0, 0.1, 0.0])
        if numpy.linalg.norm(tail - head) < 1e-4:
            tail = head + numpy.array([0.0, 0.01, 0.0])
        bone = armature.edit_bones.new(joint["name"])
        bone.head = head.tolist()
        bone.tail = tail.tolist()
        if joint["parent"] >= 0:
            bone.parent = bones[joint["parent"]]
        bones.append(bone)
    bpy.ops.object.mode_set(mode="OBJECT")
    return obj


def parent_with_automatic_weights(mesh_obj, armature_obj):
    """Runs ARMATURE_AUTO with Blender's C-level stdout sent to a file; returns wall and CPU seconds (all
    threads), the operator's result and that output."""
    bpy.ops.object.select_all(action="DESELECT")
    mesh_obj.select_set(True)
    armature_obj.select_set(True)
    bpy.context.view_layer.objects.active = armature_obj
    sys.stdout.flush()
    saved = os.dup(1)
    with tempfile.TemporaryFile(mode="w+b") as captured:
        os.dup2(captured.fileno(), 1)
        try:
            start = time.perf_counter()
            cpu_start = time.process_time()
            result = bpy.ops.object.parent_set(type="ARMATURE_AUTO")
            cpu_seconds = time.process_time() - cpu_start
            seconds = time.perf_counter() - start
        finally:
            sys.stdout.flush()
            os.dup2(saved, 1)
            os.close(saved)
        captured.seek(0)
        output = captured.read().decode("utf-8", "replace")
    sys.stdout.write(output)
    return seconds, cpu_seconds, sorted(result), output


def weight_census(mesh_obj, bone_names):
    """Counts bones whose vertex group is missing or empty and vertices with no weight above zero."""
    group_sizes = {group.name: 0 for group in mesh_obj.vertex_groups}
    index_to_name = {group.index: group.name for group in mesh_obj.vertex_groups}
    unweighted = 0
    for vertex in mesh_obj.data.vertices:
        weighted = False
        for element in vertex.groups:
            if element.weight > 0.0:
                weighted = True
                group_sizes[index_to_name[element.group]] += 1
        if not weighted:
            unweighted += 1
    empty = [name for name in bone_names if group_sizes.get(name, 0) == 0]
    return empty, unweighted


def main():
    mesh_path, skeleton_path = sys.argv[sys.argv.index("--") + 1:][:2]
    bpy.ops.wm.read_factory_settings(use_empty=True)
    vertices, triangles = read_binary_ply(mesh_path)
    with open(skeleton_path) as stream:
        joints = json.load(stream)["joints"]
    mesh_obj = make_mesh_object(vertices, triangles)
    armature_obj = make_armature_object(joints)
    seconds, cpu_seconds, result, output = parent_with_automatic_weights(mesh_obj, armature_obj)
    empty, unweighted = weight_census(mesh_obj, [joint["name"] for joint in joints])
    report = {
        "mesh": mesh_path,
        "vertices": len(mesh_obj.data.vertices),
        "triangles": len(triangles),
        "bones": len(joints),
        "result": result,
        "seconds": seconds,
        "cpuSeconds": cpu_seconds,
        "heatFailed": HEAT_FAILURE in output,
        "emptyBones": empty,
        "unweightedVertices": unweighted,
    }
    print("RIGFORGE_BLENDER " + json.dumps(report), flush=True)


main()
