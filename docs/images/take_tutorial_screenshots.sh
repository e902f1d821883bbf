#!/usr/bin/env bash
# Retakes the editor screenshots of tutorial 1 (docs/tutorials.md): the end-to-end authoring test
# (tests/ui/test_authoring.cpp) walks File > New -> template -> word -> scrub -> colour -> export
# with real mouse and key events and grabs the window at each step, under Xvfb with Mesa's
# software GL so the viewport draws.
# Usage: docs/images/take_tutorial_screenshots.sh [build dir]   (default: build; needs
# `cmake --build build --target test_ui_authoring test_ui_final_look`, xvfb-run and ImageMagick)
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
build=$(realpath "${1:-$top/build}")
QT_QPA_PLATFORM=xcb LIBGL_ALWAYS_SOFTWARE=1 KEYSWARM_SOURCE_DIR="$top" \
KEYSWARM_TUTORIAL_SHOTS="$top/docs/images" \
    xvfb-run -a -s "-screen 0 1400x900x24" \
    "$build/tests/ui/test_ui_authoring" fromFileNewToAnExportedWordInColour

# Tutorial 11: the howdy example paused on frame 160, the final look in the viewport's export
# frame and the key light's arrow on the canvas (tests/ui/test_final_look.cpp), cropped to the
# canvas and the viewport with ImageMagick.
shot=$(mktemp --suffix=.png)
trap 'rm -f "$shot"' EXIT
QT_QPA_PLATFORM=xcb LIBGL_ALWAYS_SOFTWARE=1 KEYSWARM_SOURCE_DIR="$top" KEYSWARM_SCREENSHOT="$shot" \
    xvfb-run -a -s "-screen 0 1400x900x24" \
    "$build/tests/ui/test_ui_final_look" screenshot
convert "$shot" -crop 1030x560+0+88 +repage -strip "$top/docs/images/editor-final-look.png"
