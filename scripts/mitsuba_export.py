#!/usr/bin/env python3
"""Exports a glTF 2.0 scene to Mitsuba 3, for side-by-side benchmarks with `tessera render`.

    python3 scripts/mitsuba_export.py scene.gltf --res 256x256 --spp 64 --max-depth 5 \
        -o out/mitsuba/scene.xml

What is exported, matching what tessera renders:
  * triangle meshes (mode 4) with their node transforms (matrix or TRS, whole hierarchy of the
    default scene), as binary PLY files beside the XML (positions, and normals when present);
  * materials: a matte glTF material (metallic 0 and KHR_materials_specular 0 or
    KHR_materials_ior 1, as the shipped Cornell box asks) becomes `diffuse` with the base colour
    factor; any other becomes `principled` (base colour, metallic, roughness); doubleSided ->
    `twosided`. The base colour texture is exported as a `bitmap` (UVs in the PLY; the factor
    is then dropped, with a warning); other textures are not (factors only);
  * glass (KHR_materials_transmission, _ior, _volume; see dielectric_bsdf_xml): with a volume
    `roughdielectric` and a purely absorbing `homogeneous` interior medium (Beer-Lambert,
    sigma_t = -ln(attenuationColor) / attenuationDistance), the integrator becoming `volpath`;
    thin-walled `gltf_thin_dielectric` (scripts/mitsuba_gltf.py: register it before loading);
    partial transmission as a `blendbsdf` of the two;
  * emission: emissiveFactor * KHR_materials_emissive_strength as an `area` emitter. Mitsuba's
    area lights emit on the front side only, tessera's from both sides of a doubleSided
    material: those get a second, flipped copy a hair behind them with the same emitter and,
    for an opaque material, the same BSDF, so that a ray arriving from behind finds the back's
    emission and reflection in one interaction, as in tessera (transmitting emitters get a
    `null` BSDF on the copy, and rays from behind then skip their real interface too, see
    below: not handled, no compared scene has one). The copy used to have a `null` BSDF
    whatever the material: a ray passing it is re-spawned by Mitsuba with its ray offset,
    about 1e-3 on the Cornell box, while the copy lies 1e-5 of the scene's diagonal (3e-5)
    behind the surface, so the ray started beyond the real surface and went through: the
    light was transparent and black from behind, and the 1 cm gap between the Cornell box's
    light and its ceiling lost its reflector (Mitsuba's image 3% darker at --max-depth 5, 5%
    at 40, and less noisy: scripts/mitsuba_variance.py; --back null keeps the old export);
  * camera: the glTF camera of the default scene (first in node order, like tessera's
    --camera 0), or, when the file has none, the same default camera as tessera
    (renderer/src/camera_setup.cpp: yfov 0.8, looking along -Z at the centre of the bounds,
    the bounds' front face fitted with a 5% margin);
  * integrator `path` (`volpath` when there is a medium) with max_depth = tessera's --max-depth + 1 (Mitsuba counts path
    segments: 1 = emitters seen directly, 2 = direct light; tessera counts bounces: 1 = direct
    light) and rr_depth = tessera's --rr-depth (the same meaning and survival rule on both
    sides: roulette after the BSDF sample of path vertex rr_depth on, 1 = the camera ray's hit);
  * film hdrfilm of the same resolution with a Gaussian filter of stddev 0.5 (tessera's
    --filter gaussian:radius=2,sigma=0.5 exactly; its default Gaussian, sigma 0.5 cut at 1.5
    pixels, nearly: FILTERS below), and the same spp with the Mitsuba sampler that matches
    tessera's --sampler: `independent` for independent, `ldsampler` (padded (0,2)-sequences,
    Kollig and Keller) for sobol, `stratified` for stratified (SAMPLERS below).

Only the Python standard library and numpy are needed for the export (numpy comes with the
Mitsuba wheel); the module's export_scene() is also used by scripts/bench-mitsuba.sh.
"""

import argparse
import base64
import json
import math
import os
import struct
import sys

try:
    import numpy as np
except ImportError:
    sys.exit("mitsuba_export.py: needs numpy: run it with .venv-mitsuba/bin/python "
             "(scripts/bench-mitsuba.sh creates that environment)")

COMPONENT_DTYPES = {5120: np.int8, 5121: np.uint8, 5122: np.int16, 5123: np.uint16,
                    5125: np.uint32, 5126: np.float32}
