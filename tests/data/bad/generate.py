#!/usr/bin/env python3
"""Writes the hand-made bad glTF files in this folder (run from anywhere; stdlib only).

Each file is the same valid skinned triangle (3 vertices, skin of 2 joints, one LINEAR clip)
with exactly one defect, so a test that loads it proves that one check fires:
  joints_out_of_range.gltf  vertex 2 uses joint 5 with weight 1; the skin has 2 joints
  skin_missing_node.gltf    skin 0 lists node 99 as its second joint
  node_cycle.gltf           nodes 1 and 2 are each other's child
  uri_escape.gltf           buffer 0 is the external file "../outside.bin"
  uri_absolute.gltf         buffer 0 is the external file "/etc/passwd"
  index_out_of_range.gltf   index 7 into a 3-vertex primitive
  accessor_overflow.gltf    POSITION accessor count 300 exceeds its 36-byte bufferView
  nan_position.gltf         vertex 1 has a NaN coordinate
  bad_sampler_output.gltf   rotation output holds 1 key for 2 input times
valid_triangle.gltf is the defect-free original.
"""
import base64, copy, json, os, struct

HERE = os.path.dirname(os.path.abspath(__file__))


def build(joint_of_v2=1, position1=(1.0, 0.0, 0.0), output_keys=2):
    positions = struct.pack("<9f", 0, 0, 0, *position1, 0, 1, 0)
    joints = struct.pack("<12H", 0, 0, 0, 0, 1, 0, 0, 0, joint_of_v2, 0, 0, 0)
    weights = struct.pack("<12f", 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0)
    ibm = struct.pack("<16f", 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1)
    ibm += struct.pack("<16f", 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -1, 0, 1)
    indices = struct.pack("<3H", 0, 1, 2) + b"\0\0"
    times = struct.pack("<2f", 0.0, 1.0)
    rotations = struct.pack("<8f", 0, 0, 0, 1, 0, 0, 0.70710678, 0.70710678)
    parts = [positions, joints, weights, ibm, indices, times, rotations]
    blob, views, offset = b"", [], 0
    for p in parts:
        views.append({"buffer": 0, "byteOffset": offset, "byteLength": len(p)})
        blob += p
        offset += len(p)
    acc = [
        {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
        {"bufferView": 1, "componentType": 5123, "count": 3, "type": "VEC4"},
        {"bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC4"},
        {"bufferView": 3, "componentType": 5126, "count": 2, "type": "MAT4"},
        {"bufferView": 4, "componentType": 5123, "count": 3, "type": "SCALAR"},
        {"bufferView": 5, "componentType": 5126, "count": 2, "type": "SCALAR"},
        {"bufferView": 6, "componentType": 5126, "count": output_keys, "type": "VEC4"},
    ]
    return {
        "asset": {"version": "2.0", "generator": "tests/data/bad/generate.py"},
        "scene": 0,
        "scenes": [{"nodes": [0, 1]}],
        "nodes": [
            {"name": "mesh", "mesh": 0, "skin": 0},
            {"name": "root", "children": [2]},
            {"name": "tip", "translation": [0, 1, 0]},
        ],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "JOINTS_0": 1, "WEIGHTS_0": 2},
                                    "indices": 4}]}],
        "skins": [{"joints": [1, 2], "inverseBindMatrices": 3}],
        "animations": [{"name": "bend",
                        "samplers": [{"input": 5, "output": 6, "interpolation": "LINEAR"}],
                        "channels": [{"sampler": 0, "target": {"node": 2, "path": "rotation"}}]}],
        "buffers": [{"byteLength": len(blob),
                     "uri": "data:application/octet-stream;base64," +
                            base64.b64encode(blob).decode()}],
        "bufferViews": views,
        "accessors": acc,
    }


def write(name, doc):
    with open(os.path.join(HERE, name), "w") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")


def main():
    write("valid_triangle.gltf", build())
    write("joints_out_of_range.gltf", build(joint_of_v2=5))
    doc = build(); doc["skins"][0]["joints"] = [1, 99]; write("skin_missing_node.gltf", doc)
    doc = build(); doc["nodes"][2]["children"] = [1]; write("node_cycle.gltf", doc)
    for name, uri in (("uri_escape.gltf", "../outside.bin"), ("uri_absolute.gltf", "/etc/passwd")):
        doc = build(); doc["buffers"][0]["uri"] = uri; write(name, doc)
    doc = build()
    blob = base64.b64decode(doc["buffers"][0]["uri"].split(",", 1)[1])
    off = doc["bufferViews"][4]["byteOffset"]
    blob = blob[:off] + struct.pack("<H", 7) + blob[off + 2:]
    doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64.b64encode(blob).decode()
    write("index_out_of_range.gltf", doc)
    doc = build(); doc["accessors"][0]["count"] = 300; write("accessor_overflow.gltf", doc)
    write("nan_position.gltf", build(position1=(float("nan"), 0.0, 0.0)))
    write("bad_sampler_output.gltf", build(output_keys=1))


if __name__ == "__main__":
    main()
