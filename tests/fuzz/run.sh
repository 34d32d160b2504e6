#!/usr/bin/env bash
# Runs one fuzz target for SECONDS from its seed corpus (shipped files) and dictionary. A crash
# leaves its input in WORK/NAME/crash-* and fails; every crash found becomes a regression test.
# usage: run.sh NAME FUZZER SECONDS WORK [extra libFuzzer flags]
set -euo pipefail
name=$1 fuzzer=$(realpath "$2") seconds=$3 work=$4/$1
shift 4
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
rm -rf "$work/seeds" && mkdir -p "$work/seeds" "$work/corpus"
dict=$here/json.dict
case $name in
  gltf) cp "$top"/tests/data/bad/*.gltf "$top"/demos/assets/*/*.glb "$top"/demos/viewspaces/*.glb "$work/seeds/" ;;
  viewspace) cp "$top"/demos/viewspaces/*.json "$top"/tests/data/bad/viewspace_*.json "$work/seeds/" ;;
  scene) cp "$top"/demos/mexican_wave/*scene*.json "$work/seeds/" ;;
  cli_args)
    dict=$here/cli.dict
    printf 'render\x00x.glb\x00--out\x00a_%%04d.png\x00--size\x00640x360' >"$work/seeds/render"
    printf 'bench\x00s.json\x00--frames\x0012\x00--camera\x001,2,3\x00--validation' >"$work/seeds/bench" ;;
  output_name)
    dict=$here/cli.dict
    for o in 'wave.mp4' 'frame_%04d.png' 'one.png' 'dir/' 'frames' '100%%_%d.PNG'; do
      printf '%s' "$o" >"$work/seeds/$(echo "$o" | md5sum | cut -c1-8)"
    done ;;
  *) echo "run.sh: unknown target $name"; exit 2 ;;
esac
cd "$work"
# -rss_limit_mb: an 8192-texel texture decodes to 256 MB; anything far past that is a bug.
rc=0
"$fuzzer" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=3072 -max_len=1048576 -dict="$dict" \
  -print_final_stats=1 "$@" corpus seeds >fuzz.log 2>&1 || rc=$?
# The log's end (a crash's report, the coverage and the final stats), without the dictionary
# libFuzzer recommends.
sed '/Recommended dictionary/,/End of recommended dictionary/d' fuzz.log | tail -n 60
exit "$rc"
