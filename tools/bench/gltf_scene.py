#!/usr/bin/python3
"""Writes the textured glTF benchmark scene of tools/bench/gltf_textures.sh into a folder.

  /usr/bin/python3 tools/bench/gltf_scene.py OUT_DIR [--grid 512]

terrain.gltf (+ .bin, PNG maps): a 512 x 512-quad height field (524,288 triangles) with a
2048^2 base colour, 1024^2 metallic-roughness and normal maps, repeated 8 times across it,
and 24 columns (32-sided, 4 rings) under one parent node, each a child node using the same
mesh (a node hierarchy); sky.exr: a 1024 x 512 equirectangular HDRI (Blender's convention)
with a sky gradient and a 5 x 5-texel sun; textured.yaml (the glTF's materials, the HDRI),
untextured.yaml (the same glTF in one plain material, a constant sky) and path.yaml.
Needs Debian's numpy and python3-openimageio; everything is computed, nothing downloaded.
"""
import argparse
import json
import math
import os
import struct

import numpy as np
import OpenImageIO as oiio


def write_image(path, pixels, fmt):
    h, w, c = pixels.shape
    out = oiio.ImageOutput.create(path)
    spec = oiio.ImageSpec(w, h, c, fmt)
    if fmt == "uint8":
        spec.attribute("oiio:UnassociatedAlpha", 1)
    out.open(path, spec)
    out.write_image(pixels)
    out.close()


def height(x, z):
    return (1.5 * np.sin(0.21 * x) * np.cos(0.17 * z) + 0.6 * np.sin(0.53 * x + 0.31 * z)
            + 0.25 * np.cos(1.3 * x - 0.7 * z))


def terrain(grid, extent):
    s = np.linspace(-extent / 2, extent / 2, grid + 1)
    x, z = np.meshgrid(s, s)
    y = height(x, z)
    e = 1e-3
    dx = (height(x + e, z) - height(x - e, z)) / (2 * e)
    dz = (height(x, z + e) - height(x, z - e)) / (2 * e)
    n = np.stack([-dx, np.ones_like(dx), -dz], -1)
    n /= np.linalg.norm(n, axis=-1, keepdims=True)
    positions = np.stack([x, y, z], -1).reshape(-1, 3).astype(np.float32)
    normals = n.reshape(-1, 3).astype(np.float32)
    u, v = np.meshgrid(np.linspace(0, 8, grid + 1), np.linspace(0, 8, grid + 1))
    uvs = np.stack([u, v], -1).reshape(-1, 2).astype(np.float32)
    i = np.arange(grid)
    a = (i[None, :] + (grid + 1) * i[:, None]).reshape(-1)
    b, c, d = a + 1, a + grid + 1, a + grid + 2
    # Counter-clockwise seen from above (+y): a, c, b and b, c, d.
    indices = np.stack([a, c, b, b, c, d], -1).reshape(-1).astype(np.uint32)
    return positions, normals, uvs, indices


def column(segments=32, rings=4, radius=0.4, tall=3.0):
    angles = np.linspace(0, 2 * math.pi, segments + 1)
    heights = np.linspace(0, tall, rings + 1)
    a, h = np.meshgrid(angles, heights)
    positions = np.stack([radius * np.cos(a), h, -radius * np.sin(a)], -1).reshape(-1, 3)
    normals = np.stack([np.cos(a), 0 * a, -np.sin(a)], -1).reshape(-1, 3)
    uvs = np.stack([a / (2 * math.pi) * 2, h / tall], -1).reshape(-1, 2)
    idx = []
    for r in range(rings):
        for k in range(segments):
            p = r * (segments + 1) + k
            q = p + segments + 1
            idx += [p, p + 1, q, p + 1, q + 1, q]
    return (positions.astype(np.float32), normals.astype(np.float32), uvs.astype(np.float32),
            np.array(idx, dtype=np.uint32))


def maps(folder):
    n = 2048
    y, x = np.mgrid[0:n, 0:n] / n
    bump = (np.sin(2 * math.pi * 6 * x) * np.sin(2 * math.pi * 6 * y) * 0.5
            + 0.25 * np.sin(2 * math.pi * 23 * (x + 0.3 * y)))
    tiles = ((np.floor(x * 8) + np.floor(y * 8)) % 2)[..., None]
    base = (0.35 + 0.25 * tiles) * np.array([0.75, 0.6, 0.4]) + 0.15 * bump[..., None] * np.array([0.4, 0.5, 0.2])
    write_image(os.path.join(folder, "base_color.png"),
                (np.clip(base, 0, 1) * 255).astype(np.uint8), "uint8")
    m = 1024
    y, x = np.mgrid[0:m, 0:m] / m
    tiles = (np.floor(x * 8) + np.floor(y * 8)) % 2
    mr = np.stack([np.zeros_like(x), 0.3 + 0.6 * tiles, 0.0 * tiles + 0.9 * (1 - tiles)], -1)
    write_image(os.path.join(folder, "metallic_roughness.png"), (mr * 255).astype(np.uint8), "uint8")
    bump = np.sin(2 * math.pi * 6 * x) * np.sin(2 * math.pi * 6 * y)
    gy, gx = np.gradient(bump * 0.02 * m / 6)
    nrm = np.stack([-gx, gy, np.ones_like(gx)], -1)  # +y toward the image's top
    nrm /= np.linalg.norm(nrm, axis=-1, keepdims=True)
    write_image(os.path.join(folder, "normal.png"), ((nrm * 0.5 + 0.5) * 255).round().astype(np.uint8), "uint8")


