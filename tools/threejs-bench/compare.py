#!/usr/bin/env python3
"""Table of `facsrig bench` against the three.js bench (bench.mjs) from their
saved outputs: medians over the runs of fps and CPU ms per frame per size,
antialiasing mode and pose, and the ratio facsrig / three.js (fps; for CPU,
three.js ms / facsrig ms, so above 1 means facsrig is cheaper either way).

  compare.py --facsrig run1-facsrig.txt run2-facsrig.txt --three run1-three.txt run2-three.txt
"""
import argparse
import re
import statistics
import sys

# "held" (facsrig's held expression) is optional: three.js's lines and older runs have none,
# and the table compares static and morph only.
LINE = re.compile(r"^\s*(\d+x\d+)\s+aa (\w+)\s+static\s+([\d.]+) fps \(cpu\s+([\d.]+) ms\)"
                  r"(?:\s+held\s+([\d.]+) fps \(cpu\s+([\d.]+) ms\))?\s+morph\s+([\d.]+) fps \(cpu\s+([\d.]+) ms")
RENDERER = re.compile(r"^three\.js bench \[([\w-]+)\]: .*?morph targets; (.*?); \d+ frames each")


def read(path):
    """{(backend, size, aa, pose): (fps, cpu ms)}; facsrig's lines have backend "facsrig"."""
    rows = {}
    try:
        text = open(path).read()
    except OSError as e:
        sys.exit(f"compare.py: {path}: {e.strerror}")
    backend = "facsrig"
    for line in text.splitlines():
        r = RENDERER.match(line)
        if r:
            backend = r.group(1)
        m = LINE.match(line)
        if m:
            size, aa, sf, sc, _, _, mf, mc = m.groups()
            rows[(backend, size, aa, "static")] = (float(sf), float(sc))
            rows[(backend, size, aa, "morph")] = (float(mf), float(mc))
    if not rows:
        sys.exit(f"compare.py: {path}: no bench lines (did the run fail?)")
    return rows


def medians(paths):
    runs = [read(p) for p in paths]
    keys = set().union(*runs)
    return {k: (statistics.median(r[k][0] for r in runs if k in r), statistics.median(r[k][1] for r in runs if k in r))
            for k in keys}


def renderers(paths):
    seen = []
    for p in paths:
        for line in open(p).read().splitlines():
            m = RENDERER.match(line)
            if m:
                seen.append(f"[{m.group(1)}] {m.group(2)}")
    return sorted(set(seen))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--facsrig", nargs="+", required=True)
    ap.add_argument("--three", nargs="+", required=True)
    args = ap.parse_args()
    f, t = medians(args.facsrig), medians(args.three)
    for r in renderers(args.three):
        print(f"three.js renderer: {r}")
    print(f"medians of {len(args.facsrig)} facsrig and {len(args.three)} three.js runs")
    print("| three.js backend | size | aa | pose | facsrig fps (CPU ms) | three.js fps (CPU ms) "
          "| facsrig/three.js fps | three.js/facsrig CPU ms |")
    print("|---|---|---|---|---|---|---|---|")
    order = {"none": 0, "fxaa": 1, "msaa": 2}
    for k in sorted(t, key=lambda k: (k[0], -int(k[1].split("x")[0]), order.get(k[2], 9), k[3] != "static")):
        fk = ("facsrig",) + k[1:]
        if fk not in f:
            continue
        (ff, fc), (tf, tc) = f[fk], t[k]
        print(f"| {k[0]} | {k[1]} | {k[2]} | {k[3]} | {ff:.1f} ({fc:.1f}) | {tf:.1f} ({tc:.1f}) "
              f"| {ff / tf:.2f} | {tc / fc:.2f} |")


if __name__ == "__main__":
    main()
