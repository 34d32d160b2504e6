#!/usr/bin/env bash
# One CLI test case: runs `vantage` and checks its exit code and what it prints.
# usage: run_cli_case.sh CASE VANTAGE_BIN ASSETS_DIR TEST_DATA_DIR WORK_DIR
set -u
case_name=$1 vantage=$2 assets=$3 data=$4 work=$5/$1
rm -rf "$work" && mkdir -p "$work"
out=$work/stdout err=$work/stderr
fig=$assets/RiggedFigure/RiggedFigure.glb

demos=$(dirname "$assets")
scene=$demos/mexican_wave/scene.json
edit=$(dirname "$0")/edit_json.py
tri=$data/bad/valid_triangle.gltf

fail() { echo "FAIL [$case_name]: $*"; echo "--- stdout"; cat "$out"; echo "--- stderr"; cat "$err"; exit 1; }

# nothing_written: the work folder holds only the captured stdout and stderr.
nothing_written() {
  local left; left=$(ls -A "$work" | grep -vxE 'stdout|stderr|input.*' || true)
  [ -z "$left" ] || fail "files written for a refused command: $left"
}

# with_file_limit KB -- ARGS...: vantage under a file-size limit (ulimit -f), as on a full disk.
# Its output goes through a pipe, which the limit does not touch.
with_file_limit() {
  local kb=$1; shift 2
  ( ulimit -f "$kb"; exec "$vantage" "$@" ) </dev/null 2>&1 >"$out" | cat >"$err"
  return "${PIPESTATUS[0]}"
}

# interrupt SIGNAL FRAMES -- ARGS...: starts vantage, sends SIGNAL once FRAMES frames are done,
# and leaves its exit code in $got.
interrupt() {
  local sig=$1 after=$2; shift 3
  # Job control on: a background job of a script otherwise starts with SIGINT ignored.
  set -m
  "$vantage" "$@" >"$out" 2>"$err" </dev/null &
  set +m
  local pid=$! i
  for i in $(seq 600); do
    tr '\r' '\n' <"$err" | grep -qE "^\[.*\] ($after|[0-9]{3,})/[0-9]+ frames" && break
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.1
  done
  kill -s "$sig" "$pid"
  for i in $(seq 300); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  kill -0 "$pid" 2>/dev/null && { kill -9 "$pid"; fail "still running 30 s after SIG$sig"; }
  wait "$pid"
  got=$?
}

# expect CODE PATTERN FILE -- ARGS...: exit code CODE; for code 1 stderr holds exactly one
# "error:" line (progress lines may precede it) that matches PATTERN (extended regex) and names
# FILE.
expect() {
  local code=$1 pattern=$2 file=$3; shift 4
  "$vantage" "$@" >"$out" 2>"$err" </dev/null
  local got=$?
  [ "$got" -eq "$code" ] || fail "exit code $got, expected $code"
  if [ "$code" -eq 1 ]; then
    [ "$(grep -c '^error: ' "$err")" -eq 1 ] || fail "stderr has not exactly one error line"
    local line; line=$(grep '^error: ' "$err")
    [[ $line =~ $pattern ]] || fail "error line does not match /$pattern/"
    [ -z "$file" ] || [[ $line == *"$(basename "$file")"* ]] || fail "error line does not name $file"
  elif [ -n "$pattern" ]; then
    grep -qE -e "$pattern" "$out" "$err" || fail "output does not match /$pattern/"
  fi
}

