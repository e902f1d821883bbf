#!/usr/bin/env bash
# Renders the picture of tutorial 9 (docs/tutorials.md, "Finish in Blender") with Blender from a
# Keyswarm cache, following the tutorial's steps: `keyswarm render --ply` writes the cache, Blender
# (headless, a scratch HOME so your own preferences stay untouched) installs and enables the add-on
# from this source tree, imports the cache, goes to frame 127, turns on motion blur and a Fog Glow
# glare in the compositor, and renders with Cycles.
# Usage: docs/images/render_blender_tutorial.sh [path/to/keyswarm]   (default: build/bin/keyswarm;
# needs blender, about a minute on two cores)
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
keyswarm=$(realpath "${1:-$top/build/bin/keyswarm}")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

"$keyswarm" render "$top/resources/examples/howdy.keyswarm" -o "$work/howdy-cache" \
    --frames 100-210 --size 960x540 --ply --progress none

mkdir "$work/home"
env -u BLENDER_USER_CONFIG -u BLENDER_USER_SCRIPTS -u BLENDER_USER_DATAFILES -u BLENDER_SYSTEM_SCRIPTS \
    HOME="$work/home" XDG_CONFIG_HOME="$work/home/.config" blender -b --factory-startup --python-exit-code 1 --python-expr '
import sys
import bpy

addon, cache, picture = sys.argv[sys.argv.index("--") + 1:]
bpy.ops.preferences.addon_install(filepath=addon)
bpy.ops.preferences.addon_enable(module="keyswarm_cache")
# The factory scene'"'"'s cube, light and camera are not wanted.
for obj in list(bpy.data.objects):
    bpy.data.objects.remove(obj)
bpy.ops.import_scene.keyswarm_cache(directory=cache)

scene = bpy.context.scene
scene.frame_set(127)
scene.cycles.samples = 64
scene.render.use_motion_blur = True
scene.use_nodes = True
tree = scene.node_tree
glare = tree.nodes.new("CompositorNodeGlare")
glare.glare_type = "FOG_GLOW"
glare.quality = "HIGH"
glare.threshold = 0.3
glare.size = 8
tree.links.new(tree.nodes["Render Layers"].outputs["Image"], glare.inputs["Image"])
tree.links.new(glare.outputs["Image"], tree.nodes["Composite"].inputs["Image"])

scene.render.image_settings.file_format = "PNG"
scene.render.image_settings.color_mode = "RGB"
scene.render.image_settings.compression = 100
scene.render.filepath = picture
bpy.ops.render.render(write_still=True)
' -- "$top/packaging/blender/keyswarm_cache.py" "$work/howdy-cache" "$top/docs/images/tutorial-9-blender.png"
