# A two-part asset made in Blender, for meso's attribute maps and its AO comparison:
#   blender -b --factory-startup --python bench/blender_asset.py -- OUT_DIR
# Writes OUT_DIR/high.glb (parts head_high and ball_high; materials "skin" with a generated
# colour-grid texture and a roughness / metallic texture, "paint" with plain factors and an
# emission; a colour attribute), OUT_DIR/high.obj
# (the same surfaces, for Blender's own OBJ-based bakes) and OUT_DIR/low.obj (head_low and
# ball_low, Smart UV Project into one atlas). Both files are Y-up, as glTF is. The ball overlaps the head's cheek, so a bake
# without --match name shows each part's detail on the other.
import math
import os
import sys

import bpy
import bmesh

out = sys.argv[sys.argv.index("--") + 1]
os.makedirs(out, exist_ok=True)
bpy.ops.wm.read_factory_settings(use_empty=True)


def finish(obj, levels, noise):
    bpy.context.view_layer.objects.active = obj
    if levels:
        m = obj.modifiers.new("subdivision", "SUBSURF")
        m.levels = m.render_levels = levels
        bpy.ops.object.modifier_apply(modifier=m.name)
    if noise:
        tex = bpy.data.textures.new(obj.name + "_noise", "CLOUDS")
        tex.noise_scale = 0.08
        m = obj.modifiers.new("displace", "DISPLACE")
        m.texture = tex
        m.strength = noise
        bpy.ops.object.modifier_apply(modifier=m.name)
    for p in obj.data.polygons:
        p.use_smooth = True


def part(kind, name, location, levels, noise):
    if kind == "head":
        bpy.ops.mesh.primitive_monkey_add(size=2, location=location)
    else:
        bpy.ops.mesh.primitive_uv_sphere_add(radius=0.45, segments=24, ring_count=12,
                                             location=location)
    obj = bpy.context.active_object
    obj.name = obj.data.name = name
    finish(obj, levels, noise)
    return obj


# Low parts: one atlas for both.
head_low = part("head", "head_low", (0, 0, 0), 1, 0)
ball_low = part("ball", "ball_low", (1.05, -0.35, -0.25), 0, 0)
for o in bpy.context.view_layer.objects:
    o.select_set(o in (head_low, ball_low))
bpy.context.view_layer.objects.active = head_low
bpy.ops.object.mode_set(mode="EDIT")
bpy.ops.mesh.select_all(action="SELECT")
bpy.ops.uv.smart_project(island_margin=0.02)
bpy.ops.object.mode_set(mode="OBJECT")
bpy.ops.wm.obj_export(filepath=os.path.join(out, "low.obj"), export_selected_objects=True,
                      export_materials=False, export_uv=True, export_normals=True,
                      export_triangulated_mesh=True)

# High parts: subdivided, with clouds displacement for detail.
head_high = part("head", "head_high", (0, 0, 0), 3, 0.02)
ball_high = part("ball", "ball_high", (1.05, -0.35, -0.25), 4, 0.03)
grid = bpy.data.images.new("grid", 512, 512)
grid.generated_type = "COLOR_GRID"
grid.filepath_raw = os.path.join(out, "grid.png")
grid.file_format = "PNG"
grid.save()


# Roughness in G and metallic in B of one data image, as glTF packs them: smooth blobs of
# roughness 0.2 to 0.8 (no thin lines, so that both bakers' filtering agrees), metallic in
# the image's right half.
rough = bpy.data.images.new("rough_metal", 256, 256)
rough.colorspace_settings.name = "Non-Color"  # before the pixels, which a change of it clears
pixels = []
for y in range(256):
    for x in range(256):
        u, v = x / 256, y / 256
        r = 0.5 + 0.3 * math.sin(2 * math.pi * 2 * u) * math.cos(2 * math.pi * 3 * v)
        pixels += [0.0, r, 1.0 if u > 0.5 else 0.0, 1.0]
rough.pixels[:] = pixels
rough.update()
rough.filepath_raw = os.path.join(out, "rough_metal.png")
rough.file_format = "PNG"
rough.save()


def material(name, color, image=None, metal_roughness=None, emission=None):
    m = bpy.data.materials.new(name)
    m.use_nodes = True
    bsdf = m.node_tree.nodes["Principled BSDF"]
    bsdf.inputs["Base Color"].default_value = color
    if image:
        tex = m.node_tree.nodes.new("ShaderNodeTexImage")
        tex.image = image
        m.node_tree.links.new(tex.outputs["Color"], bsdf.inputs["Base Color"])
    if metal_roughness:
        tex = m.node_tree.nodes.new("ShaderNodeTexImage")
        tex.image = metal_roughness
        split = m.node_tree.nodes.new("ShaderNodeSeparateColor")
        m.node_tree.links.new(tex.outputs["Color"], split.inputs["Color"])
        m.node_tree.links.new(split.outputs["Green"], bsdf.inputs["Roughness"])
        m.node_tree.links.new(split.outputs["Blue"], bsdf.inputs["Metallic"])
    else:
        bsdf.inputs["Roughness"].default_value = 0.35
        bsdf.inputs["Metallic"].default_value = 0.0
    if emission:
        bsdf.inputs["Emission"].default_value = emission
        bsdf.inputs["Emission Strength"].default_value = 1.0
    return m


skin = material("skin", (1, 1, 1, 1), grid, metal_roughness=rough)
paint = material("paint", (0.8, 0.15, 0.1, 1), emission=(0.9, 0.3, 0.1, 1))
for o in (head_high, ball_high):
    o.data.materials.append(skin)
    o.data.materials.append(paint)
    # The head's right half (x < 0) and the ball's lower half are painted.
    for p in o.data.polygons:
        c = o.matrix_world @ p.center
        p.material_index = 1 if (c.x < 0 if o is head_high else c.z < -0.25) else 0
    # A colour attribute: a gradient over the position.
    colors = o.data.color_attributes.new("Col", "BYTE_COLOR", "POINT")
    for i, v in enumerate(o.data.vertices):
        p = o.matrix_world @ v.co
        colors.data[i].color = (0.5 + 0.4 * p.x, 0.5 + 0.4 * p.y, 0.5 + 0.4 * p.z, 1)
    # UVs for the texture: Smart UV Project of the high part itself.
    bpy.context.view_layer.objects.active = o
    for x in bpy.context.view_layer.objects:
        x.select_set(x is o)
    bpy.ops.object.mode_set(mode="EDIT")
    bpy.ops.mesh.select_all(action="SELECT")
    bpy.ops.uv.smart_project(island_margin=0.01)
    bpy.ops.object.mode_set(mode="OBJECT")
for x in bpy.context.view_layer.objects:
    x.select_set(x in (head_high, ball_high))
bpy.ops.export_scene.gltf(filepath=os.path.join(out, "high.glb"), export_format="GLB",
                          use_selection=True, export_colors=True, export_apply=True)
bpy.ops.wm.obj_export(filepath=os.path.join(out, "high.obj"), export_selected_objects=True,
                      export_materials=False, export_uv=True, export_normals=True,
                      export_triangulated_mesh=True)
print("asset written to", out)
