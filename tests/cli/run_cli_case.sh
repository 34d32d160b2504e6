#!/usr/bin/env bash
# One CLI test case: runs `vantage` and checks its exit code and what it prints.
# usage: run_cli_case.sh CASE VANTAGE_BIN ASSETS_DIR TEST_DATA_DIR WORK_DIR
set -u
case_name=$1 vantage=$2 assets=$3 data=$4 work=$5/$1
rm -rf "$work" && mkdir -p "$work"
out=$work/stdout err=$work/stderr
fig=$assets/RiggedFigure/RiggedFigure.glb

fail() { echo "FAIL [$case_name]: $*"; echo "--- stdout"; cat "$out"; echo "--- stderr"; cat "$err"; exit 1; }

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
    grep -qE "$pattern" "$out" "$err" || fail "output does not match /$pattern/"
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
              "blend_fraction_of_copy_bandwidth", "frame_times_ms", "cpu_ms_per_frame"]:
        assert k in r, k
    assert r["cpu_ms_per_frame"] > 0, r["cpu_ms_per_frame"]
    assert set(r["gpu_ms"]) == {"cull", "finalize", "blend", "draw"}
assert [r["characters"] for r in d["results"]] == [40, 80]
PY
    [ "$(wc -l <"$work/bench.csv")" -eq 3 ] || fail "bench CSV should have a header and 2 rows" ;;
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
    # ffmpeg cannot write the output (a folder by that name): an error, not SIGPIPE or a crash.
    scene=$(dirname "$assets")/mexican_wave/scene.json
    mkdir -p "$work/dir.mp4"
    expect 1 'ffmpeg (stopped accepting frames|failed)' "$work/dir.mp4" -- \
      render "$scene" --frames 12 --size 96x64 --out "$work/dir.mp4" ;;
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
    # panel, a click on the stands that picks a character (Embree), validation on.
    scene=$(dirname "$assets")/mexican_wave/scene.json
    xvfb-run -a -s "-screen 0 1024x768x24" "$vantage" view "$scene" --size 640x360 --frames 20 \
      --resize-at 8 --click 400,150 --validation --screenshot "$work/window.png" >"$out" 2>"$err" </dev/null ||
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
  *) echo "unknown case $case_name"; exit 2 ;;
esac
echo "PASS [$case_name]"
