#!/usr/bin/env python3
"""Writes the glTF scenes that show the material features of docs/renderer-gltf.md.

    python3 scenes/make_feature_scenes.py [OUT_DIR]     (default: scenes/features)

glass.gltf    a refracting glass sphere (KHR_materials_transmission 1, KHR_materials_ior 1.5,
              KHR_materials_volume with a blue-green attenuation), a rough thin-walled glass
              panel (no volume: thin-walled), on a checkered floor under an area light.
mixed_lights.gltf  a floor with three boxes in the sun (a directional light of 2000 lux) and
              three spot lights of 30000 cd casting pools of light: the mixed light types on
              which light selection is measured (docs/renderer-gltf.md).
foliage.gltf  two leaf cards: alphaMode MASK (cutoff 0.5) with a leaf-shaped alpha texture,
              and BLEND (alpha 0.5), standing on a floor in the sun (a directional light), so
              that their shadows show the alpha too.

Standard library only; buffers and images are embedded as data URIs (one file per scene).
"""
import base64
import json
import math
import os
import struct
import sys
import zlib


def png_rgba(width, height, pixel):
    """An 8-bit RGBA PNG; pixel(x, y) -> (r, g, b, a) in 0..255."""
    rows = b""
    for y in range(height):
        rows += b"\0" + bytes(c for x in range(width) for c in pixel(x, y))

    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data +
                struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(rows, 9)) + chunk(b"IEND", b""))


class Builder:
    def __init__(self):
        self.bin = bytearray()
        self.gltf = {"asset": {"version": "2.0", "generator": "tessera make_feature_scenes.py"},
                     "buffers": [], "bufferViews": [], "accessors": [], "meshes": [],
                     "materials": [], "nodes": [], "scenes": [{"nodes": []}], "scene": 0}

    def view(self, data, target=None):
        while len(self.bin) % 4:
            self.bin += b"\0"
        v = {"buffer": 0, "byteOffset": len(self.bin), "byteLength": len(data)}
        if target:
            v["target"] = target
        self.bin += data
        self.gltf["bufferViews"].append(v)
        return len(self.gltf["bufferViews"]) - 1

    def accessor(self, values, kind, n):
        flat = [c for v in values for c in v] if n > 1 else values
        a = {"bufferView": self.view(struct.pack(f"<{len(flat)}f", *flat), 34962),
             "componentType": 5126, "count": len(values), "type": kind}
        if kind == "VEC3":
            a["min"] = [min(v[i] for v in values) for i in range(3)]
            a["max"] = [max(v[i] for v in values) for i in range(3)]
        self.gltf["accessors"].append(a)
        return len(self.gltf["accessors"]) - 1

    def mesh(self, name, positions, normals, uvs, indices, material, translation=(0, 0, 0)):
        idx = {"bufferView": self.view(struct.pack(f"<{len(indices)}I", *indices), 34963),
               "componentType": 5125, "count": len(indices), "type": "SCALAR"}
        self.gltf["accessors"].append(idx)
        index_accessor = len(self.gltf["accessors"]) - 1
        attributes = {"POSITION": self.accessor(positions, "VEC3", 3),
                      "NORMAL": self.accessor(normals, "VEC3", 3)}
        if uvs:
            attributes["TEXCOORD_0"] = self.accessor(uvs, "VEC2", 2)
        self.gltf["meshes"].append({"name": name, "primitives": [
            {"attributes": attributes, "indices": index_accessor,
             "material": material}]})
        self.node({"mesh": len(self.gltf["meshes"]) - 1, "translation": list(translation)})

    def node(self, node):
        self.gltf["nodes"].append(node)
        self.gltf["scenes"][0]["nodes"].append(len(self.gltf["nodes"]) - 1)

    def material(self, m):
        self.gltf["materials"].append(m)
        return len(self.gltf["materials"]) - 1

    def texture(self, png):
        g = self.gltf
        g.setdefault("images", []).append(
            {"uri": "data:image/png;base64," + base64.b64encode(png).decode()})
        g.setdefault("samplers", [{"wrapS": 10497, "wrapT": 10497}])
        g.setdefault("textures", []).append({"source": len(g["images"]) - 1, "sampler": 0})
        return len(g["textures"]) - 1

    def camera(self, eye, target, yfov):
        # A rotation taking -Z to (target - eye), +Y kept up (a quaternion from the look-at).
        f = [t - e for t, e in zip(target, eye)]
        n = math.sqrt(sum(c * c for c in f))
        f = [c / n for c in f]
        yaw = math.atan2(-f[0], -f[2])
        pitch = math.asin(f[1])
        cy, sy, cp, sp = math.cos(yaw / 2), math.sin(yaw / 2), math.cos(pitch / 2), math.sin(pitch / 2)
        q = [cy * sp, sy * cp, -sy * sp, cy * cp]  # yaw about Y, then pitch about X
        self.gltf["cameras"] = [{"type": "perspective",
                                 "perspective": {"yfov": yfov, "znear": 0.01}}]
        self.node({"camera": 0, "translation": list(eye), "rotation": q})

    def write(self, path):
        self.gltf["buffers"] = [{"byteLength": len(self.bin), "uri": "data:application/octet-stream;base64," +
                                 base64.b64encode(bytes(self.bin)).decode()}]
        tmp = path + ".tmp"
        with open(tmp, "w") as f:
            json.dump(self.gltf, f, indent=1)
        os.replace(tmp, path)


