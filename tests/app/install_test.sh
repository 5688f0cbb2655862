#!/usr/bin/env bash
# Installs the build to a temporary prefix, moves the prefix, hides the source
# tree (a tmpfs over it in a private mount namespace) and renders with the
# installed binary: it must find its data next to itself, nowhere else.
#   install_test.sh BUILD_DIR SOURCE_DIR PLAIN(1: not a sanitizer build)
set -euo pipefail
build=$1 src=$2 plain=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$tmp/a" --strip >"$tmp/install.log" || { cat "$tmp/install.log"; fail "cmake --install"; }
mv "$tmp/a" "$tmp/moved"
p=$tmp/moved
for f in bin/facsrig share/facsrig/profiles/arkit.json share/facsrig/profiles/openfacs.json \
         share/facsrig/mappings/alfred-gamepad.json share/doc/facsrig/README.md share/doc/facsrig/mappings.md \
         share/doc/facsrig/examples/surprise_then_smile.csv share/bash-completion/completions/facsrig; do
  [[ -e $p/$f ]] || fail "not installed: $f"
done
[[ -d $p/share/facsrig/face ]] || fail "the default head (assets/face) is not installed"
if command -v help2man >/dev/null; then
  grep -q '^\.TH FACSRIG' "$p/share/man/man1/facsrig.1" || fail "no man page"
fi
file "$p/bin/facsrig" | grep -q ', stripped' || fail "installed binary not stripped: $(file "$p/bin/facsrig")"
if [[ $plain == 1 ]] && grep -q -F "$src" "$p/bin/facsrig"; then
  fail "the installed binary contains the source path $src"
fi
echo "installed: $(du -sh "$p" | cut -f1), binary $(du -h "$p/bin/facsrig" | cut -f1) stripped" \
     "(build tree: $(du -h "$build/src/app/facsrig" | cut -f1))"

# What runs with the source tree (and the build tree inside or beside it) hidden.
cat >"$tmp/run.sh" <<EOF
set -eu
unset FACSRIG_ASSETS FACSRIG_MAPPINGS
cd "$tmp"
"$p/bin/facsrig" --version
"$p/bin/facsrig" render --aus AU12=3,AU26=2 --size 64x64 --out "$tmp/out.png"
"$p/bin/facsrig" check "$p"/share/facsrig/mappings/*.json "$p"/share/facsrig/profiles/*.json
EOF
hide="mount -t tmpfs none '$src'"
case $build in "$src"/*) ;; *) hide="$hide && mount -t tmpfs none '$build'" ;; esac
if unshare -m true 2>/dev/null; then ns=(unshare -m); elif unshare -rm true 2>/dev/null; then ns=(unshare -rm); else ns=(); fi
if ((${#ns[@]})); then
  out=$("${ns[@]}" sh -c "$hide && [ ! -e '$src/CMakeLists.txt' ] && bash '$tmp/run.sh'" 2>&1) || { echo "$out"; fail "installed binary with the source tree hidden"; }
else
  echo "note: no mount namespace here (unshare); running without hiding the source tree"
  out=$(bash "$tmp/run.sh" 2>&1) || { echo "$out"; fail "installed binary"; }
fi
echo "$out"
grep -q "data: $p/share/facsrig (installed, next to $p/bin/facsrig)" <<<"$out" || fail "--version does not name the moved prefix"
[[ -s $tmp/out.png ]] || fail "no PNG rendered"
[[ $(head -c 8 "$tmp/out.png" | od -An -tx1 | tr -d ' \n') == 89504e470d0a1a0a ]] || fail "out.png is not a PNG"

# Without its data the binary says where it looked instead of using anything else.
mkdir -p "$tmp/bare/bin"
cp "$p/bin/facsrig" "$tmp/bare/bin/"
ver=$(env -u FACSRIG_ASSETS "$tmp/bare/bin/facsrig" --version)
grep -q "not found: no $tmp/bare/share/facsrig" <<<"$ver" || fail "a binary without data should say so: $ver"

# Bash completion: commands, and a command's options from its --help.
comp=$(PATH="$p/bin:$PATH" bash -c "
  source '$p/share/bash-completion/completions/facsrig'
  COMP_WORDS=(facsrig ch); COMP_CWORD=1; _facsrig; echo \"\${COMPREPLY[*]}\"
  COMP_WORDS=(facsrig render --ov); COMP_CWORD=2; _facsrig; echo \"\${COMPREPLY[*]}\"")
[[ $comp == $'check\n--overwrite' ]] || fail "completion gave: $comp"
echo "install test: ok"
