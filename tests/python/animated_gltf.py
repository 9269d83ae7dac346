"""The animated glTF of the C++ tests (tests/scene/animated_gltf.hpp), for the Python and CLI tests:
node "spinner" (rotation about +y: identity at 1 s, 90 degrees at 3 s) holds node "box" (a unit
cube about the origin whose translation channel gives (1, 0, 0) at 0 s, (1, 2, 0) at 1 s, (1, 2, 4)
at 2 s); node "floor" (a quad 8 x 8 at y = -1) is still. Up to 1 s the box is exactly its corners
plus (1, 2 t, 0).

As a script: animated_gltf.py OUT.gltf [T OUT.obj] writes the glTF, and with T <= 1 the scene
posed at T by hand as an OBJ."""

import base64
import json
import struct
import sys

CORNERS = [((0.5 if i & 1 else -0.5), (0.5 if i & 2 else -0.5), (0.5 if i & 4 else -0.5)) for i in range(8)]
CUBE = [0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
        2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5]
FLOOR = [(-4, -1, -4), (4, -1, -4), (4, -1, 4), (-4, -1, 4)]
QUAD = [0, 2, 1, 0, 3, 2]


def gltf_text():
    buffer = bytearray()
    views = []

    def view(fmt, values):
        offset = len(buffer)
        buffer.extend(struct.pack("<%d%s" % (len(values), fmt), *values))
        views.append({"buffer": 0, "byteOffset": offset, "byteLength": len(buffer) - offset})
        while len(buffer) % 4:
            buffer.append(0)

    h = 0.70710678
    view("f", [c for p in CORNERS for c in p])
    view("H", CUBE)
    view("f", [c for p in FLOOR for c in p])
    view("H", QUAD)
    view("f", [0, 1, 2])
    view("f", [1, 0, 0, 1, 2, 0, 1, 2, 4])
    view("f", [1, 3])
    view("f", [0, 0, 0, 1, 0, h, 0, h])
    accessors = [
        {"bufferView": 0, "componentType": 5126, "count": 8, "type": "VEC3", "min": [-0.5] * 3, "max": [0.5] * 3},
        {"bufferView": 1, "componentType": 5123, "count": 36, "type": "SCALAR"},
        {"bufferView": 2, "componentType": 5126, "count": 4, "type": "VEC3", "min": [-4, -1, -4], "max": [4, -1, 4]},
        {"bufferView": 3, "componentType": 5123, "count": 6, "type": "SCALAR"},
        {"bufferView": 4, "componentType": 5126, "count": 3, "type": "SCALAR", "min": [0], "max": [2]},
        {"bufferView": 5, "componentType": 5126, "count": 3, "type": "VEC3"},
        {"bufferView": 6, "componentType": 5126, "count": 2, "type": "SCALAR", "min": [1], "max": [3]},
        {"bufferView": 7, "componentType": 5126, "count": 2, "type": "VEC4"},
    ]
    return json.dumps({
        "asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0, 2]}],
        "nodes": [{"name": "spinner", "children": [1]}, {"name": "box", "mesh": 0, "translation": [5, 5, 5]},
                  {"name": "floor", "mesh": 1}],
        "meshes": [{"name": "box", "primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]},
                   {"name": "floor", "primitives": [{"attributes": {"POSITION": 2}, "indices": 3}]}],
        "accessors": accessors,
        "animations": [{"name": "move",
                        "samplers": [{"input": 4, "output": 5, "interpolation": "LINEAR"},
                                     {"input": 6, "output": 7, "interpolation": "LINEAR"}],
                        "channels": [{"sampler": 0, "target": {"node": 1, "path": "translation"}},
                                     {"sampler": 1, "target": {"node": 0, "path": "rotation"}}]}],
        "bufferViews": views,
        "buffers": [{"byteLength": len(buffer),
                     "uri": "data:application/octet-stream;base64," + base64.b64encode(bytes(buffer)).decode()}],
    })


def posed_by_hand(t):
    """The soup's positions at t <= 1 s (box corners, then the floor), exact in float32."""
    assert t <= 1
    y = 2 * max(t, 0)
    return [(x + 1, yy + y, z) for x, yy, z in CORNERS] + list(FLOOR)


def obj_text(t):
    lines = ["v %r %r %r" % p for p in posed_by_hand(t)]
    lines += ["f %d %d %d" % tuple(i + 1 for i in CUBE[k:k + 3]) for k in range(0, len(CUBE), 3)]
    lines += ["f %d %d %d" % tuple(i + 9 for i in QUAD[k:k + 3]) for k in range(0, len(QUAD), 3)]
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    with open(sys.argv[1], "w") as f:
        f.write(gltf_text())
    if len(sys.argv) == 4:
        with open(sys.argv[3], "w") as f:
            f.write(obj_text(float(sys.argv[2])))