case $case_name in
  version) expect 0 '^vantage [0-9]+\.[0-9]+\.[0-9]+' "" -- --version ;;
  render_png)
    expect 0 'wrote' "" -- render "$fig" --out "$work/fig.png" --size 128x128 --time 0.5 --validation
    head -c 8 "$work/fig.png" | od -An -tx1 | grep -q '89 50 4e 47' || fail "not a PNG" ;;
  validate_ok) expect 0 'ok: .* vertices' "" -- validate "$assets/CesiumMan/CesiumMan.glb" ;;
  missing_file) expect 1 'no such file' "$work/nope.glb" -- validate "$work/nope.glb" ;;
  empty_file)
    : >"$work/empty.glb"
    expect 1 'empty' "$work/empty.glb" -- render "$work/empty.glb" --out "$work/x.png" ;;
  truncated_glb)
    head -c 20000 "$fig" >"$work/truncated.glb"
    expect 1 'truncated|length|exceeds|short' "$work/truncated.glb" -- validate "$work/truncated.glb" ;;
  wrong_magic)
    { printf 'gLTF'; tail -c +5 "$fig"; } >"$work/magic.glb"
    expect 1 'magic' "$work/magic.glb" -- validate "$work/magic.glb" ;;
  joints_out_of_range)
    f=$data/bad/joints_out_of_range.gltf; expect 1 'out of range' "$f" -- render "$f" --out "$work/x.png" ;;
  skin_missing_node)
    f=$data/bad/skin_missing_node.gltf; expect 1 'node' "$f" -- validate "$f" ;;
  node_cycle)
    f=$data/bad/node_cycle.gltf; expect 1 'cycle' "$f" -- validate "$f" ;;
  uri_escape)
    f=$data/bad/uri_escape.gltf; expect 1 'outside|absolute' "$f" -- validate "$f" ;;
  bad_size) expect 2 '' "" -- render "$fig" --out "$work/x.png" --size 12xfoo ;;
  character_not_png)
    expect 2 '' "" -- render "$fig" --out "$work/new/x.mp4"
    grep -q 'renders one PNG' "$err" || fail "no message about the PNG output"
    [ ! -e "$work/new" ] || fail "a folder was made for a refused output"
    # A bad flag is refused before the output's folder is made too, for scenes as for characters.
    expect 2 '' "" -- render "$fig" --out "$work/new/x.png" --size 12xfoo
    expect 2 '' "" -- render "$(dirname "$assets")/mexican_wave/scene.json" --out "$work/new/x.png" --frames 0
    [ ! -e "$work/new" ] || fail "a folder was made for a refused command" ;;
  unknown_option) expect 2 '' "" -- render "$fig" --out "$work/x.png" --frobnicate ;;
  unknown_clip) expect 1 'no clip' "$fig" -- render "$fig" --out "$work/x.png" --clip Dance ;;
  pose_json)
    vs=$(dirname "$assets")/viewspaces/sphere_1a.json
    expect 0 '' "" -- pose "$vs" --camera 0,1,2.5 --json
    python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); s=d["stencil"]; assert s[0]["view"]=="front" and abs(s[0]["weight"]-1)<1e-6, s; assert len(d["joints"])>=19' "$out" ||
      fail "pose --json output is wrong" ;;
  pose_camera_at_lookat)
    vs=$(dirname "$assets")/viewspaces/sphere_1a.json
    expect 1 'look-at point' "$vs" -- pose "$vs" --camera 0,1,0 ;;
  pose_barycentric_needs_sphere)
    vs=$(dirname "$assets")/viewspaces/high_jump_1b.json
    expect 1 'single view sphere' "$vs" -- pose "$vs" --camera 0,1,3 --weights barycentric ;;
  pose_bad_weights)
    vs=$(dirname "$assets")/viewspaces/sphere_1a.json
    expect 2 '' "" -- pose "$vs" --camera 0,1,3 --weights smooth ;;
  pose_bad_viewspace)
    # The character lies outside the file's folder: allowed only under --asset-root, and then
    # the JSON error names its path.
    f=$data/bad/viewspace_zero_direction.json root=$(cd "$data/../.." && pwd)
    expect 1 'samples\[0\]\.views\[1\]\.direction: zero-length direction' "$f" -- pose "$f" --camera 0,1,3 --asset-root "$root" ;;
  pose_asset_escape)
    f=$data/bad/viewspace_zero_direction.json
    expect 1 'character: .*outside' "$f" -- pose "$f" --camera 0,1,3 ;;
  render_viewspace)
    vs=$(dirname "$assets")/viewspaces/sphere_1a.json
    expect 0 'wrote' "" -- render "$vs" --camera 1,1.5,3 --out "$work/vs.png" --size 96x96 ;;
  bench_smoke)
    # Every pass, the naive baseline and both ceilings, under the validation layers.
    vs=$(dirname "$assets")/viewspaces
    expect 0 '' "" -- bench "$vs/sphere_1a.json,$vs/two_lookats_2.json" --characters 40,80 --frames 2 -bw 0 \
      --size 160x90 --json "$work/bench.json" -bf "$work/bench.csv" -bt --validation
    python3 - "$work/bench.json" <<'PY' || fail "bench JSON lacks fields"
import json, sys
d = json.load(open(sys.argv[1]))
assert d["device"] and d["driver"] and "lp_num_threads" in d and d["startup_ms"] > 0
phases = d["startup_phases_ms"]  # consecutive parts of the start-up, in order
assert sorted(phases) == sorted(["scene", "context", "layout", "renderer", "first_frame"]), phases
assert all(v >= 0 for v in phases.values()) and phases["renderer"] > 0 and phases["first_frame"] > 0
assert abs(sum(phases.values()) - d["startup_ms"]) < 1e-6 * d["startup_ms"] + 1e-3
assert d["input"].endswith("two_lookats_2.json") and d["shadows"] is False  # the grid: no stands
assert d["lod_pixels"] == [90, 40] and d["shadow_pixels"] == 16  # the defaults
for r in d["results"]:
    for k in ["characters", "median_frame_ms", "p95_frame_ms", "gpu_ms", "visible", "triangles",
              "point_sprites", "gpu_memory_mb", "speedup_vs_naive", "fraction_of_raster_ceiling",
              "blend_fraction_of_copy_bandwidth", "frame_times_ms", "cpu_ms_per_frame", "blended",
              "lod_counts", "far_pose", "far_pose_error_rad", "far_pose_error_m"]:
        assert k in r, k
    assert r["cpu_ms_per_frame"] > 0, r["cpu_ms_per_frame"]
    # What the frame really did: every visible character at one level, the meshes blended.
    assert len(r["lod_counts"]) == 3 and sum(r["lod_counts"]) == r["visible"], (r["lod_counts"], r["visible"])
    assert r["blended"] == r["lod_counts"][0] + r["lod_counts"][1], (r["blended"], r["lod_counts"])
    # The default far level: each wave-mapped impostor its own pose, within what the atlas met.
    assert r["far_pose"] == "wave-poses" and 0 < r["far_pose_error_rad"] < 3.2 and r["far_pose_error_m"] >= 0, r
    assert set(r["gpu_ms"]) == {"cull", "finalize", "blend", "draw"}
