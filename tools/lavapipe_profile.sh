#!/usr/bin/env bash
# A per-shader CPU profile of lavapipe. Debian's Mesa is stripped and its JIT-compiled shaders
# are anonymous to perf; this builds the installed Mesa version from Debian's source package with
# symbols and LLVM's perf JIT listener, and records a command under perf with that driver, so that
# `perf report` names lavapipe's functions (lp_rast_triangle_32_3, lp_setup_bin_triangle, ...) and
# each compiled shader module: jitted-PID-N.so, N in compile order, holding fs_variant_partial (a
# fragment shader), draw_llvm_vs_variant (a vertex shader), cs_co_variant (a compute shader) or
# texfunc_* (a sampler). For measuring only: neither setup nor CI uses it.
#
#   bash tools/lavapipe_profile.sh build      # once, ~5 min on 2 cores, into $VANTAGE_MESA_DIR
#   bash tools/lavapipe_profile.sh record OUT.data -- build/tools/vantage bench SCENE --no-naive
#   perf report -i OUT.data --no-children --sort dso,sym -g none [--time START,END]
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

case "${1:-}" in
  build) build ;;
  record) shift; [ $# -ge 2 ] || { echo "usage: $0 record OUT.data -- COMMAND..." >&2; exit 2; }; record "$@" ;;
  *) echo "usage: $0 build | record OUT.data -- COMMAND..." >&2; exit 2 ;;
esac
