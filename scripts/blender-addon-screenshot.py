"""The screenshot of the Blender add-on in docs/images/blender-addon.png, run by scripts/blender-addon-screenshot.sh.

Usage: blender --factory-startup --enable-event-simulate --python-exit-code 1 \
           --python scripts/blender-addon-screenshot.py -- ZIP MODELS OUTPUT.png
in a real window (the shell script runs it on a virtual X display). It installs the add-on from ZIP into the user
folder BLENDER_USER_SCRIPTS names, opens MODELS/BLEND/HUMAN.blend (its scene, not its old screen layout; the lamp
and camera removed, the body moved up onto the floor grid), Auto-Rigs the body and retargets MODELS/BVH/01_01.bvh
onto the new armature with the panels' default settings, goes to the top of the first jump (or to the frame
RIGFORGE_SCREENSHOT_FRAME names), opens the 3D view's sidebar on the RigForge tab, widens it, scrolls it to the
end of the Auto-Rig report, the Retarget panel with its report and the Chain Map's list (the panels are about
2100 px tall, the sidebar 820), frames the character in the part of the viewport the sidebar leaves and writes
the window to OUTPUT.png once it has drawn. The script runs the startup steps, then a chain of bpy.app.timers
steps (the window only draws between them); any failure ends Blender with exit code 1.

Blender 3.4 has no Python API for a sidebar's tab (Region.active_panel_category came with 4.x), its width or
its scrolling, so the script does what a user does, with Blender's event simulation (--enable-event-simulate):
the mouse wheel over the sidebar's tab strip (each notch goes to the next tab; RigForge's, registered after
Blender's own, is the last one), a drag of the sidebar's left edge, and middle-mouse drags over the panels. A
draw function appended to the Retarget panel (Panel.append, drawing nothing) tells whether the RigForge tab is
the one drawn, and the sidebar's View2D how far it scrolled.
"""

import math
import os
import sys
import time
import traceback

import numpy

# Debian's numpy has no numpy.bool, which Blender 3.4's importers still use (tests/blender/support.py).
if "bool" not in numpy.__dict__:
    numpy.bool = bool

import bpy  # noqa: E402
import mathutils  # noqa: E402
from bpy_extras import view3d_utils  # noqa: E402

STARTED = time.monotonic()
TIME_LIMIT = 300.0  # seconds for the whole run, startup steps included
SIDEBAR_WIDTH = 680  # pixels at UI scale 1: the Chain Map's rows are not cut short, the viewport keeps 550
UI_SCALE = 1.0
YAW = 55  # degrees from the character's front toward its left, where the view looks from
EYE = 1.0  # the eye's height above the floor, × the body's height
FILL = 0.9  # of the viewport's height (or of the width the sidebar leaves) the body takes
SCROLL_BACK = 300  # pixels above the panels' end: the Chain Map's list ends at the sidebar's bottom


def say(text):
    print(f"RIGFORGE_SCREENSHOT {text}", flush=True)


def fail(text):
    say(f"FAILED: {text}")
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(1)


def check(condition, text):
    if not condition:
        fail(text)
    say(f"ok: {text}")


def arguments():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    if len(argv) != 3:
        fail("usage: blender --enable-event-simulate --python blender-addon-screenshot.py -- ZIP MODELS OUTPUT.png")
    return argv


zip_path, models, output = arguments()
check(not bpy.app.background, "Blender runs with a window (not -b)")
check("event_simulate" in bpy.types.Window.bl_rna.functions and bpy.app.use_event_simulate,
      "Window.event_simulate is on (--enable-event-simulate)")
preferences = bpy.context.preferences
preferences.view.show_splash = False
preferences.view.ui_scale = UI_SCALE
preferences.view.use_save_prompt = False

# ---- The add-on, from its zip, into the private user folder.
check(os.path.isfile(zip_path), f"the add-on zip {zip_path} exists")
check(bpy.ops.preferences.addon_install(filepath=zip_path, overwrite=True) == {"FINISHED"}, "addon_install")
check(bpy.ops.preferences.addon_enable(module="rigforge_blender") == {"FINISHED"}, "addon_enable")
import rigforge_blender  # noqa: E402
from rigforge_blender import module  # noqa: E402

check(module.rigforge() is not None, f"the add-on finds the module: {module.origin()}")
where = os.path.dirname(rigforge_blender.__file__)
check(where.startswith(bpy.utils.user_resource("SCRIPTS")), f"the add-on runs from the install folder {where}")

