#!/usr/bin/env python3
"""docs/arcball-drag.input names the quaternion pane's circle in a comment ("centred at
(CX, CY) with radius R"): check it against the circle the window computes (ui_layout_probe),
so the comment a reader aims by is the circle the drag really uses.

usage: docs_input_comment_test.py PROBE INPUT_FILE"""
import json
import re
import subprocess
import sys


def main():
    probe, input_file = sys.argv[1], sys.argv[2]
    text = open(input_file, encoding="utf-8").read()
    stated = re.search(r"centred\s*#?\s*at \(([-\d.]+), ([-\d.]+)\) with radius ([-\d.]+)", text)
    if not stated:
        print(f"FAIL: {input_file} names no circle ('centred at (X, Y) with radius R')")
        return 1
    cx, cy, r = (float(g) for g in stated.groups())
    layout = json.loads(subprocess.run([probe, "1600x900"], check=True, capture_output=True,
                                       text=True).stdout)
    qx, qy, qr = layout["circles"][2]  # the quaternion pane, right-most
    ok = abs(cx - qx) <= 0.5 and abs(cy - qy) <= 0.5 and abs(r - qr) <= 0.5
    print(f"{'ok' if ok else 'FAIL'}: comment ({cx}, {cy}) r {r}; window ({qx:.2f}, {qy:.2f}) r {qr:.2f}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
