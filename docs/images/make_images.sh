#!/usr/bin/env bash
# Re-renders every picture of the user guide with Keyswarm itself, then joins frames into strips
# with ImageMagick (`apt-get install imagemagick`; not needed to build or test).
# Usage: docs/images/make_images.sh [path/to/keyswarm]   (default: build/bin/keyswarm)
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
keyswarm=$(realpath "${1:-$top/build/bin/keyswarm}")
out="$top/docs/images"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

# strip NAME DIR FRAME...: the given frames of DIR side by side.
strip() {
    local name=$1 dir=$2
    shift 2
    local files=()
    for f in "$@"; do files+=("$dir/$(printf 'frame_%04d.png' "$f")"); done
    convert "${files[@]}" +append -strip "$out/$name.png"
}

examples="$top/resources/examples"
"$keyswarm" render "$examples/howdy.keyswarm" -o howdy --frames 0-210 --size 384x216
strip howdy-strip howdy 30 70 100 118 130 200

# Tutorial 11, "Make it look like smoke": howdy as it was (additive, no light) and as it is.
sed -e '/"shading": "volumetric"/d' -e '/"motionBlur"/d' -e '/"sprite"/d' \
    -e 's/"absorption": 0.5,/"absorption": 0.5/' -e 's/"sizeMultiplier": 5,/"sizeMultiplier": 1,/' \
    -e 's/0.95, 0.04\]/0.95, 0.12]/' -e 's/"opacity": 0.04,/"opacity": 0.12,/' \
    "$examples/howdy.keyswarm" > howdy-additive.keyswarm
"$keyswarm" render howdy-additive.keyswarm -o smoke-before --frames 100-160 --size 640x360
"$keyswarm" render "$examples/howdy.keyswarm" -o smoke-after --frames 100-160 --size 640x360
strip smoke-before smoke-before 100 160
strip smoke-after smoke-after 100 160

"$keyswarm" render "$examples/letter-s.keyswarm" -o letter-s --frames 0-150 --size 320x180
strip letter-s-strip letter-s 1 60 90 105 150

"$keyswarm" quick --text "Smoke" --font "DejaVu Serif" --particles 15000 -o text --frames 0-210 --size 320x180
strip text-strip text 40 100 120 130 205

"$keyswarm" quick --svg "$top/docs/examples/star.svg" --particles 10000 -o svg --frames 0-210 --size 320x180
strip svg-strip svg 40 100 120 130 205

"$keyswarm" render "$examples/image-morph.keyswarm" -o morph --size 320x180
strip morph-strip morph 1 20 35 155 165 200

"$keyswarm" render "$top/docs/examples/density-flow.keyswarm" -o density --size 320x180
strip density-strip density 1 40 70 90 100

"$keyswarm" render "$top/docs/examples/density-volumes.keyswarm" -o density-volumes --size 320x180
strip density-volumes-strip density-volumes 1 40 70 100 140

"$keyswarm" render "$examples/morph-square-triangle.keyswarm" -o square-triangle --size 320x180
strip morph-square-triangle-strip square-triangle 0 30 55 80 100 119