# ---- HUMAN.blend (its scene, not its 2.x screen layout) and the two operators, as a user clicks them.
human = os.path.join(models, "BLEND", "HUMAN.blend")
bvh = os.path.join(models, "BVH", "01_01.bvh")
check(os.path.isfile(human) and os.path.isfile(bvh), f"{human} and {bvh} exist")
check(bpy.ops.wm.open_mainfile(filepath=human, load_ui=False) == {"FINISHED"}, f"opened {human}")
scene = bpy.context.scene
body = bpy.data.objects.get("Cube")
check(body is not None and body.type == "MESH", "HUMAN.blend has its body, the mesh 'Cube'")
for obj in list(scene.objects):  # its lamp and camera are far from the body and would only clutter the view
    if obj != body:
        bpy.data.objects.remove(obj)
bpy.context.view_layer.update()
# The body's origin is at its waist: on the viewport's floor grid (z = 0) it would stand waist-deep. It is moved
# up onto the grid, as a user would, so that the jump shows.
evaluated = body.evaluated_get(bpy.context.evaluated_depsgraph_get())
body.location.z -= min((evaluated.matrix_world @ v.co).z for v in evaluated.data.vertices)
bpy.context.view_layer.update()

# ---- The window: the 3D view, its sidebar, the timeline.
window = bpy.context.window_manager.windows[0]
screen = window.screen


def area_of(kind):
    areas = [a for a in screen.areas if a.type == kind]
    check(len(areas) >= 1, f"the window has a {kind} area")
    return max(areas, key=lambda a: a.width * a.height)


view_area = area_of("VIEW_3D")
space = view_area.spaces.active


def view_region():
    return [r for r in view_area.regions if r.type == "WINDOW"][0]


def sidebar():
    return [r for r in view_area.regions if r.type == "UI"][0]


def in_view():
    return bpy.context.temp_override(window=window, screen=screen, area=view_area, region=view_region())


scene.render.fps = 24
scene.render.fps_base = 1.0
for obj in scene.objects:
    obj.select_set(False)
body.select_set(True)
bpy.context.view_layer.objects.active = body
settings = scene.rigforge
t = time.monotonic()
with in_view():  # the operators run from the 3D view, as its sidebar's buttons do
    check(bpy.ops.rigforge.auto_rig() == {"FINISHED"}, "Auto-Rig finished")
armature = body.parent
check(armature is not None and armature.type == "ARMATURE" and armature.rigforge.rig_report,
      f"the body is rigged by {armature.name if armature else None} ({time.monotonic() - t:.1f} s)")
settings.source_type = "FILE"
settings.source_file = bvh
for obj in scene.objects:
    obj.select_set(False)
armature.select_set(True)
bpy.context.view_layer.objects.active = armature
t = time.monotonic()
with in_view():
    check(bpy.ops.rigforge.retarget() == {"FINISHED"}, "Retarget finished")
check(armature.animation_data is not None and armature.animation_data.action is not None
      and armature.rigforge.retarget_report and len(armature.rigforge.chains) > 0,
      f"the armature plays '{armature.animation_data.action.name}', the report and chain map are set "
      f"({time.monotonic() - t:.1f} s)")

# ---- The frame: the top of the first jump, where the lower of the two feet is highest above where they stand.
rows = {row.label: row for row in armature.rigforge.chains}
check("leg.L" in rows and "leg.R" in rows, "the chain map has both legs")
feet = [rows["leg.L"].target_effector, rows["leg.R"].target_effector]
hips = [rows["leg.L"].target_root, rows["leg.R"].target_root]
check(all(name in armature.pose.bones for name in feet + hips), f"feet {feet} and hips {hips} are bones")


def world_head(name):
    return armature.matrix_world @ armature.pose.bones[name].head


standing = max((armature.matrix_world @ armature.data.bones[name].head_local).z for name in feet)
tall = max(v.co.z for v in body.data.vertices) - min(v.co.z for v in body.data.vertices)
lift = {}  # frame → how far the lower foot is above where the feet stand, × the body's height
for frame in range(scene.frame_start, scene.frame_end + 1):
    scene.frame_set(frame)
    lift[frame] = (min(world_head(name).z for name in feet) - standing) / tall
