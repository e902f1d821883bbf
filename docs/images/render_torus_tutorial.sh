#!/usr/bin/env bash
# Tutorial 10's picture: resources/examples/torus.keyswarm seen through a keyframed perspective
# document camera (the camera block of the tutorial's step 1, in the animation format: each camera
# field its own keys), rendered by `keyswarm render`, five frames joined into a strip with
# ImageMagick (`apt-get install imagemagick`; not needed to build or test).
# Usage: docs/images/render_torus_tutorial.sh [path/to/keyswarm]   (default: build/bin/keyswarm)
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
keyswarm=$(realpath "${1:-$top/build/bin/keyswarm}")
out="$top/docs/images"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

cp "$top/resources/examples/torus.ply" .
python3 - "$top/resources/examples/torus.keyswarm" torus-camera.keyswarm <<'PY'
import json, sys
doc = json.load(open(sys.argv[1]))
doc["settings"]["camera"] = {
    "position": {"keys": [
        {"frame": 0, "value": [0, 0.4, 4.6], "interpolation": "bezier", "out": [43, 0, 0, 0]},
        {"frame": 130, "value": [2.2, 1.2, 3.6]},
        {"frame": 239, "value": [3.6, 2.0, 1.2], "in": [-36, 0, 0, 0]},
    ]},
    "target": {"keys": [{"frame": 0, "value": [0, -0.2, 0]}, {"frame": 130, "value": [0, 0, 0]}]},
    "fov": {"keys": [{"frame": 130, "value": 40}, {"frame": 239, "value": 34}]},
}
json.dump(doc, open(sys.argv[2], "w"), indent=2)
PY
"$keyswarm" render torus-camera.keyswarm -o torus --size 320x180 --progress none
convert torus/frame_0040.png torus/frame_0100.png torus/frame_0140.png torus/frame_0185.png \
    torus/frame_0230.png +append -strip "$out/torus-camera-strip.png"
