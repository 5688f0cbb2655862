#!/bin/sh
# Renders the AU contact sheet and the six basic emotions of facs.md with facsrig's renderer:
#   tools/contact-sheet.sh [build dir]     (default: build; needs targets facsrig, contact-sheet)
# writes docs/images/au-contact-sheet.png, emotions.png and identities.png.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-"$root/build"}
case "$build" in /*) ;; *) build="$root/$build" ;; esac
facsrig="$build/src/app/facsrig"
sheet="$build/tools/contact-sheet/contact-sheet"
for exe in "$facsrig" "$sheet"; do
  [ -x "$exe" ] || { echo "contact-sheet.sh: $exe missing: cmake --build $build --target facsrig contact-sheet" >&2; exit 1; }
done
size=256x256
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
render() {  # render <name> <aus or empty> [more facsrig render options]
  _name=$1 _aus=$2
  shift 2
  if [ -n "$_aus" ]; then
    "$facsrig" render --log-level warn --size $size --camera front --aus "$_aus" --out "$tmp/$_name.png" "$@"
  else
    "$facsrig" render --log-level warn --size $size --camera front --out "$tmp/$_name.png" "$@"
  fi
}
mkdir -p "$root/docs/images"

# Every AU of the catalog, at intensity 5.
aus="1 2 4 5 6 7 9 10 11 12 13 14 15 16 17 18 20 22 23 24 25 26 27 28 38 39 41 42 43 44 45 46 51 52 53 54 55 56 57 58 61 62 63 64"
render neutral ""
args="neutral=$tmp/neutral.png"
for n in $aus; do
  render "AU$n" "AU$n=5"
  args="$args AU$n=$tmp/AU$n.png"
done
# shellcheck disable=SC2086
"$sheet" "$root/docs/images/au-contact-sheet.png" 9 "facsrig default head (ICT-FaceKit): every AU at 5 (front)" $args

# The six basic emotions (EMFACS prototypes, facs.md).
render happiness "AU6=5,AU12=5"
render sadness "AU1=5,AU4=5,AU15=5"
render surprise "AU1=5,AU2=5,AU5=2,AU26=5"
render fear "AU1=5,AU2=5,AU4=5,AU5=5,AU7=5,AU20=5,AU26=5"
render anger "AU4=5,AU5=5,AU7=5,AU23=5"
render disgust "AU9=5,AU15=5,AU16=5"
"$sheet" "$root/docs/images/emotions.png" 7 "facsrig default head (ICT-FaceKit): basic emotions (EMFACS, AUs at 5)" \
  "neutral=$tmp/neutral.png" "happiness 6+12=$tmp/happiness.png" "sadness 1+4+15=$tmp/sadness.png" \
  "surprise 1+2+5B+26=$tmp/surprise.png" "fear 1+2+4+5+7+20+26=$tmp/fear.png" \
  "anger 4+5+7+23=$tmp/anger.png" "disgust 9+15+16=$tmp/disgust.png"

# Identities across the Monk skin tones: identity N, --skin, --eyes.
args=""
set -- "1 1 blue" "2 2 grey" "3 3 green" "4 4 hazel" "5 5 brown" "6 6 brown" "7 7 brown" "8 8 brown" \
  "9 9 brown" "10 10 brown" "11 3 blue" "12 6 hazel" "0 4 brown" "13 8 brown" "14 2 green" "15 5 grey"
for spec in "$@"; do
  # shellcheck disable=SC2086
  set -- $spec
  render "id$1" "" --identity "$1" --skin "$2" --eyes "$3"
  args="$args identity-$1/skin-$2/$3=$tmp/id$1.png"
done
# shellcheck disable=SC2086
"$sheet" "$root/docs/images/identities.png" 8 "facsrig default head: identities (--identity N) across Monk skin tones (--skin 1-10)" $args

# Keep the repository small without banding: the sheets re-encoded at
# zlib's best (about half the size) when python3-pil is there. 256-colour
# palettes band the backdrop and the darker skin tones, so they are not used.
if python3 -c 'import PIL' 2>/dev/null; then
  for f in au-contact-sheet emotions identities; do
    python3 -c 'import sys; from PIL import Image; Image.open(sys.argv[1]).convert("RGB").save(sys.argv[2], optimize=True)' \
      "$root/docs/images/$f.png" "$tmp/$f.png" && mv "$tmp/$f.png" "$root/docs/images/$f.png"
  done
fi