def quad(b, name, corners, material, uv_scale=1.0):
    a, bb, c, d = corners
    e1 = [bb[i] - a[i] for i in range(3)]
    e2 = [d[i] - a[i] for i in range(3)]
    n = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]]
    ln = math.sqrt(sum(x * x for x in n))
    n = [x / ln for x in n]
    uvs = [(0, uv_scale), (uv_scale, uv_scale), (uv_scale, 0), (0, 0)]
    b.mesh(name, [a, bb, c, d], [n] * 4, uvs, [0, 1, 2, 0, 2, 3], material)


def sphere(b, name, centre, radius, material, rings=48, segments=96):
    pos, nrm, idx = [], [], []
    for i in range(rings + 1):
        t = math.pi * i / rings
        for j in range(segments + 1):
            p = 2 * math.pi * j / segments
            n = (math.sin(t) * math.cos(p), math.cos(t), -math.sin(t) * math.sin(p))
            nrm.append(n)
            pos.append(tuple(centre[k] + radius * n[k] for k in range(3)))
    for i in range(rings):
        for j in range(segments):
            a = i * (segments + 1) + j
            c = a + segments + 1
            idx += [a, c, a + 1, a + 1, c, c + 1]  # counter-clockwise seen from outside
    b.mesh(name, pos, nrm, None, idx, material)


def checker(n=8):
    return png_rgba(n, n, lambda x, y: (200, 200, 200, 255) if (x + y) % 2 else (60, 60, 70, 255))