TYPE_SIZES = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT4": 16}
DEFAULT_YFOV = 0.8  # tessera's Camera::yfov default


class ExportError(Exception):
    pass


def load_gltf(path):
    """Returns (json, [buffer bytes]) for .gltf (external or data-URI buffers) and .glb."""
    with open(path, "rb") as f:
        data = f.read()
    base = os.path.dirname(os.path.abspath(path))
    glb_bin = None
    if data[:4] == b"glTF":
        _, _, length = struct.unpack_from("<III", data, 0)
        offset, doc = 12, None
        while offset < min(length, len(data)):
            chunk_len, chunk_type = struct.unpack_from("<II", data, offset)
            chunk = data[offset + 8: offset + 8 + chunk_len]
            if chunk_type == 0x4E4F534A:
                doc = json.loads(chunk.decode("utf-8"))
            elif chunk_type == 0x004E4942:
                glb_bin = chunk
            offset += 8 + chunk_len
        if doc is None:
            raise ExportError(f"{path}: GLB without a JSON chunk")
    else:
        doc = json.loads(data.decode("utf-8"))
    buffers = []
    for i, b in enumerate(doc.get("buffers", [])):
        uri = b.get("uri")
        if uri is None:
            if glb_bin is None:
                raise ExportError(f"{path}: buffer {i} has no uri and there is no GLB chunk")
            buffers.append(glb_bin)
        elif uri.startswith("data:"):
            buffers.append(base64.b64decode(uri.split(",", 1)[1]))
        else:
            from urllib.parse import unquote
            with open(os.path.join(base, unquote(uri)), "rb") as f:
                buffers.append(f.read())
    return doc, buffers


def read_accessor(doc, buffers, index):
    acc = doc["accessors"][index]
    dtype = np.dtype(COMPONENT_DTYPES[acc["componentType"]])
    ncomp = TYPE_SIZES[acc["type"]]
    count = acc["count"]
    if "bufferView" not in acc:
        return np.zeros((count, ncomp), dtype=dtype)
    view = doc["bufferViews"][acc["bufferView"]]
    buf = buffers[view["buffer"]]
    start = view.get("byteOffset", 0) + acc.get("byteOffset", 0)
    elem = dtype.itemsize * ncomp
    stride = view.get("byteStride", elem)
    if stride == elem:
        out = np.frombuffer(buf, dtype=dtype, count=count * ncomp, offset=start)
        out = out.reshape(count, ncomp)
    else:
        raw = np.frombuffer(buf, dtype=np.uint8, count=(count - 1) * stride + elem, offset=start)
        rows = np.lib.stride_tricks.as_strided(raw, shape=(count, elem), strides=(stride, 1))
        out = np.ascontiguousarray(rows).view(dtype).reshape(count, ncomp)
    if acc.get("normalized"):
        out = out.astype(np.float32) / float(np.iinfo(dtype).max)
    return out


def quat_to_matrix(q):
    x, y, z, w = q
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w), 0],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w), 0],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y), 0],
        [0, 0, 0, 1]], dtype=np.float64)


def node_matrix(node):
    if "matrix" in node:
        return np.array(node["matrix"], dtype=np.float64).reshape(4, 4).T  # column-major
    t = np.eye(4)
    t[:3, 3] = node.get("translation", [0, 0, 0])
    r = quat_to_matrix(node.get("rotation", [0, 0, 0, 1]))
    s = np.diag(list(node.get("scale", [1, 1, 1])) + [1])
    return t @ r @ s


def traverse(doc):
    """Yields (node, world matrix) for every node of the default scene, depth first."""
    scene_index = doc.get("scene", 0)
    scenes = doc.get("scenes", [])
    roots = scenes[scene_index]["nodes"] if scenes else range(len(doc.get("nodes", [])))
    stack = [(n, np.eye(4)) for n in reversed(list(roots))]
    while stack:
        index, parent = stack.pop()
        node = doc["nodes"][index]
        world = parent @ node_matrix(node)
        yield node, world
        for child in reversed(node.get("children", [])):
            stack.append((child, world))


