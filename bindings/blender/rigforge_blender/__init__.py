"""RigForge for Blender: auto-rig a mesh, retarget motion onto an armature and recompute skin weights with the
RigForge library (its Python module `rigforge`, used in-process). The panels are in the 3D view's sidebar
(N), tab RigForge."""

bl_info = {
    "name": "RigForge",
    "author": "RigForge",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "View3D > Sidebar > RigForge",
    "description": "Auto-rigging, skin weights and motion retargeting for humanoid characters",
    "category": "Rigging",
}

if "operators" in locals():
    # Blender's Reload Scripts: take the edited files again, dependencies first.
    import importlib

    for _name in ("module", "convert", "properties", "operators", "panels"):
        importlib.reload(globals()[_name])
else:
    from . import convert, module, operators, panels, properties  # noqa: F401

def register():
    properties.register()
    operators.register()
    panels.register()


def unregister():
    panels.unregister()
    operators.unregister()
    properties.unregister()
