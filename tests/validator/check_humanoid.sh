#!/usr/bin/env bash
# CTest case: writes a humanoid with vantage-humanoid, then runs the Khronos glTF validator on it.
# usage: check_humanoid.sh HUMANOID_EXE NODE OUT_FILE [vantage-humanoid options...]
set -euo pipefail
humanoid=$1 node=$2 out=$3
shift 3
mkdir -p "$(dirname "$out")"
"$humanoid" --out "$out" "$@"
"$node" "$(dirname "$0")/validate.js" "$out"