def write_ply(path, positions, normals, faces, uvs=None):
    n, m = len(positions), len(faces)
    header = ["ply", "format binary_little_endian 1.0", f"element vertex {n}",
              "property float x", "property float y", "property float z"]
    if normals is not None:
        header += ["property float nx", "property float ny", "property float nz"]
    if uvs is not None:
        header += ["property float u", "property float v"]
    header += [f"element face {m}", "property list uchar int vertex_indices", "end_header"]
    verts = positions.astype("<f4")
    if normals is not None:
        verts = np.hstack([verts, normals.astype("<f4")])
    if uvs is not None:
        verts = np.hstack([verts, uvs.astype("<f4")])
    face_rec = np.zeros(m, dtype=[("n", "u1"), ("i", "<i4", 3)])
    face_rec["n"] = 3
    face_rec["i"] = faces
    with open(path, "wb") as f:
        f.write(("\n".join(header) + "\n").encode("ascii"))
        f.write(np.ascontiguousarray(verts).tobytes())
        f.write(face_rec.tobytes())


def material_params(doc, index):
    if index is None:
        return {"base": [1, 1, 1], "matte": True, "metallic": 1.0, "roughness": 1.0,
                "double_sided": False, "emission": [0, 0, 0], "transmission": 0.0,
                "ior": 1.5, "volume": None, "texture": None}
    mat = doc["materials"][index]
    pbr = mat.get("pbrMetallicRoughness", {})
    ext = mat.get("extensions", {})
    metallic = float(pbr.get("metallicFactor", 1.0))
    roughness = float(pbr.get("roughnessFactor", 1.0))
    specular = float(ext.get("KHR_materials_specular", {}).get("specularFactor", 1.0))
    ior = float(ext.get("KHR_materials_ior", {}).get("ior", 1.5))
    strength = float(ext.get("KHR_materials_emissive_strength", {}).get("emissiveStrength", 1.0))
    emission = [strength * float(c) for c in mat.get("emissiveFactor", [0, 0, 0])]
    transmission = float(ext.get("KHR_materials_transmission", {}).get("transmissionFactor", 0.0))
    if "transmissionTexture" in ext.get("KHR_materials_transmission", {}):
        print(f"mitsuba_export.py: material {index}: transmissionTexture not exported "
              "(factor only)", file=sys.stderr)
    # glTF: thin-walled unless KHR_materials_volume gives a thickness > 0 (tessera's rule).
    volume = None
    vol = ext.get("KHR_materials_volume")
    if vol is not None and float(vol.get("thicknessFactor", 0.0)) > 0.0:
        colour = [float(c) for c in vol.get("attenuationColor", [1, 1, 1])]
        distance = float(vol.get("attenuationDistance", math.inf))
        # tessera: sigma = -ln(attenuationColor) / attenuationDistance (0 at infinite distance)
        sigma = [0.0 if not math.isfinite(distance) or c >= 1.0 else
                 -math.log(max(c, 1e-30)) / distance for c in colour]
        volume = {"sigma": sigma}
    texture = None
    if "baseColorTexture" in pbr:
        texture = int(pbr["baseColorTexture"]["index"])
    return {"base": [float(c) for c in pbr.get("baseColorFactor", [1, 1, 1, 1])[:3]],
            "matte": metallic == 0.0 and (specular == 0.0 or ior == 1.0),
            "metallic": metallic, "roughness": roughness,
            "double_sided": bool(mat.get("doubleSided", False)), "emission": emission,
            "transmission": min(max(transmission, 0.0), 1.0), "ior": ior, "volume": volume,
            "texture": texture}


def export_texture(doc, buffers, gltf_path, texture, out_dir, tex_dir, cache):
    """Writes the image of glTF texture `texture` beside the XML; returns its relative path."""
    if texture in cache:
        return cache[texture]
    tex = doc["textures"][texture]
    image = doc["images"][tex["source"]]
    mime = image.get("mimeType", "")
    if "uri" in image and image["uri"].startswith("data:"):
        header, payload = image["uri"].split(",", 1)
        data, mime = base64.b64decode(payload), header[5:].split(";")[0]
    elif "uri" in image:
        from urllib.parse import unquote
        with open(os.path.join(os.path.dirname(os.path.abspath(gltf_path)),
                               unquote(image["uri"])), "rb") as f:
            data = f.read()
        mime = mime or ("image/png" if image["uri"].lower().endswith(".png") else "image/jpeg")
    else:
        view = doc["bufferViews"][image["bufferView"]]
        start = view.get("byteOffset", 0)
        data = bytes(buffers[view["buffer"]][start:start + view["byteLength"]])
    suffix = ".png" if mime == "image/png" else ".jpg"
    path = os.path.join(tex_dir, f"texture{texture:03d}{suffix}")
    with open(path, "wb") as f:
        f.write(data)
    sampler = doc.get("samplers", [{}])[tex["sampler"]] if "sampler" in tex else {}
    wrap = {33071: "clamp", 33648: "mirror", 10497: "repeat"}.get(sampler.get("wrapS", 10497),
                                                                   "repeat")
    cache[texture] = (os.path.relpath(path, out_dir), wrap)
    return cache[texture]