assert [r["characters"] for r in d["results"]] == [40, 80]
PY
    [ "$(wc -l <"$work/bench.csv")" -eq 3 ] || fail "bench CSV should have a header and 2 rows"
    # The key-pose far level, for the comparison: no wave poses, so no error to state.
    expect 0 '' "" -- bench "$vs/sphere_1a.json" --characters 40 --frames 2 -bw 0 --size 160x90 --no-naive \
      --far key-pose --json "$work/bench_keys.json"
    python3 -c 'import json,sys; r=json.load(open(sys.argv[1]))["results"][0]; assert r["far_pose"]=="key-pose" and r["far_pose_error_rad"]==0, r' \
      "$work/bench_keys.json" || fail "bench --far key-pose is not reported"
    expect 2 "--far 'poses': expected wave-poses or key-pose" "" -- bench "$vs/sphere_1a.json" --far poses ;;
  scene_frames)
    scene=$(dirname "$assets")/mexican_wave/scene.json
    expect 0 'wrote' "" -- render "$scene" --frames 3 --size 96x64 --out "$work/frames" --validation
    [ -f "$work/frames/frame_0000.png" ] && [ -f "$work/frames/frame_0002.png" ] || fail "frames missing"
    python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert len(d["frame_ms"])==3 and len(d["visible"])==3 and set(d["lod_histogram"])=={"0","1","2"}' \
      "$work/frames/stats.json" || fail "stats.json is wrong" ;;
  scene_one_png)
    scene=$(dirname "$assets")/mexican_wave/scene.json
    expect 0 'wrote' "" -- render "$scene" --size 96x64 --out "$work/one.png"
    [ -f "$work/one.png" ] && head -c 8 "$work/one.png" | od -An -tx1 | grep -q '89 50 4e 47' || fail "not a PNG file"
    expect 2 '' "" -- render "$scene" --frames 3 --size 96x64 --out "$work/three.png"
    grep -q 'holds one frame' "$err" || fail "no message about the single-frame name" ;;
  scene_mp4)
    scene=$(dirname "$assets")/mexican_wave/scene.json
    expect 0 'wrote' "" -- render "$scene" --frames 6 --size 128x72 --out "$work/wave.mp4"
    [ "$(ffprobe -v error -select_streams v:0 -count_frames -show_entries stream=nb_read_frames -of csv=p=0 "$work/wave.mp4")" = 6 ] ||
      fail "the MP4 does not hold 6 frames" ;;
  scene_rigid)
    scene=$(dirname "$assets")/mexican_wave/rigid_scene.json
    expect 0 'wrote' "" -- render "$scene" --frames 2 --size 96x64 --out "$work/rigid" --validation ;;
  scene_bad)
    f=$data/bad/viewspace_zero_direction.json
    { printf '{"format": "vantage-scene", "version": 1, "archetypes": [{"name": "a", "viewSpace": "nope.json"}], '
      printf '"crowd": {}, "camera": {"keys": []}}'; } >"$work/scene.json"
    expect 1 'archetypes\[0\]\.viewSpace' "$work/scene.json" -- render "$work/scene.json" --out "$work/x.mp4" ;;
  bench_layers)
    # Each part of the wave scene's frame left out in turn, under the validation layers.
    scene=$(dirname "$assets")/mexican_wave/scene.json
    expect 0 '' "" -- bench "$scene" --characters 300 --frames 6 -bw 0 --size 160x90 --no-naive --layers \
      --json "$work/layers.json" --validation
    python3 - "$work/layers.json" <<'PY' || fail "bench JSON lacks the layer figures"
import json, sys
r = json.load(open(sys.argv[1]))["results"][0]
parts = {"sky", "scenery", "meshes", "impostors", "mesh_shadows", "impostor_shadows", "drawing"}
assert set(r["layer_frames_ms"]) == parts | {"all"}, r["layer_frames_ms"]
assert all(ms > 0 for ms in r["layer_frames_ms"].values())
assert set(r["layer_cost_ms"]) == parts
for p in parts:
    assert abs(r["layer_cost_ms"][p] - (r["layer_frames_ms"]["all"] - r["layer_frames_ms"][p])) < 1e-9
