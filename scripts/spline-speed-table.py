#!/usr/bin/python3
"""The three spline schemes' angular speed over five keys, as a table.

Runs `rotlab calc spline --scheme S --samples K --json` for slerp, catmull-rom and squad on
the same five keys (a tour of different axes) and prints, per sample time T, each scheme's
angular speed omega (deg per unit T) and its rate omega_dot (deg per unit T^2). Piecewise
slerp's speed is flat within a segment and steps at every interior key; Catmull-Rom's and
squad's are continuous there. Below the table: at each interior key, each scheme's speed just
before the key (the last sample of the segment ending there, continued to the key) and at it.

It checks, outside the UI, what the timeline's speed plots show.

    scripts/spline-speed-table.py [--rotlab build/rotlab] [--samples 41]
"""
import argparse
import json
import math
import subprocess
import sys

SCHEMES = ["slerp", "catmull-rom", "squad"]


def axis_angle(axis, degrees):
    n = math.sqrt(sum(a * a for a in axis))
    h = math.radians(degrees) / 2
    return [math.cos(h)] + [a / n * math.sin(h) for a in axis]


def mul(a, b):
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return [aw * bw - ax * bx - ay * by - az * bz,
            aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw]


def five_keys():
    """Identity, then turns of different sizes about different axes, each on the one before."""
    steps = [([0, 0, 1], 90), ([1, 0, 0], 60), ([0, 1, 1], 120), ([1, -1, 0], 45)]
    keys = [[1.0, 0.0, 0.0, 0.0]]
    for axis, deg in steps:
        keys.append(mul(axis_angle(axis, deg), keys[-1]))
    return keys


def run(rotlab, args):
    r = subprocess.run([rotlab, "calc", "spline"] + args + ["--json"], capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"spline-speed-table: rotlab failed: {r.stderr.strip()}")
    return json.loads(r.stdout)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--rotlab", default="build/rotlab")
    p.add_argument("--samples", type=int, default=41, help="samples over [0, 4] (default 41: every 0.1)")
    a = p.parse_args()
    keys = five_keys()
    key_args = [",".join(f"{c:.17g}" for c in k) for k in keys]
    results = {s: run(a.rotlab, ["--scheme", s, "--samples", str(a.samples)] + key_args)["samples"]
               for s in SCHEMES}

    print("keys (w,x,y,z) at T = 0..4:")
    for i, k in enumerate(key_args):
        print(f"  c_{i} = {k}")
    print()
    header = f"{'T':>6} " + " ".join(f"{s + ' omega':>18} {'omega_dot':>10}" for s in SCHEMES)
    print(header)
    print("-" * len(header))
    for j in range(a.samples):
        t = results["slerp"][j]["t"]
        row = f"{t:6.3f} "
        # + 0.0: a rate of -1e-10 prints as 0.000, not -0.000
        row += " ".join(f"{results[s][j]['omega'] + 0.0:18.6f} {round(results[s][j]['omega_dot'], 3) + 0.0:10.3f}"
                        for s in SCHEMES)
        print(row)
    print()
    print("omega in deg per unit T, omega_dot in deg per unit T^2; a sample at a key belongs to")
    print("the segment it starts. At each interior key, the speed arriving (left) and leaving (right):")
    # The left limit at key k is segment k-1's speed at u = 1. With 1000 samples per segment key
    # k is a sample; the speed arriving is the sample before it continued to the key by its
    # rate (two-step Adams-Bashforth, error ~1e-7 deg per unit T here).
    dense = 4 * 1000 + 1
    fine = {s: run(a.rotlab, ["--scheme", s, "--samples", str(dense)] + key_args)["samples"] for s in SCHEMES}
    for k in range(1, len(keys) - 1):
        j = k * 1000
        cells = []
        for s in SCHEMES:
            older, before, at = fine[s][j - 2], fine[s][j - 1], fine[s][j]
            dt = at["t"] - before["t"]
            left = before["omega"] + dt * (1.5 * before["omega_dot"] - 0.5 * older["omega_dot"])
            cells.append(f"{s}: {left:9.4f} -> {at['omega']:9.4f} (jump {at['omega'] - left:+9.4f})")
        print(f"  key {k}: " + "   ".join(cells))


if __name__ == "__main__":
    main()
