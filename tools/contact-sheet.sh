#!/bin/sh
# Renders the AU contact sheet and the six basic emotions of facs.md with facsrig's renderer:
#   tools/contact-sheet.sh [build dir]     (default: build; needs targets facsrig, contact-sheet)
# writes docs/images/au-contact-sheet.png and docs/images/emotions.png.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-"$root/build"}
case "$build" in /*) ;; *) build="$root/$build" ;; esac
facsrig="$build/src/app/facsrig"
sheet="$build/tools/contact-sheet/contact-sheet"
for exe in "$facsrig" "$sheet"; do
  [ -x "$exe" ] || { echo "contact-sheet.sh: $exe missing: cmake --build $build --target facsrig contact-sheet" >&2; exit 1; }
done
size=192x192
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
render() {  # render <name> <aus or empty>
  if [ -n "$2" ]; then
    "$facsrig" render --log-level warn --size $size --camera front --aus "$2" --out "$tmp/$1.png"
  else
    "$facsrig" render --log-level warn --size $size --camera front --out "$tmp/$1.png"
  fi
}
mkdir -p "$root/docs/images"

# Every AU with a morph target on the face, at intensity 5.
aus="1 2 4 5 6 7 9 10 11 12 13 14 15 16 17 18 20 22 23 24 25 26 27 28 38 39 41 42 43 44 45 46"
render neutral ""
args="neutral=$tmp/neutral.png"
for n in $aus; do
  render "AU$n" "AU$n=5"
  args="$args AU$n=$tmp/AU$n.png"
done
# shellcheck disable=SC2086
"$sheet" "$root/docs/images/au-contact-sheet.png" 8 "facsrig default head: every AU at 5 (front)" $args

# The six basic emotions (EMFACS prototypes, facs.md).
render happiness "AU6=5,AU12=5"
render sadness "AU1=5,AU4=5,AU15=5"
render surprise "AU1=5,AU2=5,AU5=2,AU26=5"
render fear "AU1=5,AU2=5,AU4=5,AU5=5,AU7=5,AU20=5,AU26=5"
render anger "AU4=5,AU5=5,AU7=5,AU23=5"
render disgust "AU9=5,AU15=5,AU16=5"
"$sheet" "$root/docs/images/emotions.png" 7 "facsrig default head: basic emotions (EMFACS, AUs at 5)" \
  "neutral=$tmp/neutral.png" "happiness 6+12=$tmp/happiness.png" "sadness 1+4+15=$tmp/sadness.png" \
  "surprise 1+2+5B+26=$tmp/surprise.png" "fear 1+2+4+5+7+20+26=$tmp/fear.png" \
  "anger 4+5+7+23=$tmp/anger.png" "disgust 9+15+16=$tmp/disgust.png"
