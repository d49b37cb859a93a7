#!/usr/bin/python3
"""The window's tests under Xvfb (run by CTest through xvfb-run; see tests/ui/CMakeLists.txt).

  window_test.py screenshot ROTLAB PROBE WORKDIR   --frames/--screenshot writes a PNG of three panes
  window_test.py drag       ROTLAB PROBE WORKDIR   an xdotool drag in the quaternion pane moves key B
                                                   by exactly the arcball rotation of last_drag
  window_test.py hidpi      ROTLAB PROBE WORKDIR   at Xft.dpi 192: a 3200x1800 window, font 18, and a drag
                                                   at twice the pixels turns key B as at 100 %
  window_test.py shiftdrag  ROTLAB PROBE WORKDIR   a Shift-drag (xdotool) is constrained to the eye's y
  window_test.py keys       ROTLAB WORKDIR         shortcuts E, P and Ctrl+C / Ctrl+V through the clipboard
  window_test.py doubleclick ROTLAB WORKDIR        a double click in a pane frames the keys as F does
  window_test.py fontkeys   ROTLAB PROBE WORKDIR   twelve font changes (+ and −): every panel still drawn
  window_test.py nodisplay  ROTLAB WORKDIR         no DISPLAY: one line suggesting capture, exit 1
  window_test.py badstate   ROTLAB WORKDIR         malformed --state: one line naming the field, exit 2
  window_test.py allornothing ROTLAB WORKDIR       --state-out fails (a full device): the --screenshot
                                                   that was there is not replaced, nothing left behind
  window_test.py demos      ROTLAB PROBE WORKDIR   every demo (--list-demos) opens with --demo, draws its
                                                   card, and its state is the loader's; a bad demo exits 2
  window_test.py demokeys   ROTLAB PROBE WORKDIR         Right / Left / Page Down / Page Up step through the menu

Each prints what it checked and exits non-zero on the first failed check.
"""
import json
import math
import os
import stat
import struct
import subprocess
import sys
import time
import zlib


def fail(message):
    print("FAIL: " + message, file=sys.stderr)
    sys.exit(1)


def check(condition, message):
    if not condition:
        fail(message)
    print("ok: " + message)


# --- a minimal PNG reader (8-bit RGB/RGBA, the five filters) --------------------------------
def read_png(path):
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        fail(path + " is not a PNG")
    pos, idat, width, height, channels = 8, b"", 0, 0, 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        pos += 12 + length
        if kind == b"IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", body[:10])
            if depth != 8 or colour not in (2, 6):
                fail("unexpected PNG format depth %d colour %d" % (depth, colour))
            channels = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            idat += body
    raw = zlib.decompress(idat)
    stride = width * channels
    rows, previous = [], bytearray(stride)
    for y in range(height):
        kind = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - channels] if i >= channels else 0
            b = previous[i]
            c = previous[i - channels] if i >= channels else 0
            if kind == 1:
                line[i] = (line[i] + a) & 255
            elif kind == 2:
                line[i] = (line[i] + b) & 255
            elif kind == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                pred = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
                line[i] = (line[i] + pred) & 255
        rows.append(line)
        previous = line
    return width, height, lambda x, y: tuple(rows[y][x * channels:x * channels + 3])


def read_png_row(path, y):
    """(width, height, row): one row of a PNG as RGB triples, through ImageMagick's convert (a
    tenth of a second, where read_png decodes the whole picture in Python in 1.5 s)."""
    size = subprocess.run(["convert", path, "-format", "%w %h", "info:"], check=True,
                          capture_output=True, text=True, timeout=30).stdout.split()
    width, height = int(size[0]), int(size[1])
    raw = subprocess.run(["convert", path, "-crop", "%dx1+0+%d" % (width, y), "+repage", "-alpha", "off",
                          "-depth", "8", "rgb:-"], check=True, capture_output=True, timeout=30).stdout
    if len(raw) != 3 * width:
        fail("%s: row %d is %d bytes, expected %d" % (path, y, len(raw), 3 * width))
    return width, height, [tuple(raw[3 * x:3 * x + 3]) for x in range(width)]


# --- quaternions [w, x, y, z] as the notes write them ------------------------------------
def qmul(a, b):
    w1, x1, y1, z1 = a
    w2, x2, y2, z2 = b
    return [w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
            w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
            w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
            w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2]