PY
    ;;
  bench_bad_count) expect 2 '' "" -- bench x.json --characters 0 ;;
  bench_bad_seconds) expect 2 '' "" -- bench x.json -bw -1 ;;
  outputs_in_new_folders)
    # Every output's folder is made, as a folder output is.
    vs=$(dirname "$assets")/viewspaces/sphere_1a.json
    expect 0 'wrote' "" -- render "$fig" --out "$work/a/b/fig.png" --size 64x64
    expect 0 '' "" -- bench "$vs" --characters 10 --frames 2 -bw 0 --size 64x64 --no-naive \
      --json "$work/c/bench.json" --csv "$work/d/bench.csv" --png "$work/e/bench.png"
    for f in a/b/fig.png c/bench.json d/bench.csv e/bench.png; do [ -s "$work/$f" ] || fail "$f not written"; done ;;
  output_unwritable)
    # A folder that cannot be made (under a file) fails before any work, naming the output.
    expect 1 'cannot create its folder' "$work/x.json" -- bench x.json --json "$fig/x.json" ;;
  scene_mp4_ffmpeg_fails)
    # A folder by the output's name is refused before the work.
    mkdir -p "$work/dir.mp4"
    expect 1 'dir\.mp4: is a folder' "$work/dir.mp4" -- render "$scene" --frames 12 --size 96x64 --out "$work/dir.mp4"
    # ffmpeg dies part-way (a file-size limit): an error naming the output, not SIGPIPE or a
    # crash, and no MP4 or partial file left.
    with_file_limit 2 -- render "$scene" --frames 60 --size 96x64 --out "$work/wave.mp4" && fail "exit code 0"
    [ "$(grep -c '^error: ' "$err")" -eq 1 ] && grep -qE "^error: $work/wave.mp4: ffmpeg (stopped accepting frames|failed)" "$err" ||
      fail "no error line naming wave.mp4"
    left=$(ls -A "$work" | grep -vxE 'stdout|stderr|dir.mp4' || true)
    [ -z "$left" ] || fail "files left: $left" ;;
  bench_more_than_seats)
    scene=$(dirname "$assets")/mexican_wave/scene.json
    expect 1 'crowd\.characters: 100000 characters but the stadium has [0-9]+ seats' "$scene" -- \
      bench "$scene" --characters 100000 --frames 2 --no-naive ;;
  view_xvfb)
    # A real window on a virtual X server: 40 frames with a resize at frame 10, validation on.
    xvfb-run -a -s "-screen 0 1024x768x24" "$vantage" view "$fig" --size 320x240 --frames 40 \
      --resize-at 10 --validation >"$out" 2>"$err" </dev/null || fail "exit code $?"
    grep -qE 'presented 40 frames.* [1-9][0-9]* swapchain recreations' "$err" ||
      fail "no swapchain recreation after resize" ;;
  view_scene_xvfb)
    # The crowd scene in a window on a virtual X server: frames in flight, a resize, the ImGui
    # panel with the global camera's path drawn, a click on the stands that picks a character
    # (Embree), validation on.
    scene=$(dirname "$assets")/mexican_wave/scene.json
    xvfb-run -a -s "-screen 0 1024x768x24" "$vantage" view "$scene" --size 640x360 --frames 20 \
      --resize-at 8 --click 400,150 --global-path --validation --screenshot "$work/window.png" >"$out" 2>"$err" </dev/null ||
      fail "exit code $?"
    grep -qE 'presented 20 frames.* [1-9][0-9]* swapchain recreations' "$err" ||
      fail "no swapchain recreation after resize"
    grep -qE 'picked character [0-9]+' "$err" || fail "the click picked no character"
    # The screenshot of the last presented frame shows the crowd: a blank 480x360 frame
    # compresses to a few KB, thousands of characters do not.
    head -c 8 "$work/window.png" | od -An -tx1 | grep -q '89 50 4e 47' || fail "screenshot is not a PNG"
    [ "$(stat -c %s "$work/window.png")" -gt 20000 ] || fail "the window screenshot looks empty" ;;
  view_viewspace_xvfb)
    # A view space in a window: the camera orbits as if dragged (the pose and stencil follow),
    # the envelope, key viewpoints and traced path drawn over it; validation on.
    vs=$(dirname "$assets")/viewspaces/sphere_1a.json
    xvfb-run -a -s "-screen 0 1024x768x24" "$vantage" view "$vs" --size 480x360 --frames 24 --orbit 4 \
      --validation --screenshot "$work/viewspace.png" >"$out" 2>"$err" </dev/null || fail "exit code $?"
    grep -qE 'presented 24 frames' "$err" || fail "frames not presented"
    head -c 8 "$work/viewspace.png" | od -An -tx1 | grep -q '89 50 4e 47' || fail "screenshot is not a PNG"
    [ "$(stat -c %s "$work/viewspace.png")" -gt 20000 ] || fail "the window screenshot looks empty" ;;
  out_pattern_refused)
    # --out is data, not a printf format: any conversion but one %d is a usage error, before
    # anything is rendered or written.
    for o in 'f_%s.png' 'f_%n.png' 'f_%d_%p.png' '100%.png'; do
      expect 2 '' "" -- render "$scene" --frames 2 --size 32x32 --out "$work/$o"
      grep -q 'the frame number is %d or %0Nd' "$err" || fail "no message for --out $o"
      nothing_written
    done ;;
  out_pattern_numbers)
    expect 0 'wrote' "" -- render "$scene" --frames 2 --size 32x32 --out "$work/f_%03d.png"
    [ -f "$work/f_000.png" ] && [ -f "$work/f_001.png" ] || fail "f_000.png, f_001.png missing"
    expect 0 'wrote' "" -- render "$scene" --frames 1 --size 32x32 --out "$work/100%%_%d.png"
    [ -f "$work/100%_0.png" ] || fail "100%_0.png missing" ;;
  deep_json)
    # Deep nesting is refused before any recursive parser sees it, in every loader.
    deep=$(python3 -c 'print("[" * 20000 + "]" * 20000)')
    python3 "$edit" "$tri" "$work/deep.gltf" --replace '"generator"' "\"extras\": $deep, \"generator\""
    expect 1 'asset\.extras\[0\].*nested deeper than 64 levels' "$work/deep.gltf" -- validate "$work/deep.gltf"
    expect 1 'nested deeper than 64 levels' "$work/deep.gltf" -- render "$work/deep.gltf" --out "$work/x.png"
    python3 "$edit" "$demos/viewspaces/sphere_1a.json" "$work/deep_vs.json" --replace '"t_pose": {}' "\"t_pose\": $deep"
    expect 1 'poses\.t_pose\[0\].*nested deeper than 64 levels' "$work/deep_vs.json" -- \
      pose "$work/deep_vs.json" --camera 0,1,3 --asset-root /
    python3 "$edit" "$scene" "$work/deep_scene.json" --replace '"rows": 40' "\"rows\": $deep"
    expect 1 'stadium\.rows\[0\].*nested deeper than 64 levels' "$work/deep_scene.json" -- \
      render "$work/deep_scene.json" --out "$work/x.mp4" --asset-root /
    python3 "$edit" "$scene" "$work/deep_file.json" --exec "d['stadium'] = {'file': 'deep.gltf'}"
    expect 1 'stadium\.file: .*deep\.gltf: .*nested deeper than 64 levels' "$work/deep_file.json" -- \
      render "$work/deep_file.json" --out "$work/x.mp4" --asset-root / ;;
  write_fails)
    # A write that fails part-way (a file-size limit, as a full disk) is exit 1 naming the file,
    # and leaves neither a truncated file nor a partial one; an older file keeps its content.
    echo old >"$work/fig.png"
    with_file_limit 4 -- render "$fig" --out "$work/fig.png" --size 512x512 && fail "exit code 0"
    [ "$(grep -c '^error: ' "$err")" -eq 1 ] && grep -q "^error: $work/fig.png: cannot write (File too large)" "$err" ||
      fail "no error line naming fig.png"
    [ "$(cat "$work/fig.png")" = old ] || fail "fig.png was changed"
    with_file_limit 4 -- render "$scene" --frames 2 --size 256x256 --out "$work/frames/" && fail "exit code 0"
    grep -q "^error: $work/frames/frame_0000.png: cannot write" "$err" || fail "no error line naming the frame"
    with_file_limit 1 -- bench "$demos/viewspaces/sphere_1a.json" --characters 10 --frames 2 -bw 0 --size 64x64 \
      --no-naive --json "$work/bench.json" && fail "exit code 0"
    grep -q "$work/bench.json: cannot write" "$err" || fail "no error naming bench.json"
    left=$(ls -A "$work" "$work/frames" | grep -E 'partial|frame_|bench' || true)
    [ -z "$left" ] || fail "partial or truncated files left: $left" ;;
  scene_interrupt_mp4)
    # Ctrl-C: the frame loop stops, ffmpeg finishes the file, the stats cover the frames done.
    interrupt INT 8 -- render "$scene" --frames 100000 --size 96x64 --out "$work/wave.mp4"
    [ "$got" -eq 130 ] || fail "exit code $got, expected 130"
    line=$(grep -E '^interrupted after [0-9]+ frames: ' "$err") || fail "no interrupted line"
    n=$(echo "$line" | sed -E 's/^interrupted after ([0-9]+) frames.*/\1/')
    [[ $line == "interrupted after $n frames: $work/wave.mp4 is complete up to frame $n" ]] || fail "wrong line: $line"
    [ "$n" -ge 8 ] || fail "only $n frames"
    [ "$(ffprobe -v error -select_streams v:0 -count_frames -show_entries stream=nb_read_frames -of csv=p=0 "$work/wave.mp4")" = "$n" ] ||
      fail "the MP4 does not hold $n frames"
    python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert d["frames"]==int(sys.argv[2])==len(d["frame_ms"]) and d["interrupted_by"]=="SIGINT", d' \
      "$work/wave.mp4.stats.json" "$n" || fail "stats.json does not cover the $n frames"
    ! pgrep -f "$work/" >/dev/null || fail "a process is still writing into $work" ;;
  scene_interrupt_frames)
    interrupt TERM 5 -- render "$scene" --frames 100000 --size 96x64 --out "$work/frames/"
    [ "$got" -eq 143 ] || fail "exit code $got, expected 143"
    n=$(grep -E '^interrupted after [0-9]+ frames' "$err" | sed -E 's/^interrupted after ([0-9]+) frames.*/\1/')
    [ -n "$n" ] && [ "$(ls "$work/frames" | grep -c '^frame_[0-9]*\.png$')" -eq "$n" ] || fail "not $n frames written"
    python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert d["frames"]==int(sys.argv[2]) and d["interrupted_by"]=="SIGTERM", d' \
      "$work/frames/stats.json" "$n" || fail "stats.json does not cover the $n frames" ;;
  scene_missing_or_malformed)
    # The real error (exit 1), not a usage error about the output's kind.
    expect 1 'no such file' "$work/nope.json" -- render "$work/nope.json" --out "$work/x.mp4"
    printf '{"format": "vantage-scene",' >"$work/bad.json"
    expect 1 'invalid JSON at byte' "$work/bad.json" -- render "$work/bad.json" --out "$work/x.mp4"
    expect 1 'no such file' "$work/nope.glb" -- render "$work/nope.glb" --out "$work/x.mp4" ;;
  gltf_float_overflow)
    python3 "$edit" "$tri" "$work/big.gltf" --exec "d['nodes'][2]['translation'] = [0, 1e39, 0]"
    expect 1 "node 2: transform contains NaN, infinity or a number beyond a float's range" "$work/big.gltf" -- \
      validate "$work/big.gltf" ;;
  viewspace_unused_pose)
    python3 "$edit" "$demos/viewspaces/sphere_1a.json" "$work/vs.json" --exec "d['poses']['spare'] = {'jionts': {}}"
    expect 1 'poses\.spare\.jionts: unknown key' "$work/vs.json" -- pose "$work/vs.json" --camera 0,1,3 --asset-root / ;;
  flags_not_applying)
    expect 2 '--time 600: the camera path runs from 0 to' "" -- render "$scene" --time 600 --out "$work/x.png" --size 32x32
    expect 2 '--camera does not apply to a scene' "" -- render "$scene" --camera 1,1,1 --out "$work/x.png"
    expect 2 '--clip does not apply to a scene' "" -- render "$scene" --clip 0 --out "$work/x.png"
    expect 2 "--frames 'abc'" "" -- render "$fig" --frames abc --out "$work/x.png"
    expect 2 '--frames does not apply to a glTF character' "" -- render "$fig" --frames 3 --out "$work/x.png"
    expect 2 '--camera does not apply to a glTF character' "" -- render "$fig" --camera 1,1,1 --out "$work/x.png"
    expect 2 '--clip does not apply to a view space' "" -- render "$demos/viewspaces/sphere_1a.json" --clip 0 --out "$work/x.png"
    expect 2 '--asset-root does not apply to a glTF character' "" -- view "$fig" --asset-root /
    expect 2 '--global-path does not apply to a view space' "" -- view "$demos/viewspaces/sphere_1a.json" --global-path
    nothing_written ;;
  scene_time)
    # --time renders the scene at that time on its camera path.
    expect 0 'wrote' "" -- render "$scene" --size 96x64 --out "$work/t0.png"
    expect 0 'wrote' "" -- render "$scene" --size 96x64 --time 6 --out "$work/t6.png"
    expect 0 'wrote' "" -- render "$scene" --size 96x64 --time 6 --out "$work/t6_again.png"
    ! cmp -s "$work/t0.png" "$work/t6.png" || fail "--time 6 rendered the frame at t = 0"
    cmp -s "$work/t6.png" "$work/t6_again.png" || fail "the frame at t = 6 is not reproducible"
    python3 -c 'import json,sys; assert json.load(open(sys.argv[1]))["start_time"] == 6' "$work/t6.png.stats.json" ||
      fail "stats do not record the start time" ;;
  command_help)
    for c in render validate view pose bench stadium devices; do
      expect 0 "^usage: vantage $c" "" -- "$c" --help
      [ -s "$out" ] && [ ! -s "$err" ] || fail "$c --help: help belongs on stdout"
    done
    expect 0 'render SCENE.json' "" -- render -h ;;
  output_extensions)
    expect 0 'wrote' "" -- render "$fig" --out "$work/FIG.PNG" --size 64x64
    head -c 8 "$work/FIG.PNG" | od -An -tx1 | grep -q '89 50 4e 47' || fail "FIG.PNG is not a PNG"
    expect 0 'wrote' "" -- render "$scene" --frames 2 --size 64x64 --out "$work/wave.MP4"
    [ "$(ffprobe -v error -count_frames -show_entries stream=nb_read_frames -of csv=p=0 "$work/wave.MP4")" = 2 ] ||
      fail "wave.MP4 is not a 2-frame video"
    rm -f "$work"/*.PNG "$work"/*.MP4 "$work"/*.json
    for o in x.gif x.webm x.jpg . /; do
      expect 2 '' "" -- render "$scene" --frames 2 --size 64x64 --out "$( [ "$o" = / ] || [ "$o" = . ] && echo "$o" || echo "$work/$o")"
      grep -q 'expected NAME.png (one frame), NAME_%04d.png (numbered frames), NAME.mp4, or a folder (DIR/)' "$err" ||
        fail "--out $o: no list of the accepted forms"
    done
    nothing_written
    expect 0 'wrote' "" -- render "$scene" --frames 1 --size 64x64 --out "$work/dir/"
    [ -f "$work/dir/frame_0000.png" ] || fail "--out DIR/ wrote no frame" ;;
  control_chars)
    # A key holding a newline, an ANSI escape and a NUL: one error line, escaped.
    python3 "$edit" "$scene" "$work/evil.json" --replace '"rows": 40' '"rows": 40, "x\u001b[2J\nwrote fake.png\u0000y": 1'
    expect 1 'stadium\.x\\x1b\[2J\\nwrote fake\.png\\x00y: unknown key' "$work/evil.json" -- \
      render "$work/evil.json" --out "$work/x.mp4" --asset-root /
    ! grep -q $'\x1b' "$err" || fail "a raw escape reached stderr"
    ! grep -q '^wrote fake' "$err" || fail "a forged line reached stderr"
    # A 4 MB data: URI that does not decode: a short message.
    python3 "$edit" "$tri" "$work/uri.gltf" --exec "d['buffers'][0]['uri'] = 'data:application/octet-stream;base64,' + '!' * (4 << 20)"
    expect 1 '' "$work/uri.gltf" -- validate "$work/uri.gltf"
    [ "$(wc -c <"$err")" -lt 1000 ] || fail "a $(wc -c <"$err")-byte message" ;;
  duplicate_keys)
    python3 "$edit" "$scene" "$work/dup.json" --replace '"rows": 40' '"rows": 40, "rows": 12'
    expect 1 "stadium: duplicate key 'rows'" "$work/dup.json" -- render "$work/dup.json" --out "$work/x.mp4" --asset-root /
    python3 "$edit" "$tri" "$work/dup.gltf" --replace '"version": "2.0"' '"version": "2.0", "version": "1.0"'
    expect 1 "asset: duplicate key 'version'" "$work/dup.gltf" -- validate "$work/dup.gltf" ;;
  usage_before_startup)
    # Flag errors come before the device starts and the assets load: an unusable device and a
    # missing scene do not hide them.
    VANTAGE_DEVICE=999 expect 2 "--size '0'" "" -- render "$scene" --size 0x0 --out "$work/x.mp4"
    VANTAGE_DEVICE=999 expect 2 "--frames '0'" "" -- render "$scene" --frames 0 --out "$work/x.mp4"
    expect 2 "--frames '0'" "" -- render "$work/nope.json" --frames 0 --out "$work/x.mp4"
    ! grep -qiE 'device|loaded' "$err" || fail "the device started or assets loaded first" ;;
  wording)
    mkfifo "$work/pipe.glb"
    expect 1 'pipe\.glb: not a regular file' "$work/pipe.glb" -- validate "$work/pipe.glb"
    python3 "$edit" "$tri" "$work/fifo_buffer.gltf" --exec "d['buffers'][0]['uri'] = 'pipe.glb'"
    expect 1 'not a regular file' "$work/fifo_buffer.gltf" -- validate "$work/fifo_buffer.gltf"
    expect 1 "asset root '/nonexistent': no such folder" "$scene" -- render "$scene" --out "$work/x.mp4" --asset-root /nonexistent
    VANTAGE_DEVICE=nothing-like-it expect 1 '^error: VANTAGE_DEVICE=nothing-like-it: no Vulkan 1\.3 device' "" -- \
      render "$fig" --out "$work/x.png" --size 32x32
    expect 1 "^error: --device nothing-like-it: " "" -- render "$fig" --out "$work/x.png" --size 32x32 --device nothing-like-it
    python3 "$edit" "$scene" "$work/seat.json" --exec "d['crowd']['seatWidth'] = 0.05"
    expect 1 'crowd\.seatWidth: must be in \(0\.1, 100\)' "$work/seat.json" -- render "$work/seat.json" --out "$work/x.mp4" --asset-root / ;;
  faults)
    # Failures injected where they happen for real (VANTAGE_FAULTS, gpu/faults.h): each ends
    # with one error line and exit 1, and leaves no output, finished or not.
    VANTAGE_FAULTS=allocate-memory@1 expect 1 '^error: out of GPU memory \(VK_ERROR_OUT_OF_DEVICE_MEMORY: vkAllocateMemory' "" -- \
      render "$fig" --out "$work/x.png" --size 64x64
    VANTAGE_FAULTS=create-buffer@3 expect 1 '^error: out of GPU memory \(VK_ERROR_OUT_OF_DEVICE_MEMORY: vkCreateBuffer' "" -- \
      render "$scene" --frames 4 --size 64x64 --out "$work/frames/"
    VANTAGE_FAULTS=submit@1 expect 1 '^error: the GPU device was lost \(VK_ERROR_DEVICE_LOST: vkQueueSubmit2' "" -- \
      render "$fig" --out "$work/x.png" --size 64x64
    # Lost on the first frame, and mid-video with ffmpeg running: its partial file is removed.
    VANTAGE_FAULTS=frame-submit@1 expect 1 '^error: the GPU device was lost' "" -- \
      render "$scene" --frames 4 --size 64x64 --out "$work/wave.mp4"
    VANTAGE_FAULTS=frame-submit@6 expect 1 '^error: the GPU device was lost' "" -- \
      render "$scene" --frames 30 --size 64x64 --out "$work/wave.mp4"
    VANTAGE_FAULTS=frame-submit@6 expect 1 '^error: the GPU device was lost' "" -- \
      bench "$demos/viewspaces/sphere_1a.json" --characters 10 --frames 8 -bw 0 --size 64x64 --no-naive --json "$work/b.json"
    left=$(ls -A "$work" | grep -vxE 'stdout|stderr|frames' || true)
    [ -z "$left" ] && [ -z "$(ls -A "$work/frames" 2>/dev/null)" ] || fail "files left: $left $(ls -A "$work/frames")"
    VANTAGE_FAULTS=bogus@1 expect 1 "fault 'bogus@1': expected POINT@N" "" -- render "$fig" --out "$work/x.png" --size 64x64
    # No Vulkan driver at all; no validation layer when validation is asked for.
    VK_ICD_FILENAMES=$work/none.json expect 1 '^error: no Vulkan 1\.3 driver found' "" -- render "$fig" --out "$work/x.png" --size 64x64
    VK_LOADER_LAYERS_DISABLE='*validation*' expect 1 'VK_LAYER_KHRONOS_validation is not installed' "" -- \
      render "$fig" --out "$work/x.png" --size 64x64 --validation
    [ ! -e "$work/x.png" ] || fail "x.png written" ;;
  fault_first_frame_xvfb)
    # A window's first frame allocates its depth buffers: that allocation fails.
    VANTAGE_FAULTS=allocate-memory@frame xvfb-run -a -s "-screen 0 1024x768x24" "$vantage" view "$fig" --size 160x120 \
      --frames 5 >"$out" 2>"$err" </dev/null
    got=$?
    [ "$got" -eq 1 ] || fail "exit code $got, expected 1"
    [ "$(grep -c '^error: ' "$err")" -eq 1 ] && grep -q '^error: out of GPU memory' "$err" || fail "no error line" ;;
  deterministic_frames)
    # The same frames from run to run and whatever lavapipe's thread count.
    for threads in 1 2 default; do
      if [ $threads = default ]; then
        expect 0 'wrote' "" -- render "$scene" --frames 3 --time 5 --size 160x90 --out "$work/$threads/"
      else
        LP_NUM_THREADS=$threads expect 0 'wrote' "" -- render "$scene" --frames 3 --time 5 --size 160x90 --out "$work/$threads/"
      fi
    done
    expect 0 'wrote' "" -- render "$scene" --frames 3 --time 5 --size 160x90 --out "$work/again/"
    for f in frame_0000.png frame_0001.png frame_0002.png; do
      for other in 2 default again; do
        cmp -s "$work/1/$f" "$work/$other/$f" || fail "$f differs between 1 thread and $other"
      done
    done
    ! cmp -s "$work/1/frame_0000.png" "$work/1/frame_0002.png" || fail "the frames do not change over time" ;;
  long_render)
    # 1,000 frames headless: under tools/sanitize.sh, LeakSanitizer checks the whole run.
    expect 0 'wrote' "" -- render "$scene" --frames 1000 --size 32x32 --out "$work/long.mp4"
    [ "$(ffprobe -v error -count_frames -show_entries stream=nb_read_frames -of csv=p=0 "$work/long.mp4")" = 1000 ] ||
      fail "long.mp4 does not hold 1000 frames" ;;
  *) echo "unknown case $case_name"; exit 2 ;;
esac
echo "PASS [$case_name]"
