#!/usr/bin/env bash
# A per-shader CPU profile of lavapipe. Debian's Mesa is stripped and its JIT-compiled shaders
# are anonymous to perf; this builds the installed Mesa version from Debian's source package with
# symbols and LLVM's perf JIT listener, and records a command under perf with that driver, so that
# `perf report` names lavapipe's functions (lp_rast_triangle_32_3, lp_setup_bin_triangle, ...) and
# each compiled shader module: jitted-PID-N.so, N in compile order, holding fs_variant_partial (a
# fragment shader), draw_llvm_vs_variant (a vertex shader), cs_co_variant (a compute shader) or
# texfunc_* (a sampler). For measuring only: neither setup nor CI uses it.
#
#   bash tools/lavapipe_profile.sh build      # once, ~3-5 min on 2 cores, into $VANTAGE_MESA_DIR
#   bash tools/lavapipe_profile.sh record OUT.data -- build/tools/vantage bench SCENE --no-naive
#   perf report -i OUT.data --no-children --sort dso,sym -g none [--time START,END]
#   bash tools/lavapipe_profile.sh blocks -- build/tools/vantage bench SCENE --no-naive
#
# `blocks` counts, per fragment-shader variant, how many 4x4 blocks the rasterizer shaded (each
# one call of the compiled shader): a measure of fill that the machine's speed hardly changes, for
# comparing two variants of a frame where timings drift (docs/PERFORMANCE.md). It
# counts all the process draws, bench's other phases too (two runs of one bench command agreed
# within 0.2 %): compare runs of the same command.
# An older build (no `blocks`): run `build` again.
#
# `bench` also measures the other skinning mode and the ceilings after the measured frames:
# `perf script -i OUT.data -F time,ip,sym,dso` shows when each phase ran, --time keeps one.
set -euo pipefail
dir=${VANTAGE_MESA_DIR:-/tmp/vantage-mesa}
icd=$dir/lvp_icd.json