def colour_xml(name, p, tex):
    """An rgb value, or the base colour texture (glTF: sRGB; Mitsuba decodes 8-bit PNG/JPEG as
    sRGB too). The factor is not multiplied in when there is a texture (Mitsuba's bitmap has no
    scale for colours): the exporter says so."""
    if tex is None:
        return f'<rgb name="{name}" value="{", ".join(f"{c:.6g}" for c in p["base"])}"/>'
    rel, wrap = tex
    return (f'<texture type="bitmap" name="{name}"><string name="filename" value="{rel}"/>'
            f'<string name="filter_type" value="bilinear"/>'
            f'<string name="wrap_mode" value="{wrap}"/></texture>')


def opaque_bsdf_xml(p, tex):
    if p["matte"]:
        inner = f'<bsdf type="diffuse">{colour_xml("reflectance", p, tex)}</bsdf>'
    else:
        inner = (f'<bsdf type="principled">{colour_xml("base_color", p, tex)}'
                 f'<float name="metallic" value="{p["metallic"]:.6g}"/>'
                 f'<float name="roughness" value="{max(p["roughness"], 1e-3):.6g}"/></bsdf>')
    if p["double_sided"]:
        return f'<bsdf type="twosided">{inner}</bsdf>'
    return inner


def dielectric_bsdf_xml(p, thin="plugin"):
    """tessera's dielectric interface (bsdf.h): GGX of alpha = max(roughness^2, 1e-3), exact
    Fresnel at the IOR against a vacuum (ext_ior 1: Mitsuba's default is air, 1.000277),
    transmission tinted by the base colour. Refracting (a volume): `roughdielectric`.
    Thin-walled: tessera's (and glTF's) thin sheet transmits along the reflected direction
    mirrored through the surface, with a single interface's Fresnel; Mitsuba has no such
    plugin (its `thindielectric` is smooth and sums the slab's inner reflections), so the
    exporter writes `gltf_thin_dielectric`, the same formula as a Python plugin
    (scripts/mitsuba_gltf.py, registered by the scripts that load these scenes)."""
    alpha = max(p["roughness"] ** 2, 1e-3)
    tint = ", ".join(f"{c:.6g}" for c in p["base"])
    if p["volume"] is None and thin == "builtin":
        # Mitsuba's own thin sheet, for measuring how far it is from glTF's (docs): smooth,
        # slab reflectance 2R / (1 + R).
        return (f'<bsdf type="thindielectric"><float name="int_ior" value="{p["ior"]:.6g}"/>'
                f'<float name="ext_ior" value="1"/>'
                f'<rgb name="specular_transmittance" value="{tint}"/></bsdf>')
    if p["volume"] is None:
        return (f'<bsdf type="gltf_thin_dielectric"><float name="alpha" value="{alpha:.6g}"/>'
                f'<float name="eta" value="{p["ior"]:.6g}"/>'
                f'<rgb name="tint" value="{tint}"/></bsdf>')
    return (f'<bsdf type="roughdielectric"><string name="distribution" value="ggx"/>'
            f'<float name="alpha" value="{alpha:.6g}"/>'
            f'<float name="int_ior" value="{p["ior"]:.6g}"/><float name="ext_ior" value="1"/>'
            f'<rgb name="specular_transmittance" value="{tint}"/></bsdf>')


