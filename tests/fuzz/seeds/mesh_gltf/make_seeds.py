#!/usr/bin/env python3
"""Writes the seed corpus of the mesh_gltf fuzz target (tests/fuzz/fuzz_mesh_gltf.cpp): small,
self-contained glTF 2.0 files (no external buffers or images) that reach the parts of the
importer a fuzzer would take long to find — node trees with matrix and TRS transforms, 16- and
32-bit indices, a primitive without normals, points and lines, a sparse accessor, materials
with textures and KHR_texture_transform, and a .glb whose BIN chunk holds the buffer and an
embedded PNG. Standard library only:

    /usr/bin/python3 tests/fuzz/seeds/mesh_gltf/make_seeds.py
"""
import base64
import json
import pathlib
import struct
import zlib

HERE = pathlib.Path(__file__).resolve().parent


def png(width, height, rgb):
    """A tiny RGB PNG (one colour), by the PNG specification's chunk layout."""
    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))
    rows = b"".join(b"\x00" + bytes(rgb) * width for _ in range(height))
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b""))


class Buffer:
    def __init__(self):
        self.data = bytearray()
        self.views = []
        self.accessors = []

    def view(self, payload, target=None):
        while len(self.data) % 4:
            self.data.append(0)
        view = {"buffer": 0, "byteOffset": len(self.data), "byteLength": len(payload)}
        if target:
            view["target"] = target
        self.data += payload
        self.views.append(view)
        return len(self.views) - 1

    def accessor(self, fmt, values, component, kind, count, target=None, bounds=False):
        view = self.view(struct.pack("<" + fmt * len(values), *values), target)
        accessor = {"bufferView": view, "componentType": component, "count": count, "type": kind}
        if bounds:
            accessor["min"] = [min(values[i::3]) for i in range(3)]
            accessor["max"] = [max(values[i::3]) for i in range(3)]
        self.accessors.append(accessor)
        return len(self.accessors) - 1