airborne = [frame for frame, value in lift.items() if value > 0.08]
check(len(airborne) > 0, f"the character leaves the ground ({max(lift.values()):.0%} of its height at most)")
first_jump = [airborne[0]]
while first_jump[-1] + 1 in airborne:
    first_jump.append(first_jump[-1] + 1)
best_frame = int(os.environ.get("RIGFORGE_SCREENSHOT_FRAME") or max(first_jump, key=lift.get))
scene.frame_set(best_frame)
say(f"frame {best_frame}: the first jump is in the air from frame {first_jump[0]} to {first_jump[-1]}, the lower "
    f"foot {lift[best_frame]:.0%} of the body's height up")
# The Chain Map's list shows a leg's pair as the selected row (the first rows are the spine's).
armature.rigforge.chain_index = [row.label for row in armature.rigforge.chains].index("leg.L")


with in_view():  # its update redoes the area's layout, which needs the window in the context
    space.show_region_ui = True
space.shading.type = "SOLID"
space.overlay.show_relationship_lines = False
space.overlay.show_axis_x = False  # the floor's axis lines would run past the feet as if they stood on them
space.overlay.show_axis_y = False
space.shading.light = "MATCAP"  # reads the body's form better than the default studio light
space.shading.studio_light = "basic_1.exr"
draws = {"retarget_panel": 0, "sidebar_width": 0}


def panel_drawn(panel, context):  # draws nothing: counts the Retarget panel's draws (only its tab draws it)
    draws["retarget_panel"] += 1
    draws["sidebar_width"] = context.region.width


bpy.types.VIEW3D_PT_rigforge_retarget.append(panel_drawn)


def simulate(kind, value, x, y, **modifiers):
    window.event_simulate(type=kind, value=value, x=int(x), y=int(y), **modifiers)


def redraw():
    for area in screen.areas:
        area.tag_redraw()


# ---- The timer steps: each returns the seconds until the next (None ends the chain).
steps = []
state = {"step": 0, "tries": 0}


def step(function):
    steps.append(function)
    return function


def run_steps():
    try:
        if time.monotonic() - STARTED > TIME_LIMIT:
            fail(f"not done after {TIME_LIMIT:.0f} s (step {steps[state['step']].__name__})")
        delay = steps[state["step"]]()
        if delay is None:
            return None
        if delay is True:  # the step is done: the next one, after a redraw
            state["step"] += 1
            state["tries"] = 0
            redraw()
            return 0.5
        state["tries"] += 1
        if state["tries"] > 40:
            fail(f"step {steps[state['step']].__name__} never finished")
        return delay
    except SystemExit:
        raise
    except BaseException:
        traceback.print_exc()
        fail(f"step {steps[state['step']].__name__} raised")


@step
def window_drawn():
    check(window.width >= 1200 and window.height >= 800, f"the window is {window.width} × {window.height}")
    return True


@step
def wheel_to_last_tab():
    check(not hasattr(sidebar(), "active_panel_category"), "Region has no active_panel_category (Blender 3.4)")
    # The tab strip is the sidebar's last widget unit on the right (UI_PANEL_CATEGORY_MARGIN_WIDTH).
    x = sidebar().x + sidebar().width - 0.4 * 20 * preferences.view.ui_scale
    y = sidebar().y + 0.5 * sidebar().height
    simulate("MOUSEMOVE", "NOTHING", x, y)
    for _ in range(12):  # more notches than tabs: the wheel stops at the last one
        simulate("WHEELDOWNMOUSE", "PRESS", x, y)
    draws["retarget_panel"] = 0
    return True


@step
def rigforge_tab_drawn():
    if draws["retarget_panel"] > 0:
        say(f"the RigForge tab is drawn (sidebar {draws['sidebar_width']} px)")
        return True
    if state["tries"] % 4 == 3:  # not the last tab after all: one tab up, and look again
        x = sidebar().x + sidebar().width - 0.4 * 20 * preferences.view.ui_scale
        simulate("WHEELUPMOUSE", "PRESS", x, sidebar().y + 0.5 * sidebar().height)
    redraw()
    return 0.25


drag = {}


@step
def press_sidebar_edge():
    # The scale zone of an overlapping sidebar is 0.4 widget units inside its left edge (region_azone_edge).
    drag["x"] = sidebar().x + 0.4 * 20 * preferences.view.ui_scale
    drag["y"] = sidebar().y + 0.6 * sidebar().height
    drag["from"] = sidebar().width
    simulate("MOUSEMOVE", "NOTHING", drag["x"], drag["y"])
    simulate("LEFTMOUSE", "PRESS", drag["x"], drag["y"])
    return True


