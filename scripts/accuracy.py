#!/usr/bin/python3
"""Accuracy of rotlab's pow and slerp against a 50-digit mpmath reference.

Run with Debian's /usr/bin/python3 (python3-mpmath):

    /usr/bin/python3 scripts/accuracy.py --rotlab build/rotlab \
        --dump build/tests/math/rotlab_accuracy_dump

Two sources of rotlab results, both read back from 17 significant digits:
  * the `rotlab calc pow|slerp ... --json --rad` CLI, a few hundred process runs;
  * rotlab_accuracy_dump, the same math core in one process, thousands of cases, with
    GLM's and Eigen's short-way slerp (and power) printed beside ours for comparison.

Input classes (seeded): random; near-identical (θ = 1e-12 .. 1e-6, and 1e-9); opposite sign
(w < 0, or b on the far side of a); near-180° (π ± 1e-12 .. 1e-6, and π − 1e-9); α in
[0, 1] and, for 30% of the cases, in [−0.5, 1.5]. Every path (direct, short, long) for pow
and for slerp. (The long way round a near-identical pair powers the axis v/|v| of a
transition whose |v| ~ θ/2: a plain b a⁻¹ would leave ε/θ there; rotlab computes that
transition with compensated sums, so it is checked like the rest.)

The CLI normalizes its quaternion arguments first ("normalized first", rotlab::normalize in
double), so its reference is computed from those normalized doubles, mirrored here bit for
bit (Q · (1/√(w² + x² + y² + z²)), summed left to right). That matters only where the
problem itself is ill-conditioned: the long way round a pair 1e-10 apart turns about an
axis that a 1-ulp change of a or b tilts by ~ε/θ = 1e-6 rad, for any implementation.

Measures, per case, with ref the mpmath value of the notes' formula
(Q^α = [cos(αθ/2), v̂ sin(αθ/2)], θ/2 = atan2(|v|, w); slerp(a, b, α) = (b a⁻¹)^α a, the
path picking the antipode of the transition) for the inputs as the doubles they are:
  angle error  = 2 atan2(|vec(ref⁻¹ r)|, w(ref⁻¹ r))   (radians; the antipode counts as 2π)
  norm error   = | |r| − 1 |
Exits 1 if any rotlab figure is above 1e-15 (or a CLI run fails), 0 otherwise.
"""

import argparse
import concurrent.futures
import json
import math
import random
import subprocess
import sys
import time

from mpmath import mp, mpf, sqrt, atan2, sin, cos, pi

mp.dps = 50
LIMIT = 1e-15
PATHS = ("direct", "short", "long")
CLASSES = ("random", "near-identical", "opposite-sign", "near-180")


# ---------------------------------------------------------------------------- reference
def qmul(a, b):
    """Q1 Q2 = [w1 w2 − v1·v2, w1 v2 + w2 v1 + v1 × v2]"""
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return (aw * bw - ax * bx - ay * by - az * bz,
            aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw)


def conj(q):
    return (q[0], -q[1], -q[2], -q[3])


def normalized(q):
    n = sqrt(sum(c * c for c in q))
    return tuple(c / n for c in q)


def ref_pow(q, alpha, path):
    """The notes' power of q (as given, normalized), after the path's choice of antipode."""
    q = normalized(q)
    # At an exact flip (w = 0) long takes −q, short keeps q (rotlab's documented choice).
    if (path == "short" and q[0] < 0) or (path == "long" and q[0] >= 0):
        q = tuple(-c for c in q)
    s = sqrt(q[1] ** 2 + q[2] ** 2 + q[3] ** 2)
    if s == 0:
        if q[0] > 0:
            return (mpf(1), mpf(0), mpf(0), mpf(0))
        return (cos(alpha * pi), sin(alpha * pi), mpf(0), mpf(0))  # rotlab's documented choice
    h = alpha * atan2(s, q[0])
    k = sin(h) / s
    return (cos(h), k * q[1], k * q[2], k * q[3])


def ref_slerp(a, b, alpha, path):
    a, b = normalized(a), normalized(b)
    return qmul(ref_pow(qmul(b, conj(a)), alpha, path), a)


def errors(result, ref):
    """(angle error, |norm − 1|) of a double result against the reference."""
    r = tuple(mpf(c) for c in result)
    e = qmul(conj(ref), r)
    angle = 2 * atan2(sqrt(e[1] ** 2 + e[2] ** 2 + e[3] ** 2), e[0])
    norm_error = abs(sqrt(sum(c * c for c in r)) - 1)
    return float(angle), float(norm_error)


