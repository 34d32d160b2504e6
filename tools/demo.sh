#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: install dependencies, build, and render the shipped
# characters headless (lavapipe or a real GPU) to out/*.png.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
bash tools/build.sh
mkdir -p out
build/tools/vantage render demos/assets/CesiumMan/CesiumMan.glb --time 0.5 --out out/cesium_man.png
build/tools/vantage render demos/assets/RobotExpressive/RobotExpressive.glb --clip Wave --time 0.6 --out out/robot_wave.png
V=demos/viewspaces
build/tools/vantage render $V/sphere_1a.json --camera 2.2,1.4,2.2 --out out/view_dependent_pose.png
build/tools/vantage bench demos/mexican_wave/scene.json --frames 10 --no-naive \
  --png out/crowd.png --json out/crowd_bench.json >/dev/null
build/tools/vantage render demos/mexican_wave/scene.json --frames 240 --size 960x540 --out out/wave.mp4
echo "wrote out/wave.mp4 (the Mexican wave, 10,000 characters) and out/{cesium_man,robot_wave,view_dependent_pose,crowd}.png"

