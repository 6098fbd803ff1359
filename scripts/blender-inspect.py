# Imports a glTF/GLB file into an empty Blender scene and prints what Blender made of it as one JSON line
# prefixed with "RIGFORGE_REPORT ": armatures (bone names), meshes (vertex counts, vertex groups, skinned
# vertices), empties (names), and actions (name, frame range, animated bones).
# Usage: blender -b --factory-startup --python scripts/blender-inspect.py -- FILE
import json
import sys

import numpy

# Debian's numpy has no numpy.bool, which Blender 3.4's glTF importer still uses.
if not hasattr(numpy, "bool"):
    numpy.bool = bool

import bpy

path = sys.argv[sys.argv.index("--") + 1]
bpy.ops.wm.read_factory_settings(use_empty=True)
result = bpy.ops.import_scene.gltf(filepath=path)
report = {"file": path, "result": sorted(result), "armatures": [], "meshes": [], "empties": [], "actions": []}
for obj in bpy.data.objects:
    if obj.type == "ARMATURE":
        report["armatures"].append({"name": obj.name, "bones": [bone.name for bone in obj.data.bones]})
    elif obj.type == "MESH":
        groups = [group.name for group in obj.vertex_groups]
        weighted = sum(1 for vertex in obj.data.vertices if any(g.weight > 0 for g in vertex.groups))
        modifiers = [m.type for m in obj.modifiers]
        report["meshes"].append({"name": obj.name, "vertices": len(obj.data.vertices), "vertexGroups": len(groups),
                                 "weightedVertices": weighted, "modifiers": modifiers})
    elif obj.type == "EMPTY":
        report["empties"].append(obj.name)
for action in bpy.data.actions:
    bones = sorted({curve.data_path.split('"')[1] for curve in action.fcurves if curve.data_path.startswith("pose.bones")})
    report["actions"].append({"name": action.name, "frameRange": list(action.frame_range), "bones": len(bones),
                              "fcurves": len(action.fcurves)})
print("RIGFORGE_REPORT " + json.dumps(report))
