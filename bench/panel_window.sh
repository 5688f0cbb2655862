#!/usr/bin/env bash
# The live window's frame rate and the simulation's tick rate at 1280x720,
# with the face alone and with the control panel open (docs/panel.md).
# The window logs both when it closes; this runs each case RUNS times and
# prints one line per run. Default: SDL's offscreen driver (llvmpipe, no
# vsync); set SDL_VIDEODRIVER=x11 under Xvfb or on a desktop instead.
#   bench/panel_window.sh build/src/app/facsrig [SECONDS] [RUNS]
set -euo pipefail
bin=${1:?usage: $0 FACSRIG_BINARY [SECONDS] [RUNS]}
seconds=${2:-10}
runs=${3:-2}
export SDL_VIDEODRIVER=${SDL_VIDEODRIVER:-offscreen}
port=$((20000 + RANDOM % 20000))  # not the default 5000: other rigs may run
for case in "face alone" "face + panel"; do
  extra=()
  [[ $case == *panel* ]] && extra=(--panel --panel-dir "${TMPDIR:-/tmp}")
  for ((i = 1; i <= runs; ++i)); do
    line=$("$bin" --no-devices --window-size 1280x720 --duration "$seconds" --listen "127.0.0.1:$port" "${extra[@]}" 2>&1 |
           grep -o 'window: [0-9]* frames.*' || true)
    echo "$case: ${line:-no window line (did the window open?)}"
  done
done