def qinv(q):
    return [q[0], -q[1], -q[2], -q[3]]


def lift(cx, cy, r, px, py):
    x, y = (px - cx) / r, (cy - py) / r
    r2 = x * x + y * y
    if r2 >= 1.0:
        n = math.sqrt(r2)
        return [x / n, y / n, 0.0]
    z = math.sqrt(1.0 - r2)
    n = math.sqrt(x * x + y * y + z * z)
    return [x / n, y / n, z / n]


def probe(probe_binary, size, *state):
    out = subprocess.run([probe_binary, size] + list(state), check=True, capture_output=True,
                         text=True).stdout
    return json.loads(out)


def default_state(path, **overrides):
    state = {
        "version": 1,
        "keys": {"a": {"t": [0, 0, 0], "q": [1, 0, 0, 0]},
                 "b": {"t": [0, 0, 0], "q": [0.3153223623952687, 0, 0.9489846193555862, 0]}},
        # The sandbox's default eye (sandbox/app_state.h): 6 from the origin, 20° up, pitched down.
        "eye": {"t": [0, 2.0521208599540124, 5.638155724715451],
                "q": [0.984807753012208, -0.17364817766693033, 0, 0]},
        "alpha": 0.5, "target": "b", "frame": "object-eye", "path": "short",
        "euler_order": "XYZ", "last_drag": None, "font_size": 18,
    }
    state.update(overrides)
    with open(path, "w") as f:
        json.dump(state, f)
    return state


def window_env(workdir):
    env = dict(os.environ)
    env["XDG_CONFIG_HOME"] = os.path.join(workdir, "config")  # imgui.ini goes here, not ~
    return env


# --- the tests ------------------------------------------------------------------------------
def test_screenshot(rotlab, probe_binary, workdir):
    state_path = os.path.join(workdir, "screenshot_state.json")
    default_state(state_path)
    png = os.path.join(workdir, "window.png")
    if os.path.exists(png):
        os.remove(png)
    run = subprocess.run([rotlab, "--state", state_path, "--frames", "5", "--screenshot", png],
                         env=window_env(workdir), capture_output=True, text=True, timeout=60)
    check(run.returncode == 0, "rotlab --frames 5 --screenshot exits 0 (stderr: %r)" % run.stderr)
    width, height, pixel = read_png(png)
    check((width, height) == (1600, 900), "the screenshot is 1600x900 (got %dx%d)" % (width, height))
    layout = probe(probe_binary, "1600x900", state_path)
    clear = (28, 31, 36)  # render::PaneScene's clear colour (0.11, 0.12, 0.14)

    def near(a, b, tol=6):
        return all(abs(p - q) <= tol for p, q in zip(a, b))

    for i, (x, y, w, h) in enumerate(layout["panes"]):
        x, y, w, h = int(x), int(y), int(w), int(h)
        # A pane's upper right corner, below its title, is the clear colour of its viewport.
        corner = pixel(x + w - 12, y + int(0.15 * h))
        check(near(corner, clear), "pane %d shows its background at its upper right %r" % (i, corner))
        # Its object is drawn where its arcball circle is centred.
        cx, cy, r = layout["circles"][i]
        covered = sum(1 for dx in range(-20, 21, 5) for dy in range(-20, 21, 5)
                      if not near(pixel(int(cx) + dx, int(cy) + dy), clear, 12))
        check(covered >= 60, "pane %d draws its object at the circle's centre (%d/81 samples)" % (i, covered))
    # Under each pane its numbers panel, parted from the scene by the panel's border: a line
    # across the panel's top edge, on the window's one background (no per-pane clear).
    for i, (nx, ny, nw, nh) in enumerate(layout["numbers"]):
        columns = range(int(nx) + 8, int(nx + nw) - 8, 16)
        on_border = sum(1 for x in columns if any(not near(pixel(x, int(ny) + dy), clear, 30)
                                                  for dy in (-1, 0, 1)))
        check(on_border == len(columns), "pane %d's numbers panel has its border along its top "
              "(%d/%d columns)" % (i, on_border, len(columns)))
        inside = pixel(int(nx + nw - 6), int(ny + 6))
        check(near(inside, clear, 3), "pane %d's numbers panel shows the window's background %r" % (i, inside))
    # The panes differ where the methods differ (α = ½ of a 143° pair): matrix vs quaternion.
    differing = 0
    for dx in range(-60, 61, 6):
        for dy in range(-60, 61, 6):
            a = layout["circles"][0]
            q = layout["circles"][2]
            if not near(pixel(int(a[0]) + dx, int(a[1]) + dy), pixel(int(q[0]) + dx, int(q[1]) + dy), 20):
                differing += 1
    check(differing > 20, "the matrix and quaternion panes draw different objects (%d samples)" % differing)