build() {
  apt-get install -y --no-install-recommends meson ninja-build llvm-15-dev python3-mako bison flex \
    libzstd-dev libdrm-dev zlib1g-dev libexpat1-dev glslang-tools linux-perf dpkg-dev >/dev/null
  local version
  version=$(dpkg-query -W -f='${source:Version}' mesa-vulkan-drivers)
  mkdir -p "$dir" && cd "$dir"
  echo "deb-src http://deb.debian.org/debian bookworm main" >sources.list
  apt-get update -o Dir::Etc::sourcelist="$dir/sources.list" -o Dir::Etc::sourceparts=- \
    -o APT::Get::List-Cleanup=0 >/dev/null
  apt-get source --download-only -o Dir::Etc::sourcelist="$dir/sources.list" \
    -o Dir::Etc::sourceparts=- "mesa=$version" >/dev/null
  local upstream=${version%%-*}
  rm -rf "mesa-$upstream" && tar xzf "mesa_$upstream.orig.tar.gz"
  # LLVM's perf JIT listener (a jit-PID.dump file that `perf inject --jit` reads), when
  # VANTAGE_PERF_JIT is set.
  /usr/bin/python3 - "mesa-$upstream/src/gallium/auxiliary/gallivm/lp_bld_misc.cpp" <<'PY'
import sys
p = sys.argv[1]
s = open(p).read()
s = s.replace('#include <llvm-c/Core.h>',
              '#include <llvm-c/Core.h>\n#include <llvm/ExecutionEngine/JITEventListener.h>\n#include <cstdlib>', 1)
anchor = '   if (JIT) {\n      *OutJIT = wrap(JIT);'
assert anchor in s, 'lp_bld_misc.cpp changed: update the patch'
s = s.replace(anchor, '''   if (JIT && getenv("VANTAGE_PERF_JIT")) {
      static JITEventListener *perf = JITEventListener::createPerfJITEventListener();
      if (perf) JIT->RegisterJITEventListener(perf);
   }
''' + anchor, 1)
open(p, 'w').write(s)
PY
  # Fragment-shader calls per 4x4 block and shader variant, printed at exit when VANTAGE_FS_BLOCKS
  # is set (the `blocks` command): what a frame's fill costs, counted, not timed.
  /usr/bin/python3 - "mesa-$upstream/src/gallium/drivers/llvmpipe" <<'PY'
import sys
root = sys.argv[1]
priv = root + '/lp_rast_priv.h'
s = open(priv).read()
anchor = 'static inline void\nlp_rast_shade_quads_all('
assert anchor in s, 'lp_rast_priv.h changed: update the patch'
s = s.replace(anchor, 'void vantage_count_fs_block(const struct lp_fragment_shader_variant *variant, int whole);\n\n' + anchor, 1)
anchor = '   uint64_t mask = 0;\n   for (unsigned i = 0; i < scene->fb_max_samples; i++)\n      mask |= (uint64_t)0xffff << (16 * i);'
assert anchor in s, 'lp_rast_priv.h changed: update the patch'
s = s.replace(anchor, '   vantage_count_fs_block(variant, 1);\n' + anchor, 1)
open(priv, 'w').write(s)
rast = root + '/lp_rast.c'
s = open(rast).read()
counter = r'''
/* Vantage: fragment-shader calls per 4x4 block and variant, printed at exit when
 * VANTAGE_FS_BLOCKS is set (tools/lavapipe_profile.sh blocks). */
#include <stdio.h>
#include <stdlib.h>
#define VANTAGE_SLOTS 512
static struct {
   const struct lp_fragment_shader_variant *variant;
   unsigned shader, no, inputs, kill;
   unsigned long partial, whole;
} vantage_fs[VANTAGE_SLOTS];
static int vantage_fs_on = -1;
static void vantage_fs_dump(void)
{
   for (int i = 0; i < VANTAGE_SLOTS; i++)
      if (vantage_fs[i].variant)
         fprintf(stderr, "fs_blocks shader %u variant %u inputs %u kill %u partial %lu whole %lu\n",
                 vantage_fs[i].shader, vantage_fs[i].no, vantage_fs[i].inputs, vantage_fs[i].kill,
                 vantage_fs[i].partial, vantage_fs[i].whole);
}
void vantage_count_fs_block(const struct lp_fragment_shader_variant *variant, int whole)
{
   if (vantage_fs_on < 0) {
      vantage_fs_on = getenv("VANTAGE_FS_BLOCKS") != NULL;
      if (vantage_fs_on) atexit(vantage_fs_dump);
   }
   if (!vantage_fs_on) return;
   unsigned h = (unsigned)(((uintptr_t)variant >> 4) * 2654435761u) % VANTAGE_SLOTS;
   for (int k = 0; k < VANTAGE_SLOTS; k++, h = (h + 1) % VANTAGE_SLOTS) {
      const struct lp_fragment_shader_variant *cur = __atomic_load_n(&vantage_fs[h].variant, __ATOMIC_ACQUIRE);
      if (cur == variant) break;
      if (!cur) {
         const struct lp_fragment_shader_variant *expected = NULL;
         if (__atomic_compare_exchange_n(&vantage_fs[h].variant, &expected, variant, 0,
                                         __ATOMIC_ACQ_REL, __ATOMIC_ACQUIRE)) {
            vantage_fs[h].shader = variant->shader->no;
            vantage_fs[h].no = variant->no;
            vantage_fs[h].inputs = variant->shader->info.base.num_inputs;
            vantage_fs[h].kill = variant->shader->info.base.uses_kill;
            break;
         }
         if (expected == variant) break;
      }
   }
   __atomic_fetch_add(whole ? &vantage_fs[h].whole : &vantage_fs[h].partial, 1, __ATOMIC_RELAXED);
}

'''
anchor = 'void\nlp_rast_shade_quads_mask_sample('
assert anchor in s, 'lp_rast.c changed: update the patch'
s = s.replace(anchor, counter + anchor, 1)
anchor = '      /* run shader on 4x4 block */\n      BEGIN_JIT_CALL(state, task);'
assert anchor in s, 'lp_rast.c changed: update the patch'
s = s.replace(anchor, '      /* run shader on 4x4 block */\n      vantage_count_fs_block(variant, 0);\n      BEGIN_JIT_CALL(state, task);', 1)
open(rast, 'w').write(s)
PY
  printf "[binaries]\nllvm-config = '/usr/bin/llvm-config-15'\n" >llvm.ini
  # Debian's python3 (it has mako), whatever python3 comes first on PATH.
  rm -rf build
  PATH=/usr/bin:$PATH meson setup build "mesa-$upstream" --native-file llvm.ini \
    -Dbuildtype=debugoptimized -Db_ndebug=true -Dgallium-drivers=swrast -Dvulkan-drivers=swrast \
    -Dplatforms= -Dglx=disabled -Degl=disabled -Dgbm=disabled -Dgles1=disabled -Dgles2=disabled \
    -Dopengl=false -Dllvm=enabled -Dshared-llvm=enabled -Dvalgrind=disabled -Dlibunwind=disabled \
    -Dzstd=enabled -Dshared-glapi=disabled >/dev/null
  PATH=/usr/bin:$PATH ninja -C build -j2 src/gallium/targets/lavapipe/libvulkan_lvp.so
  printf '{"file_format_version": "1.0.0", "ICD": {"library_path": "%s", "api_version": "1.3.230"}}\n' \
    "$dir/build/src/gallium/targets/lavapipe/libvulkan_lvp.so" >"$icd"
  echo "built: $icd"
}

