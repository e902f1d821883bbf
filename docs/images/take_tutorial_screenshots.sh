#!/usr/bin/env bash
# Retakes the editor screenshots of tutorial 1 (docs/tutorials.md): the end-to-end authoring test
# (tests/ui/test_authoring.cpp) walks File > New -> template -> word -> scrub -> colour -> export
# with real mouse and key events and grabs the window at each step, under Xvfb with Mesa's
# software GL so the viewport draws.
# Usage: docs/images/take_tutorial_screenshots.sh [build dir]   (default: build; needs
# `cmake --build build --target test_ui_authoring` and xvfb-run)
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
build=$(realpath "${1:-$top/build}")
QT_QPA_PLATFORM=xcb LIBGL_ALWAYS_SOFTWARE=1 KEYSWARM_SOURCE_DIR="$top" \
KEYSWARM_TUTORIAL_SHOTS="$top/docs/images" \
    xvfb-run -a -s "-screen 0 1400x900x24" \
    "$build/tests/ui/test_ui_authoring" fromFileNewToAnExportedWordInColour
