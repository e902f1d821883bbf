#!/usr/bin/env bash
# Tutorial 10's picture: resources/examples/torus.keyswarm seen through a keyframed perspective
# document camera (the tutorial's move in the older key-list form, which reads as the same smooth
# curve the key list always meant; not the tutorial's eased keys), rendered by `keyswarm render`, five frames
# joined into a strip with ImageMagick (`apt-get install imagemagick`; not needed to build or test).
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
    "position": [0, 0.4, 4.6], "target": [0, 0, 0], "fov": 40,
    "keys": [
        {"frame": 0, "position": [0, 0.4, 4.6], "target": [0, -0.2, 0]},
        {"frame": 130, "position": [2.2, 1.2, 3.6], "target": [0, 0, 0]},
        {"frame": 239, "position": [3.6, 2.0, 1.2], "target": [0, 0, 0], "fov": 34},
    ],
}
json.dump(doc, open(sys.argv[2], "w"), indent=2)
PY
"$keyswarm" render torus-camera.keyswarm -o torus --size 320x180 --progress none
convert torus/frame_0040.png torus/frame_0100.png torus/frame_0140.png torus/frame_0185.png \
    torus/frame_0230.png +append -strip "$out/torus-camera-strip.png"
