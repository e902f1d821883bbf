# Run by test_cli_blender_refusals inside Blender (`blender -b --factory-startup --python THIS --
# ARGS`): installs and enables the add-on, then imports each cache folder and records, for each,
# the message the import raised and what it left in the file: the datablocks (objects, meshes,
# cameras, materials, node groups, worlds) and the scene's frame range, frame rate, resolution and
# camera, before and after. It judges nothing itself.
#
# ARGS: ADDON OUT CACHE...   (the last CACHE is a good one, imported to show the record changes)

import json
import os
import sys

import bpy

args = sys.argv[sys.argv.index("--") + 1:]
addon, out, caches = args[0], args[1], args[2:]

bpy.ops.preferences.addon_install(filepath=addon)
bpy.ops.preferences.addon_enable(module="keyswarm_cache")


def state():
    scene = bpy.context.scene
    return {
        "blocks": {name: sorted(block.name for block in getattr(bpy.data, name))
                   for name in ("objects", "meshes", "cameras", "materials", "node_groups", "worlds")},
        "frame_start": scene.frame_start, "frame_end": scene.frame_end, "frame_current": scene.frame_current,
        "fps": scene.render.fps, "fps_base": scene.render.fps_base,
        "resolution": [scene.render.resolution_x, scene.render.resolution_y],
        "camera": scene.camera.name if scene.camera else "",
        "film_transparent": scene.render.film_transparent,
    }


results = []
for cache in caches:
    before = state()
    try:
        bpy.ops.import_scene.keyswarm_cache(directory=cache)
        message = ""
    except RuntimeError as e:
        message = str(e)
    results.append({"cache": cache, "message": message, "before": before, "after": state()})

with open(os.path.join(out, "refusals.json"), "w") as f:
    json.dump(results, f, indent=1)