# ---------------------------------------------------------------------------- inputs
class Inputs:
    """Seeded inputs, rounded to doubles (what the programs read); the reference uses those
    doubles exactly."""

    def __init__(self, seed):
        self.rnd = random.Random(seed)

    def unit_vec(self):
        while True:
            v = [mpf(self.rnd.gauss(0, 1)) for _ in range(3)]
            n = sqrt(sum(c * c for c in v))
            if n > 1e-3:
                return [c / n for c in v]

    def unit_quat(self):
        while True:
            q = [mpf(self.rnd.gauss(0, 1)) for _ in range(4)]
            n = sqrt(sum(c * c for c in q))
            if n > 1e-3:
                return tuple(c / n for c in q)

    def rot(self, angle):
        axis = self.unit_vec()
        s = sin(angle / 2)
        return (cos(angle / 2), axis[0] * s, axis[1] * s, axis[2] * s)

    def tiny_angle(self):
        return mpf(10) ** mpf(self.rnd.uniform(-12, -6))

    def alpha(self):
        return self.rnd.uniform(-0.5, 1.5) if self.rnd.random() < 0.3 else self.rnd.random()

    @staticmethod
    def doubles(q):
        return tuple(float(c) for c in q)

    def pow_case(self, cls, i):
        """(q, alpha) as doubles."""
        if cls == "random":
            q = self.unit_quat()
        elif cls == "near-identical":
            q = self.rot(mpf("1e-9") if i % 7 == 0 else self.tiny_angle())
            if i % 2:
                q = tuple(-c for c in q)  # near −1: the direct path's long way round
        elif cls == "opposite-sign":
            q = self.unit_quat()
            if q[0] > 0:
                q = tuple(-c for c in q)
        else:  # near-180: θ = π ∓ gap, w ≈ ±gap/2
            gap = mpf("1e-9") if i % 7 == 0 else self.tiny_angle()
            q = self.rot(pi - gap if i % 2 else pi + gap)
        return self.doubles(q), self.alpha()

    def slerp_case(self, cls, path, i):
        """(a, b, alpha) as doubles, or None when the case is ill-conditioned on this path."""
        a = self.unit_quat()
        if cls == "random":
            b = self.unit_quat()
        elif cls == "near-identical":
            b = qmul(self.rot(mpf("1e-9") if i % 7 == 0 else self.tiny_angle()), a)
        elif cls == "opposite-sign":
            if path == "short" and i % 2:
                b = tuple(-c for c in qmul(self.rot(self.tiny_angle()), a))  # −(a, nudged)
            else:
                b = tuple(-c for c in qmul(self.rot(mpf(self.rnd.uniform(0.05, 3.1))), a))
        else:
            gap = mpf("1e-9") if i % 7 == 0 else self.tiny_angle()
            b = qmul(self.rot(pi - gap if i % 2 else pi + gap), a)
        return self.doubles(a), self.doubles(b), self.alpha()


def rotlab_normalize(q):
    """rotlab::normalize of a double quaternion, in the same double operations."""
    n2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]
    k = 1.0 / math.sqrt(n2)
    return tuple(k * c for c in q)


def fmt(x):
    return "%.17g" % x


def qarg(q):
    return ",".join(fmt(c) for c in q)


# ---------------------------------------------------------------------------- runs
class Worst:
    def __init__(self):
        self.table = {}

    def add(self, who, op, cls, path, angle, norm_error):
        key = (who, op, cls, path)
        n, a, e = self.table.get(key, (0, 0.0, 0.0))
        self.table[key] = (n + 1, max(a, angle), max(e, norm_error))

    def overall(self, who):
        rows = [v for k, v in self.table.items() if k[0] == who]
        return (sum(r[0] for r in rows), max((r[1] for r in rows), default=0.0),
                max((r[2] for r in rows), default=0.0))


def run_dump(dump, inputs, per_cell, worst):
    cases = []
    lines = []
    for op in ("pow", "slerp"):
        for cls in CLASSES:
            for path in PATHS:
                made = 0
                i = 0
                while made < per_cell and i < 4 * per_cell:
                    i += 1
                    if op == "pow":
                        q, alpha = inputs.pow_case(cls, i)
                        lines.append("pow %s %s %s" % (" ".join(map(fmt, q)), fmt(alpha), path))
                        cases.append((op, cls, path, ref_pow(tuple(map(mpf, q)), mpf(alpha), path)))
                    else:
                        c = inputs.slerp_case(cls, path, i)
                        if c is None:
                            break
                        a, b, alpha = c
                        lines.append("slerp %s %s %s %s" % (" ".join(map(fmt, a)), " ".join(map(fmt, b)),
                                                            fmt(alpha), path))
                        cases.append((op, cls, path, ref_slerp(tuple(map(mpf, a)), tuple(map(mpf, b)),
                                                               mpf(alpha), path)))
                    made += 1
    out = subprocess.run([dump], input="\n".join(lines) + "\n", capture_output=True, text=True,
                         check=True).stdout.splitlines()
    if len(out) != len(cases):
        sys.exit("accuracy: dump printed %d lines for %d cases" % (len(out), len(cases)))
    for (op, cls, path, ref), line in zip(cases, out):
        fields = line.split()
        i = 0
        while i < len(fields):
            who = fields[i]
            q = tuple(float(f) for f in fields[i + 1:i + 5])
            worst.add(who if who != "rotlab" else "rotlab (dump)", op, cls, path, *errors(q, ref))
            i += 5
    return len(cases)


