#!/usr/bin/env python3
"""ctest: clients/facsrig_client.py and clients/facsrig.sh against the real
facsrig binary on a loopback port. Usage: python_client_test.py FACSRIG CLIENTS_DIR"""

import json
import os
import re
import signal
import subprocess
import sys
import time

facsrig, clients = sys.argv[1], sys.argv[2]
sys.path.insert(0, clients)
from facsrig_client import Client, FacsrigError, FacsrigTimeout  # noqa: E402

failures = []


def check(condition, what):
    if not condition:
        failures.append(what)
        print("FAIL:", what)


def wait_for(client, predicate, seconds=3.0):
    deadline = time.time() + seconds
    state = client.get()
    while not predicate(state) and time.time() < deadline:
        time.sleep(0.01)
        state = client.get()
    return state


proc = subprocess.Popen([facsrig, "--listen", "127.0.0.1:0", "--no-idle", "--seed", "1", "--log-level", "info"],
                        stderr=subprocess.PIPE, text=True)
port = None
for line in proc.stderr:
    m = re.search(r"listening on udp 127\.0\.0\.1:(\d+)", line)
    if m:
        port = int(m.group(1))
        break
try:
    check(port is not None, "facsrig announced its port")
    with Client(port=port, timeout=1.0) as face:
        h = face.help()
        check({"set", "get", "preset", "presets", "idle", "reset"} <= set(h["commands"]), "help lists the commands")
        check(isinstance(h["version"], str), "help gives the version")

        r = face.set({"AU12": 3}, speed=1.0)
        check(r["ok"] is True and isinstance(r["tick"], int), "set replies ok with the tick")
        s = wait_for(face, lambda s: s["current"].get("AU12L") == 3)
        check(s["current"].get("AU12R") == 3, "set AU12 drives both sides")

        face.set({"AU1": 2}, speed=1.0, merge=True)
        s = wait_for(face, lambda s: s["current"].get("AU1L") == 2)
        check(s["target"].get("AU12L") == 3, "merge keeps the other AUs")
        face.set({"AU6L": "B"}, speed=1.0)
        s = wait_for(face, lambda s: s["target"].get("AU6L") == 2)
        check("AU12L" not in s["target"] and "AU1L" not in s["target"], "set without merge replaces the expression")

        face.envelope({"AU26": 4}, onset=0.1, apex=0.3, offset=0.1)
        s = wait_for(face, lambda s: s["current"].get("AU26") == 4)
        check(s["current"].get("AU26") == 4, "the envelope reaches its apex")
        check(s["target"].get("AU6L") == 2, "an envelope touches only its AUs")
        s = wait_for(face, lambda s: "AU26" not in s["current"])
        check("AU26" not in s["current"], "the envelope returns to rest")

        names = [p["name"] for p in face.presets()]
        check({"happiness", "sadness", "surprise", "fear", "anger", "disgust", "contempt"} <= set(names),
              "presets lists the EMFACS prototypes")
        r = face.preset("surprise", intensity=3, speed=1.0)
        check(r["preset"] == "surprise", "preset replies with its name")
        s = wait_for(face, lambda s: s["target"].get("AU1L") == 3)
        check(s["target"].get("AU26") == 3 and s["target"].get("AU5L") == 1.2, "preset scaled by intensity 3/5")

        idle = face.idle(blink=False)
        check(idle["blink"] is False, "idle blink off")
        check(face.get(all=True)["current"].get("AU45") == 0, "get all lists every channel")

        try:
            face.set({"AU99": 1})
            check(False, "an unknown AU is refused")
        except FacsrigError as err:
            check("/aus/AU99" in str(err), "the error names the field: %s" % err)
            check(err.reply["ok"] is False, "the error reply is kept")

        face.send_openfacs({"AU1": 3, "AU2": 3, "AU5": 3, "AU26": 3}, speed=1.0)
        s = wait_for(face, lambda s: s["target"].get("AU2R") == 3)
        check(s["target"].get("AU26") == 3 and "AU6L" not in s["target"], "OpenFACS message replaces the expression")

        face.reset(speed=1.0)
        s = wait_for(face, lambda s: not s["target"])
        check(s["target"] == {}, "reset clears every target")
        check(face.freeze()["frozen"] is True and face.freeze(False)["frozen"] is False, "freeze on and off")

    # The command line.
    out = subprocess.run([sys.executable, os.path.join(clients, "facsrig_client.py"), "--port", str(port),
                          "set", "AU12=4", "AU6L=C", "--speed", "1"], capture_output=True, text=True, timeout=20)
    check(out.returncode == 0 and json.loads(out.stdout)["ok"] is True, "CLI set: %s %s" % (out.stdout, out.stderr))
    out = subprocess.run([sys.executable, os.path.join(clients, "facsrig_client.py"), "--port", str(port),
                          "set", "AU12=9"], capture_output=True, text=True, timeout=20)
    check(out.returncode == 1 and "out of range" in out.stderr, "CLI reports refusals: %s" % out.stderr)

    # The shell example.
    env = dict(os.environ, FACSRIG_PORT=str(port))
    out = subprocess.run(["bash", os.path.join(clients, "facsrig.sh"), '{"cmd":"get"}'], capture_output=True,
                         text=True, env=env, timeout=20)
    check(out.returncode == 0 and json.loads(out.stdout)["target"].get("AU6L") == 3,
          "facsrig.sh get: %r %r" % (out.stdout, out.stderr))
    out = subprocess.run(["bash", os.path.join(clients, "facsrig.sh"), '{"cmd":"set","aus":{"AU99":1}}'],
                         capture_output=True, text=True, env=env, timeout=20)
    check(out.returncode == 1 and '"ok":false' in out.stdout, "facsrig.sh reports refusals: %r" % out.stdout)
finally:
    proc.send_signal(signal.SIGINT)
    try:
        proc.wait(timeout=10)
    except subprocess.TimeoutExpired:
        proc.kill()
        failures.append("facsrig stopped on SIGINT")

# Nobody listening: a clear timeout, after the retries.
with Client(port=9, timeout=0.1, retries=1) as nobody:
    try:
        nobody.get()
        check(False, "a timeout without a server")
    except FacsrigTimeout as err:
        check("after 2 tries" in str(err), "timeout message: %s" % err)
    except ConnectionRefusedError:
        pass  # loopback may report the closed port instead; also not a hang

check(proc.returncode == 0, "facsrig exited cleanly (%s)" % proc.returncode)
print("%d failures" % len(failures))
sys.exit(1 if failures else 0)