record() {
  [ -f "$icd" ] || { echo "no profiling build at $dir: run '$0 build' first" >&2; exit 1; }
  local out=$1 status=0
  shift
  [ "${1:-}" = "--" ] && shift
  VK_DRIVER_FILES=$icd VANTAGE_PERF_JIT=1 perf record -k mono -o "$out.raw" -- "$@" || status=$?
  perf inject --jit -i "$out.raw" -o "$out"
  rm -f "$out.raw"
  echo "wrote $out"
  return $status
}

# The command's fragment-shader calls per shader variant, most first: "shader S variant V (inputs
# I, discard D): P partly + W wholly covered 4x4 blocks". S counts the fragment shaders the process
# created, in order; a renderer's pipelines keep their order from run to run.
blocks() {
  [ -f "$icd" ] || { echo "no profiling build at $dir: run '$0 build' first" >&2; exit 1; }
  [ "${1:-}" = "--" ] && shift
  local log status=0
  log=$(mktemp)
  VK_DRIVER_FILES=$icd VANTAGE_FS_BLOCKS=1 "$@" 2>"$log" || status=$?
  grep -v '^fs_blocks ' "$log" >&2 || true
  grep -q '^fs_blocks ' "$log" || { echo "no block counts: $icd predates them, run '$0 build' again" >&2; status=1; }
  grep '^fs_blocks ' "$log" | awk '{printf "%d shader %s variant %s (inputs %s, discard %s): %s partly + %s wholly covered 4x4 blocks\n", $11 + $13, $3, $5, $7, $9, $11, $13}' |
    sort -rn | cut -d' ' -f2- || true
  rm -f "$log"
  return $status
}

case "${1:-}" in
  build) build ;;
  record) shift; [ $# -ge 2 ] || { echo "usage: $0 record OUT.data -- COMMAND..." >&2; exit 2; }; record "$@" ;;
  blocks) shift; [ $# -ge 1 ] || { echo "usage: $0 blocks -- COMMAND..." >&2; exit 2; }; blocks "$@" ;;
  *) echo "usage: $0 build | record OUT.data -- COMMAND... | blocks -- COMMAND..." >&2; exit 2 ;;
esac
