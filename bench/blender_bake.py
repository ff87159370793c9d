# Blender's Cycles normal-map bake of the benchmark pair, for bench/bake.sh:
#   blender -b --factory-startup --python bench/blender_bake.py -- HIGH LOW OUT SIZE SAMPLES
# Selected-to-active bake (high selected, low active) with a 0.02 cage extrusion like meso's
# --extrude 0.02, tangent-space normals, denoising off (this Blender build writes zeros with it
# on). Prints "blender-bake import S bake S save S".
import sys
import time

import bpy

high_path, low_path, out_path, size, samples = sys.argv[sys.argv.index("--") + 1:]
size, samples = int(size), int(samples)

t0 = time.time()
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.wm.obj_import(filepath=high_path)
high = bpy.context.selected_objects[0]
bpy.ops.wm.obj_import(filepath=low_path)
low = bpy.context.selected_objects[0]
# The OBJ files carry no normals, which Blender imports as flat shading; meso interpolates
# area-weighted vertex normals, so shade both smooth for the same surfaces.
for o in (high, low):
    for polygon in o.data.polygons:
        polygon.use_smooth = True
t1 = time.time()

scene = bpy.context.scene
scene.render.engine = "CYCLES"
scene.cycles.device = "CPU"
scene.cycles.samples = samples
scene.cycles.use_denoising = False
scene.cycles.use_adaptive_sampling = False
image = bpy.data.images.new("baked", width=size, height=size, float_buffer=False)
image.colorspace_settings.name = "Non-Color"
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
bake = scene.render.bake
bake.use_selected_to_active = True
bake.cage_extrusion = 0.02
bake.margin = 16
bpy.ops.object.bake(type="NORMAL", normal_space="TANGENT", use_selected_to_active=True,
                    cage_extrusion=0.02, margin=16)
t2 = time.time()
image.filepath_raw = out_path
image.file_format = "PNG"
image.save()
t3 = time.time()
print("blender-bake import %.2f bake %.2f save %.2f" % (t1 - t0, t2 - t1, t3 - t2))
