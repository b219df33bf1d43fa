#!/usr/bin/env python3
"""Writes the seed corpus of fuzz_gltf: the shipped scenes made self-contained.

usage: make_seeds.py SCENES_DIR OUT_DIR

For every .gltf under SCENES_DIR whose buffers total at most 256 KiB: an embedded .gltf
(buffers and small images as base64 data URIs; images over 16 KiB replaced by a 1x1 PNG so the
seeds stay small) and a .glb (buffer 0 in the BIN chunk). Plus one synthetic seed that touches
what the shipped scenes do not: normal map without tangents, sparse accessor, triangle strip,
lines, a mirroring node, perspective and orthographic cameras with thin-lens extras, punctual
lights, material extensions and a texture in a buffer view.
"""
import base64
import json
import os
import struct
import sys
import zlib

MAX_BUFFER_BYTES = 256 * 1024
MAX_IMAGE_BYTES = 16 * 1024


def tiny_png(rgba=(128, 128, 255, 255)):
    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data +
                struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))
    raw = b"\x00" + bytes(rgba)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", 1, 1, 8, 6, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


def data_uri(data, mime="application/octet-stream"):
    return "data:%s;base64,%s" % (mime, base64.b64encode(data).decode("ascii"))


def glb(doc, bin_data):
    text = json.dumps(doc, separators=(",", ":")).encode("utf-8")
    text += b" " * (-len(text) % 4)
    bin_data += b"\x00" * (-len(bin_data) % 4)
    out = struct.pack("<4sII", b"glTF", 2, 12 + 8 + len(text) + (8 + len(bin_data) if bin_data else 0))
    out += struct.pack("<II", len(text), 0x4E4F534A) + text
    if bin_data:
        out += struct.pack("<II", len(bin_data), 0x004E4942) + bin_data
    return out


def write_seeds(name, doc, buffers, out_dir):
    embedded = json.loads(json.dumps(doc))
    for i, data in enumerate(buffers):
        embedded["buffers"][i]["uri"] = data_uri(data)
    with open(os.path.join(out_dir, name + ".gltf"), "w") as f:
        json.dump(embedded, f, separators=(",", ":"))
    binary = json.loads(json.dumps(embedded))
    if buffers:
        del binary["buffers"][0]["uri"]
    with open(os.path.join(out_dir, name + ".glb"), "wb") as f:
        f.write(glb(binary, buffers[0] if buffers else b""))


def shipped(scenes_dir, out_dir):
    for root, _, files in sorted(os.walk(scenes_dir)):
        for file in sorted(files):
            if not file.endswith(".gltf"):
                continue
            path = os.path.join(root, file)
            with open(path) as f:
                doc = json.load(f)
            buffers = []
            for b in doc.get("buffers", []):
                if b["uri"].startswith("data:"):  # embedded already (base64 after the comma)
                    buffers.append(base64.b64decode(b["uri"].split(",", 1)[1]))
                    continue
                with open(os.path.join(root, b["uri"]), "rb") as f:
                    buffers.append(f.read())
            if sum(len(b) for b in buffers) > MAX_BUFFER_BYTES:
                continue
            for image in doc.get("images", []):
                if "uri" not in image or image["uri"].startswith("data:"):
                    continue
                with open(os.path.join(root, image["uri"]), "rb") as f:
                    data = f.read()
                if len(data) > MAX_IMAGE_BYTES:
                    data = tiny_png()
                image["uri"] = data_uri(data, "image/png" if data[:4] == b"\x89PNG" else "image/jpeg")
            write_seeds(os.path.splitext(file)[0], doc, buffers, out_dir)


