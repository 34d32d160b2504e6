#!/usr/bin/env bash
# A soak run: the wave scene rendered headless for many frames at a small size, its resident
# memory sampled every few seconds. Prints the RSS at each tenth of the run, after the first
# tenth (warm) and at the end, the drift between them and the peak (docs/SECURITY.md has the
# figures; the stats JSON's per-frame lists grow by 12 bytes a frame by design).
# usage: tools/soak.sh [FRAMES (100000)] [SIZE (64x36)] [VANTAGE (build/tools/vantage)]
set -euo pipefail
cd "$(dirname "$0")/.."
frames=${1:-100000} size=${2:-64x36} vantage=${3:-build/tools/vantage}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
: >"$work/stderr"  # before the job starts: the loop reads it at once
"$vantage" render demos/mexican_wave/scene.json --frames "$frames" --size "$size" --out "$work/soak.mp4" \
  2>"$work/stderr" </dev/null &
pid=$!
: >"$work/rss"
while kill -0 "$pid" 2>/dev/null; do
  done_frames=$( (tr '\r' '\n' <"$work/stderr" | grep -oE '[0-9]+/[0-9]+ frames' | tail -n 1 | cut -d/ -f1) || true)
  rss=$(awk '/^VmRSS:/ {print $2}' "/proc/$pid/status" 2>/dev/null || true)
  [ -n "$rss" ] && [ -n "$done_frames" ] && echo "$done_frames $rss" >>"$work/rss"
  sleep 2
done
wait "$pid"
python3 - "$work/rss" "$frames" <<'PY'
import sys
rows = [tuple(map(int, l.split())) for l in open(sys.argv[1]) if l.strip()]
frames = int(sys.argv[2])
warm = next(r for r in rows if r[0] >= frames // 10)
last = rows[-1]
print("frames %d, samples %d" % (frames, len(rows)))
print("rss by tenths of the run (MiB): " + " ".join(
    "%.1f" % (next(r for r in rows if r[0] >= frames * k // 10)[1] / 1024) for k in range(1, 10)))
print("rss after %d frames: %.1f MiB; after %d frames: %.1f MiB; drift %+.2f MiB; peak %.1f MiB"
      % (warm[0], warm[1] / 1024, last[0], last[1] / 1024, (last[1] - warm[1]) / 1024,
         max(r[1] for r in rows) / 1024))
PY
