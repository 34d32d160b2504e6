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
echo "wrote out/cesium_man.png and out/robot_wave.png"
