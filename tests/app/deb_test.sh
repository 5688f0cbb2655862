#!/usr/bin/env bash
# Builds the Debian package with CPack, lists its contents and control
# fields, and runs the packaged binary from an unpacked copy of the package.
#   deb_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1 src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
command -v dpkg-deb >/dev/null || fail "dpkg-deb missing (tools/install-deps installs dpkg-dev)"

# Its own output directory, so the package test never races another cpack run.
(cd "$tmp" && cpack --config "$build/CPackConfig.cmake" -G DEB -B "$tmp/pkg" >"$tmp/cpack.log" 2>&1) ||
  { cat "$tmp/cpack.log"; fail "cpack -G DEB"; }
deb=$(ls "$tmp"/pkg/facsrig_*.deb)
echo "package: $(basename "$deb"), $(du -h "$deb" | cut -f1)"
dpkg-deb --field "$deb"
dpkg-deb --contents "$deb" >"$tmp/contents"
cat "$tmp/contents"
for f in ./usr/bin/facsrig ./usr/share/facsrig/profiles/arkit.json ./usr/share/facsrig/mappings/alfred-gamepad.json \
         ./usr/share/facsrig/face/ ./usr/share/doc/facsrig/README.md ./usr/share/doc/facsrig/examples/ \
         ./usr/share/bash-completion/completions/facsrig; do
  grep -q " $f" "$tmp/contents" || fail "not in the package: $f"
done
if command -v help2man >/dev/null; then
  grep -q ' ./usr/share/man/man1/facsrig.1' "$tmp/contents" || fail "no man page in the package"
fi
depends=$(dpkg-deb --field "$deb" Depends)
for d in libsdl2 libhidapi-hidraw0 libusb-1.0-0 libosmesa6 libc6; do
  grep -q "$d" <<<"$depends" || fail "Depends lacks $d: $depends"
done

# The packaged binary, unpacked anywhere, works from the package's data.
dpkg-deb --extract "$deb" "$tmp/root"
file "$tmp/root/usr/bin/facsrig" | grep -q ', stripped' || fail "packaged binary not stripped"
unset FACSRIG_ASSETS FACSRIG_MAPPINGS
"$tmp/root/usr/bin/facsrig" --version | grep -q "data: $tmp/root/usr/share/facsrig (installed" || fail "--version"
"$tmp/root/usr/bin/facsrig" render --aus AU1=3,AU2=3 --size 32x32 --out "$tmp/p.png" 2>&1 || fail "render from the package"
[[ -s $tmp/p.png ]] || fail "no PNG"
echo "packaged binary $(du -h "$tmp/root/usr/bin/facsrig" | cut -f1) (unstripped $(du -h "$build/src/app/facsrig" | cut -f1))"
echo "deb test: ok"
