#!/usr/bin/env bash
# Installs every Debian package Vantage needs to build, test and run. Idempotent: packages that
# are already present are skipped, so a second run does no network work. Run as root (CI does).
set -euo pipefail

packages=(
  # toolchain; clang and its runtimes for the sanitizer and fuzzing build (tools/sanitize.sh)
  build-essential cmake ninja-build pkg-config git clang libclang-rt-14-dev
  # Vulkan: loader + headers, lavapipe (the CPU driver), validation layers, tools
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers vulkan-tools
  glslang-tools glslang-dev spirv-tools spirv-cross
  # windowing, math, glTF
  libglfw3-dev libglm-dev libtinygltf-dev nlohmann-json3-dev libstb-dev
  # geometry: ray casts, mesh simplification, convex hulls (Rademacher's view-sphere triangulation)
  libembree-dev libmeshoptimizer-dev libqhull-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  # windowed tests, video output, viewer UI, JSON Schema checks of shipped files
  xvfb xauth ffmpeg libimgui-dev python3-jsonschema
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

# Node.js runs the Khronos glTF validator in tests. A machine may already have a Node.js that
# bundles npm (Debian's separate npm package would conflict with it): only install when absent.
if ! command -v npm >/dev/null 2>&1; then
  missing+=(nodejs npm)
fi

if [ "$(id -u)" -ne 0 ]; then
  SUDO=sudo
else
  SUDO=
fi
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
else
  echo "setup: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The glTF validator (npm package gltf-validator), pinned by tests/validator/package-lock.json.
here=$(cd "$(dirname "$0")/.." && pwd)
if [ -f "$here/tests/validator/package-lock.json" ] && [ ! -d "$here/tests/validator/node_modules/gltf-validator" ]; then
  echo "setup: installing the glTF validator (npm ci)"
  npm ci --prefix "$here/tests/validator" --no-audit --no-fund --loglevel=error
fi
echo "setup: done"
