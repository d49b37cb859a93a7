#!/usr/bin/env python3
"""Replay cost of `rotlab capture --input`: wall time and peak memory (max RSS of the
process) for scripts of a few events at large frame numbers and of many events: the cost
follows the events, not the largest FRAME.

    /usr/bin/python3 scripts/bench-replay.py [BUILD_DIR]      (default: build)

Prints one line per script: events, largest FRAME, seconds, peak MB."""
import os
import resource
import subprocess
import sys
import tempfile
import time

build = sys.argv[1] if len(sys.argv) > 1 else "build"
rotlab = os.path.join(build, "rotlab")
if not os.access(rotlab, os.X_OK):
    sys.exit("bench-replay.py: no %s (build first)" % rotlab)

scripts = {
    "one event at frame 100000": "100000 left move 10 10\n",
    "press, 1000 moves (one per frame), release": "0 left press 1300 400\n"
    + "".join("%d left move %d %d\n" % (i, 1300 + (i % 50), 400 + (i % 30)) for i in range(1, 1001))
    + "1001 left release 1300 400\n",
    "press, 10 moves spread over 100000 frames": "0 left press 1300 400\n"
    + "".join("%d left move %d 420\n" % (i * 10000, 1300 + i) for i in range(1, 11)),
}
env = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
with tempfile.TemporaryDirectory() as folder:
    for name, text in scripts.items():
        path = os.path.join(folder, "in.txt")
        with open(path, "w") as f:
            f.write(text)
        start = time.monotonic()
        before = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
        # Each run is a fresh child, so RUSAGE_CHILDREN's max RSS is the largest so far.
        run = subprocess.run([rotlab, "capture", "-o", os.path.join(folder, "out.png"),
                              "--input", path], env=env, capture_output=True, text=True)
        seconds = time.monotonic() - start
        peak = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
        if run.returncode != 0:
            sys.exit("bench-replay.py: %s failed: %s" % (name, run.stderr.strip()))
        events = text.count("\n")
        last = int(text.strip().splitlines()[-1].split()[0])
        note = "" if peak > before else " (peak not above an earlier run's)"
        print("%-45s events %5d  last frame %6d  %6.2f s  peak %4d MB%s"
              % (name, events, last, seconds, peak // 1024, note))
