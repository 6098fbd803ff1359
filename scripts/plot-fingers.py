#!/usr/bin/env python3
"""The finger fit as a picture (docs/EVALUATION.md, "Fingers"): the left hand of a synthetic T-pose humanoid
with spread, together and fused fingers seen from above, its ground-truth finger joints (green) and the fitted
ones (red), and the spread hand's skin coloured by the finger joint that moves each vertex most.

Usage: scripts/plot-fingers.py OUT_PNG [BUILD_DIR]   (BUILD_DIR default build/release, for its Python module)
Prints each hand's finger joint error.
"""
import sys
from pathlib import Path

import numpy as np

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import PolyCollection  # noqa: E402

root = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(root / (sys.argv[2] if len(sys.argv) > 2 else "build/release") / "python"))
import rigforge  # noqa: E402

FINGERS = ["thumb", "index", "middle", "ring", "pinky"]
COLOURS = ["#e41a1c", "#377eb8", "#4daf4a", "#984ea3", "#ff7f00"]


def hand_of(style):
    params = rigforge.SyntheticHumanoidParams.t_pose()
    params.voxel_size = 0.005
    params.fingers = style
    return rigforge.generate_humanoid(params)


def left_hand_triangles(humanoid):
    primitive = humanoid.character.meshes[0].primitives[0]
    positions = np.asarray(primitive.positions)
    triangles = np.asarray(primitive.indices).reshape(-1, 3)
    wrist = np.asarray(humanoid.joint_positions)[rigforge.HUMANOID_JOINT_NAMES.index("LeftHand")]
    keep = positions[triangles].min(axis=1)[:, 0] > wrist[0] - 0.03
    return positions, triangles[keep], wrist


def draw_hand(axis, positions, triangles, colours):
    # Seen from above: x across the page, z (forward) up the page; the upper side drawn last.
    order = np.argsort(positions[triangles][:, :, 1].mean(axis=1))
    polygons = positions[triangles[order]][:, :, [0, 2]]
    axis.add_collection(PolyCollection(polygons, facecolors=colours[order] if colours is not None else "#d9d9d9",
                                       edgecolors="none"))
    axis.set_aspect("equal")
    axis.autoscale_view()
    axis.set_xticks([])
    axis.set_yticks([])


def draw_chains(axis, joints, colour, label):
    for finger in range(5):
        chain = joints[finger * 4:(finger + 1) * 4]
        axis.plot(chain[:, 0], chain[:, 2], "-o", color=colour, markersize=3, linewidth=1.2,
                  label=label if finger == 0 else None)


def main():
    out = Path(sys.argv[1])
    figure, axes = plt.subplots(1, 4, figsize=(16, 4.6))
    for axis, style in zip(axes[:3], ["spread", "together", "fused"]):
        humanoid = hand_of(style)
        positions, triangles, _ = left_hand_triangles(humanoid)
        draw_hand(axis, positions, triangles, None)
        primitive = humanoid.character.meshes[0].primitives[0]
        fit = rigforge.fit_humanoid(primitive.positions, primitive.indices)
        truth = np.asarray(humanoid.finger_joint_positions)[:20]
        draw_chains(axis, truth, "#1a9850", "ground truth")
        fitted = np.asarray(fit.finger_joint_positions)
        if len(fitted):
            draw_chains(axis, fitted[:20], "#d73027", "fitted")
            error = np.linalg.norm(fitted - np.asarray(humanoid.finger_joint_positions), axis=1) / humanoid.height
            title = f"{style}: mean {100 * error.mean():.2f} %, max {100 * error.max():.2f} % of height"
        else:
            title = f"{style}: no separate fingers, no finger joints"
        print(title)
        axis.set_title(title, fontsize=10)
        axis.legend(loc="upper left", fontsize=8)
    humanoid = hand_of("spread")
    rig = rigforge.rig(humanoid.character)
    character = rig.character
    primitive = character.meshes[0].primitives[0]
    names = character.skeletons[0].joint_names
    skin_joints = list(character.skins[0].joints)
    joints = np.asarray(primitive.joints).reshape(primitive.vertex_count, -1)
    weights = np.asarray(primitive.weights).reshape(primitive.vertex_count, -1)
    dominant = [names[skin_joints[j]] for j in joints[np.arange(len(joints)), weights.argmax(axis=1)]]
    palette = np.full((len(dominant), 3), 0.85)
    for v, name in enumerate(dominant):
        for finger, word in enumerate(FINGERS):
            if name.startswith("LeftHand" + word.capitalize()):
                shade = 1.0 - 0.22 * (int(name[-1]) - 1)
                palette[v] = np.array(matplotlib.colors.to_rgb(COLOURS[finger])) * shade
    positions, triangles, _ = left_hand_triangles(humanoid)
    draw_hand(axes[3], positions, triangles, palette[triangles].mean(axis=1))
    axes[3].set_title("spread, rigged: strongest finger joint per vertex", fontsize=10)
    figure.suptitle("Left hand of a synthetic T-pose (5 mm mesh), seen from above (forward is up)", fontsize=12)
    figure.tight_layout()
    figure.savefig(out, dpi=110)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
