"""Blender.addon_weights: Recompute Weights on the auto-rigged HUMAN.blend and on BCN_Epileptic (a skinned
character, loaded by rigforge, saved as GLB and imported with Blender's glTF importer: three meshes, 54 bones
with the importer's bone frames).

Checks: every vertex weighted (weights sum to 1, at most `influences` groups per vertex), one Armature modifier,
the groups equal rigforge.compute_weights() on the same armature and meshes, rebuilt here from Blender's data;
the method changes the weights; selecting one mesh re-weights only that one; a non-deforming bone gets no
weights."""

import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import support  # noqa: E402
from support import bpy, check, figure, np  # noqa: E402

zip_path, models, output = support.arguments()
addon, rigforge = support.install_addon(zip_path)
support.empty_scene()
settings = bpy.context.scene.rigforge


def check_weights(armature, meshes, method, influences, label):
    """The vertex groups of `meshes` against rigforge.compute_weights() on the same input."""
    character, names = support.scene_character(rigforge, armature, meshes)
    expected, report = rigforge.compute_weights(character, method=method, influences=influences)
    expected_dense = support.skin_dense(expected, len(names))
    offset = 0
    worst = 0.0
    for mesh in meshes:
        dense = support.group_weights(mesh, names)
        count = len(dense)
        sums = dense.sum(axis=1)
        check(np.all(sums > 0) and np.max(np.abs(sums - 1)) < 1e-4,
              f"{label}: every vertex of {mesh.name} weighted ({count} vertices, sums within "
              f"{np.max(np.abs(sums - 1)):.1e} of 1)")
        per_vertex = np.count_nonzero(dense > 0, axis=1)
        check(per_vertex.max() <= influences, f"{label}: at most {influences} groups per vertex "
                                              f"(max {per_vertex.max()})")
        armature_modifiers = [m for m in mesh.modifiers if m.type == "ARMATURE" and m.object == armature]
        check(len(armature_modifiers) == 1, f"{label}: {mesh.name} has one Armature modifier")
        worst = max(worst, float(np.max(np.abs(dense - expected_dense[offset:offset + count]))))
        offset += count
    figure(f"weights.{label}_vs_module_max", f"{worst:.2e}")
    check(worst < 1e-4, f"{label}: the vertex groups equal rigforge.compute_weights() (max difference {worst:.1e})")
    return report


# ---- HUMAN: rigged with nearest-bone weights, recomputed with bone heat.
body = support.load_human(models)
settings.rig_weights = "nearest"
check(bpy.ops.rigforge.auto_rig() == {"FINISHED"}, "Auto-Rig (nearest) finished")
armature = body.parent
names = [b.name for b in armature.data.bones]
nearest = support.group_weights(body, names)
settings.weights_method = "heat"
settings.weights_influences = "4"
support.select_only(armature)
check(bpy.ops.rigforge.weights() == {"FINISHED"}, "Recompute Weights (heat) finished")
heat = support.group_weights(body, names)
change = float(np.max(np.abs(heat - nearest)))
figure("weights.human_heat_vs_nearest_max", f"{change:.3f}")
check(change > 0.1, f"bone heat changes the weights (max change {change:.2f})")
check_weights(armature, [body], "heat", 4, "human_heat")
report = json.loads(armature.rigforge.weights_report)
check(report["blender"]["weightedVertices"] == len(body.data.vertices), "the panel's report has the run")

# A bone that does not deform gets no weights (Blender would ignore its group).
armature.data.bones["LeftHand"].use_deform = False
check(bpy.ops.rigforge.weights() == {"FINISHED"}, "Recompute Weights with a non-deforming bone finished")
hand = support.group_weights(body, names)[:, names.index("LeftHand")]
sums = support.group_weights(body, names).sum(axis=1)
check(np.all(hand == 0) and np.all(np.abs(sums - 1) < 1e-4),
      "the non-deforming LeftHand has no weights and every vertex is still weighted")
armature.data.bones["LeftHand"].use_deform = True

# ---- BCN_Epileptic through Blender's glTF importer.
glb = os.path.join(output, "BCN_Epileptic.glb")
rigforge.save(rigforge.load(os.path.join(models, "X", "BCN_Epileptic.X")), glb)
check(bpy.ops.import_scene.gltf(filepath=glb) == {"FINISHED"}, "Blender's glTF importer read BCN_Epileptic.glb")
bcn = [o for o in bpy.data.objects if o.type == "ARMATURE" and o != armature][0]
meshes = sorted([o for o in bpy.data.objects if o.type == "MESH" and
                 any(m.type == "ARMATURE" and m.object == bcn for m in o.modifiers)], key=lambda o: o.name)
check(len(meshes) == 3, f"armature {bcn.name} ({len(bcn.data.bones)} bones) deforms {len(meshes)} meshes")
before = {m.name: support.group_weights(m, [b.name for b in bcn.data.bones]) for m in meshes}
settings.weights_method = "voxel"
settings.weights_influences = "8"
support.select_only(bcn)
check(bpy.ops.rigforge.weights() == {"FINISHED"}, "Recompute Weights (voxel, 8 influences) on BCN finished")
check_weights(bcn, meshes, "voxel", 8, "bcn_voxel")
bcn_names = [b.name for b in bcn.data.bones]
changed = max(float(np.max(np.abs(support.group_weights(m, bcn_names) - before[m.name]))) for m in meshes)
figure("weights.bcn_voxel_vs_original_max", f"{changed:.3f}")
check(changed > 0.05, f"the voxel weights differ from the file's (max change {changed:.2f})")

# Only the selected mesh: select the armature and one mesh.
legs = [m for m in meshes if m.name.startswith("Legs")][0]
others = {m.name: support.group_weights(m, bcn_names) for m in meshes if m != legs}
settings.weights_method = "nearest"
settings.weights_influences = "4"
support.select_only(bcn)
legs.select_set(True)
check(bpy.ops.rigforge.weights() == {"FINISHED"}, "Recompute Weights (nearest) on the selected mesh finished")
check(all(np.array_equal(support.group_weights(m, bcn_names), others[m.name]) for m in meshes if m != legs),
      "the meshes not selected keep their weights")
check_weights(bcn, [legs], "nearest", 4, "bcn_legs_nearest")
support.done("addon_weights")
