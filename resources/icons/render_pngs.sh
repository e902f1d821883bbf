#!/usr/bin/env bash
# Renders the PNG sizes of the application icon from keyswarm.svg (the source of truth).
# Run after editing the SVG and commit the PNGs: the build does not need librsvg.
set -euo pipefail
cd "$(dirname "$0")"
for size in 16 22 24 32 48 64 128 256 512; do
    rsvg-convert --width "$size" --height "$size" keyswarm.svg --output "keyswarm-$size.png"
done
