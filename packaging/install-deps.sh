#!/usr/bin/env bash
# Installs every Debian 12 package that building, running and testing Keyswarm need.
# Idempotent: when everything is present it changes nothing and needs no network.
set -euo pipefail

packages=(
    # toolchain
    g++ cmake make ccache pkg-config
    # libraries
    qt6-base-dev qt6-base-dev-tools qt6-svg-dev libqt6opengl6-dev libqt6svgwidgets6 qt6-qpa-plugins
    qt6-image-formats-plugins libgl-dev libegl-dev libxkbcommon-dev
    libeigen3-dev libcgal-dev libgmp-dev libmpfr-dev libboost-dev
    # fast deflate for frame PNGs (core/render/png_writer.cpp); zlib is the fallback
    libdeflate-dev zlib1g-dev
    # running the editor and its OpenGL tests without a display or a GPU
    xvfb xauth libgl1-mesa-dri libglx-mesa0 mesa-utils
    # the editor under a real window manager, driven by real X input (test_ui_window_layout)
    openbox wmctrl xdotool x11-utils
    # test inputs: real fonts and real icon SVGs, and librsvg to rasterise them for comparison
    fonts-dejavu-core fonts-urw-base35 adwaita-icon-theme librsvg2-bin
    # preview video export
    ffmpeg
    # volume and float-image output (render --vdb, --exr) and the tools that check them
    libopenvdb-dev libopenexr-dev openimageio-tools
    # the pipeline tests: Blender 3.4 opens caches, VDB and EXR files; a single-node Slurm runs farm jobs
    blender slurm-wlm munge
    # the Python module (`import keyswarm`, core/python) and its tests, for Debian's /usr/bin/python3
    python3-dev python3-numpy pybind11-dev python3-pybind11
    # sound: decoding (libsndfile), onsets, tempo and bands (aubio), playback in the editor (Qt Multimedia)
    libsndfile1-dev libaubio-dev qt6-multimedia-dev
    # packaging checks
    appstream desktop-file-utils dpkg-dev file shared-mime-info
)

missing=()
for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if ((${#missing[@]} == 0)); then
    echo "install-deps: all ${#packages[@]} packages present"
    exit 0
fi

echo "install-deps: installing ${missing[*]}"
if [[ $(id -u) -ne 0 ]]; then
    sudo=sudo
else
    sudo=
fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
