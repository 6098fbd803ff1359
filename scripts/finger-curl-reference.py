#!/usr/bin/env python3
"""A synthetic T-pose humanoid with fingers, its designed reference skin and a clip that curls every finger,
as one .glb for `rigforge eval-rig --skin-reference` (docs/EVALUATION.md, "Fingers"): the clip bends each
finger's three joints from 0 to 70° (the thumb's to 42°) over 24 frames towards the palm, so the comparison
measures how each weights method moves the fingers against the designed skin.

Usage: scripts/finger-curl-reference.py OUT.glb [spread|together|fused] [BUILD_DIR]
  (default spread; BUILD_DIR default build/release, for its Python module)
"""
import sys
from pathlib import Path

import numpy as np

root = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(root / (sys.argv[3] if len(sys.argv) > 3 else "build/release") / "python"))
import rigforge  # noqa: E402

FRAMES = 25
CURL_DEGREES = 70.0
THUMB_SHARE = 0.6
FINGERS = ("Thumb", "Index", "Middle", "Ring", "Pinky")


def multiply(a, b):
    """Quaternion product a·b, both (x, y, z, w)."""
    x1, y1, z1, w1 = a
    x2, y2, z2, w2 = b
    return np.array([w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2, w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
                     w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2, w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2])


def main():
    out = sys.argv[1]
    params = rigforge.SyntheticHumanoidParams.t_pose()
    params.voxel_size = 0.005
    params.fingers = sys.argv[2] if len(sys.argv) > 2 else "spread"
    humanoid = rigforge.generate_humanoid(params, reference_skin=True)
    source = humanoid.character
    skeleton = source.skeletons[0]
    rest = skeleton.rest_pose
    translations = np.repeat(np.asarray(rest.translations)[None], FRAMES, axis=0)
    rotations = np.repeat(np.asarray(rest.rotations)[None], FRAMES, axis=0)
    for j, name in enumerate(skeleton.joint_names):
        finger = next((f for f in FINGERS if name.startswith(("LeftHand" + f, "RightHand" + f))), None)
        if finger is None or name.endswith("4"):
            continue
        # Palms face down in the T-pose and each finger joint's +Z is forward: a turn about +Z curls the left
        # hand's fingers with a negative angle and the right hand's with a positive one.
        sign = -1.0 if name.startswith("Left") else 1.0
        for frame in range(FRAMES):
            angle = sign * np.radians(CURL_DEGREES) * frame / (FRAMES - 1) * (THUMB_SHARE if finger == "Thumb" else 1)
            turn = np.array([0.0, 0.0, np.sin(angle / 2), np.cos(angle / 2)])
            rotations[frame, j] = multiply(rotations[frame, j], turn)
    clip = rigforge.clip_from_poses(skeleton, np.arange(FRAMES) / 24.0, translations, rotations, name="finger_curl")
    primitive = source.meshes[0].primitives[0]
    skin_joints = np.asarray(list(source.skins[0].joints))
    joints = skin_joints[np.asarray(primitive.joints).reshape(primitive.vertex_count, -1)]
    weights = np.asarray(primitive.weights).reshape(primitive.vertex_count, -1)
    character = rigforge.make_character(skeleton=skeleton, positions=np.asarray(primitive.positions),
                                        triangles=np.asarray(primitive.indices).reshape(-1, 3), joints=joints,
                                        weights=weights, clips=[clip], name=f"fingers_{params.fingers}")
    rigforge.save(character, out)
    print(f"wrote {out}: {primitive.vertex_count} vertices, {skeleton.joint_count} joints, clip finger_curl")


if __name__ == "__main__":
    main()