def document(buffer_uri_or_none, with_texture_view=False):
    b = Buffer()
    quad = [-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0]
    position = b.accessor("f", quad, 5126, "VEC3", 4, 34962, bounds=True)
    normal = b.accessor("f", [0, 0, 1] * 4, 5126, "VEC3", 4, 34962)
    uv = b.accessor("f", [0, 1, 1, 1, 1, 0, 0, 0], 5126, "VEC2", 4, 34962)
    indices16 = b.accessor("H", [0, 1, 2, 0, 2, 3], 5123, "SCALAR", 6, 34963)
    tetra = [0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1]
    tetra_position = b.accessor("f", tetra, 5126, "VEC3", 4, 34962, bounds=True)
    indices32 = b.accessor("I", [0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3], 5125, "SCALAR", 12, 34963)
    lines = b.accessor("B", [0, 1, 1, 2], 5121, "SCALAR", 4, 34963)
    # A sparse accessor: the quad's positions with vertex 2 lifted.
    sparse_indices = b.view(struct.pack("<H", 2))
    sparse_values = b.view(struct.pack("<3f", 1, 1, 0.5))
    b.accessors.append({"bufferView": b.accessors[position]["bufferView"], "componentType": 5126,
                        "count": 4, "type": "VEC3", "min": [-1, -1, 0], "max": [1, 1, 0.5],
                        "sparse": {"count": 1,
                                   "indices": {"bufferView": sparse_indices, "componentType": 5123},
                                   "values": {"bufferView": sparse_values}}})
    lifted = len(b.accessors) - 1
    gltf = {
        "asset": {"version": "2.0", "generator": "flypath fuzz seeds"},
        "extensionsUsed": ["KHR_texture_transform", "KHR_materials_emissive_strength"],
        "scene": 0,
        "scenes": [{"nodes": [0, 3]}],
        "nodes": [
            {"name": "root", "children": [1, 2], "translation": [0, 0, 1],
             "rotation": [0, 0.3826834, 0, 0.9238795], "scale": [2, 2, 2]},
            {"name": "quad", "mesh": 0},
            {"name": "tetra", "mesh": 1,
             "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 3, 0, 0, 1]},
            {"name": "lifted", "mesh": 2, "translation": [-3, 0, 0]},
        ],
        "meshes": [
            {"name": "quad", "primitives": [{"attributes": {"POSITION": position, "NORMAL": normal,
                                                            "TEXCOORD_0": uv},
                                             "indices": indices16, "material": 0}]},
            {"name": "tetra", "primitives": [
                {"attributes": {"POSITION": tetra_position}, "indices": indices32, "material": 1},
                {"attributes": {"POSITION": tetra_position}, "indices": lines, "mode": 1},
                {"attributes": {"POSITION": tetra_position}, "mode": 0}]},
            {"name": "lifted", "primitives": [{"attributes": {"POSITION": lifted},
                                               "indices": indices16}]},
        ],
        "materials": [
            {"name": "textured", "doubleSided": False, "alphaMode": "MASK", "alphaCutoff": 0.3,
             "pbrMetallicRoughness": {"baseColorFactor": [1, 0.5, 0.25, 1], "metallicFactor": 0.2,
                                      "roughnessFactor": 0.7},
             "emissiveFactor": [0.1, 0.1, 0.1],
             "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 2}}},
            {"name": "plain", "alphaMode": "BLEND",
             "pbrMetallicRoughness": {"baseColorFactor": [0.2, 0.8, 0.2, 0.5]}},
        ],
    }
    if with_texture_view:
        image_view = b.view(png(2, 2, (200, 120, 40)))
        gltf["images"] = [{"bufferView": image_view, "mimeType": "image/png"}]
        gltf["samplers"] = [{"magFilter": 9729, "minFilter": 9987, "wrapS": 10497, "wrapT": 33648}]
        gltf["textures"] = [{"source": 0, "sampler": 0}]
        gltf["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = {
            "index": 0, "extensions": {"KHR_texture_transform": {"offset": [0.5, 0], "scale": [2, 2],
                                                                  "rotation": 0.5}}}
    while len(b.data) % 4:
        b.data.append(0)
    gltf["bufferViews"] = b.views
    gltf["accessors"] = b.accessors
    gltf["buffers"] = [{"byteLength": len(b.data)}]
    if buffer_uri_or_none is not None:
        gltf["buffers"][0]["uri"] = buffer_uri_or_none(bytes(b.data))
    return gltf, bytes(b.data)


def write_gltf(name):
    gltf, _ = document(lambda data: "data:application/octet-stream;base64," +
                       base64.b64encode(data).decode())
    (HERE / name).write_text(json.dumps(gltf, separators=(",", ":")) + "\n")


def write_glb(name):
    gltf, data = document(None, with_texture_view=True)
    text = json.dumps(gltf, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 4)
    body = (struct.pack("<II", len(text), 0x4E4F534A) + text +
            struct.pack("<II", len(data), 0x004E4942) + data)
    (HERE / name).write_bytes(struct.pack("<III", 0x46546C67, 2, 12 + len(body)) + body)


def write_minimal(name):
    """The smallest useful file: one triangle, no indices, no normals, no material."""
    data = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
    gltf = {"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
            "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
            "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                           "min": [0, 0, 0], "max": [1, 1, 0]}],
            "bufferViews": [{"buffer": 0, "byteLength": 36}],
            "buffers": [{"byteLength": 36, "uri": "data:application/octet-stream;base64," +
                         base64.b64encode(data).decode()}]}
    (HERE / name).write_text(json.dumps(gltf, separators=(",", ":")) + "\n")


if __name__ == "__main__":
    write_gltf("scene_tree.gltf")
    write_glb("scene_tree_texture.glb")
    write_minimal("triangle.gltf")