def xdotool(*args):
    return subprocess.run(["xdotool"] + [str(a) for a in args], check=True, capture_output=True,
                          text=True, timeout=20).stdout.strip()


def test_drag(rotlab, probe_binary, workdir, scale=1):
    """`scale`: the screen's pixels per logical pixel (Xft.dpi 96·scale); xdotool aims in screen
    pixels, the layout and every expected number are logical."""
    state_path = os.path.join(workdir, "drag_state.json")
    out_path = os.path.join(workdir, "drag_state_out.json")
    if os.path.exists(out_path):
        os.remove(out_path)
    before = default_state(state_path, target="b", frame="object-eye")
    layout = probe(probe_binary, "1600x900", state_path)
    cx, cy, r = layout["circles"][2]  # the quaternion pane
    px0, py0 = round(cx - 0.30 * r), round(cy - 0.25 * r)
    pxm, pym = round(cx + 0.6 * r), round(cy + 0.5 * r)  # a detour: path independence
    px1, py1 = round(cx + 0.35 * r), round(cy + 0.20 * r)

    window = subprocess.Popen([rotlab, "--state", state_path, "--state-out", out_path],
                              env=window_env(workdir), stderr=subprocess.PIPE, text=True)
    try:
        wid = xdotool("search", "--sync", "--onlyvisible", "--name", "^rotlab$").split()[0]
        time.sleep(1.0)  # a few frames, so Dear ImGui knows where the mouse is
        xdotool("mousemove", "--window", wid, px0 * scale, py0 * scale)
        time.sleep(0.4)
        xdotool("mousedown", 1)
        time.sleep(0.3)
        xdotool("mousemove", "--window", wid, pxm * scale, pym * scale)
        time.sleep(0.3)
        xdotool("mousemove", "--window", wid, px1 * scale, py1 * scale)
        time.sleep(0.3)
        xdotool("mouseup", 1)
        time.sleep(0.4)
        xdotool("windowfocus", "--sync", wid)
        xdotool("key", "Escape")
        window.wait(timeout=10)
    except subprocess.TimeoutExpired:
        window.terminate()  # SIGTERM still writes --state-out
        window.wait(timeout=10)
        fail("the window did not quit on Escape")
    finally:
        if window.poll() is None:
            window.kill()
    check(window.returncode == 0, "the window exits 0 after Escape (stderr: %r)" % window.stderr.read())
    after = json.load(open(out_path))
    drag = after["last_drag"]
    check(drag is not None, "--state-out records last_drag")

    v0 = lift(cx, cy, r, px0, py0)
    v1 = lift(cx, cy, r, px1, py1)
    close = lambda a, b, tol=1e-9: all(abs(p - q) <= tol for p, q in zip(a, b))
    check(close(drag["v0"], v0), "v0 is the press pixel lifted onto the pane's circle %r" % (drag["v0"],))
    check(close(drag["v1"], v1), "v1 is the release pixel lifted onto the circle %r" % (drag["v1"],))
    dot = sum(a * b for a, b in zip(v0, v1))
    cross = [v0[1] * v1[2] - v0[2] * v1[1], v0[2] * v1[0] - v0[0] * v1[2], v0[0] * v1[1] - v0[1] * v1[0]]
    check(close(drag["quat"], [dot] + cross), "last_drag.quat = [v0·v1, v0×v1]")

    calc = subprocess.run([rotlab, "calc", "arcball", "--center", "%r,%r" % (cx, cy), "--radius", repr(r),
                           "--from", "%d,%d" % (px0, py0), "--to", "%d,%d" % (px1, py1), "--json"],
                          capture_output=True, text=True, timeout=20)
    check(calc.returncode == 0, "rotlab calc arcball runs (stderr: %r)" % calc.stderr)
    predicted = json.loads(calc.stdout)
    check(close(predicted["quat"], drag["quat"]) and close(predicted["v0"], drag["v0"])
          and close(predicted["v1"], drag["v1"]), "rotlab calc arcball predicts the same v0, v1, quat")

    # Do Q to O wrt A, A = T(O) R(E): the rotation becomes R(E) Q R(E)⁻¹ R(O), t unchanged.
    eye_q = after["eye"]["q"]
    b0 = before["keys"]["b"]["q"]  # the file written is version 1; --state-out writes version 2
    expected = qmul(qmul(qmul(eye_q, drag["quat"]), qinv(eye_q)), b0)
    got = after["keys"][1]["q"]
    same_rotation = close(got, expected, 1e-9) or close(got, [-c for c in expected], 1e-9)
    check(same_rotation, "key B turned by exactly A Q A⁻¹: got %r, predicted %r" % (got, expected))
    check(close(after["keys"][1]["t"], before["keys"]["b"]["t"], 1e-12), "key B did not move")
    check(close(after["keys"][0]["q"], before["keys"]["a"]["q"], 0.0), "key A is untouched")
    angle = 2.0 * math.degrees(math.acos(max(-1.0, min(1.0, dot))))
    check(angle > 20.0, "the drag was a real rotation (θ = %.1f°)" % angle)