@step
def drag_sidebar_edge():
    target = SIDEBAR_WIDTH * preferences.view.ui_scale
    for k in range(1, 6):
        simulate("MOUSEMOVE", "NOTHING", drag["x"] - k * (target - drag["from"]) / 5, drag["y"])
    return True


@step
def release_sidebar_edge():
    target = SIDEBAR_WIDTH * preferences.view.ui_scale
    simulate("LEFTMOUSE", "RELEASE", drag["x"] - (target - drag["from"]), drag["y"])
    return True


@step
def sidebar_widened():
    if abs(sidebar().width - SIDEBAR_WIDTH * preferences.view.ui_scale) > 12:
        if state["tries"] >= 8:
            fail(f"the sidebar is {sidebar().width} px wide after the drag (from {drag['from']} px)")
        redraw()
        return 0.25
    say(f"the sidebar is {sidebar().width} px wide (was {drag['from']} px)")
    draws["retarget_panel"] = 0
    return True


scroll = {}


def view_top():  # the sidebar's top edge in its View2D (0 unscrolled, panels going down to negative y)
    return sidebar().view2d.region_to_view(0, sidebar().height - 1)[1]


def pan(stroke):
    """The sidebar's View2D dragged with the middle mouse button (view2d.pan: the panels follow the mouse;
    the wheel would scroll the Chain Map's list instead when it passes under the mouse)."""
    (x, y0), (_, y1) = stroke
    simulate("MOUSEMOVE", "NOTHING", x, y0)
    simulate("MIDDLEMOUSE", "PRESS", x, y0)
    for k in range(1, 11):
        simulate("MOUSEMOVE", "NOTHING", x, y0 + (y1 - y0) * k / 10)
    simulate("MIDDLEMOUSE", "RELEASE", x, y1)


@step
def scroll_to_bottom():
    # The panels are taller than the sidebar: dragged up until View2D stops at their end ...
    x = sidebar().x + 0.5 * sidebar().width
    low, high = sidebar().y + 40, sidebar().y + sidebar().height - 40
    if "top" not in scroll:
        scroll["top"] = view_top()
        scroll["last"] = None
    now = view_top()
    if scroll["last"] is not None and abs(now - scroll["last"]) < 1:
        scroll["bottom"] = now
        check(scroll["bottom"] < scroll["top"] - 100, f"the sidebar scrolled {scroll['top'] - now:.0f} px down to "
                                                      f"the panels' end")
        return True
    scroll["last"] = now
    pan(((x, low), (x, high)))
    return 0.4


@step
def scroll_back():
    # ... and down again by what is below the Chain Map's list: the chain pair's fields and the Weights panel.
    x = sidebar().x + 0.5 * sidebar().width
    high = sidebar().y + sidebar().height - 40
    pan(((x, high), (x, high - SCROLL_BACK)))
    return True


@step
def scrolled():
    say(f"the sidebar shows its panels from {scroll['top'] - view_top():.0f} px down, "
        f"{view_top() - scroll['bottom']:.0f} px above the end")
    check(abs(view_top() - scroll["bottom"] - SCROLL_BACK) < 3, f"the sidebar scrolled back {SCROLL_BACK} px")
    return True


framing = {}