def run_cli(rotlab, inputs, per_cell, worst, failures, jobs):
    """Runs the CLI on per_cell cases of every (op, class, path), `jobs` processes at a time."""
    cases = []  # (op, cls, path, args, ref)
    for op in ("pow", "slerp"):
        for cls in CLASSES:
            for path in PATHS:
                for i in range(1, per_cell + 1):
                    if op == "pow":
                        q, alpha = inputs.pow_case(cls, i)
                        args = ["calc", "pow", qarg(q), fmt(alpha), "--path", path, "--json", "--rad"]
                        ref = ref_pow(tuple(map(mpf, rotlab_normalize(q))), mpf(alpha), path)
                    else:
                        c = inputs.slerp_case(cls, path, i)
                        if c is None:
                            break
                        a, b, alpha = c
                        args = ["calc", "slerp", qarg(a), qarg(b), fmt(alpha), "--path", path,
                                "--json", "--rad"]
                        ref = ref_slerp(tuple(map(mpf, rotlab_normalize(a))),
                                        tuple(map(mpf, rotlab_normalize(b))), mpf(alpha), path)
                    cases.append((op, cls, path, args, ref))

    def run(case):
        return subprocess.run([rotlab] + case[3], capture_output=True, text=True)

    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        for (op, cls, path, args, ref), p in zip(cases, pool.map(run, cases)):
            try:
                if p.returncode != 0:
                    raise ValueError("exit %d: %s" % (p.returncode, p.stderr.strip()))
                q = json.loads(p.stdout)["quat"]
                if len(q) != 4:
                    raise ValueError("quat has %d numbers" % len(q))
                worst.add("rotlab (cli)", op, cls, path, *errors(tuple(map(float, q)), ref))
            except (ValueError, KeyError, TypeError) as e:
                failures.append("rotlab %s -> %s" % (" ".join(args), e))
    return len(cases)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rotlab", help="the built rotlab binary (CLI checks)")
    ap.add_argument("--dump", help="the built rotlab_accuracy_dump (bulk checks, GLM/Eigen)")
    ap.add_argument("--dump-cases", type=int, default=500, help="cases per (op, class, path)")
    ap.add_argument("--cli-cases", type=int, default=10, help="CLI runs per (op, class, path)")
    ap.add_argument("--jobs", type=int, default=4, help="CLI processes at a time")
    ap.add_argument("--seed", type=int, default=20261214)
    args = ap.parse_args()
    if not args.rotlab and not args.dump:
        ap.error("give --rotlab and/or --dump")

    start = time.time()
    worst = Worst()
    failures = []
    counts = {}
    if args.dump:
        counts["dump cases"] = run_dump(args.dump, Inputs(args.seed), args.dump_cases, worst)
    if args.rotlab:
        counts["cli runs"] = run_cli(args.rotlab, Inputs(args.seed + 1), args.cli_cases, worst, failures,
                                     args.jobs)

    print("accuracy of pow and slerp vs mpmath (%d digits); limit %.0e; %s; %.1f s"
          % (mp.dps, LIMIT, ", ".join("%d %s" % (v, k) for k, v in counts.items()),
             time.time() - start))
    print("%-14s %-5s %-15s %-6s %6s %12s %12s" % ("source", "op", "class", "path", "cases",
                                                  "angle(rad)", "|norm-1|"))
    for key in sorted(worst.table):
        n, a, e = worst.table[key]
        print("%-14s %-5s %-15s %-6s %6d %12.3e %12.3e" % (key + (n, a, e)))
    print("worst per source and class:")
    whos = sorted({k[0] for k in worst.table})
    for who in whos:
        for cls in CLASSES:
            rows = [v for k, v in worst.table.items() if k[0] == who and k[2] == cls]
            if rows:
                print("  %-14s %-15s angle %.3e rad   |norm-1| %.3e"
                      % (who, cls, max(r[1] for r in rows), max(r[2] for r in rows)))
    print("short path only, beside GLM and Eigen (glm::pow / Eigen identity-slerp for pow):")
    for op in ("pow", "slerp"):
        cells = []
        for who in whos:
            rows = [v for k, v in worst.table.items() if k[0] == who and k[1] == op and k[3] == "short"]
            if rows:
                cells.append("%s %.3e" % (who, max(r[1] for r in rows)))
        print("  %-5s angle: %s" % (op, "   ".join(cells)))
    bad = False
    for who in whos:
        n, a, e = worst.overall(who)
        ours = who.startswith("rotlab")
        verdict = ("ok" if a <= LIMIT and e <= LIMIT else "ABOVE LIMIT") if ours else "(comparison)"
        print("WORST %-14s angle %.3e rad  |norm-1| %.3e  over %d cases  %s" % (who, a, e, n, verdict))
        bad |= ours and not (a <= LIMIT and e <= LIMIT)
    for f in failures[:10]:
        print("CLI FAILURE: " + f)
    if failures:
        print("%d CLI runs failed" % len(failures))
    return 1 if bad or failures else 0


if __name__ == "__main__":
    sys.exit(main())
