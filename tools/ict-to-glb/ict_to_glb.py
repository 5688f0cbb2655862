#!/usr/bin/env python3
"""ict_to_glb: ICT-FaceKit's FaceXModel/ folder as a plain glTF 2.0 binary.

A benchmark input for comparing renderers on a third-party file, not an asset:
every part of the neutral mesh (face, head, mouth, eyes, lashes, ...) in one
primitive with one flat material, and every expression OBJ (55 shapes and the
two pupil dilations: 57 targets; the identity modes are left out) as a dense morph target
with POSITION and NORMAL deltas, named in mesh.extras.targetNames as glTF
exporters do. No facsrig extras (profile, wrinkles, frame node).

  tar -xJf FaceXModel.tar.xz -C /work/cache/ict
  tools/ict-to-glb/ict_to_glb.py /work/cache/ict/FaceXModel /work/cache/ict/ict-plain.glb

Vertices are ICT's own (26,719, one per OBJ `v`; UVs are dropped so no
vertex is split), quads are split into triangles, units go from cm to m.
Needs Python 3 and numpy (Debian: python3-numpy).

--neck-skin adds a glTF skin, as a rigged third-party character has: joints
"neck" (at the neck's cut), "neck_upper" and "head" (at the chin's height),
a chain on the neck's axis, each vertex weighted by its height between the
cut and the chin (quadratic Bernstein weights: the cut stays with "neck",
everything above the chin goes with "head"). A profile turns the head by
rotating those nodes, e.g. {"AU51": {"rotate": [{"node": "head", "axis":
[0, 1, 0], "degrees": 20}, {"node": "neck_upper", "axis": [0, 1, 0],
"degrees": 10}]}}.
"""
import argparse
import json
import pathlib
import struct
import sys

import numpy as np

NEUTRAL = "generic_neutral_mesh.obj"


def fail(msg):
    sys.exit("ict_to_glb: " + msg)


def read_obj(path, with_faces):
    """Positions (n x 3, float64) and, if asked, triangles (m x 3, 0-based)."""
    positions, triangles = [], []
    try:
        lines = path.read_text().splitlines()
    except OSError as e:
        fail(f"{path}: {e.strerror}")
    for lineno, line in enumerate(lines, 1):
        if line.startswith("v "):
            parts = line.split()
            if len(parts) < 4:
                fail(f"{path}:{lineno}: a 'v' line needs 3 coordinates")
            positions.append([float(p) for p in parts[1:4]])
        elif with_faces and line.startswith("f "):
            corners = [int(c.split("/")[0]) - 1 for c in line.split()[1:]]
            if len(corners) < 3:
                fail(f"{path}:{lineno}: a face needs at least 3 corners")
            for k in range(1, len(corners) - 1):  # fan: ICT's faces are convex quads
                triangles.append([corners[0], corners[k], corners[k + 1]])
    if not positions:
        fail(f"{path}: no vertices")
    return np.array(positions), np.array(triangles, dtype=np.uint32)


def vertex_normals(positions, triangles):
    """Area-weighted smooth normals, as a glTF viewer would compute them."""
    a, b, c = (positions[triangles[:, k]] for k in range(3))
    face = np.cross(b - a, c - a)
    n = np.zeros_like(positions)
    for k in range(3):
        np.add.at(n, triangles[:, k], face)
    length = np.linalg.norm(n, axis=1, keepdims=True)
    return np.where(length > 0, n / np.maximum(length, 1e-30), [0.0, 0.0, 1.0])


class Buffer:
    """The glb's one binary chunk, with a bufferView and accessor per array."""

    def __init__(self):
        self.data = bytearray()
        self.views, self.accessors = [], []

    def add(self, array, component, kind, target, with_bounds):
        while len(self.data) % 4:
            self.data += b"\0"
        raw = array.tobytes()
        view = {"buffer": 0, "byteOffset": len(self.data), "byteLength": len(raw)}
        if target is not None:
            view["target"] = target
        self.views.append(view)
        self.data += raw
        acc = {"bufferView": len(self.views) - 1, "componentType": component, "count": int(array.shape[0]), "type": kind}
        if with_bounds:
            acc["min"] = array.min(axis=0).tolist()
            acc["max"] = array.max(axis=0).tolist()
        self.accessors.append(acc)
        return len(self.accessors) - 1

    def vec3(self, array):
        return self.add(array.astype(np.float32), 5126, "VEC3", 34962, True)


def shape_files(folder):
    shapes = sorted(p for p in folder.glob("*.obj") if p.name != NEUTRAL and not p.stem.startswith("identity"))
    if not shapes:
        fail(f"{folder}: no expression OBJs beside {NEUTRAL}")
    return shapes