def test_hidpi(rotlab, probe_binary, workdir):
    # A 200 % screen (Xft.dpi 192, as a 4K laptop): the window opens at twice the size with the
    # same logical layout (its screenshot is 3200x1800, the font still 18), and a drag aimed at
    # twice the logical pixels turns the key exactly as the 100 % drag does.
    xres = os.path.join(workdir, "xresources")
    with open(xres, "w") as f:
        f.write("Xft.dpi:\t192\n")
    subprocess.run(["xrdb", "-nocpp", "-merge", xres], check=True, timeout=20)
    png = os.path.join(workdir, "hidpi.png")
    state_out = os.path.join(workdir, "hidpi_state.json")
    run = subprocess.run([rotlab, "--frames", "5", "--screenshot", png, "--state-out", state_out],
                         env=window_env(workdir), capture_output=True, text=True, timeout=60)
    check(run.returncode == 0, "rotlab at 200 %% exits 0 (stderr: %r)" % run.stderr)
    width, height, _ = read_png(png)
    check((width, height) == (3200, 1800), "the 200 %% window is 3200x1800 (got %dx%d)" % (width, height))
    check(json.load(open(state_out))["font_size"] == 18, "the font stays 18 logical pixels")
    test_drag(rotlab, probe_binary, workdir, scale=2)


