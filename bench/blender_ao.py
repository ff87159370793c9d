# Blender's Cycles AO bake of a high/low pair, for the AO comparison in docs/ALGORITHMS.md:
#   blender -b --factory-startup --python bench/blender_ao.py -- HIGH LOW OUT SIZE SAMPLES DISTANCE COLORSPACE
# Selected-to-active (high selected, low active), cage extrusion 0.02 like meso's --extrude
# 0.02, AO distance from the world's light settings, one AO ray per sample. COLORSPACE is the
# baked image's: "Non-Color" stores the AO value itself, "sRGB" (a new image's default) stores
# it through the sRGB curve.
import sys

import bpy

high_path, low_path, out_path, size, samples, distance, colorspace = sys.argv[
    sys.argv.index("--") + 1:]
size, samples, distance = int(size), int(samples), float(distance)

bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.wm.obj_import(filepath=high_path)
high = bpy.context.selected_objects[0]
bpy.ops.wm.obj_import(filepath=low_path)
low = bpy.context.selected_objects[0]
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
bpy.ops.object.bake(type="AO", use_selected_to_active=True, cage_extrusion=0.02, margin=0)
image.filepath_raw = out_path
image.file_format = "PNG"
image.save()
print("blender-ao done")