def neck_skin(buf, neutral):
    """Joints, weights, inverse bind matrices and the joint nodes (indices 1-3)."""
    y = neutral[:, 1]
    cut, top = y.min(), y.max()
    chin = cut + 0.42 * (top - cut)  # ICT's chin sits about this high between the neck's cut and the crown
    low = neutral[y < cut + 0.02 * (top - cut)]
    centre_z = float(low[:, 2].mean()) if len(low) else 0.0
    t = np.clip((y - cut) / (chin - cut), 0.0, 1.0)
    t = t * t * (3 - 2 * t)
    weights = np.stack([(1 - t) ** 2, 2 * t * (1 - t), t * t, np.zeros_like(t)], axis=1).astype(np.float32)
    joints = np.tile(np.array([0, 1, 2, 0], dtype=np.uint16), (len(y), 1))
    heights = [float(cut), float((cut + chin) / 2), float(chin)]
    ibm = np.zeros((3, 16), dtype=np.float32)
    for k, h in enumerate(heights):  # column-major inverse of a move to (0, h, centre_z)
        ibm[k] = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -h, -centre_z, 1]
    attrs = {"JOINTS_0": buf.add(joints, 5123, "VEC4", 34962, False),
             "WEIGHTS_0": buf.add(weights, 5126, "VEC4", 34962, False)}
    skin = {"name": "neck", "joints": [1, 2, 3], "inverseBindMatrices": buf.add(ibm, 5126, "MAT4", None, False)}
    nodes = [{"name": "neck", "translation": [0.0, heights[0], centre_z], "children": [2]},
             {"name": "neck_upper", "translation": [0.0, heights[1] - heights[0], 0.0], "children": [3]},
             {"name": "head", "translation": [0.0, heights[2] - heights[1], 0.0]}]
    return attrs, skin, nodes


def build(folder, scale, material, with_skin=False):
    neutral, triangles = read_obj(folder / NEUTRAL, True)
    neutral *= scale
    normals = vertex_normals(neutral, triangles)
    buf = Buffer()
    attributes = {"POSITION": buf.vec3(neutral), "NORMAL": buf.vec3(normals)}
    indices = buf.add(triangles.reshape(-1), 5125, "SCALAR", 34963, False)
    targets, names = [], []
    for path in shape_files(folder):
        shape, _ = read_obj(path, False)
        if shape.shape != neutral.shape:
            fail(f"{path}: {shape.shape[0]} vertices, the neutral mesh has {neutral.shape[0]}")
        shape *= scale
        dn = vertex_normals(shape, triangles) - normals
        targets.append({"POSITION": buf.vec3(shape - neutral), "NORMAL": buf.vec3(dn)})
        names.append(path.stem)
    gltf = {
        "asset": {"version": "2.0", "generator": "facsrig tools/ict-to-glb (ICT-FaceKit, MIT, (c) 2020 USC ICT)"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"name": "ICTFaceModel", "mesh": 0}],
        "meshes": [{
            "name": "ICTFaceModel",
            "primitives": [{"attributes": attributes, "indices": indices, "material": 0, "targets": targets}],
            "weights": [0.0] * len(targets),
            "extras": {"targetNames": names},
        }],
        "materials": [{
            "name": material,
            "pbrMetallicRoughness": {"baseColorFactor": [0.80, 0.60, 0.50, 1.0], "metallicFactor": 0.0,
                                     "roughnessFactor": 0.6},
        }],
        "buffers": [{"byteLength": len(buf.data)}],
        "bufferViews": buf.views,
        "accessors": buf.accessors,
    }
    if with_skin:
        attrs, skin, nodes = neck_skin(buf, neutral)
        gltf["meshes"][0]["primitives"][0]["attributes"].update(attrs)
        gltf["skins"] = [skin]
        gltf["nodes"][0]["skin"] = 0
        gltf["nodes"] += nodes
        gltf["scenes"][0]["nodes"].append(1)
        gltf["buffers"][0]["byteLength"] = len(buf.data)
        gltf["bufferViews"], gltf["accessors"] = buf.views, buf.accessors
    return gltf, bytes(buf.data), neutral.shape[0], triangles.shape[0], len(names)


def glb(gltf, binary):
    js = json.dumps(gltf, separators=(",", ":")).encode()
    js += b" " * (-len(js) % 4)
    binary += b"\0" * (-len(binary) % 4)
    total = 12 + 8 + len(js) + 8 + len(binary)
    return (struct.pack("<III", 0x46546C67, 2, total) + struct.pack("<II", len(js), 0x4E4F534A) + js +
            struct.pack("<II", len(binary), 0x004E4942) + binary)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("folder", type=pathlib.Path, help="the extracted FaceXModel/ folder")
    ap.add_argument("out", type=pathlib.Path, help="the .glb to write")
    ap.add_argument("--scale", type=float, default=0.01, help="units per ICT unit (ICT is in cm; glTF in m)")
    ap.add_argument("--material", default="skin", help="the one material's name")
    ap.add_argument("--neck-skin", action="store_true", help="add a skin with three neck joints (see above)")
    args = ap.parse_args()
    if not (args.folder / NEUTRAL).is_file():
        fail(f"{args.folder}: no {NEUTRAL} (extract FaceXModel.tar.xz and pass its FaceXModel/ folder)")
    gltf, binary, verts, tris, shapes = build(args.folder, args.scale, args.material, args.neck_skin)
    data = glb(gltf, binary)
    args.out.write_bytes(data)
    print(f"{args.out}: {verts} vertices, {tris} triangles, {shapes} morph targets, {len(data)} bytes")


if __name__ == "__main__":
    main()