def sky(folder):
    w, h = 1024, 512
    v = (np.arange(h) + 0.5) / h
    theta = v * math.pi
    up = np.cos(theta)[:, None, None]
    zenith, horizon, ground = np.array([0.25, 0.45, 1.0]), np.array([1.0, 0.95, 0.9]), np.array([0.12, 0.1, 0.08])
    t = np.clip(up, 0, 1)
    img = np.where(up > 0, horizon + (zenith - horizon) * t ** 0.5, ground) * np.ones((h, w, 3))
    sun_x, sun_y = int(0.62 * w), int(0.3 * h)
    img[sun_y - 2:sun_y + 3, sun_x - 2:sun_x + 3] = np.array([1.0, 0.95, 0.85]) * 8000.0
    write_image(os.path.join(folder, "sky.exr"), img.astype(np.float32), "float")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("folder")
    parser.add_argument("--grid", type=int, default=512)
    args = parser.parse_args()
    os.makedirs(args.folder, exist_ok=True)
    maps(args.folder)
    sky(args.folder)

    blobs, views, accessors = [], [], []

    def add(array, kind, target=None):
        data = array.tobytes()
        while len(data) % 4:
            data += b"\0"
        offset = sum(len(b) for b in blobs)
        blobs.append(data)
        view = {"buffer": 0, "byteOffset": offset, "byteLength": array.nbytes}
        if target:
            view["target"] = target
        views.append(view)
        accessor = {"bufferView": len(views) - 1,
                    "componentType": 5125 if array.dtype == np.uint32 else 5126,
                    "count": int(array.shape[0]) if array.ndim > 1 else int(array.size),
                    "type": kind}
        if kind == "VEC3" and target == 34962:
            accessor["min"] = array.min(0).tolist()
            accessor["max"] = array.max(0).tolist()
        accessors.append(accessor)
        return len(accessors) - 1

    def primitive(mesh, material):
        p, n, uv, idx = mesh
        return {"attributes": {"POSITION": add(p, "VEC3", 34962), "NORMAL": add(n, "VEC3", 34962),
                               "TEXCOORD_0": add(uv, "VEC2", 34962)},
                "indices": add(idx, "SCALAR", 34963), "material": material}

    meshes = [{"name": "terrain", "primitives": [primitive(terrain(args.grid, 40.0), 0)]},
              {"name": "column", "primitives": [primitive(column(), 1)]}]
    nodes = [{"name": "terrain", "mesh": 0}, {"name": "columns", "translation": [0, 0, 0], "children": []}]
    for k in range(24):
        a = 2 * math.pi * k / 24
        x, z = 12 * math.cos(a), 12 * math.sin(a)
        nodes[1]["children"].append(len(nodes))
        nodes.append({"name": "column%02d" % k, "mesh": 1,
                      "translation": [x, float(height(np.array(x), np.array(z))) - 0.2, z],
                      "rotation": [0, math.sin(a / 2), 0, math.cos(a / 2)]})
    gltf = {
        "asset": {"version": "2.0", "generator": "flypath tools/bench/gltf_scene.py"},
        "scene": 0, "scenes": [{"nodes": [0, 1]}], "nodes": nodes, "meshes": meshes,
        "materials": [
            {"name": "ground", "doubleSided": False,
             "pbrMetallicRoughness": {"baseColorTexture": {"index": 0}, "metallicFactor": 1,
                                      "roughnessFactor": 1, "metallicRoughnessTexture": {"index": 1}},
             "normalTexture": {"index": 2}},
            {"name": "stone", "pbrMetallicRoughness": {"baseColorTexture": {"index": 0},
                                                       "metallicFactor": 0, "roughnessFactor": 0.6}},
        ],
        "textures": [{"source": 0}, {"source": 1}, {"source": 2}],
        "images": [{"uri": "base_color.png"}, {"uri": "metallic_roughness.png"}, {"uri": "normal.png"}],
        "buffers": [{"byteLength": sum(len(b) for b in blobs), "uri": "terrain.bin"}],
        "bufferViews": views, "accessors": accessors,
    }
    with open(os.path.join(args.folder, "terrain.bin"), "wb") as f:
        for b in blobs:
            f.write(b)
    with open(os.path.join(args.folder, "terrain.gltf"), "w") as f:
        json.dump(gltf, f, indent=1)

    common = "render: {width: 1280, height: 720, spp: 16, max_bounces: 4, seed_mode: fixed}\n"
    with open(os.path.join(args.folder, "textured.yaml"), "w") as f:
        f.write(common + "environment: {file: sky.exr}\n"
                "objects:\n  - {type: gltf, name: world, file: terrain.gltf, y_up_to_z_up: true}\n")
    with open(os.path.join(args.folder, "untextured.yaml"), "w") as f:
        f.write(common + "environment: {color: [0.6, 0.7, 0.9]}\n"
                "materials:\n  plain: {color: [0.6, 0.5, 0.4], roughness: 0.8}\n"
                "objects:\n  - {type: gltf, name: world, file: terrain.gltf, y_up_to_z_up: true,"
                " material: plain}\n")
    with open(os.path.join(args.folder, "path.yaml"), "w") as f:
        f.write("fps: 24\nframes: 48\ncurve: {type: bezier, points: [[-18, -18, 4], [-6, -10, 3.5],"
                " [4, -2, 3], [12, 8, 4]]}\ncamera: {fov: 55}\n")
    triangles = 2 * args.grid * args.grid + 24 * 2 * 32 * 4
    print("wrote %s: %d triangles" % (args.folder, triangles))


if __name__ == "__main__":
    main()
