"""Makes torus.ply, the mesh of the torus example: a Blender torus (48 x 16 segments, quads, major radius
1, minor radius 0.35) with vertex colours running round the ring from warm to cool.

    blender -b --factory-startup --python resources/examples/generate_torus_mesh.py
"""
import math
import os

import bpy

bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.mesh.primitive_torus_add(major_segments=48, minor_segments=16, major_radius=1.0, minor_radius=0.35)
torus = bpy.context.active_object
mesh = torus.data
# Blender 3.4's PLY exporter writes the face-corner byte colours, one per vertex.
colors = mesh.color_attributes.new(name="Col", type="BYTE_COLOR", domain="CORNER")
for loop in mesh.loops:
    v = mesh.vertices[loop.vertex_index]
    t = (math.atan2(v.co.y, v.co.x) / math.pi + 1.0) / 2.0  # 0..1 round the ring
    colors.data[loop.index].color = (1.0 - 0.8 * t, 0.35 + 0.4 * math.sin(math.pi * t), 0.2 + 0.8 * t, 1.0)
out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "torus.ply")
bpy.ops.export_mesh.ply(filepath=out, use_ascii=True, use_normals=False, use_uv_coords=False, use_colors=True)
