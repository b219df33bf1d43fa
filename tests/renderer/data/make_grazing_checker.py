#!/usr/bin/env python3
"""Writes grazing_checker.gltf: a 200 x 200 floor with a 64 x 64 checkerboard texture
(8-texel checks, sRGB 40 / 230) repeating every 4 units, seen from 0.5 units above it, looking
at the horizon (a camera tilted down by 0.1 rad). Everything is embedded (base64 data URIs).
It shows texture aliasing at a distance: render with `--background 1,1,1`.

Usage: python3 make_grazing_checker.py [OUT.gltf]   (default: next to this script)
"""
import base64
import json
import math
import os
import struct
import sys
import zlib


def png(width, height, rows):
    """8-bit greyscale PNG from a list of byte rows."""
    raw = b"".join(b"\x00" + bytes(r) for r in rows)

    def chunk(kind, data):
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body))

    header = struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(raw, 9))
            + chunk(b"IEND", b""))


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(
        os.path.dirname(os.path.abspath(__file__)), "grazing_checker.gltf")
    n = 64
    rows = [[230 if ((x // 8 + y // 8) % 2) else 40 for x in range(n)] for y in range(n)]
    image = png(n, n, rows)

    x0, x1, z0, z1 = -100.0, 100.0, 2.0, -198.0
    positions = [(x0, 0, z0), (x1, 0, z0), (x1, 0, z1), (x0, 0, z1)]
    normals = [(0, 1, 0)] * 4
    uvs = [(p[0] / 4.0, p[2] / 4.0) for p in positions]
    indices = [0, 1, 2, 0, 2, 3]
    blob = b"".join(struct.pack("<3f", *p) for p in positions)
    blob += b"".join(struct.pack("<3f", *v) for v in normals)
    blob += b"".join(struct.pack("<2f", *t) for t in uvs)
    blob += struct.pack("<6H", *indices) + b"\x00\x00"

    pitch = -0.1  # radians about +X: looking slightly down
    doc = {
        "asset": {"version": "2.0", "generator": "tessera make_grazing_checker.py"},
        "scene": 0,
        "scenes": [{"nodes": [0, 1]}],
        "nodes": [
            {"mesh": 0},
            {"camera": 0, "translation": [0.0, 0.5, 0.0],
             "rotation": [math.sin(pitch / 2), 0.0, 0.0, math.cos(pitch / 2)]},
        ],
        "cameras": [{"type": "perspective",
                     "perspective": {"yfov": 0.6, "znear": 0.01}}],
        "meshes": [{"name": "floor", "primitives": [{
            "attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2},
            "indices": 3, "material": 0}]}],
        "materials": [{"name": "checks", "pbrMetallicRoughness": {
            "baseColorTexture": {"index": 0}, "metallicFactor": 0.0, "roughnessFactor": 1.0}}],
        "textures": [{"source": 0, "sampler": 0}],
        "samplers": [{"wrapS": 10497, "wrapT": 10497}],
        "images": [{"name": "checks",
                    "uri": "data:image/png;base64," + base64.b64encode(image).decode()}],
        "buffers": [{"byteLength": len(blob),
                     "uri": "data:application/octet-stream;base64,"
                            + base64.b64encode(blob).decode()}],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": 48},
            {"buffer": 0, "byteOffset": 48, "byteLength": 48},
            {"buffer": 0, "byteOffset": 96, "byteLength": 32},
            {"buffer": 0, "byteOffset": 128, "byteLength": 12},
        ],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
             "min": [x0, 0, z1], "max": [x1, 0, z0]},
            {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC3"},
            {"bufferView": 2, "componentType": 5126, "count": 4, "type": "VEC2"},
            {"bufferView": 3, "componentType": 5123, "count": 6, "type": "SCALAR"},
        ],
    }
    with open(out, "w") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")


if __name__ == "__main__":
    main()
