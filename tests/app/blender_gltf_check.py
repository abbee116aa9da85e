# Imports a glTF file with Blender's own importer and prints what Blender made of it as one
# JSON line after "FLYPATH_GLTF ": every mesh object (name, world-space vertex positions)
# and every material (blend mode, alpha threshold, back-face culling, the images its node
# tree uses, whether a normal map node is there), one line per file. Run as
#   blender -b --factory-startup --python blender_gltf_check.py -- FILE.gltf ...
import json
import sys

import bpy
import numpy

if not hasattr(numpy, "bool"):  # Blender 3.4's importer still uses numpy.bool
    numpy.bool = bool

def report(path):
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj, do_unlink=True)
    for material in list(bpy.data.materials):
        bpy.data.materials.remove(material)
    for image in list(bpy.data.images):
        bpy.data.images.remove(image)
    bpy.ops.import_scene.gltf(filepath=path)

    objects = []
    for obj in bpy.data.objects:
        if obj.type != "MESH":
            continue
        world = obj.matrix_world
        objects.append({
            "name": obj.name,
            "vertices": [list(world @ v.co) for v in obj.data.vertices],
            "materials": [slot.material.name for slot in obj.material_slots if slot.material],
        })
    materials = []
    for material in bpy.data.materials:
        if not material.use_nodes:
            continue
        images = sorted({node.image.name for node in material.node_tree.nodes
                         if node.type == "TEX_IMAGE" and node.image})
        sizes = sorted({tuple(node.image.size) for node in material.node_tree.nodes
                        if node.type == "TEX_IMAGE" and node.image})
        materials.append({
            "name": material.name,
            "blend_method": material.blend_method,
            "alpha_threshold": material.alpha_threshold,
            "backface_culling": material.use_backface_culling,
            "images": images,
            "image_sizes": [list(s) for s in sizes],
            "normal_map": any(node.type == "NORMAL_MAP" for node in material.node_tree.nodes),
            "mapping": any(node.type == "MAPPING" for node in material.node_tree.nodes),
        })
    print("FLYPATH_GLTF " + json.dumps({"objects": objects, "materials": materials}))


for path in sys.argv[sys.argv.index("--") + 1:]:
    report(path)
