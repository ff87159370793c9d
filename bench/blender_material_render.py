# Blender's glTF importer on meso's baked material: renders the high mesh with its own
# materials and the low mesh with the material meso baked (--preset gltf), from one camera,
# as Cycles' Diffuse Color pass (albedo, no lighting), for docs/PERFORMANCE.md:
#   blender -b --factory-startup --python bench/blender_material_render.py -- HIGH.glb \
#       LOW.gltf OUT_DIR SIZE
# Writes OUT_DIR/render_high.exr and OUT_DIR/render_low.exr (linear albedo, alpha = coverage).
import math
import os
import sys

import bpy
import numpy

# Debian's Blender 3.4 glTF importer still names numpy.bool, which NumPy 1.24 removed.
if not hasattr(numpy, "bool"):
    numpy.bool = bool

high_path, low_path, out, size = sys.argv[sys.argv.index("--") + 1:]
size = int(size)


def render(path, name):
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.import_scene.gltf(filepath=path)
    objects = [o for o in bpy.context.scene.objects if o.type == "MESH"]
    scene = bpy.context.scene
    camera = bpy.data.objects.new("camera", bpy.data.cameras.new("camera"))
    scene.collection.objects.link(camera)
    # The asset's two parts from the front and a little above (glTF's +Z is Blender's -Y).
    camera.location = (0.6, -4.5, 1.2)
    camera.rotation_euler = (math.radians(76), 0, math.radians(7))
    camera.data.lens = 40
    scene.camera = camera
    scene.render.engine = "CYCLES"
    scene.cycles.device = "CPU"
    scene.cycles.samples = 16
    scene.cycles.use_denoising = False
    scene.render.resolution_x = scene.render.resolution_y = size
    scene.render.film_transparent = True
    layer = scene.view_layers[0]
    layer.use_pass_diffuse_color = True
    scene.use_nodes = True
    tree = scene.node_tree
    tree.nodes.clear()
    layers = tree.nodes.new("CompositorNodeRLayers")
    output = tree.nodes.new("CompositorNodeOutputFile")
    output.base_path = out
    output.format.file_format = "OPEN_EXR"
    output.format.color_mode = "RGBA"
    output.file_slots[0].path = name
    alpha = tree.nodes.new("CompositorNodeSetAlpha")
    tree.links.new(layers.outputs["DiffCol"], alpha.inputs["Image"])
    tree.links.new(layers.outputs["Alpha"], alpha.inputs["Alpha"])
    tree.links.new(alpha.outputs["Image"], output.inputs[0])
    scene.render.filepath = os.path.join(out, name + "_beauty.png")
    bpy.ops.render.render(write_still=True)
    # The file output node appends the frame number.
    os.replace(os.path.join(out, f"{name}0001.exr"), os.path.join(out, f"{name}.exr"))


render(high_path, "render_high")
render(low_path, "render_low")
print("blender-material-render done")
