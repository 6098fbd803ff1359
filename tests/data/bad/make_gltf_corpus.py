#!/usr/bin/env python3
"""Writes the glTF and GLB files of the bad-input corpus (tests/data/bad/gltf_*, glb_*), each a small valid
file (one triangle on a two-joint skin with a one-key animation) damaged in one way that its name says.
The files are committed; run this again only to change them: python3 make_gltf_corpus.py (in this folder)."""
import base64
import copy
import json
import math
import struct

NAN = float("nan")
INF = float("inf")


def triangle(positions=((0, 0, 0), (1, 0, 0), (0, 1, 0)), indices=(0, 1, 2), times=(0.0,)):
    """A valid document and its binary buffer: POSITION (accessor 0), indices (1), key times (2), rotations (3)."""
    bin_ = b"".join(struct.pack("<3f", *p) for p in positions)
    index_offset = len(bin_)
    bin_ += struct.pack(f"<{len(indices)}H", *indices)
    bin_ += b"\0" * (-len(bin_) % 4)
    time_offset = len(bin_)
    bin_ += struct.pack(f"<{len(times)}f", *times)
    rotation_offset = len(bin_)
    bin_ += b"".join(struct.pack("<4f", 0, 0, 0, 1) for _ in times)
    finite = [p for p in positions if all(math.isfinite(c) for c in p)] or [(0, 0, 0)]
    doc = {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0, 2]}],
        "nodes": [
            {"name": "hips", "children": [1]},
            {"name": "spine", "translation": [0, 1, 0]},
            {"name": "body", "mesh": 0},
        ],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": len(positions), "type": "VEC3",
             "min": [min(p[i] for p in finite) for i in range(3)],
             "max": [max(p[i] for p in finite) for i in range(3)]},
            {"bufferView": 1, "componentType": 5123, "count": len(indices), "type": "SCALAR"},
            {"bufferView": 2, "componentType": 5126, "count": len(times), "type": "SCALAR",
             "min": [min(times)], "max": [max(times)]},
            {"bufferView": 3, "componentType": 5126, "count": len(times), "type": "VEC4"},
        ],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": index_offset},
            {"buffer": 0, "byteOffset": index_offset, "byteLength": 2 * len(indices)},
            {"buffer": 0, "byteOffset": time_offset, "byteLength": 4 * len(times)},
            {"buffer": 0, "byteOffset": rotation_offset, "byteLength": 16 * len(times)},
        ],
        "buffers": [{"byteLength": len(bin_)}],
        "animations": [{"name": "wave",
                        "samplers": [{"input": 2, "output": 3}],
                        "channels": [{"sampler": 0, "target": {"node": 1, "path": "rotation"}}]}],
    }
    return doc, bin_


def gltf_text(doc, bin_):
    doc = copy.deepcopy(doc)
    doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64.b64encode(bin_).decode()
    return json.dumps(doc, indent=1)


def glb_bytes(doc, bin_):
    text = json.dumps(doc).encode()
    text += b" " * (-len(text) % 4)
    bin_ += b"\0" * (-len(bin_) % 4)
    total = 12 + 8 + len(text) + 8 + len(bin_)
    return (struct.pack("<4sII", b"glTF", 2, total) + struct.pack("<I4s", len(text), b"JSON") + text +
            struct.pack("<I4s", len(bin_), b"BIN\0") + bin_)


def write(name, data):
    with open(name, "wb") as out:
        out.write(data.encode() if isinstance(data, str) else data)


def damaged(change, **geometry):
    doc, bin_ = triangle(**geometry)
    change(doc)
    return doc, bin_


def main():
    doc, bin_ = triangle()
    text = gltf_text(doc, bin_)
    write("gltf_truncated.gltf", text[: len(text) // 2])
    write("gltf_top_level_array.gltf", "[" + text + "]")
    write("gltf_meshes_wrong_type.gltf", gltf_text(*damaged(lambda d: d.update(meshes=3))))
    write("gltf_accessor_count_larger_than_buffer.gltf",
          gltf_text(*damaged(lambda d: d["accessors"][0].update(count=1000))))
    write("gltf_buffer_length_larger_than_data.gltf",
          gltf_text(*damaged(lambda d: d["buffers"][0].update(byteLength=4096))))
    write("gltf_negative_accessor_count.gltf", gltf_text(*damaged(lambda d: d["accessors"][1].update(count=-3))))
    write("gltf_nan_position.gltf", gltf_text(*triangle(positions=((0, 0, 0), (NAN, 0, 0), (0, 1, 0)))))
    write("gltf_inf_position.gltf", gltf_text(*triangle(positions=((0, 0, 0), (1, INF, 0), (0, 1, 0)))))
    write("gltf_huge_coordinates.gltf", gltf_text(*triangle(positions=((0, 0, 0), (1e30, 0, 0), (0, 1e30, 0)))))
    write("gltf_node_cycle.gltf", gltf_text(*damaged(lambda d: d["nodes"][1].update(children=[0]))))
    write("gltf_node_is_its_own_child.gltf", gltf_text(*damaged(lambda d: d["nodes"][2].update(children=[2]))))
    write("gltf_index_beyond_vertex_count.gltf", gltf_text(*triangle(indices=(0, 1, 7))))
    write("gltf_node_translation_overflows.gltf",
          gltf_text(*damaged(lambda d: d["nodes"][1].update(translation=[0, 1e39, 0]))).replace("1e+39", "1e39"))
    write("gltf_number_overflows_double.gltf",
          gltf_text(*damaged(lambda d: d["nodes"][1].update(translation=[0, 1e39, 0]))).replace("1e+39", "1e999"))
    write("gltf_skin_joint_out_of_range.gltf",
          gltf_text(*damaged(lambda d: (d.update(skins=[{"joints": [0, 9]}]), d["nodes"][2].update(skin=0)))))
    write("gltf_nan_key_time.gltf", gltf_text(*triangle(times=(0.0, NAN))))
    write("gltf_mesh_of_one_point.gltf", gltf_text(*triangle(positions=((0, 0, 0),), indices=(0, 0, 0))))
    write("gltf_degenerate_triangles.gltf",
          gltf_text(*triangle(positions=((0, 0, 0), (1, 1, 1), (2, 2, 2)), indices=(0, 1, 2, 2, 1, 0))))

    glb = glb_bytes(doc, bin_)
    write("glb_truncated_header.glb", glb[:10])
    write("glb_truncated_bin_chunk.glb", glb[: len(glb) - 20])
    write("glb_total_length_larger_than_file.glb", glb[:8] + struct.pack("<I", 1 << 20) + glb[12:])
    write("glb_json_chunk_length_larger_than_file.glb", glb[:12] + struct.pack("<I", 1 << 20) + glb[16:])
    write("glb_json_chunk_not_json.glb", glb[:20] + b"\x00\xff" + glb[22:])
    write("glb_nan_position.glb", glb_bytes(*triangle(positions=((0, 0, 0), (1, 0, NAN), (0, 1, 0)))))
    write("glb_huge_coordinates.glb", glb_bytes(*triangle(positions=((-3e38, 0, 0), (3e38, 0, 0), (0, 1, 0)))))
    write("glb_node_cycle.glb", glb_bytes(*damaged(lambda d: d["nodes"][1].update(children=[0]))))


if __name__ == "__main__":
    main()
