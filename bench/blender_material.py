# Blender's Cycles bakes of a glTF high's material channels into an OBJ low, for meso's
# material maps (docs/PERFORMANCE.md, "Engine-ready materials"):
#   blender -b --factory-startup --python bench/blender_material.py -- HIGH.glb LOW.obj OUT_DIR \
#       SIZE EXTRUSION
# Imports the high with Blender's glTF importer (its materials become Principled BSDFs), bakes
# selected-to-active with cage extrusion EXTRUSION and no margin: ROUGHNESS into a Non-Color
# image (OUT_DIR/blender_roughness.png) and EMIT into an sRGB one (OUT_DIR/blender_emissive.png).
import os
import sys

import bpy
import numpy

# Debian's Blender 3.4 glTF importer still names numpy.bool, which NumPy 1.24 removed.
if not hasattr(numpy, "bool"):
    numpy.bool = bool

high_path, low_path, out, size, extrusion = sys.argv[sys.argv.index("--") + 1:]
size, extrusion = int(size), float(extrusion)
bpy.ops.wm.read_factory_settings(use_empty=True)


def joined(objects):
    objects = [o for o in objects if o.type == "MESH"]
    for o in bpy.context.view_layer.objects:
        o.select_set(o in objects)
    bpy.context.view_layer.objects.active = objects[0]
    if len(objects) > 1:
        bpy.ops.object.join()
    return bpy.context.view_layer.objects.active


bpy.ops.import_scene.gltf(filepath=high_path)
high = joined(list(bpy.context.selected_objects))
bpy.ops.wm.obj_import(filepath=low_path)
low = joined(list(bpy.context.selected_objects))
for polygon in low.data.polygons:
    polygon.use_smooth = True

scene = bpy.context.scene
scene.render.engine = "CYCLES"
scene.cycles.device = "CPU"
scene.cycles.samples = 16
scene.cycles.use_denoising = False
material = bpy.data.materials.new("bake")
material.use_nodes = True
node = material.node_tree.nodes.new("ShaderNodeTexImage")
material.node_tree.nodes.active = node
low.data.materials.clear()
low.data.materials.append(material)
for kind, name, colorspace in (("ROUGHNESS", "roughness", "Non-Color"), ("EMIT", "emissive", "sRGB")):
    image = bpy.data.images.new(name, width=size, height=size, float_buffer=False)
    image.colorspace_settings.name = colorspace
    node.image = image
    for o in bpy.context.view_layer.objects:
        o.select_set(o in (high, low))
    bpy.context.view_layer.objects.active = low
    bpy.ops.object.bake(type=kind, use_selected_to_active=True, cage_extrusion=extrusion,
                        margin=0)
    image.filepath_raw = os.path.join(out, f"blender_{name}.png")
    image.file_format = "PNG"
    image.save()
print("blender-material done")
