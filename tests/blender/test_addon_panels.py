"""Blender.addon_panels: every panel of the RigForge sidebar tab draws, in each state the add-on can be in.

Background Blender draws no UI, so each panel's draw() runs against a strict stand-in for UILayout: every
property it shows must exist on its data, every operator must be registered, every icon must be one of
Blender's, and the reports it shows are checked for their figures. States: a mesh selected before rigging; the
rigged armature with its fit report; after a retarget (report, chain map rows, file and armature sources); after
Recompute Weights with each method."""

import os
import sys
import types

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import support  # noqa: E402
from support import bpy, check  # noqa: E402

ICONS = set(bpy.types.UILayout.bl_rna.functions["label"].parameters["icon"].enum_items.keys())


class Layout:
    """Records what a panel draws and fails on anything the real UILayout would reject."""

    def __init__(self, log):
        self.log = log
        self.use_property_split = False
        self.use_property_decorate = False
        self.enabled = True
        self.active = True
        self.alert = False
        self.scale_y = 1.0

    def _child(self, *args, **kwargs):
        return Layout(self.log)

    column = row = box = split = column_flow = grid_flow = _child

    def separator(self, **kwargs):
        pass

    def _icon(self, icon):
        if icon not in ICONS:
            raise AssertionError(f"unknown icon {icon}")

    def label(self, text="", icon="NONE", **kwargs):
        self._icon(icon)
        self.log.append(("label", text))

    def prop(self, data, name, **kwargs):
        if name not in data.bl_rna.properties:
            raise AssertionError(f"{data.bl_rna.identifier} has no property {name}")
        self._icon(kwargs.get("icon", "NONE"))
        self.log.append(("prop", name))

    def prop_search(self, data, name, search_data, search_name, **kwargs):
        if name not in data.bl_rna.properties or search_name not in search_data.bl_rna.properties:
            raise AssertionError(f"prop_search {data.bl_rna.identifier}.{name} in "
                                 f"{search_data.bl_rna.identifier}.{search_name}")
        self.log.append(("prop_search", name, search_name))

    def operator(self, idname, text=None, icon="NONE", **kwargs):
        category, name = idname.split(".")
        if not hasattr(getattr(bpy.ops, category), name):
            raise AssertionError(f"operator {idname} is not registered")
        self._icon(icon)
        self.log.append(("operator", idname))
        return types.SimpleNamespace()

    def template_list(self, list_type, list_id, data, name, active_data, active_name, **kwargs):
        if not hasattr(bpy.types, list_type):
            raise AssertionError(f"UIList {list_type} is not registered")
        if name not in data.bl_rna.properties or active_name not in active_data.bl_rna.properties:
            raise AssertionError(f"template_list {name} / {active_name}")
        self.log.append(("template_list", name))
        ui_list = getattr(bpy.types, list_type)
        for index, item in enumerate(getattr(data, name)):
            ui_list.draw_item(None, bpy.context, Layout(self.log), data, item, 0, active_data, active_name, index)


def draw_all(state):
    """Draws every RigForge panel whose poll() passes; returns the log of each panel."""
    from rigforge_blender import panels

    logs = {}
    for cls in panels.CLASSES:
        if not issubclass(cls, bpy.types.Panel):
            continue
        if hasattr(cls, "poll") and not cls.poll(bpy.context):
            continue
        log = []
        cls.draw(types.SimpleNamespace(layout=Layout(log)), bpy.context)
        logs[cls.__name__] = log
    check(len(logs) >= 5, f"{state}: {len(logs)} panels drew ({', '.join(sorted(logs))})")
    return logs


def labels(log):
    return " | ".join(entry[1] for entry in log if entry[0] == "label")


zip_path, models, output = support.arguments()
addon, rigforge = support.install_addon(zip_path)
support.empty_scene()
settings = bpy.context.scene.rigforge
body = support.load_human(models)
logs = draw_all("a mesh selected")
check(("operator", "rigforge.auto_rig") in logs["VIEW3D_PT_rigforge_rig"], "the Auto-Rig button is drawn")
check(labels(logs["VIEW3D_PT_rigforge"]).startswith("rigforge "),
      f"the module's version: {labels(logs['VIEW3D_PT_rigforge'])}")

settings.rig_rigger = "rignet"
logs = draw_all("an external rigger chosen")
check(("prop", "rig_config") in logs["VIEW3D_PT_rigforge_rig"], "the config file field shows for an external rigger")
settings.rig_rigger = "native"

settings.rig_weights = "nearest"
check(bpy.ops.rigforge.auto_rig() == {"FINISHED"}, "Auto-Rig finished")
armature = body.parent
logs = draw_all("the rigged armature")
text = labels(logs["VIEW3D_PT_rigforge_rig"])
check("Fit report" in text and "Humanoid 1.00" in text and "rigged in place" in text,
      f"the fit report shows the humanoid check and the placement: {text[:200]}…")
support.select_only(body)
text = labels(draw_all("the rigged mesh")["VIEW3D_PT_rigforge_rig"])
check("Fit report: " + armature.name in text, "the mesh shows its armature's fit report")

support.select_only(armature)
settings.source_file = os.path.join(models, "BVH", "01_01.bvh")
check(bpy.ops.rigforge.retarget() == {"FINISHED"}, "Retarget finished")
logs = draw_all("after a retarget")
text = labels(logs["VIEW3D_PT_rigforge_retarget"])
check("552 keys" in text and "Foot sliding" in text and "Source pose" in text and "IK: " in text,
      f"the retarget report: {text[:200]}…")
chain_log = logs["VIEW3D_PT_rigforge_chain_map"]
check(("template_list", "chains") in chain_log, "the chain map list is drawn")
check("leg.L" in labels(chain_log) and "LeftUpLeg..LeftToeBase" in labels(chain_log),
      "the chain map rows show labels and chains")
check(("prop_search", "target_root", "bones") in chain_log and
      ("prop_search", "source_root", "source_joints") in chain_log,
      "the active pair's joints are chosen among the target's bones and the source file's joints")
check(set(("prop", n) for n in ("solver", "indexing", "limb_scale", "root_scale", "in_place", "contacts", "smooth",
                                "fps")) <= set(logs["VIEW3D_PT_rigforge_retarget_options"]),
      "the retarget options of the CLI are in the Options panel")

bpy.ops.object.armature_add()
other = bpy.context.active_object
support.select_only(armature)
settings.source_type = "ARMATURE"
settings.source_armature = other
logs = draw_all("an armature source")
check(("prop", "source_action") in logs["VIEW3D_PT_rigforge_retarget"] and
      ("prop_search", "source_root", "bones") in logs["VIEW3D_PT_rigforge_chain_map"],
      "with an armature source, the action field and the source's bones")
settings.source_type = "FILE"

for method in ("heat", "voxel", "nearest"):
    settings.weights_method = method
    check(bpy.ops.rigforge.weights() == {"FINISHED"}, f"Recompute Weights ({method}) finished")
    log = draw_all(f"after {method} weights")["VIEW3D_PT_rigforge_weights"]
    text = labels(log)
    check(f"{method}: 1072 of 1072 vertices weighted" in text, f"the weights report: {text[:120]}")
    check((("prop", "weights_fallback") in log) == (method == "heat") and
          (("prop", "weights_voxel_resolution") in log) == (method == "voxel"), f"{method}'s own options show")
support.done("addon_panels")