def bsdf_xml(p, tex=None, thin="plugin"):
    # tessera: f = (1 - tw) f_opaque + tw f_dielectric, tw = (1 - metallic) transmission.
    tw = (1.0 - min(max(p["metallic"], 0.0), 1.0)) * p.get("transmission", 0.0)
    if tw <= 0.0:
        return opaque_bsdf_xml(p, tex)
    if tw >= 1.0:
        return dielectric_bsdf_xml(p, thin)
    q = dict(p, metallic=min(1.0, p["metallic"] / (1.0 - tw)))
    return (f'<bsdf type="blendbsdf"><float name="weight" value="{tw:.6g}"/>'
            f'{opaque_bsdf_xml(q, tex)}{dielectric_bsdf_xml(p, thin)}</bsdf>')


def default_camera(lo, hi, aspect):
    """tessera's DefaultCamera (renderer/src/camera_setup.cpp): origin and forward/up."""
    centre, half = 0.5 * (lo + hi), 0.5 * (hi - lo)
    tan_half = math.tan(0.5 * DEFAULT_YFOV)
    fit = 1.05 * max(half[1] / tan_half, half[0] / (tan_half * aspect))
    distance = half[2] + max(fit, 1e-3 * max(half[0], half[1], half[2], 1e-3))
    origin = centre + np.array([0.0, 0.0, distance])
    return origin, np.array([0.0, 0.0, -1.0]), np.array([0.0, 1.0, 0.0]), DEFAULT_YFOV


# tessera --filter -> Mitsuba's rfilter. Mitsuba's gaussian (stddev 0.5) is cut at 4 stddev = 2
# pixels, minus its value there: tessera's gaussian:radius=2,sigma=0.5 is the same filter (what
# the side-by-side benchmark uses). tessera's default Gaussian (sigma 0.5) is cut at 1.5
# pixels: mapped to the same Mitsuba filter, the effective number of samples per pixel for
# white noise differs by 5% (2.97 against 3.13 pixels' worth).
MITSUBA_GAUSSIAN = '<rfilter type="gaussian"><float name="stddev" value="0.5"/></rfilter>'
FILTERS = {"gaussian": MITSUBA_GAUSSIAN,
           "gaussian:radius=2,sigma=0.5": MITSUBA_GAUSSIAN,
           "box": '<rfilter type="box"/>'}

# tessera --sampler -> the Mitsuba 3 sampler built on the same idea.
SAMPLERS = {"independent": "independent", "sobol": "ldsampler", "stratified": "stratified"}


