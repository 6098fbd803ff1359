"""The RigForge tab of the 3D view's sidebar (N): Auto-Rig, Retarget, Chain Map and Weights panels."""

import json
import textwrap

import bpy

from . import module


def _report(text):
    if not text:
        return None
    try:
        return json.loads(text)
    except ValueError:
        return None


def _rig_owner(obj):
    """The armature whose reports the panels show for the active object (a mesh shows its armature's)."""
    if obj is None:
        return None
    if obj.type == "ARMATURE":
        return obj
    if obj.type == "MESH":
        for modifier in obj.modifiers:
            if modifier.type == "ARMATURE" and modifier.object is not None:
                return modifier.object
        if obj.parent is not None and obj.parent.type == "ARMATURE":
            return obj.parent
    return None


def _lines(layout, lines, icon="NONE", context=None):
    """Labels for report lines, wrapped to the sidebar's width (labels do not wrap by themselves)."""
    column = layout.column(align=True)
    width = 40
    if context is not None and context.region is not None:
        scale = context.preferences.view.ui_scale * context.preferences.system.pixel_size
        width = max(16, int(context.region.width / (7.0 * scale)) - 5)
    for line in lines:
        for k, piece in enumerate(textwrap.wrap(line, width) or [""]):
            column.label(text=piece if k == 0 else "   " + piece, icon=icon)
            icon = "NONE"


class RigForgePanel:
    bl_space_type = "VIEW_3D"
    bl_region_type = "UI"
    bl_category = "RigForge"


class VIEW3D_PT_rigforge(RigForgePanel, bpy.types.Panel):
    bl_label = "RigForge"

    def draw(self, context):
        rigforge = module.rigforge()
        if rigforge is None:
            self.layout.label(text="Module rigforge not found", icon="ERROR")
            self.layout.label(text=module.error()[:80])
        else:
            self.layout.label(text=f"rigforge {rigforge.__version__}", icon="ARMATURE_DATA")


class VIEW3D_PT_rigforge_rig(RigForgePanel, bpy.types.Panel):
    bl_label = "Auto-Rig"
    bl_parent_id = "VIEW3D_PT_rigforge"

    def draw(self, context):
        layout = self.layout
        settings = context.scene.rigforge
        layout.use_property_split = True
        layout.use_property_decorate = False
        column = layout.column()
        column.prop(settings, "rig_profile")
        column.prop(settings, "rig_weights")
        column.row(align=True).prop(settings, "rig_influences", expand=True)
        column.prop(settings, "rig_up")
        column.prop(settings, "rig_rigger")
        if settings.rig_rigger.strip() not in ("", "native"):
            column.prop(settings, "rig_config")
        column.prop(settings, "rig_force")
        column.prop(settings, "rig_apply_modifiers")
        layout.operator("rigforge.auto_rig", icon="OUTLINER_OB_ARMATURE")
        owner = _rig_owner(context.active_object)
        report = _report(owner.rigforge.rig_report) if owner is not None else None
        if report:
            box = layout.box()
            box.label(text=f"Fit report: {owner.name}", icon="INFO")
            lines = [f"Rigger: {report.get('rigger', '?')}, {len(report.get('joints', []))} joints, "
                     f"{report.get('seconds', 0.0):.1f} s"]
            humanoid = report.get("humanoid")
            if humanoid:
                lines.append(f"Humanoid {humanoid['score']:.2f} (threshold {humanoid['threshold']:.2f}): "
                             f"{humanoid['legs']} legs, {humanoid['arms']} arms, {humanoid['heads']} heads")
                for cue in humanoid.get("cues", []):
                    lines.append(f"  {cue['name']}: {cue['score']:.2f}  {cue['found']}")
            placement = report.get("placement") or {}
            if placement.get("sentence"):
                lines.append(placement["sentence"])
            for key in ("preparation", "detected", "assumptions"):
                lines.extend(report.get(key) or [])
            _lines(box, lines, context=context)
            warnings = report.get("warnings") or []
            if warnings:
                _lines(box, warnings, icon="ERROR", context=context)


class VIEW3D_PT_rigforge_retarget(RigForgePanel, bpy.types.Panel):
    bl_label = "Retarget"
    bl_parent_id = "VIEW3D_PT_rigforge"

    def draw(self, context):
        layout = self.layout
        settings = context.scene.rigforge
        layout.use_property_split = True
        layout.use_property_decorate = False
        column = layout.column()
        column.row(align=True).prop(settings, "source_type", expand=True)
        if settings.source_type == "FILE":
            column.prop(settings, "source_file")
            column.prop(settings, "source_clip")
            row = column.row(align=True)
            row.prop(settings, "source_unit")
            row.prop(settings, "source_up", text="")
        else:
            column.prop(settings, "source_armature")
            column.prop(settings, "source_action")
        column = layout.column(align=True)
        column.operator("rigforge.match_chains", icon="LINKED")
        column.operator("rigforge.retarget", icon="ACTION")
        obj = context.active_object
        report = _report(obj.rigforge.retarget_report) if obj is not None and obj.type == "ARMATURE" else None
        if report:
            metrics = report.get("metrics", {})
            box = layout.box()
            box.label(text=report["action"], icon="ACTION")
            lines = [f"{report['frames']} keys at {report['fps']:g} per second from {report['source']}"]
            for key, label, scale, unit in (("footSlidingAfterCm", "Foot sliding", 1.0, "cm"),
                                            ("floorPenetrationMax", "Floor penetration", 100.0, "cm"),
                                            ("plantedFootGapMax", "Planted foot gap", 100.0, "cm"),
                                            ("effectorErrorMax", "Effector error", 100.0, "cm")):
                if key in metrics:
                    lines.append(f"{label}: {scale * metrics[key]:.2f} {unit}")
            lines.append(f"Source pose: {report.get('sourceReference', '')}")
            lines.append(f"Target pose: {report.get('targetReference', '')}")
            chains = report.get("chains") or []
            if chains:
                lines.append("IK: " + ", ".join(f"{c['label']} {c['solver']}" for c in chains))
            _lines(box, lines, context=context)


