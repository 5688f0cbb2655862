#!/usr/bin/env bash
# clients/facsrig.sh: --help is help (never a datagram), and with nothing
# listening the user gets one line, not dd's "Connection refused".
set -uo pipefail
client=$1
fail() { echo "FAIL: $*" >&2; exit 1; }
out=$(bash "$client" --help 2>&1); st=$?
[[ $st == 0 ]] || fail "--help exited $st"
grep -q "^usage: " <<<"$out" || fail "--help: $out"
out=$(bash "$client" -x 2>&1); st=$?
[[ $st == 64 ]] || fail "-x exited $st: $out"
# A free port: nothing listens there (the kernel answers with ICMP port unreachable).
port=$(python3 -c 'import socket; s=socket.socket(socket.AF_INET, socket.SOCK_DGRAM); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
out=$(FACSRIG_PORT=$port FACSRIG_TIMEOUT=2 bash "$client" '{"cmd":"get"}' 2>&1); st=$?
[[ $st == 2 ]] || fail "no server: exited $st: $out"
grep -q "dd:" <<<"$out" && fail "dd's error leaked: $out"
grep -q "^facsrig.sh: no " <<<"$out" || fail "no server: $out"
echo "shell client: ok"