def test_shiftdrag(rotlab, probe_binary, workdir):
    """Shift held at the press constrains the drag to the eye axis nearest its initial motion
    (sideways: the eye's y), through real X input: v0, v1 projected onto the plane ⟂ y."""
    state_path = os.path.join(workdir, "shiftdrag_state.json")
    out_path = os.path.join(workdir, "shiftdrag_state_out.json")
    if os.path.exists(out_path):
        os.remove(out_path)
    before = default_state(state_path, target="b", frame="object-eye")
    layout = probe(probe_binary, "1600x900", state_path)
    cx, cy, r = layout["circles"][2]  # the quaternion pane
    px0, py0 = round(cx - 0.30 * r), round(cy - 0.35 * r)
    pxm, pym = round(cx - 0.10 * r), round(cy - 0.33 * r)  # the initial motion: sideways
    px1, py1 = round(cx + 0.40 * r), round(cy + 0.10 * r)
    window = subprocess.Popen([rotlab, "--state", state_path, "--state-out", out_path],
                              env=window_env(workdir), stderr=subprocess.PIPE, text=True)
    try:
        wid = xdotool("search", "--sync", "--onlyvisible", "--name", "^rotlab$").split()[0]
        time.sleep(1.0)
        xdotool("mousemove", "--window", wid, px0, py0)
        time.sleep(0.4)
        xdotool("windowfocus", "--sync", wid)
        xdotool("keydown", "shift")
        time.sleep(0.3)
        xdotool("mousedown", 1)
        time.sleep(0.3)
        xdotool("keyup", "shift")  # the constraint is the press's: Shift may go
        xdotool("mousemove", "--window", wid, pxm, pym)
        time.sleep(0.3)
        xdotool("mousemove", "--window", wid, px1, py1)
        time.sleep(0.3)
        xdotool("mouseup", 1)
        time.sleep(0.4)
        xdotool("key", "Escape")
        window.wait(timeout=10)
    except subprocess.TimeoutExpired:
        window.terminate()
        window.wait(timeout=10)
        fail("the window did not quit on Escape")
    finally:
        if window.poll() is None:
            window.kill()
    check(window.returncode == 0, "shiftdrag: the window exits 0 after Escape (stderr: %r)" % window.stderr.read())
    after = json.load(open(out_path))
    drag = after["last_drag"]
    check(drag is not None, "--state-out records last_drag")
    v0 = lift(cx, cy, r, px0, py0)
    v1 = lift(cx, cy, r, px1, py1)
    close = lambda a, b, tol=1e-9: all(abs(p - q) <= tol for p, q in zip(a, b))
    check(close(drag["v0"], v0) and close(drag["v1"], v1), "v0, v1 are the pixels lifted onto the circle")
    # Projected onto the plane ⟂ the eye's y and normalized: c = (x, 0, z) / |(x, 0, z)|.
    def onto(v):
        n = math.hypot(v[0], v[2])
        return [v[0] / n, 0.0, v[2] / n]
    c0, c1 = onto(v0), onto(v1)
    dot = sum(a * b for a, b in zip(c0, c1))
    cross = [c0[1] * c1[2] - c0[2] * c1[1], c0[2] * c1[0] - c0[0] * c1[2], c0[0] * c1[1] - c0[1] * c1[0]]
    check(close(drag["quat"], [dot] + cross), "last_drag.quat = [c0·c1, c0×c1], about the eye's y: %r" % (drag["quat"],))
    check(abs(drag["quat"][1]) < 1e-12 and abs(drag["quat"][3]) < 1e-12 and abs(drag["quat"][2]) > 0.1,
          "a turn about the eye's y alone")
    eye_q = after["eye"]["q"]
    expected = qmul(qmul(qmul(eye_q, drag["quat"]), qinv(eye_q)), before["keys"]["b"]["q"])
    got = after["keys"][1]["q"]  # --state-out writes version 2: a list of keys
    check(close(got, expected) or close(got, [-c for c in expected]), "key B turned by R(E) Q R(E)⁻¹")


def run_keys(rotlab, workdir, name, keys, screenshot=None, double_click=False):
    """Opens the window on the default state, types `keys` (xdotool key names) or double-clicks
    in a pane, quits with Escape and returns the --state-out JSON (and writes the last frame to
    `screenshot`)."""
    state_path = os.path.join(workdir, name + "_state.json")
    out_path = os.path.join(workdir, name + "_state_out.json")
    if os.path.exists(out_path):
        os.remove(out_path)
    default_state(state_path)
    command = [rotlab, "--state", state_path, "--state-out", out_path]
    if screenshot:
        command += ["--screenshot", screenshot]
    window = subprocess.Popen(command, env=window_env(workdir))
    try:
        wid = xdotool("search", "--sync", "--onlyvisible", "--name", "^rotlab$").split()[0]
        time.sleep(1.0)
        xdotool("mousemove", "--window", wid, 5, 300)  # over a pane, not a widget
        xdotool("windowfocus", "--sync", wid)
        if double_click:
            time.sleep(0.3)
            xdotool("click", "--repeat", 2, "--delay", 80, 1)
            time.sleep(0.5)
        for key in keys:
            xdotool("key", key)
            time.sleep(0.3)
        xdotool("key", "Escape")
        window.wait(timeout=10)
    finally:
        if window.poll() is None:
            window.kill()
            fail("the window did not quit on Escape")
    check(window.returncode == 0, "%s: the window exits 0 after Escape" % name)
    return json.load(open(out_path))


