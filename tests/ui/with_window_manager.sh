#!/usr/bin/env bash
# Runs a test under the X server that xvfb-run started, with a real window manager (openbox), so
# that maximizing, focus and window placement behave as on a desktop. Skips (77) without openbox.
set -u
command -v openbox >/dev/null 2>&1 || { echo "openbox is not installed: skipped"; exit 77; }
openbox --sm-disable >/dev/null 2>&1 &
wm=$!
# The window manager is up when it has claimed the root window (_NET_SUPPORTING_WM_CHECK).
for _ in $(seq 1 100); do
    xprop -root _NET_SUPPORTING_WM_CHECK 2>/dev/null | grep -q 'window id' && break
    sleep 0.1
done
"$@"
rc=$?
kill "$wm" 2>/dev/null
wait "$wm" 2>/dev/null
exit $rc
