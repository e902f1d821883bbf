# Run by test_cli_blender inside Blender (`blender -b --factory-startup --python THIS -- ARGS`):
# installs and enables the add-on the way a user does, imports a Keyswarm cache, and writes what
# Blender ended up with into OUT (result.json, raw attribute arrays per frame, a Cycles render),
# for the C++ test to compare with the PLY files and Keyswarm's own PNG. It judges nothing itself.
#
# ARGS: ADDON CACHE FRAME_A FRAME_B OUT OTHER_LAYOUT KEYED BAD_CACHE...
#   OTHER_LAYOUT is a cache whose frame FRAME_A is a PLY in another layout than Keyswarm's;
#   KEYED is a cache rendered through a keyframed perspective camera (settings.camera.keys);
#   each BAD_CACHE is a folder or manifest path the import must refuse; its message is recorded.

import array
import json
import math
import os
import sys

import bpy

addon, cache, frame_a, frame_b, out, other_layout, keyed = sys.argv[sys.argv.index("--") + 1:][:7]
bad_caches = sys.argv[sys.argv.index("--") + 8:]
frame_a, frame_b = int(frame_a), int(frame_b)
result = {}

bpy.ops.preferences.addon_install(filepath=addon)
bpy.ops.preferences.addon_enable(module="keyswarm_cache")
# File > Import lists it.
result["import_menu"] = [f.__module__ for f in bpy.types.TOPBAR_MT_file_import._dyn_ui_initialize()]

# The factory scene's cube, light and camera are not part of the cache.
for obj in list(bpy.data.objects):
    bpy.data.objects.remove(obj)

result["errors"] = []
for bad in bad_caches:
    key = "filepath" if bad.endswith(".json") else "directory"
    try:
        bpy.ops.import_scene.keyswarm_cache(**{key: bad})
        result["errors"].append("")
    except RuntimeError as e:
        result["errors"].append(str(e))
result["objects_after_errors"] = len(bpy.data.objects)

bpy.ops.import_scene.keyswarm_cache(filepath=os.path.join(cache, "manifest.json"))
scene = bpy.context.scene
particles = [o for o in scene.objects if o.type == "MESH"]
result["mesh_objects"] = len(particles)
obj = particles[0]


def dump(tag):
    """The mesh's vertices and point attributes now, as raw native arrays in OUT."""
    mesh = obj.data
    n = len(mesh.vertices)
    info = {"count": n, "faces": len(mesh.polygons), "edges": len(mesh.edges), "attributes": {}}
    co = array.array("f", bytes(12 * n))
    mesh.vertices.foreach_get("co", co)
    arrays = {"position": co}
    for name, field, width, code in (("color", "color", 4, "f"), ("size", "value", 1, "f"),
                                     ("opacity", "value", 1, "f"), ("velocity", "vector", 3, "f"),
                                     ("id", "value", 1, "i")):
        attribute = mesh.attributes[name]
        info["attributes"][name] = [attribute.data_type, attribute.domain]
        values = array.array(code, bytes(4 * width * n))
        attribute.data.foreach_get(field, values)
        arrays[name] = values
    for name, values in arrays.items():
        with open(os.path.join(out, "%s_%s.bin" % (tag, name)), "wb") as f:
            values.tofile(f)
    result[tag] = info


scene.frame_set(frame_a)
dump("frame_a")
scene.frame_set(frame_b)
dump("frame_b")

camera = scene.camera
result["scene"] = {
    "fps": scene.render.fps, "fps_base": scene.render.fps_base,
    "frame_start": scene.frame_start, "frame_end": scene.frame_end,
    "resolution": [scene.render.resolution_x, scene.render.resolution_y,
                   scene.render.resolution_percentage],
    "camera_type": camera.data.type, "ortho_scale": camera.data.ortho_scale,
    "sensor_fit": camera.data.sensor_fit, "camera_location": list(camera.location),
    "camera_rotation": list(camera.rotation_euler),
    "modifiers": [m.type for m in obj.modifiers],
}

# A saved and reopened file still follows the cache: the handler is back after loading.
saved = os.path.join(out, "scene.blend")
bpy.ops.wm.save_as_mainfile(filepath=saved)
bpy.ops.wm.open_mainfile(filepath=saved)
scene = bpy.context.scene
obj = [o for o in scene.objects if o.type == "MESH"][0]
scene.frame_set(frame_a)
dump("reopened_a")

# Render frame B from frame A's state, so the frame handler must run inside the render.
scene.frame_start = scene.frame_end = frame_b
scene.cycles.device = "CPU"
scene.cycles.samples = 16
scene.render.image_settings.file_format = "PNG"
scene.render.filepath = os.path.join(out, "blender_")
bpy.ops.render.render(animation=True)
result["render"] = scene.render.frame_path(frame=frame_b)

# A PLY another tool wrote: the add-on finds the properties by name.
bpy.ops.import_scene.keyswarm_cache(directory=other_layout)
obj = bpy.context.view_layer.objects.active
scene.frame_set(frame_a)
dump("other_layout")

# A frame file that disappears after the import: the object shows no points rather than stale ones.
os.remove(os.path.join(other_layout, "other.ply"))
scene.frame_set(frame_a)
result["points_after_removal"] = len(obj.data.vertices)

# A keyframed perspective camera: Blender's camera at each frame, and a render of frame B through it.
for other in list(bpy.data.objects):
    bpy.data.objects.remove(other)
bpy.ops.import_scene.keyswarm_cache(directory=keyed)
scene = bpy.context.scene
camera = scene.camera
keyed_result = {"camera_type": camera.data.type, "sensor_fit": camera.data.sensor_fit, "frames": {}}
for frame in (frame_a, frame_b):
    scene.frame_set(frame)
    world = camera.matrix_world
    keyed_result["frames"][str(frame)] = {
        "position": list(world.translation), "forward": list(-world.col[2].xyz),
        "up": list(world.col[1].xyz), "fov": math.degrees(camera.data.angle_y)}
scene.frame_start = scene.frame_end = frame_b
scene.render.filepath = os.path.join(out, "keyed_")
bpy.ops.render.render(animation=True)
keyed_result["render"] = scene.render.frame_path(frame=frame_b)
result["keyed"] = keyed_result

with open(os.path.join(out, "result.json"), "w") as f:
    json.dump(result, f, indent=1)
