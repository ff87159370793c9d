# Blender's Cycles AO bake of a high/low pair, for the AO comparison in docs/ALGORITHMS.md:
#   blender -b --factory-startup --python bench/blender_ao.py -- HIGH LOW OUT SIZE SAMPLES \
#       DISTANCE EXTRUSION COLORSPACE
# Selected-to-active (high selected, low active; each file's objects joined), cage extrusion
# EXTRUSION like meso's --extrude, AO distance DISTANCE from the world's light settings, one AO
# ray per sample (SAMPLES like meso's --ao-rays). COLORSPACE is the
# baked image's: "Non-Color" stores the AO value itself, "sRGB" (a new image's default) stores
# it through the sRGB curve.
import sys

import bpy

high_path, low_path, out_path, size, samples, distance, extrusion, colorspace = sys.argv[
    sys.argv.index("--") + 1:]
size, samples, distance, extrusion = int(size), int(samples), float(distance), float(extrusion)

bpy.ops.wm.read_factory_settings(use_empty=True)


def import_joined(path):
    # Every object of the file as one (selected-to-active bakes one high and one low object).
    bpy.ops.wm.obj_import(filepath=path)
    objects = list(bpy.context.selected_objects)
    bpy.context.view_layer.objects.active = objects[0]
    if len(objects) > 1:
        bpy.ops.object.join()
    return bpy.context.view_layer.objects.active


high = import_joined(high_path)
for o in bpy.context.view_layer.objects:
    o.select_set(False)
low = import_joined(low_path)
for o in (high, low):
    for polygon in o.data.polygons:
        polygon.use_smooth = True

scene = bpy.context.scene
scene.render.engine = "CYCLES"
scene.cycles.device = "CPU"
scene.cycles.samples = samples
scene.cycles.use_denoising = False
scene.cycles.use_adaptive_sampling = False
if scene.world is None:
    scene.world = bpy.data.worlds.new("world")
scene.world.light_settings.distance = distance
image = bpy.data.images.new("baked", width=size, height=size, float_buffer=False)
image.colorspace_settings.name = colorspace
material = bpy.data.materials.new("bake")
material.use_nodes = True
node = material.node_tree.nodes.new("ShaderNodeTexImage")
node.image = image
material.node_tree.nodes.active = node
low.data.materials.clear()
low.data.materials.append(material)
for o in bpy.context.view_layer.objects:
    o.select_set(False)
high.select_set(True)
low.select_set(True)
bpy.context.view_layer.objects.active = low
bpy.ops.object.bake(type="AO", use_selected_to_active=True, cage_extrusion=extrusion, margin=0)
image.filepath_raw = out_path
image.file_format = "PNG"
image.save()
print("blender-ao done")
