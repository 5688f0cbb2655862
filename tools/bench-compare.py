#!/usr/bin/env python3
"""Paired, alternating `facsrig bench` runs of two binaries (or two settings)
on a shared, noisy machine: medians of fps and CPU ms per frame, and the
ratio B/A per configuration.

  tools/bench-compare.py --runs 5 A=old/facsrig B=build/src/app/facsrig -- --size 512x512 --aa none fxaa
  tools/bench-compare.py --runs 5 'A=env LP_NUM_THREADS=1 build/src/app/facsrig' 'B=env LP_NUM_THREADS=2 build/src/app/facsrig'
"""
import argparse
import re
import shlex
import statistics
import subprocess
import sys

# "held" is optional: runs of an older facsrig bench have none.
LINE = re.compile(r"^\s*(\d+x\d+)\s+aa (\w+)\s+static\s+([\d.]+) fps \(cpu\s+([\d.]+) ms\)"
                  r"(?:\s+held\s+([\d.]+) fps \(cpu\s+([\d.]+) ms\))?\s+morph\s+([\d.]+) fps \(cpu\s+([\d.]+) ms")


def run(cmd, extra):
    out = subprocess.run(shlex.split(cmd) + ["bench"] + extra, capture_output=True, text=True, check=True).stdout
    rows = {}
    for line in out.splitlines():
        m = LINE.match(line)
        if m:
            size, aa, sf, sc, hf, hc, mf, mc = m.groups()
            rows[(size, aa, "static")] = (float(sf), float(sc))
            if hf is not None:
                rows[(size, aa, "held")] = (float(hf), float(hc))
            rows[(size, aa, "morph")] = (float(mf), float(mc))
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("variants", nargs="+", help="NAME=COMMAND (the facsrig binary, maybe behind env)")
    argv = sys.argv[1:]
    cut = argv.index("--") if "--" in argv else len(argv)
    args, extra = ap.parse_args(argv[:cut]), argv[cut + 1:]
    variants = [v.split("=", 1) for v in args.variants]
    results = {name: {} for name, _ in variants}
    for i in range(args.runs):
        order = variants if i % 2 == 0 else list(reversed(variants))  # alternate who goes first
        for name, cmd in order:
            for key, val in run(cmd, extra).items():
                results[name].setdefault(key, []).append(val)
        print(f"run {i + 1}/{args.runs} done", file=sys.stderr)
    base = variants[0][0]
    # Every variant's rows, in the bench's order: an older binary has no "held".
    pose_order = {"static": 0, "held": 1, "morph": 2}
    keys = sorted(set().union(*(results[n] for n, _ in variants)), key=lambda k: (k[0], k[1], pose_order.get(k[2], 3)))
    print(f"| size | aa | pose | " + " | ".join(f"{n} fps (cpu ms)" for n, _ in variants) +
          "".join(f" | {n}/{base} fps" for n, _ in variants[1:]) + " |")
    print("|---" * (3 + len(variants) + len(variants) - 1) + "|")
    for k in keys:
        med = {n: (statistics.median(v[0] for v in results[n][k]), statistics.median(v[1] for v in results[n][k]))
               for n, _ in variants if k in results[n]}
        cells = " | ".join(f"{med[n][0]:.1f} ({med[n][1]:.1f})" if n in med else "-" for n, _ in variants)
        ratios = "".join(f" | {med[n][0] / med[base][0]:.2f}" if n in med and base in med else " | -"
                         for n, _ in variants[1:])
        print(f"| {k[0]} | {k[1]} | {k[2]} | {cells}{ratios} |")


if __name__ == "__main__":
    main()
