#!/usr/bin/env python3
"""A stand-in for RigNet used by the tests: reads an OBJ, writes a valid rig in RigNet's text format.

usage: fake_rignet.py MESH.obj OUTPUT_rig.txt [--leave-unweighted N]

Three joints run up the middle of the mesh's bounding box (hips at 20 %, chest at 55 %, head at 90 % of
its height); every vertex is weighted to its two nearest joints by inverse distance, except the last N
vertices when --leave-unweighted is given. It also writes a line to stderr, as real tools do.
"""
import sys


def main():
    mesh, output = sys.argv[1], sys.argv[2]
    leave = int(sys.argv[4]) if len(sys.argv) > 4 and sys.argv[3] == "--leave-unweighted" else 0
    vertices = []
    with open(mesh) as f:
        for line in f:
            if line.startswith("v "):
                vertices.append([float(x) for x in line.split()[1:4]])
    low = [min(v[i] for v in vertices) for i in range(3)]
    high = [max(v[i] for v in vertices) for i in range(3)]
    centre = [(low[i] + high[i]) / 2 for i in range(3)]
    joints = []
    for name, fraction in (("hips", 0.2), ("chest", 0.55), ("head", 0.9)):
        joints.append((name, [centre[0], low[1] + fraction * (high[1] - low[1]), centre[2]]))
    with open(output, "w") as out:
        for name, p in joints:
            out.write("joints %s %.6f %.6f %.6f\n" % (name, p[0], p[1], p[2]))
        out.write("root hips\nhier hips chest\nhier chest head\n")
        for index, v in enumerate(vertices[: len(vertices) - leave]):
            distances = sorted(
                (sum((v[i] - p[i]) ** 2 for i in range(3)) ** 0.5 + 1e-6, name) for name, p in joints
            )[:2]
            inverse = [1.0 / d for d, _ in distances]
            total = sum(inverse)
            pairs = " ".join("%s %.6f" % (name, w / total) for (_, name), w in zip(distances, inverse))
            out.write("skin %d %s\n" % (index, pairs))
    sys.stderr.write("fake_rignet: rigged %d vertices\n" % len(vertices))


main()
