#!/bin/sh
# Regenerate assets/face/ (face.glb, profile.json, identity.bin, NOTICE) from ICT-FaceKit.
# Usage: tools/facegen/generate.sh <FaceXModel dir>
#   <FaceXModel dir>: an extracted FaceXModel/ folder (github.com/ICT-VGL/ICT-FaceKit, commit da5f95a),
#   e.g. mkdir -p /work/cache/ict && tar -xJf FaceXModel.tar.xz -C /work/cache/ict
#   then tools/facegen/generate.sh /work/cache/ict/FaceXModel
# Builds the generator in $FACEGEN_BUILD (default /work/cache/facegen-build, outside the repository).
set -eu
if [ $# -ne 1 ]; then
  echo "usage: $0 <FaceXModel dir>" >&2
  exit 2
fi
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${FACEGEN_BUILD:-/work/cache/facegen-build}
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j2 >/dev/null
mkdir -p "$root/assets/face"
"$build/facegen" "$1" "$root/assets/face"
cp "$here/NOTICE" "$root/assets/face/NOTICE"
