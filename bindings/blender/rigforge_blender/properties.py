"""The add-on's settings: the options of each operator on the scene (scene.rigforge, what the panels show) and
per armature what the last runs left (object.rigforge: the editable chain map, the reports)."""

import bpy
from bpy.props import (BoolProperty, CollectionProperty, EnumProperty, FloatProperty, IntProperty,
                       PointerProperty, StringProperty)

PROFILES = [("mixamo", "Mixamo", "Mixamo joint names (Hips, LeftUpLeg, …)"),
            ("vrm", "VRM", "VRM humanoid bone names (hips, leftUpperLeg, …)"),
            ("unity", "Unity", "Unity Mecanim names"),
            ("unreal", "Unreal", "Unreal Engine mannequin names (pelvis, thigh_l, …)")]
WEIGHT_METHODS = [("heat", "Bone Heat", "Bone heat diffusion (Baran & Popović), RigForge's default"),
                  ("voxel", "Voxel", "Geodesic voxel binding (robust to holes and overlapping parts)"),
                  ("nearest", "Nearest Bone", "Nearest bone segment, fast")]
INFLUENCES = [("4", "4", "Four bones per vertex"), ("8", "8", "Eight bones per vertex")]
UP_AXES = [("AUTO", "Auto", "Detect the body's up axis"),
           ("Z", "Z", "The mesh stands along +Z (Blender's up)"),
           ("Y", "Y", "The mesh stands along +Y"),
           ("NEG_Y", "-Y", "The mesh stands along -Y"),
           ("X", "X", "The mesh stands along +X")]
SOLVERS = [("AUTO", "Automatic", "Two-bone for arms and legs, FABRIK for the spine and other chains"),
           ("two-bone", "Two-Bone", "Analytic two-bone IK"),
           ("fabrik", "FABRIK", "Forward and backward reaching IK"),
           ("dls", "Damped Least Squares", "Jacobian damped least squares"),
           ("sdls", "Selectively Damped", "Selectively damped least squares"),
           ("ccd", "CCD", "Cyclic coordinate descent"),
           ("pseudo-inverse", "Pseudo-Inverse", "Jacobian pseudo-inverse"),
           ("jacobian-transpose", "Jacobian Transpose", "Jacobian transpose"),
           ("hybrid", "Hybrid", "Two-bone core, then a numeric solve")]
INDEXING = [("arc-length", "Arc Length", "Target joints follow the source chain by normalized arc length"),
            ("index", "Index", "Proportional joint index"),
            ("nearest", "Nearest", "The nearest source joint in normalized body space")]
SOURCE_TYPES = [("FILE", "File", "A BVH, glTF, GLB, FBX or other motion file"),
                ("ARMATURE", "Armature", "The action of another armature in the scene")]


def _is_other_armature(settings, obj):
    active = bpy.context.view_layer.objects.active if bpy.context.view_layer else None
    return obj.type == "ARMATURE" and obj != active


