#!/usr/bin/env python3
"""facsrig UDP client: Python 3 standard library only.

Use as a module:

    from facsrig_client import Client
    with Client(port=5000) as face:
        face.set({"AU12": 3, "AU6": "B"}, speed=0.1)          # replaces the expression
        face.set({"AU1": 2}, merge=True)                        # changes only AU1
        face.envelope({"AU12": 4}, onset=0.3, apex=1.0, offset=0.5)
        face.preset("surprise", intensity=3)
        print(face.get()["current"])
        face.send_openfacs({"AU1": 3, "AU2": 3, "Speed": 0.05})  # OpenFACS message, no reply

or as a tiny command line (python3 facsrig_client.py --help):

    python3 facsrig_client.py set AU12=3 AU6=B --speed 0.1
    python3 facsrig_client.py envelope AU12=4 --onset 0.3 --apex 1 --offset 0.5
    python3 facsrig_client.py get

Every extended command gets exactly one JSON reply; the client tags each
request with an "id", waits up to `timeout` seconds for the reply carrying
that id and resends up to `retries` times (UDP may drop datagrams). A reply
with "ok": false raises FacsrigError with the server's message. See docs/api.md.
"""

import argparse
import itertools
import json
import socket
import sys

__all__ = ["Client", "FacsrigError", "FacsrigTimeout"]


class FacsrigError(RuntimeError):
    """The server refused a request ("ok": false); the message names the field."""

    def __init__(self, message, reply):
        super().__init__(message)
        self.reply = reply


class FacsrigTimeout(TimeoutError):
    """No reply after every retry: is facsrig running, on this host and port?"""


class Client:
    def __init__(self, host="127.0.0.1", port=5000, timeout=1.0, retries=3):
        self.address = (host, port)
        self.timeout = timeout
        self.retries = retries
        self._ids = itertools.count(1)
        family = socket.AF_INET6 if ":" in host else socket.AF_INET
        self._sock = socket.socket(family, socket.SOCK_DGRAM)

    def close(self):
        self._sock.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    # -- transport ---------------------------------------------------------

    def send_raw(self, message):
        """Sends one datagram (a dict is JSON-encoded) and does not wait."""
        data = message if isinstance(message, (bytes, bytearray)) else (
            message.encode() if isinstance(message, str) else json.dumps(message).encode())
        self._sock.sendto(data, self.address)

    def send_openfacs(self, aus, speed=None):
        """An OpenFACS message ({"AU1": 3, ..., "Speed": 0.05}): replaces the whole
        expression (AUs not named go to 0). OpenFACS messages get no reply."""
        message = dict(aus)
        if speed is not None:
            message["Speed"] = speed
        self.send_raw(message)

    def request(self, cmd, **keys):
        """Sends {"cmd": cmd, **keys, "id": n} and returns the reply dict.
        Keys whose value is None are left out."""
        request_id = next(self._ids)
        message = {"cmd": cmd, "id": request_id}
        message.update({k: v for k, v in keys.items() if v is not None})
        data = json.dumps(message).encode()
        for _ in range(self.retries + 1):
            self._sock.sendto(data, self.address)
            reply = self._wait_for(request_id)
            if reply is not None:
                if not reply.get("ok", False):
                    raise FacsrigError(reply.get("error", "request refused"), reply)
                return reply
        raise FacsrigTimeout("no reply from facsrig at %s:%d to %r after %d tries of %.1f s"
                             % (self.address[0], self.address[1], cmd, self.retries + 1, self.timeout))

    def _wait_for(self, request_id):
        self._sock.settimeout(self.timeout)
        while True:
            try:
                data, _ = self._sock.recvfrom(65536)
            except socket.timeout:
                return None
            try:
                reply = json.loads(data)
            except ValueError:
                continue
            # A late reply to an earlier (retried) request carries another id: skip it.
            if isinstance(reply, dict) and reply.get("id") == request_id:
                return reply

    # -- commands ----------------------------------------------------------

    def set(self, aus, speed=None, merge=None, onset=None, apex=None, offset=None, easing=None):
        """Sets AU targets: {"AU12": 3, "AU6L": "B"} (0-5 or "A".."E"). Without
        merge, AUs not named go to 0. With onset/apex/offset (seconds) the AUs
        follow a timed envelope instead of `speed`. Returns the reply (tick)."""
        return self.request("set", aus=aus, speed=speed, merge=merge, onset=onset, apex=apex,
                            offset=offset, easing=easing)

    def envelope(self, aus, onset=0.0, apex=None, offset=0.0, easing=None, merge=None):
        """Rise over `onset` s, hold `apex` s (None: hold until replaced), return
        over `offset` s. Touches only the AUs named unless merge=False."""
        return self.set(aus, merge=merge, onset=onset, apex=apex, offset=offset, easing=easing)

    def get(self, all=False):
        """The state: tick, target, current (non-zero AUs, or all), idle, frozen."""
        return self.request("get", all=all or None)

    def presets(self):
        """The preset names and their AUs: [{"name": ..., "aus": ...}, ...]."""
        return self.request("presets")["presets"]

    def preset(self, name, intensity=None, speed=None, merge=None, onset=None, apex=None, offset=None,
               easing=None):
        """An expression preset (EMFACS "happiness" ... "contempt", OpenFACS
        "openfacs-surprise" ...) scaled by intensity 0-5 (default 5)."""
        return self.request("preset", name=name, intensity=intensity, speed=speed, merge=merge,
                            onset=onset, apex=apex, offset=offset, easing=easing)

    def idle(self, **behaviours):
        """Idle motion on/off: idle(blink=False), idle(all=True); returns the states."""
        return self.request("idle", **behaviours)["idle"]

    def reset(self, speed=None):
        """Every AU target to 0 (and unfreezes)."""
        return self.request("reset", speed=speed)

    def freeze(self, on=True):
        """Holds the face as it is now, ignoring new targets, until freeze(False)."""
        return self.request("freeze", on=on)

    def help(self):
        """The command names and the server's version."""
        return self.request("help")


