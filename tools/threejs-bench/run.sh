#!/bin/sh
# facsrig against three.js on the same plain glb, one command:
#
#   tools/threejs-bench/run.sh [--runs 3] [--frames 120] [--model F.glb]
#       [--backend "angle-gl-egl angle-vulkan swiftshader"] [--size "1280x720 512x512"] [--aa "none fxaa msaa"]
#
# Without --model it converts ICT-FaceKit (../shared/ict-facekit/FaceXModel.tar.xz,
# or $ICT_TARBALL) with tools/ict-to-glb into $CACHE (default /work/cache/ict).
# Installs three and playwright-core from npm on first use (package-lock.json),
# uses Debian's chromium (apt-get install -y chromium) and numpy (python3-numpy).
# Alternates facsrig bench and the three.js bench --runs times (the machine is
# shared: medians of alternating runs), then prints the table. Raw outputs stay
# in $OUT (default /tmp/threejs-bench).
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
runs=3 frames=120 model= backends="angle-gl-egl angle-vulkan"
sizes="1280x720 512x512" aa="none fxaa msaa"
facsrig=${FACSRIG:-$root/build/src/app/facsrig}
cache=${CACHE:-/work/cache/ict}
out=${OUT:-/tmp/threejs-bench}
while [ $# -gt 0 ]; do
  case $1 in
    --runs) runs=$2; shift 2 ;;
    --frames) frames=$2; shift 2 ;;
    --model) model=$2; shift 2 ;;
    --backend) backends=$2; shift 2 ;;
    --size) sizes=$2; shift 2 ;;
    --aa) aa=$2; shift 2 ;;
    *) echo "run.sh: unknown argument '$1' (see the comment at the top)" >&2; exit 2 ;;
  esac
done
export LP_NUM_THREADS=${LP_NUM_THREADS:-2}

[ -x /usr/bin/chromium ] || { echo "run.sh: no /usr/bin/chromium: apt-get install -y chromium" >&2; exit 1; }
[ -x "$facsrig" ] || { echo "run.sh: no $facsrig: cmake --build build -j2 --target facsrig" >&2; exit 1; }
[ -d "$here/node_modules/three" ] && [ -d "$here/node_modules/playwright-core" ] ||
  (cd "$here" && npm ci --no-audit --no-fund)

if [ -z "$model" ]; then
  model=$cache/ict-plain.glb
  if [ ! -f "$model" ]; then
    tarball=${ICT_TARBALL:-$root/../../shared/ict-facekit/FaceXModel.tar.xz}
    [ -f "$tarball" ] || tarball=/work/shared/ict-facekit/FaceXModel.tar.xz
    mkdir -p "$cache"
    [ -f "$cache/FaceXModel/generic_neutral_mesh.obj" ] || tar -xJf "$tarball" -C "$cache"
    /usr/bin/python3 "$root/tools/ict-to-glb/ict_to_glb.py" "$cache/FaceXModel" "$model"
  fi
fi

mkdir -p "$out"
# Only this call's runs are compared: an earlier call with more --runs left
# files that the table would otherwise take in.
rm -f "$out"/facsrig-*.txt "$out"/three-*.txt
i=1
while [ "$i" -le "$runs" ]; do
  echo "run $i of $runs, load average: $(cut -d' ' -f1-3 /proc/loadavg)" >&2
  # shellcheck disable=SC2086
  "$facsrig" bench --model "$model" --size $sizes --aa $aa --frames "$frames" > "$out/facsrig-$i.txt"
  # shellcheck disable=SC2086
  node "$here/bench.mjs" --model "$model" --size $sizes --aa $aa --frames "$frames" --backend $backends \
    > "$out/three-$i.txt"
  cat "$out/facsrig-$i.txt" "$out/three-$i.txt" >&2
  i=$((i + 1))
done
echo "load average after the runs: $(cut -d' ' -f1-3 /proc/loadavg)"
python3 "$here/compare.py" --facsrig "$out"/facsrig-*.txt --three "$out"/three-*.txt