def glass_scene(path):
    b = Builder()
    b.gltf["extensionsUsed"] = ["KHR_materials_transmission", "KHR_materials_ior",
                                "KHR_materials_volume", "KHR_materials_emissive_strength",
                                "KHR_materials_specular"]
    # The floor, wall and lamp are matte (KHR_materials_specular 0: Lambert, as the shipped
    # Cornell box), so that Mitsuba 3's `diffuse` is the same material and the comparison with
    # Mitsuba (docs/renderer-gltf.md) measures the glass, not two different opaque BRDFs.
    matte = {"KHR_materials_specular": {"specularFactor": 0.0}}
    floor = b.material({"name": "checker floor", "pbrMetallicRoughness": {
        "baseColorTexture": {"index": b.texture(checker())}, "metallicFactor": 0.0,
        "roughnessFactor": 1.0}, "extensions": matte})
    wall = b.material({"name": "wall", "pbrMetallicRoughness": {
        "baseColorFactor": [0.75, 0.72, 0.65, 1], "metallicFactor": 0.0, "roughnessFactor": 1.0},
        "extensions": matte})
    glass = b.material({"name": "glass with volume", "pbrMetallicRoughness": {
        "baseColorFactor": [1, 1, 1, 1], "metallicFactor": 0.0, "roughnessFactor": 0.02},
        "extensions": {"KHR_materials_transmission": {"transmissionFactor": 1.0},
                       "KHR_materials_ior": {"ior": 1.5},
                       "KHR_materials_volume": {"thicknessFactor": 1.0,
                                                "attenuationDistance": 0.8,
                                                "attenuationColor": [0.45, 0.8, 0.9]}}})
    frosted = b.material({"name": "frosted thin glass", "doubleSided": True,
        "pbrMetallicRoughness": {"baseColorFactor": [0.95, 0.95, 1, 1], "metallicFactor": 0.0,
                                 "roughnessFactor": 0.35},
        "extensions": {"KHR_materials_transmission": {"transmissionFactor": 1.0}}})
    lamp = b.material({"name": "lamp", "emissiveFactor": [1, 0.95, 0.85],
        "pbrMetallicRoughness": {"baseColorFactor": [0, 0, 0, 1], "metallicFactor": 0.0},
        "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 12.0},
                       "KHR_materials_specular": {"specularFactor": 0.0}}})
    quad(b, "floor", [(-3, 0, 2), (3, 0, 2), (3, 0, -2), (-3, 0, -2)], floor, 6.0)
    quad(b, "back wall", [(-3, 0, -2), (3, 0, -2), (3, 3, -2), (-3, 3, -2)], wall)
    sphere(b, "glass sphere", (-0.6, 0.55, 0.0), 0.55, glass)
    quad(b, "frosted panel", [(0.5, 0, 0.3), (1.5, 0, -0.3), (1.5, 1.2, -0.3), (0.5, 1.2, 0.3)],
         frosted)
    quad(b, "lamp", [(-1, 2.6, 0.8), (1, 2.6, 0.8), (1, 2.6, -0.8), (-1, 2.6, -0.8)][::-1], lamp)
    b.camera((0.0, 1.3, 3.6), (0.0, 0.55, 0.0), 0.6)
    b.write(path)


def leaf(size=128):
    """A leaf: an ellipse with a vein and a few notches, green, alpha 0 outside."""
    def pixel(x, y):
        u, v = (x + 0.5) / size * 2 - 1, (y + 0.5) / size * 2 - 1
        r = (u / 0.55) ** 2 + (v / 0.95) ** 2
        notch = 0.08 * math.sin(12 * v) ** 2
        inside = r < 1.0 - notch and not (abs(u) < 0.03 and v > 0.6)
        vein = abs(u) < 0.025 + 0.01 * (1 - v)
        g = 150 if not vein else 200
        return (40 if not vein else 120, g, 30, 255 if inside or (abs(u) < 0.03 and v > 0.6 and v < 1) else 0)
    return png_rgba(size, size, pixel)


def foliage_scene(path):
    b = Builder()
    b.gltf["extensionsUsed"] = ["KHR_lights_punctual"]
    floor = b.material({"name": "floor", "pbrMetallicRoughness": {
        "baseColorFactor": [0.7, 0.68, 0.62, 1], "metallicFactor": 0.0, "roughnessFactor": 1.0}})
    tex = b.texture(leaf())
    masked = b.material({"name": "leaf MASK", "alphaMode": "MASK", "alphaCutoff": 0.5,
        "doubleSided": True, "pbrMetallicRoughness": {
            "baseColorTexture": {"index": tex}, "metallicFactor": 0.0, "roughnessFactor": 0.7}})
    blended = b.material({"name": "tinted BLEND", "alphaMode": "BLEND", "doubleSided": True,
        "pbrMetallicRoughness": {"baseColorFactor": [0.9, 0.3, 0.2, 0.5], "metallicFactor": 0.0,
                                 "roughnessFactor": 0.7}})
    quad(b, "floor", [(-3, 0, 2), (3, 0, 2), (3, 0, -2), (-3, 0, -2)], floor)
    quad(b, "leaf card", [(-1.6, 0.05, 0.2), (-0.1, 0.05, -0.2), (-0.1, 1.55, -0.2), (-1.6, 1.55, 0.2)],
         masked)
    quad(b, "blend card", [(0.3, 0.05, -0.1), (1.5, 0.05, 0.1), (1.5, 1.25, 0.1), (0.3, 1.25, -0.1)],
         blended)
    b.gltf["extensions"] = {"KHR_lights_punctual": {"lights": [
        {"type": "directional", "color": [1, 0.95, 0.85], "intensity": 2500.0, "name": "sun"}]}}
    # The sun shines along the node's -Z: from behind-left-above towards the front-right floor.
    ang = math.radians(-50)   # pitch down
    yaw = math.radians(200)
    cy, sy, cp, sp = math.cos(yaw / 2), math.sin(yaw / 2), math.cos(ang / 2), math.sin(ang / 2)
    b.node({"extensions": {"KHR_lights_punctual": {"light": 0}},
            "rotation": [cy * sp, sy * cp, -sy * sp, cy * cp]})
    b.camera((0.2, 1.6, 3.4), (0.0, 0.6, 0.0), 0.7)
    b.write(path)