def test_keys(rotlab, workdir):
    # Shortcuts: E targets the eye, P switches to the long way, + rebuilds the fonts larger.
    # T toggles the drag style to the trackball, S shows the S³ view (optional state members).
    # W switches the arcball to world-eye; F frames the keys: both at the origin, so the eye
    # backs off along its own axis to 1.15 (1 + 0) / sin 14° from it.
    after = run_keys(rotlab, workdir, "keys", ["e", "p", "plus", "plus", "t", "s", "w", "f"])
    check(after["frame"] == "world-eye", "W switches the arcball frame to world-eye")
    distance = math.sqrt(sum(c * c for c in after["eye"]["t"]))
    check(abs(distance - 1.15 / math.sin(math.radians(14.0))) < 1e-9,
          "F frames the keys: the eye %.6f from them" % distance)
    check(after.get("drag_style") == "trackball", "T switches the drag style to the trackball")
    check(after.get("s3_view") is True, "S shows the S³ view")
    check(after["target"] == "eye", "E selects the eye as the arcball target")
    check(after["path"] == "long", "P switches the quaternion pane to the long way")
    check(after["font_size"] == 22, "+ twice raises the font from 18 to 22 (got %r)" % after["font_size"])
    # Ctrl+C copies the state (path short) to the clipboard, P changes it, Ctrl+V restores it.
    after = run_keys(rotlab, workdir, "copypaste", ["ctrl+c", "p", "ctrl+v"])
    check(after["path"] == "short", "Ctrl+C then P then Ctrl+V pastes back the copied state")


def test_doubleclick(rotlab, workdir):
    # A double click in a pane (real X clicks 80 ms apart) frames the keys as F does: the eye
    # keeps its turn and backs off to 1.15 (1 + 0) / sin 14° from the keys at the origin; the
    # keys do not move.
    before = default_state(os.path.join(workdir, "doubleclick_before.json"))
    after = run_keys(rotlab, workdir, "doubleclick", [], double_click=True)
    distance = math.sqrt(sum(c * c for c in after["eye"]["t"]))
    check(abs(distance - 1.15 / math.sin(math.radians(14.0))) < 1e-9,
          "a double click frames the keys: the eye %.6f from them" % distance)
    check(after["eye"]["q"] == before["eye"]["q"], "the eye keeps its turn: %r" % (after["eye"]["q"],))
    check(after["keys"][1]["q"] == before["keys"]["b"]["q"], "key B did not turn: %r" % (after["keys"][1]["q"],))


def test_fontkeys(rotlab, probe_binary, workdir):
    # Font up and down twelve times with + and −, as a lecturer does for the back row: after
    # every change the atlas is rebuilt, and the last frame still draws every panel (once the
    # second change left the toolbar, the numbers and the inspector blank for good).
    keys = ["plus", "plus", "plus", "minus", "minus", "minus", "minus", "minus", "plus", "plus",
            "plus", "minus"]
    png = os.path.join(workdir, "fontkeys.png")
    after = run_keys(rotlab, workdir, "fontkeys", keys, screenshot=png)
    check(after["font_size"] == 18, "six changes up and six down end at font 18 (got %r)"
          % after["font_size"])
    out_path = os.path.join(workdir, "fontkeys_state_out.json")
    layout = probe(probe_binary, "1600x900", out_path)
    _, _, pixel = read_png(png)
    clear = (28, 31, 36)

    def drawn(rect):
        x, y, w, h = (int(v) for v in rect)
        return sum(1 for px in range(x, x + w, 3) for py in range(y, y + h, 3)
                   if sum(abs(a - b) for a, b in zip(pixel(px, py), clear)) > 6)

    for name, rect in [("toolbar", layout["toolbar"]), ("inspector", layout["inspector"])] + \
            [("numbers panel %d" % i, r) for i, r in enumerate(layout["numbers"])]:
        check(drawn(rect) > 100, "after twelve font changes the %s is drawn (%d samples)"
              % (name, drawn(rect)))


def test_nodisplay(rotlab, workdir):
    env = window_env(workdir)
    env.pop("DISPLAY", None)
    env.pop("WAYLAND_DISPLAY", None)
    run = subprocess.run([rotlab], env=env, capture_output=True, text=True, timeout=30)
    check(run.returncode == 1, "no display: exit 1 (got %d)" % run.returncode)
    lines = run.stderr.strip().splitlines()
    check(len(lines) == 1, "no display: one line on stderr (%r)" % run.stderr)
    check("rotlab capture" in lines[0], "the line suggests `rotlab capture`: %r" % lines[0])