@step
def frame_character():
    # The part of the viewport the sidebar leaves (it overlaps the viewport, Region Overlap being on).
    overlaps = sidebar().x < view_region().x + view_region().width
    free = view_region().width - (sidebar().width if overlaps else 0)
    depsgraph = bpy.context.evaluated_depsgraph_get()
    evaluated = body.evaluated_get(depsgraph)
    mesh = evaluated.to_mesh()
    points = [evaluated.matrix_world @ v.co for v in mesh.vertices]
    evaluated.to_mesh_clear()
    low = mathutils.Vector([min(p[i] for p in points) for i in range(3)])
    high = mathutils.Vector([max(p[i] for p in points) for i in range(3)])
    center = (low + high) / 2
    up = mathutils.Vector((0, 0, 1))
    across = world_head(hips[0]) - world_head(hips[1])  # right hip → left hip
    forward = across.cross(up)
    forward.z = 0
    forward.normalize()
    # From in front, YAW toward the character's left, the eye EYE × the body's height above the floor (z = 0).
    side = mathutils.Matrix.Rotation(math.radians(YAW), 3, "Z") @ forward
    eye_height = EYE * (high.z - low.z)
    width, height = view_region().width, view_region().height
    # tan(half the field of view) along the region's longer side: the viewport's sensor (36 mm) × its zoom (2)
    # over twice the lens (BKE_camera_params_compute_viewplane)
    half_tan = 36.0 / space.lens
    half_tan_x = half_tan * min(width / height, 1.0)
    half_tan_y = half_tan * min(height / width, 1.0)
    pitch = 0.0
    for _ in range(4):  # the distance that fits the body at this pitch, the pitch that puts the eye there
        eye = (side * math.cos(pitch) + up * math.sin(pitch)).normalized()
        rotation = (-eye).to_track_quat("-Z", "Y")
        extent_across = max(abs((rotation @ mathutils.Vector((1, 0, 0))).dot(p - center)) for p in points)
        extent_up = max(abs((rotation @ mathutils.Vector((0, 1, 0))).dot(p - center)) for p in points)
        depth = max(abs(eye.dot(p - center)) for p in points)
        distance = max(extent_up / (FILL * half_tan_y), extent_across / (FILL * half_tan_x * free / width)) + depth
        pitch = math.asin(max(-0.9, min(0.9, (eye_height - center.z) / distance)))
    rv3d = space.region_3d
    rv3d.view_perspective = "PERSP"
    rv3d.view_rotation = rotation
    rv3d.view_distance = distance
    shift = (width - free) / 2 * (2 * distance * half_tan_x / width)
    rv3d.view_location = center + (rotation @ mathutils.Vector((1, 0, 0))) * shift
    framing.update(points=points, free=free)
    # The timeline shows the whole action.
    timeline = area_of("DOPESHEET_EDITOR")
    region = [r for r in timeline.regions if r.type == "WINDOW"][0]
    with bpy.context.temp_override(window=window, screen=screen, area=timeline, region=region):
        check(bpy.ops.action.view_all() == {"FINISHED"}, "the timeline shows the whole action")
    # The outliner shows what Auto-Rig made: the armature, its action, the body parented to it.
    outliner = area_of("OUTLINER")
    region = [r for r in outliner.regions if r.type == "WINDOW"][0]
    with bpy.context.temp_override(window=window, screen=screen, area=outliner, region=region):
        check(bpy.ops.outliner.show_one_level(open=True) == {"FINISHED"}, "the outliner opens one more level")
    # The mouse rests on the status bar, where it highlights nothing.
    simulate("MOUSEMOVE", "NOTHING", window.width * 0.5, 4)
    return True


@step
def framed():
    rv3d = space.region_3d
    projected = [view3d_utils.location_3d_to_region_2d(view_region(), rv3d, p) for p in framing["points"]]
    check(all(p is not None for p in projected), "the character is in front of the view")
    xs = [p.x for p in projected]
    ys = [p.y for p in projected]
    say(f"the character spans x {min(xs):.0f}..{max(xs):.0f} of {framing['free']:.0f} free px, "
        f"y {min(ys):.0f}..{max(ys):.0f} of {view_region().height} px")
    check(min(xs) > 0 and max(xs) < framing["free"] + 40 and min(ys) > 0 and max(ys) < view_region().height,
          "the character is in the free part of the viewport")
    check(draws["retarget_panel"] > 0 and draws["sidebar_width"] == sidebar().width,
          "the RigForge tab is still the one drawn")
    return True


@step
def settle():  # a few more frames drawn, so the window's front buffer holds the final picture
    return True if state["tries"] >= 3 else 0.5


@step
def screenshot():
    if os.path.exists(output):
        os.remove(output)
    with bpy.context.temp_override(window=window, screen=screen):
        result = bpy.ops.screen.screenshot(filepath=output, check_existing=False)
    check(result == {"FINISHED"} and os.path.isfile(output) and os.path.getsize(output) > 10000,
          f"the screenshot {output} is written ({os.path.getsize(output) if os.path.exists(output) else 0} bytes)")
    image = bpy.data.images.load(output)
    check(tuple(image.size) == (window.width, window.height), f"it is {image.size[0]} × {image.size[1]}")
    bpy.data.images.remove(image)
    say(f"done in {time.monotonic() - STARTED:.1f} s: frame {best_frame}")
    sys.stdout.flush()
    os._exit(0)


bpy.app.timers.register(run_steps, first_interval=2.0)
say("startup steps done; the window draws")
