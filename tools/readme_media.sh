#!/usr/bin/env bash
# Regenerates the README's pictures of the Mexican wave from the shipped scenes (after
# tools/build.sh): docs/images/wave.gif (the wide view along the camera path, 640x360, 15 fps) and
# docs/images/wave.png (a still of the pitch-edge pass, demos/mexican_wave/scene_near.json,
# 1280x720). Needs ffmpeg. Usage: bash tools/readme_media.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
vantage=${1:-build}/tools/vantage
[ -x "$vantage" ] || { echo "readme_media.sh: $vantage not found: run tools/build.sh first" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

run() { "$vantage" "$@" >/dev/null 2>"$work/log" || { cat "$work/log" >&2; exit 1; }; }

# 5 s of the pitch-edge pass from t = 1 (the crest sweeping past the look-at), rendered at the
# scene's 30 fps, every third frame kept; one palette for the whole animation.
run render demos/mexican_wave/scene_near.json --time 1 --frames 150 --size 640x360 --out "$work/frames/"
ffmpeg -v error -y -framerate 30 -i "$work/frames/frame_%04d.png" \
  -vf "fps=10,split[a][b];[a]palettegen=max_colors=96:stats_mode=full[p];[b][p]paletteuse=dither=bayer:bayer_scale=4" \
  -loop 0 "$work/wave.gif"
mv "$work/wave.gif" docs/images/wave.gif

# The wide view, the crest in front of the camera's look-at.
run render demos/mexican_wave/scene.json --time 3 --size 1280x720 --out "$work/wide.png"
mv "$work/wide.png" docs/images/wave.png
echo "wrote docs/images/wave.gif and docs/images/wave.png"