def synthetic(out_dir):
    buf = bytearray()

    def add(fmt, values, target=None):
        while len(buf) % 4:
            buf.append(0)
        offset = len(buf)
        buf.extend(struct.pack("<" + fmt * len(values), *values))
        view = {"buffer": 0, "byteOffset": offset, "byteLength": len(buf) - offset}
        if target:
            view["target"] = target
        views.append(view)
        return len(views) - 1

    views = []
    pos = add("f", [0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0])
    uv = add("f", [0, 1, 1, 1, 1, 0, 0, 0])
    idx = add("H", [0, 1, 2, 0, 2, 3])
    sparse_idx = add("H", [2])
    sparse_val = add("f", [1.5, 1.5, 0.25])
    png = tiny_png()
    image_view = add("B", list(png))
    accessors = [
        {"bufferView": pos, "componentType": 5126, "count": 4, "type": "VEC3",
         "min": [0, 0, 0], "max": [1, 1, 0]},
        {"bufferView": uv, "componentType": 5126, "count": 4, "type": "VEC2"},
        {"bufferView": idx, "componentType": 5123, "count": 6, "type": "SCALAR"},
        {"bufferView": pos, "componentType": 5126, "count": 4, "type": "VEC3",
         "sparse": {"count": 1, "indices": {"bufferView": sparse_idx, "componentType": 5123},
                    "values": {"bufferView": sparse_val}}},
    ]
    doc = {
        "asset": {"version": "2.0"},
        "extensionsUsed": ["KHR_lights_punctual", "KHR_materials_emissive_strength",
                           "KHR_materials_specular", "KHR_materials_ior"],
        "extensions": {"KHR_lights_punctual": {"lights": [
            {"type": "point", "intensity": 10, "color": [1, 0.5, 0.2]},
            {"type": "spot", "intensity": 5, "range": 4,
             "spot": {"innerConeAngle": 0.1, "outerConeAngle": 0.5}},
            {"type": "directional", "intensity": 2}]}},
        "buffers": [{"byteLength": len(buf)}],
        "bufferViews": views,
        "accessors": accessors,
        "images": [{"bufferView": image_view, "mimeType": "image/png"}],
        "samplers": [{"wrapS": 33648, "wrapT": 33071}],
        "textures": [{"source": 0, "sampler": 0}],
        "materials": [{
            "pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.7, 0.6, 1],
                                     "baseColorTexture": {"index": 0},
                                     "metallicRoughnessTexture": {"index": 0}},
            "normalTexture": {"index": 0, "scale": 0.8},
            "emissiveFactor": [1, 1, 1],
            "emissiveTexture": {"index": 0},
            "doubleSided": True,
            "extensions": {
                "KHR_materials_emissive_strength": {"emissiveStrength": 4},
                "KHR_materials_specular": {"specularFactor": 0.5,
                                           "specularColorFactor": [1, 0.9, 0.8],
                                           "specularTexture": {"index": 0}},
                "KHR_materials_ior": {"ior": 1.4}}}],
        "meshes": [{"primitives": [
            {"attributes": {"POSITION": 0, "TEXCOORD_0": 1}, "indices": 2, "material": 0},
            {"attributes": {"POSITION": 3, "TEXCOORD_0": 1}, "mode": 5, "material": 0},
            {"attributes": {"POSITION": 0}, "mode": 1}]}],
        "cameras": [
            {"type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.1},
             "extras": {"aperture": 0.02, "focusDistance": 3}},
            {"type": "orthographic",
             "orthographic": {"xmag": 1, "ymag": 1, "znear": 0, "zfar": 10}}],
        "nodes": [
            {"children": [1, 2], "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, -3, 1]},
            {"mesh": 0, "scale": [-1, 1, 1]},
            {"mesh": 0, "rotation": [0, 0.7071068, 0, 0.7071068], "translation": [2, 0, 0]},
            {"camera": 0, "translation": [0, 0, 2]},
            {"camera": 1},
            {"extensions": {"KHR_lights_punctual": {"light": 0}}, "translation": [0, 2, 0]},
            {"extensions": {"KHR_lights_punctual": {"light": 1}}},
            {"extensions": {"KHR_lights_punctual": {"light": 2}}}],
        "scenes": [{"nodes": [0, 3, 4, 5, 6, 7]}, {"nodes": [2]}],
        "scene": 0,
    }
    write_seeds("synthetic", doc, [bytes(buf)], out_dir)


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    os.makedirs(sys.argv[2], exist_ok=True)
    shipped(sys.argv[1], sys.argv[2])
    synthetic(sys.argv[2])


if __name__ == "__main__":
    main()