def box(b, name, lo, hi, material):
    x0, y0, z0 = lo
    x1, y1, z1 = hi
    faces = [[(x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1)],
             [(x1, y0, z0), (x0, y0, z0), (x0, y1, z0), (x1, y1, z0)],
             [(x1, y0, z1), (x1, y0, z0), (x1, y1, z0), (x1, y1, z1)],
             [(x0, y0, z0), (x0, y0, z1), (x0, y1, z1), (x0, y1, z0)],
             [(x0, y1, z1), (x1, y1, z1), (x1, y1, z0), (x0, y1, z0)]]
    for i, f in enumerate(faces):
        quad(b, f"{name} {i}", f, material)


def look_rotation(direction):
    """The quaternion turning -Z into `direction` (+Y up where possible)."""
    n = math.sqrt(sum(c * c for c in direction))
    f = [c / n for c in direction]
    yaw = math.atan2(-f[0], -f[2])
    pitch = math.asin(max(-1.0, min(1.0, f[1])))
    cy, sy, cp, sp = math.cos(yaw / 2), math.sin(yaw / 2), math.cos(pitch / 2), math.sin(pitch / 2)
    return [cy * sp, sy * cp, -sy * sp, cy * cp]


def mixed_lights_scene(path):
    b = Builder()
    b.gltf["extensionsUsed"] = ["KHR_lights_punctual"]
    grey = b.material({"name": "grey", "pbrMetallicRoughness": {
        "baseColorFactor": [0.6, 0.6, 0.6, 1], "metallicFactor": 0.0, "roughnessFactor": 1.0}})
    quad(b, "floor", [(-5, 0, 5), (5, 0, 5), (5, 0, -5), (-5, 0, -5)], grey)
    box(b, "box a", (-2.5, 0, -1.5), (-1.5, 1.0, -0.5), grey)
    box(b, "box b", (0.5, 0, -2.5), (1.5, 0.6, -1.5), grey)
    box(b, "box c", (1.8, 0, 0.5), (2.6, 1.4, 1.3), grey)
    lights = [{"type": "directional", "color": [1, 0.95, 0.85], "intensity": 2000.0}]
    spots = [((-1.0, 2.5, 1.0), (1.0, 0.3, 0.2)), ((0.8, 2.5, -0.5), (0.2, 1.0, 0.3)),
             ((-3.0, 2.0, -3.0), (0.3, 0.4, 1.0))]
    for i, (pos, colour) in enumerate(spots):
        lights.append({"type": "spot", "color": list(colour), "intensity": 30000.0,
                       "spot": {"innerConeAngle": 0.15, "outerConeAngle": 0.35}})
    b.gltf["extensions"] = {"KHR_lights_punctual": {"lights": lights}}
    b.node({"extensions": {"KHR_lights_punctual": {"light": 0}},
            "rotation": look_rotation((0.5, -0.6, -0.6))})
    for i, (pos, _) in enumerate(spots):
        b.node({"extensions": {"KHR_lights_punctual": {"light": i + 1}},
                "translation": list(pos), "rotation": look_rotation((0.05, -1.0, 0.02))})
    b.camera((0.0, 5.0, 7.5), (0.0, 0.0, -0.5), 0.75)
    b.write(path)


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "features")
    os.makedirs(out, exist_ok=True)
    glass_scene(os.path.join(out, "glass.gltf"))
    foliage_scene(os.path.join(out, "foliage.gltf"))
    mixed_lights_scene(os.path.join(out, "mixed_lights.gltf"))
    print(f"wrote {out}/glass.gltf, {out}/foliage.gltf, {out}/mixed_lights.gltf")


if __name__ == "__main__":
    main()