class VIEW3D_PT_rigforge_retarget_options(RigForgePanel, bpy.types.Panel):
    bl_label = "Options"
    bl_parent_id = "VIEW3D_PT_rigforge_retarget"
    bl_options = {"DEFAULT_CLOSED"}

    def draw(self, context):
        layout = self.layout
        settings = context.scene.rigforge
        layout.use_property_split = True
        layout.use_property_decorate = False
        column = layout.column()
        for name in ("solver", "indexing", "source_pose", "target_pose", "limb_scale", "root_scale",
                     "in_place", "contacts", "smooth", "fps", "set_frame_range"):
            column.prop(settings, name)


class RIGFORGE_UL_chains(bpy.types.UIList):
    """One chain pair per row: label, source effector → target effector, score ('edited' for a pair a person
    added)."""

    def draw_item(self, context, layout, data, item, icon, active_data, active_property, index=0, flag=0):
        split = layout.split(factor=0.3)
        split.label(text=item.label or "?")
        split = split.split(factor=0.78)
        split.label(text=f"{item.source_root}..{item.source_effector} → {item.target_root}..{item.target_effector}")
        split.label(text=f"{item.score:.2f}" if item.score > 0 else "edited")


class VIEW3D_PT_rigforge_chain_map(RigForgePanel, bpy.types.Panel):
    bl_label = "Chain Map"
    bl_parent_id = "VIEW3D_PT_rigforge"

    @classmethod
    def poll(cls, context):
        obj = context.active_object
        return obj is not None and obj.type == "ARMATURE"

    def draw(self, context):
        layout = self.layout
        settings = context.scene.rigforge
        obj = context.active_object
        object_settings = obj.rigforge
        layout.prop(settings, "use_chain_map")
        if object_settings.chain_source:
            layout.label(text=f"Source: {object_settings.chain_source}")
        row = layout.row()
        row.template_list("RIGFORGE_UL_chains", "", object_settings, "chains", object_settings, "chain_index",
                          rows=6)
        buttons = row.column(align=True)
        buttons.operator("rigforge.chain_add", icon="ADD", text="")
        buttons.operator("rigforge.chain_remove", icon="REMOVE", text="")
        buttons.separator()
        buttons.operator("rigforge.chain_clear", icon="X", text="")
        index = object_settings.chain_index
        if 0 <= index < len(object_settings.chains):
            pair = object_settings.chains[index]
            column = layout.column()
            column.use_property_split = True
            column.use_property_decorate = False
            column.prop(pair, "label")
            source = settings.source_armature if settings.source_type == "ARMATURE" else None
            for name in ("source_root", "source_effector"):
                if source is not None and source.type == "ARMATURE":
                    column.prop_search(pair, name, source.data, "bones")
                elif len(object_settings.source_joints):
                    column.prop_search(pair, name, object_settings, "source_joints")
                else:
                    column.prop(pair, name)
            for name in ("target_root", "target_effector"):
                column.prop_search(pair, name, obj.data, "bones")


class VIEW3D_PT_rigforge_weights(RigForgePanel, bpy.types.Panel):
    bl_label = "Weights"
    bl_parent_id = "VIEW3D_PT_rigforge"

    def draw(self, context):
        layout = self.layout
        settings = context.scene.rigforge
        layout.use_property_split = True
        layout.use_property_decorate = False
        column = layout.column()
        column.prop(settings, "weights_method")
        column.row(align=True).prop(settings, "weights_influences", expand=True)
        if settings.weights_method == "heat":
            column.prop(settings, "weights_fallback")
        if settings.weights_method == "voxel":
            column.prop(settings, "weights_voxel_resolution")
        column.prop(settings, "weights_smooth")
        layout.operator("rigforge.weights", icon="MOD_VERTEX_WEIGHT")
        owner = _rig_owner(context.active_object)
        report = _report(owner.rigforge.weights_report) if owner is not None else None
        if report:
            box = layout.box()
            blender = report.get("blender", {})
            box.label(text=f"{blender.get('method', '?')}: {blender.get('weightedVertices', 0)} of "
                           f"{blender.get('vertices', 0)} vertices weighted", icon="INFO")
            lines = []
            for skeleton in report.get("skeletons", []):
                lines.append(f"{skeleton['vertices']} welded vertices, {skeleton['bones']} bones, "
                             f"{skeleton['fallbacks']} fallbacks")
            _lines(box, lines, context=context)
            if report.get("warnings"):
                _lines(box, report["warnings"], icon="ERROR", context=context)


CLASSES = (VIEW3D_PT_rigforge, VIEW3D_PT_rigforge_rig, VIEW3D_PT_rigforge_retarget,
           VIEW3D_PT_rigforge_retarget_options, RIGFORGE_UL_chains, VIEW3D_PT_rigforge_chain_map,
           VIEW3D_PT_rigforge_weights)


def register():
    for cls in CLASSES:
        bpy.utils.register_class(cls)


def unregister():
    for cls in reversed(CLASSES):
        bpy.utils.unregister_class(cls)