# -- command line ------------------------------------------------------------

def _intensity(text):
    try:
        return float(text)
    except ValueError:
        return text  # "A".."E": the server checks it


def _aus(pairs):
    aus = {}
    for pair in pairs:
        key, sep, value = pair.partition("=")
        if not sep:
            raise SystemExit("expected AU=VALUE, e.g. AU12=3 or AU6L=B; got %r" % pair)
        aus[key] = _intensity(value)
    return aus


def _on_off(text):
    if text.lower() in ("on", "true", "1", "yes"):
        return True
    if text.lower() in ("off", "false", "0", "no"):
        return False
    raise SystemExit("expected on or off, got %r" % text)


def main(argv=None):
    p = argparse.ArgumentParser(description="facsrig UDP client (see docs/api.md)")
    p.add_argument("--host", default="127.0.0.1")
    p.add_argument("--port", type=int, default=5000)
    p.add_argument("--timeout", type=float, default=1.0, help="seconds to wait for each reply")
    p.add_argument("--retries", type=int, default=3)
    sub = p.add_subparsers(dest="command", required=True)
    s = sub.add_parser("set", help="set AU targets: set AU12=3 AU6L=B [--speed S] [--merge]")
    s.add_argument("aus", nargs="+")
    s.add_argument("--speed", type=float)
    s.add_argument("--merge", action="store_true", help="change only the AUs named")
    e = sub.add_parser("envelope", help="timed envelope: envelope AU12=4 --onset 0.3 --apex 1 --offset 0.5")
    e.add_argument("aus", nargs="+")
    e.add_argument("--onset", type=float, default=0.0)
    e.add_argument("--apex", type=float)
    e.add_argument("--offset", type=float, default=0.0)
    e.add_argument("--easing", choices=["linear", "ease-in", "ease-out", "ease-in-out"])
    g = sub.add_parser("get", help="print the state")
    g.add_argument("--all", action="store_true", help="every channel, not only non-zero ones")
    sub.add_parser("presets", help="list the presets")
    pr = sub.add_parser("preset", help="preset NAME [--intensity I] [--speed S]")
    pr.add_argument("name")
    pr.add_argument("--intensity", type=_intensity)
    pr.add_argument("--speed", type=float)
    i = sub.add_parser("idle", help="idle blink=off neck=on ... (blink, mouth, eyelids, neck, all)")
    i.add_argument("settings", nargs="+")
    r = sub.add_parser("reset", help="all AUs to 0")
    r.add_argument("--speed", type=float)
    o = sub.add_parser("openfacs", help="send an OpenFACS message (no reply): openfacs AU1=3 AU2=3 --speed 0.05")
    o.add_argument("aus", nargs="+")
    o.add_argument("--speed", type=float)
    raw = sub.add_parser("raw", help="send a JSON text as is and print the reply, if any")
    raw.add_argument("json")
    sub.add_parser("help", help="the server's commands and version")
    a = p.parse_args(argv)

    with Client(a.host, a.port, a.timeout, a.retries) as c:
        try:
            if a.command == "set":
                reply = c.set(_aus(a.aus), speed=a.speed, merge=True if a.merge else None)
            elif a.command == "envelope":
                reply = c.envelope(_aus(a.aus), onset=a.onset, apex=a.apex, offset=a.offset, easing=a.easing)
            elif a.command == "get":
                reply = c.get(all=a.all)
            elif a.command == "presets":
                reply = c.presets()
            elif a.command == "preset":
                reply = c.preset(a.name, intensity=a.intensity, speed=a.speed)
            elif a.command == "idle":
                settings = {}
                for pair in a.settings:
                    key, _, value = pair.partition("=")
                    settings[key] = _on_off(value)
                reply = c.idle(**settings)
            elif a.command == "reset":
                reply = c.reset(speed=a.speed)
            elif a.command == "openfacs":
                c.send_openfacs(_aus(a.aus), speed=a.speed)
                return 0
            elif a.command == "raw":
                c.send_raw(a.json)
                c._sock.settimeout(a.timeout)
                try:
                    data, _ = c._sock.recvfrom(65536)
                    print(data.decode(errors="replace"))
                except socket.timeout:
                    print("(no reply: OpenFACS messages and undecodable datagrams get none)", file=sys.stderr)
                return 0
            else:
                reply = c.help()
        except FacsrigError as err:
            print("facsrig refused: %s" % err, file=sys.stderr)
            return 1
        except FacsrigTimeout as err:
            print(str(err), file=sys.stderr)
            return 2
    print(json.dumps(reply, indent=2, sort_keys=True))
    return 0


if __name__ == "__main__":
    sys.exit(main())
