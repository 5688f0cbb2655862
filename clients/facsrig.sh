#!/usr/bin/env bash
# facsrig from the shell: bash's /dev/udp plus coreutils (timeout, dd), all in
# a default Debian install; no netcat or socat needed. See docs/api.md.
#
#   clients/facsrig.sh '{"cmd":"set","aus":{"AU12":3},"speed":0.1}'
#   clients/facsrig.sh '{"cmd":"get"}'
#   clients/facsrig.sh '{"AU1": 3, "AU2": 3, "AU26": 3, "Speed": 0.05}'   # OpenFACS: no reply
#
# Environment: FACSRIG_HOST (127.0.0.1), FACSRIG_PORT (5000), FACSRIG_TIMEOUT (1 s).
# Exit status: 0 with the reply on stdout; 1 when the reply says "ok":false;
# 2 when no reply came (an OpenFACS message never gets one: that is not an error
# for messages without "cmd").
set -u
host=${FACSRIG_HOST:-127.0.0.1}
port=${FACSRIG_PORT:-5000}
wait=${FACSRIG_TIMEOUT:-1}

usage() {
  echo "usage: $0 'JSON'   (one message per call; see docs/api.md)"
  echo "  e.g. $0 '{\"cmd\":\"set\",\"aus\":{\"AU12\":3},\"speed\":0.1}'"
  echo "environment: FACSRIG_HOST ($host), FACSRIG_PORT ($port), FACSRIG_TIMEOUT ($wait s)"
}
case ${1-} in
  -h | --help) usage; exit 0 ;;
  -*) echo "facsrig.sh: unknown option $1" >&2; usage >&2; exit 64 ;;  # never sent as a datagram
esac
if [ $# -ne 1 ]; then
  usage >&2
  exit 64
fi
message=$1

# A connected UDP socket on fd 3: writes go to facsrig, reads return its replies.
exec 3<>"/dev/udp/$host/$port" || exit 2
printf '%s' "$message" >&3

case $message in
  *'"cmd"'*) ;;
  *) exit 0 ;;  # an OpenFACS message: no reply is sent
esac

# One read() takes one whole datagram (bash's read builtin would take one byte of it).
# dd's own errors (ECONNREFUSED when nothing listens) become one clear line.
reply=$(timeout "$wait" dd bs=65536 count=1 status=none <&3 2>/dev/null)
status=$?
if [ -z "$reply" ]; then
  if [ "$status" -eq 124 ]; then
    echo "facsrig.sh: no reply from $host:$port within $wait s" >&2
  else
    echo "facsrig.sh: no facsrig listening on $host:$port (connection refused)" >&2
  fi
  exit 2
fi
printf '%s\n' "$reply"
case $reply in
  *'"ok":false'*) exit 1 ;;
esac
exit 0