def test_badstate(rotlab, workdir):
    bad = os.path.join(workdir, "bad_state.json")
    state = default_state(bad)
    state["keys"]["a"]["q"] = [1, 0, 0]
    json.dump(state, open(bad, "w"))
    out = os.path.join(workdir, "bad_state_out.json")
    if os.path.exists(out):
        os.remove(out)
    # Even with a display, a bad state file must stop before any window opens: exit 2.
    run = subprocess.run([rotlab, "--state", bad, "--state-out", out], env=window_env(workdir),
                         capture_output=True, text=True, timeout=30)
    check(run.returncode == 2, "malformed state: exit 2 (got %d)" % run.returncode)
    lines = run.stderr.strip().splitlines()
    check(len(lines) == 1 and "keys.a.q" in lines[0], "one line naming keys.a.q: %r" % run.stderr)
    check(not os.path.exists(out), "no --state-out file is written")


def test_allornothing(rotlab, workdir):
    folder = os.path.join(workdir, "all_or_nothing")
    if os.path.isdir(folder):
        for name in os.listdir(folder):
            os.remove(os.path.join(folder, name))
    os.makedirs(folder, exist_ok=True)
    full = os.path.join(folder, "full")
    os.mknod(full, 0o666 | stat.S_IFCHR, os.makedev(1, 7))  # /dev/full's numbers (needs root)
    shot = os.path.join(folder, "shot.png")
    with open(shot, "w") as f:
        f.write("mine")
    run = subprocess.run([rotlab, "--frames", "2", "--screenshot", shot, "--state-out", full],
                         env=window_env(workdir), capture_output=True, text=True, timeout=60)
    check(run.returncode == 2, "--state-out on a full device: exit 2 (got %d)" % run.returncode)
    lines = run.stderr.strip().splitlines()
    check(len(lines) == 1 and "No space left on device" in lines[0],
          "one line naming the reason: %r" % run.stderr)
    check(open(shot, "rb").read() == b"mine", "the screenshot that was there is not replaced")
    check(sorted(os.listdir(folder)) == ["full", "shot.png"],
          "no file left behind: %r" % sorted(os.listdir(folder)))


# --- demos ----------------------------------------------------------------------------------
def demo_names(rotlab):
    run = subprocess.run([rotlab, "--list-demos"], capture_output=True, text=True, timeout=30)
    check(run.returncode == 0, "rotlab --list-demos exits 0")
    return [line.split()[0] for line in run.stdout.splitlines()]


def saved_fields(state):
    """What a state file holds, minus the font (the window may scale it with the monitor)."""
    return {k: v for k, v in state.items() if k != "font_size"}


def loader_state(probe_binary, name):
    """The demo's state as app::loadDemo gives it (capture's is checked against the same in
    tests/app/capture/demo_capture_test.cpp)."""
    return probe(probe_binary, "1600x900", "--demo", name)["state"]