class RigForgeSceneSettings(bpy.types.PropertyGroup):
    # Auto-rig (`rigforge rig`).
    rig_profile: EnumProperty(name="Profile", items=PROFILES, default="mixamo",
                              description="Joint names of the new armature")
    rig_weights: EnumProperty(name="Weights", items=WEIGHT_METHODS, default="heat",
                              description="How skin weights are computed")
    rig_influences: EnumProperty(name="Influences", items=INFLUENCES, default="4",
                                 description="Bones per vertex")
    rig_up: EnumProperty(name="Up", items=UP_AXES, default="AUTO", description="The mesh's up axis")
    rig_force: BoolProperty(name="Force", default=False,
                            description="Rig a mesh the humanoid check refuses (with a warning)")
    rig_rigger: StringProperty(name="Rigger", default="native",
                               description="'native', or the name of an external rigger in the config file")
    rig_config: StringProperty(name="Config", subtype="FILE_PATH", default="",
                               description="RigForge config file listing external riggers")
    rig_apply_modifiers: BoolProperty(name="Apply Modifiers", default=True,
                                      description="Rig the mesh as its modifiers show it (Mirror, Subdivision, "
                                                  "…): the modifiers are applied first")

    # Retarget (`rigforge retarget`).
    source_type: EnumProperty(name="Source", items=SOURCE_TYPES, default="FILE")
    source_file: StringProperty(name="Motion File", subtype="FILE_PATH", default="",
                                description="BVH, glTF, GLB, FBX, … motion to put on the selected armature")
    source_clip: StringProperty(name="Clip", default="",
                                description="Clip of the file to use (name or index); empty: the first")
    source_unit: StringProperty(name="Unit", default="",
                                description="The file's length unit ('cm', 'inch', … or metres per unit); empty: "
                                            "detected (the CLI's --unit)")
    source_up: EnumProperty(name="Up", default="AUTO", description="The file's up axis (the CLI's --up)",
                            items=[("AUTO", "Auto", "Detected"), ("y", "Y", ""), ("z", "Z", ""), ("-z", "-Z", ""),
                                   ("x", "X", "")])
    source_armature: PointerProperty(name="Source Armature", type=bpy.types.Object, poll=_is_other_armature,
                                     description="Armature whose action is retargeted")
    source_action: PointerProperty(name="Action", type=bpy.types.Action,
                                   description="Action of the source armature (default: its current one)")
    solver: EnumProperty(name="Solver", items=SOLVERS, default="AUTO", description="IK solver of the cleanup")
    indexing: EnumProperty(name="Indexing", items=INDEXING, default="arc-length",
                           description="How target joints pick source joints")
    source_pose: StringProperty(name="Source Pose", default="auto",
                                description="auto, rest, first or a frame number")
    target_pose: StringProperty(name="Target Pose", default="auto",
                                description="auto, rest, first or a frame number")
    limb_scale: FloatProperty(name="Limb Scale", default=1.0, min=0.0, max=2.0,
                              description="Effector targets: 0 source lengths, 1 rescaled to the target")
    root_scale: FloatProperty(name="Root Scale", default=1.0, min=0.0, max=2.0,
                              description="Root translation: 0 source metres, 1 scaled by hip height")
    in_place: BoolProperty(name="In Place", default=False, description="Remove the horizontal root motion")
    contacts: BoolProperty(name="Foot Contacts", default=True, description="Pin planted feet")
    smooth: BoolProperty(name="Smooth", default=False, description="Smooth the IK corrections over time")
    fps: FloatProperty(name="FPS", default=0.0, min=0.0, max=1000.0,
                       description="Keys per second of the new action; 0: the scene's frame rate")
    use_chain_map: BoolProperty(name="Use Chain Map", default=False,
                                description="Retarget with the chain map shown below instead of matching the "
                                            "skeletons again")
    set_frame_range: BoolProperty(name="Set Frame Range", default=True,
                                  description="Set the scene's frame range to the new action's")

    # Weights (`rigforge weights`).
    weights_method: EnumProperty(name="Method", items=WEIGHT_METHODS, default="heat")
    weights_influences: EnumProperty(name="Influences", items=INFLUENCES, default="4")
    weights_fallback: EnumProperty(name="Fallback", default="nearest",
                                   items=[("nearest", "Nearest Bone", ""), ("voxel", "Voxel", "")],
                                   description="For a mesh piece bone heat cannot solve")
    weights_smooth: IntProperty(name="Smooth", default=0, min=0, max=1000,
                                description="Neighbour-averaging passes")
    weights_voxel_resolution: IntProperty(name="Voxel Resolution", default=128, min=8, max=1024,
                                          description="Voxels along the longest side (voxel method)")


class RigForgeChainPair(bpy.types.PropertyGroup):
    label: StringProperty(name="Label", description="arm.L, leg.R, spine, neck, …")
    source_root: StringProperty(name="Source Root", description="Source joint at the chain's root")
    source_effector: StringProperty(name="Source Effector", description="Source joint at the chain's end")
    target_root: StringProperty(name="Target Root", description="Bone at the chain's root")
    target_effector: StringProperty(name="Target Effector", description="Bone at the chain's end")
    score: FloatProperty(name="Score", min=0.0, max=1.0, description="Match score (0 for edited pairs)")


class RigForgeName(bpy.types.PropertyGroup):
    pass  # .name only


class RigForgeObjectSettings(bpy.types.PropertyGroup):
    chains: CollectionProperty(type=RigForgeChainPair)
    chain_index: IntProperty(name="Chain", default=0)
    chain_source: StringProperty(name="Source", description="What the chain map's source joints belong to")
    source_joints: CollectionProperty(type=RigForgeName)
    rig_report: StringProperty(default="", description="JSON: the last auto-rig's report")
    retarget_report: StringProperty(default="", description="JSON: the last retarget's metrics")
    weights_report: StringProperty(default="", description="JSON: the last weights computation's report")


CLASSES = (RigForgeSceneSettings, RigForgeChainPair, RigForgeName, RigForgeObjectSettings)


def register():
    for cls in CLASSES:
        bpy.utils.register_class(cls)
    bpy.types.Scene.rigforge = PointerProperty(type=RigForgeSceneSettings)
    bpy.types.Object.rigforge = PointerProperty(type=RigForgeObjectSettings)


def unregister():
    del bpy.types.Object.rigforge
    del bpy.types.Scene.rigforge
    for cls in reversed(CLASSES):
        bpy.utils.unregister_class(cls)