def export_scene(gltf_path, width, height, spp, max_depth, out_xml, sampler="independent",
                 rr_depth=5, thin="plugin", filter_name="gaussian", back_bsdf_mode="bsdf"):
    """Writes out_xml (+ PLY meshes beside it); returns a short summary dict."""
    doc, buffers = load_gltf(gltf_path)
    out_dir = os.path.dirname(os.path.abspath(out_xml))
    mesh_dir = os.path.join(out_dir, os.path.splitext(os.path.basename(out_xml))[0] + "-meshes")
    os.makedirs(mesh_dir, exist_ok=True)
    shapes, camera, media, textures = [], None, {}, {}
    lo, hi = np.full(3, np.inf), np.full(3, -np.inf)
    triangles = emitters = 0
    for node, world in traverse(doc):
        if "camera" in node and camera is None:
            camera = (doc["cameras"][node["camera"]], world)
        if "mesh" not in node:
            continue
        normal_matrix = np.linalg.inv(world[:3, :3]).T
        for k, prim in enumerate(doc["meshes"][node["mesh"]]["primitives"]):
            if prim.get("mode", 4) != 4:
                continue
            pos = read_accessor(doc, buffers, prim["attributes"]["POSITION"]).astype(np.float64)
            pos = pos @ world[:3, :3].T + world[:3, 3]
            nrm = None
            if "NORMAL" in prim["attributes"]:
                nrm = read_accessor(doc, buffers, prim["attributes"]["NORMAL"]).astype(np.float64)
                nrm = nrm @ normal_matrix.T
                nrm /= np.maximum(np.linalg.norm(nrm, axis=1, keepdims=True), 1e-30)
            if "indices" in prim:
                idx = read_accessor(doc, buffers, prim["indices"]).astype(np.int64).reshape(-1)
            else:
                idx = np.arange(len(pos), dtype=np.int64)
            faces = idx[: len(idx) // 3 * 3].reshape(-1, 3)
            if len(faces) == 0:
                continue
            lo, hi = np.minimum(lo, pos.min(axis=0)), np.maximum(hi, pos.max(axis=0))
            ply = os.path.join(mesh_dir, f"shape{len(shapes):05d}.ply")
            p = material_params(doc, prim.get("material"))
            tex, uvs = None, None
            if p["texture"] is not None and "TEXCOORD_0" in prim["attributes"]:
                tex = export_texture(doc, buffers, gltf_path, p["texture"], out_dir, mesh_dir,
                                     textures)
                uvs = read_accessor(doc, buffers, prim["attributes"]["TEXCOORD_0"])
                uvs = uvs.astype(np.float64)
                if max(p["base"]) != 1.0 or min(p["base"]) != 1.0:
                    print(f"mitsuba_export.py: material {prim.get('material')}: base colour "
                          "factor times a texture: only the texture is exported", file=sys.stderr)
            write_ply(ply, pos, nrm, faces.astype(np.int32), uvs)
            interior = ""
            if p["volume"] is not None and p["transmission"] > 0.0:
                # Beer-Lambert inside: a purely absorbing homogeneous medium (volpath).
                key = prim.get("material")
                if key not in media:
                    sig = ", ".join(f"{c:.9g}" for c in p["volume"]["sigma"])
                    media[key] = (f'  <medium type="homogeneous" id="medium{key}">'
                                  f'<rgb name="sigma_t" value="{sig}"/>'
                                  f'<rgb name="albedo" value="0, 0, 0"/></medium>')
                interior = f'<ref name="interior" id="medium{key}"/>'
            emitter = ""
            if max(p["emission"]) > 0:
                rgb = ", ".join(f"{c:.6g}" for c in p["emission"])
                emitter = f'<emitter type="area"><rgb name="radiance" value="{rgb}"/></emitter>'
                emitters += 1
            rel = os.path.relpath(ply, out_dir)
            face_normals = "false" if nrm is not None else "true"
            shapes.append(f'  <shape type="ply"><string name="filename" value="{rel}"/>'
                          f'<boolean name="face_normals" value="{face_normals}"/>'
                          f'{bsdf_xml(p, tex, thin)}{interior}{emitter}</shape>')
            triangles += len(faces)
            if emitter and p["double_sided"]:
                # tessera lets a double-sided emissive material emit from both sides; Mitsuba's
                # area emitter is one-sided. Add the back: the same triangles, flipped, moved
                # a hair behind the surface, with the same BSDF for opaque materials (rays
                # from behind reflect off the copy). A null BSDF (transmitting materials, or
                # back_bsdf_mode="null") is passed with Mitsuba's ray offset, which is larger
                # than the hair: the ray then skips the real surface too.
                e0, e1 = pos[faces[:, 1]] - pos[faces[:, 0]], pos[faces[:, 2]] - pos[faces[:, 0]]
                fn = np.cross(e0, e1)
                fn /= np.maximum(np.linalg.norm(fn, axis=1, keepdims=True), 1e-30)
                vn = np.zeros_like(pos)
                np.add.at(vn, faces.reshape(-1), np.repeat(fn, 3, axis=0))
                vn /= np.maximum(np.linalg.norm(vn, axis=1, keepdims=True), 1e-30)
                eps = 1e-5 * max(float(np.linalg.norm(pos.max(axis=0) - pos.min(axis=0))), 1e-3)
                back = os.path.join(mesh_dir, f"shape{len(shapes):05d}-back.ply")
                write_ply(back, pos - eps * vn, None if nrm is None else -nrm,
                          faces[:, ::-1].astype(np.int32), uvs)
                rel = os.path.relpath(back, out_dir)
                opaque = (1.0 - min(max(p["metallic"], 0.0), 1.0)) * p["transmission"] <= 0.0
                back_bsdf = (bsdf_xml(p, tex, thin) if opaque and back_bsdf_mode == "bsdf"
                             else '<bsdf type="null"/>')
                shapes.append(f'  <shape type="ply"><string name="filename" value="{rel}"/>'
                              f'<boolean name="face_normals" value="{face_normals}"/>'
                              f'{back_bsdf}{emitter}</shape>')
                emitters += 1
    if not shapes:
        raise ExportError(f"{gltf_path}: no triangle meshes")
    aspect = width / height
    if camera is not None and camera[0].get("type", "perspective") == "perspective":
        cam, world = camera
        yfov = float(cam["perspective"]["yfov"])
        origin = world[:3, 3]
        forward = world[:3, :3] @ np.array([0.0, 0.0, -1.0])
        up = world[:3, :3] @ np.array([0.0, 1.0, 0.0])
    else:
        origin, forward, up, yfov = default_camera(lo, hi, aspect)
    target = origin + forward / np.linalg.norm(forward)
    vec = lambda v: ", ".join(f"{c:.9g}" for c in v)  # noqa: E731
    xml = f"""<scene version="3.0.0">
  <!-- exported from {os.path.basename(gltf_path)} by scripts/mitsuba_export.py -->
  <integrator type="{"volpath" if media else "path"}">
    <integer name="max_depth" value="{max_depth + 1}"/>
    <integer name="rr_depth" value="{rr_depth}"/>
  </integrator>
  <sensor type="perspective">
    <float name="fov" value="{math.degrees(yfov):.9g}"/>
    <string name="fov_axis" value="y"/>
    <float name="near_clip" value="{max(1e-4 * np.linalg.norm(hi - lo), 1e-6):.6g}"/>
    <transform name="to_world"><lookat origin="{vec(origin)}" target="{vec(target)}" up="{vec(up)}"/></transform>
    <sampler type="{SAMPLERS[sampler]}"><integer name="sample_count" value="{spp}"/></sampler>
    <film type="hdrfilm">
      <integer name="width" value="{width}"/><integer name="height" value="{height}"/>
      {FILTERS[filter_name]}
    </film>
  </sensor>
{chr(10).join(list(media.values()) + shapes)}
</scene>
"""
    with open(out_xml, "w") as f:
        f.write(xml)
    return {"shapes": len(shapes), "triangles": triangles, "emitters": emitters,
            "camera": "glTF" if camera is not None else "tessera default",
            "media": len(media)}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("scene", help="glTF 2.0 file (.gltf or .glb)")
    ap.add_argument("--res", default="256x256", help="WIDTHxHEIGHT (default 256x256)")
    ap.add_argument("--spp", type=int, default=64, help="samples per pixel (default 64)")
    ap.add_argument("--max-depth", type=int, default=5,
                    help="tessera's --max-depth (bounces; default 5)")
    ap.add_argument("--rr-depth", type=int, default=5,
                    help="tessera's --rr-depth = Mitsuba's rr_depth (default 5)")
    ap.add_argument("--sampler", default="independent", choices=sorted(SAMPLERS),
                    help="tessera's --sampler; exported as its Mitsuba counterpart")
    ap.add_argument("--thin", default="plugin", choices=["plugin", "builtin"],
                    help="thin-walled glass as glTF's (the gltf_thin_dielectric plugin, default) "
                         "or as Mitsuba's own smooth thindielectric (to measure the difference)")
    ap.add_argument("--filter", default="gaussian", choices=sorted(FILTERS),
                    help="tessera's --filter (gaussian: stddev 0.5 on both sides, cut at 1.5 and "
                         "2 pixels; gaussian:radius=2,sigma=0.5: the same filter; box: a pixel)")
    ap.add_argument("--back", default="bsdf", choices=["bsdf", "null"],
                    help="BSDF of the back copy of a two-sided emitter: the material's (default) "
                         "or null (the old export: rays from behind pass through the light)")
    ap.add_argument("-o", "--output", required=True, help="Mitsuba XML scene to write")
    a = ap.parse_args()
    try:
        w, h = (int(v) for v in a.res.lower().split("x"))
        if w <= 0 or h <= 0 or a.spp <= 0 or a.max_depth < 0 or a.rr_depth < 1:
            raise ValueError
    except ValueError:
        sys.exit(f"mitsuba_export.py: --res/--spp/--max-depth: bad value ({a.res}, {a.spp}, "
                 f"{a.max_depth})")
    try:
        info = export_scene(a.scene, w, h, a.spp, a.max_depth, a.output, a.sampler, a.rr_depth,
                            a.thin, a.filter, a.back)
    except (OSError, ExportError, KeyError, json.JSONDecodeError) as e:
        sys.exit(f"mitsuba_export.py: {e}")
    print(f"{a.output}: {info['shapes']} shapes, {info['triangles']} triangles, "
          f"{info['emitters']} emitters, camera: {info['camera']}")


if __name__ == "__main__":
    main()