def test_demos(rotlab, probe_binary, workdir):
    names = demo_names(rotlab)
    check(len(names) >= 8, "at least eight demos (%d)" % len(names))
    clear = (28, 31, 36)
    for name in names:
        png = os.path.join(workdir, "demo_%s.png" % name)
        out = os.path.join(workdir, "demo_%s.json" % name)
        for path in (png, out):
            if os.path.exists(path):
                os.remove(path)
        run = subprocess.run([rotlab, "--demo", name, "--frames", "3", "--screenshot", png, "--state-out", out],
                             env=window_env(workdir), capture_output=True, text=True, timeout=60)
        check(run.returncode == 0 and run.stderr == "",
              "%s: the window opens the demo and exits 0 (stderr: %r)" % (name, run.stderr))
        state = json.load(open(out))
        check(saved_fields(state) == saved_fields(loader_state(probe_binary, name)),
              "%s: the window's state is the demo loader's" % name)
        # The card: at the foot of the inspector's column (the layout's card place, clear of
        # the 3D views); its opaque background differs from the scene's along a row just inside
        # its foot.
        layout = probe(probe_binary, "1600x900", out)
        check(layout["card_anchored_bottom"], "%s: the card is anchored to its place's foot" % name)
        x, y, w, h = layout["card"]
        row = int(y + h) - 4
        width, height, pixels = read_png_row(png, row)
        check((width, height) == (1600, 900), "%s: the screenshot is the 1600x900 window" % name)
        columns = range(int(x) + 10, int(x + w) - 10, 10)
        covered = sum(1 for px in columns if any(abs(a - b) > 3 for a, b in zip(pixels[px], clear)))
        samples = len(columns)
        check(covered == samples, "%s: the card is drawn (row %d: %d/%d samples)" % (name, row, covered, samples))
    # A lecturer's file with a bad member: the state file's one line naming it, exit 2.
    bad = os.path.join(workdir, "bad_demo.json")
    with open(bad, "w") as f:
        json.dump({"version": 1, "card": {"title": "mine", "text": 3}}, f)
    out = os.path.join(workdir, "bad_demo_out.json")
    if os.path.exists(out):
        os.remove(out)
    run = subprocess.run([rotlab, "--demo", bad, "--state-out", out], env=window_env(workdir),
                         capture_output=True, text=True, timeout=30)
    check(run.returncode == 2, "bad demo file: exit 2 (got %d)" % run.returncode)
    check(run.stderr == "rotlab: demo file '%s': card.text: expected a string, got a number\n" % bad,
          "one line naming the file and card.text: %r" % run.stderr)
    check(not os.path.exists(out), "no --state-out file is written")


def test_demokeys(rotlab, probe_binary, workdir):
    names = demo_names(rotlab)
    out = os.path.join(workdir, "demokeys_out.json")
    if os.path.exists(out):
        os.remove(out)
    window = subprocess.Popen([rotlab, "--demo", names[0], "--state-out", out], env=window_env(workdir))
    try:
        wid = xdotool("search", "--sync", "--onlyvisible", "--name", "^rotlab$").split()[0]
        time.sleep(1.0)
        xdotool("mousemove", "--window", wid, 5, 300)  # over a pane, not a widget
        xdotool("windowfocus", "--sync", wid)
        # 0 → 1 → 2 → 1 → 2 → 3 → 2: Right, Right, Left, Page Down, Page Down, Page Up.
        for key in ["Right", "Right", "Left", "Next", "Next", "Prior"]:
            xdotool("key", key)
            time.sleep(0.3)
        xdotool("key", "Escape")
        window.wait(timeout=10)
    finally:
        if window.poll() is None:
            window.kill()
            fail("the window did not quit on Escape")
    check(window.returncode == 0, "demokeys: the window exits 0 after Escape")
    got = saved_fields(json.load(open(out)))
    check(got == saved_fields(loader_state(probe_binary, names[2])),
          "the keys stepped to the third demo, %s" % names[2])
    check(got != saved_fields(loader_state(probe_binary, names[1])), "not the second, %s" % names[1])


def main():
    if len(sys.argv) < 3:
        fail(__doc__)
    which = sys.argv[1]
    os.makedirs(sys.argv[-1], exist_ok=True)
    if which == "screenshot":
        test_screenshot(sys.argv[2], sys.argv[3], sys.argv[4])
    elif which == "drag":
        test_drag(sys.argv[2], sys.argv[3], sys.argv[4])
    elif which == "hidpi":
        test_hidpi(sys.argv[2], sys.argv[3], sys.argv[4])
    elif which == "shiftdrag":
        test_shiftdrag(sys.argv[2], sys.argv[3], sys.argv[4])
    elif which == "keys":
        test_keys(sys.argv[2], sys.argv[3])
    elif which == "doubleclick":
        test_doubleclick(sys.argv[2], sys.argv[3])
    elif which == "fontkeys":
        test_fontkeys(sys.argv[2], sys.argv[3], sys.argv[4])
    elif which == "nodisplay":
        test_nodisplay(sys.argv[2], sys.argv[3])
    elif which == "demos":
        test_demos(sys.argv[2], sys.argv[3], sys.argv[4])
    elif which == "demokeys":
        test_demokeys(sys.argv[2], sys.argv[3], sys.argv[4])
    elif which == "badstate":
        test_badstate(sys.argv[2], sys.argv[3])
    elif which == "allornothing":
        test_allornothing(sys.argv[2], sys.argv[3])
    else:
        fail("unknown test " + which)


if __name__ == "__main__":
    main()
