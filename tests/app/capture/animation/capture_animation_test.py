#!/usr/bin/python3
"""`rotlab capture` animations read back with Pillow (Debian's python3-pil), a decoder other
than the encoders': frames against the PNG sequence, durations, loop counts, byte-identical
reruns, and bad input (exit 2, one stderr line, no file left).

    /usr/bin/python3 capture_animation_test.py ROTLAB [unittest names...]
"""
import math
import os
import resource
import shutil
import subprocess
import sys
import tempfile
import unittest

from PIL import Image, ImageChops, ImageStat

ROTLAB = None
# Small frames, few of them: each run is well under a second of rendering.
SMALL = ["--size", "480x270", "--font-size", "10", "--pane", "quat",
         "--from", "1,0,0,0", "--to", "aa:0.3,1,0.6,160"]
# The GIF's stated error (README, capture --help): RMS over a frame's channels, 0..255 units.
GIF_MAX_RMS = 2.0


def run(args, env=None, preexec_fn=None):
    environment = dict(os.environ)
    environment.pop("DISPLAY", None)
    if env:
        environment.update(env)
    return subprocess.run([ROTLAB, "capture"] + args, capture_output=True, text=True,
                          env=environment, preexec_fn=preexec_fn)


def small_unless_given(args):
    """SMALL without the options `args` gives itself (capture refuses an option given twice);
    --keys replaces --from and --to (the keys come from the file)."""
    given = set(a for a in args if a.startswith("--"))
    if "--keys" in given:
        given |= {"--from", "--to"}
    kept = []
    for flag, value in zip(SMALL[::2], SMALL[1::2]):
        if flag not in given:
            kept += [flag, value]
    return kept


def rgb(image):
    return image.convert("RGB")


def frames(path):
    """Every frame of the animation at `path` as (RGB image, duration ms), and its info."""
    image = Image.open(path)
    result = []
    for i in range(image.n_frames):
        image.seek(i)
        image.load()
        result.append((rgb(image), image.info.get("duration")))
    image.seek(0)
    return result, image.info


def rms_error(a, b):
    stat = ImageStat.Stat(ImageChops.difference(a, b))
    return math.sqrt(sum(channel * channel for channel in stat.rms) / 3)


class Folder(unittest.TestCase):
    def setUp(self):
        self.folder = tempfile.mkdtemp(prefix="rotlab-animation-")

    def tearDown(self):
        shutil.rmtree(self.folder)

    def path(self, name):
        return os.path.join(self.folder, name)

    def capture(self, name, *args):
        done = run(["-o", self.path(name)] + small_unless_given(args) + list(args))
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertEqual(done.stderr, "")
        return self.path(name)

    def sequence(self, *args):
        """The PNG sequence's frames for the same arguments, in order."""
        self.capture("seq.png", *args)
        names = sorted(n for n in os.listdir(self.folder) if n.startswith("seq_"))
        return [rgb(Image.open(self.path(n))) for n in names]


class Animation(Folder):
    def test_webp_frames_equal_the_png_sequence_exactly(self):
        args = ["--frames", "4", "--ping-pong", "--caption", "constant speed"]
        expected = self.sequence(*args)
        self.assertEqual(len(expected), 6)  # 0, ⅓, ⅔, 1, ⅔, ⅓
        got, info = frames(self.capture("anim.webp", *args, "--fps", "20", "--loop", "3"))
        self.assertEqual(len(got), len(expected))
        for i, ((frame, duration), png) in enumerate(zip(got, expected)):
            self.assertEqual(frame.size, png.size)
            self.assertTrue(frame.tobytes() == png.tobytes(), f"frame {i} differs")
            self.assertEqual(duration, 50)  # 1000/20 ms
        self.assertEqual(info.get("loop"), 3)  # WebP stores the number of plays

    def test_gif_frames_equal_the_png_sequence_within_the_stated_error(self):
        args = ["--frames", "5"]
        expected = self.sequence(*args)
        got, info = frames(self.capture("anim.gif", *args))
        self.assertEqual(len(got), 5)
        for i, ((frame, duration), png) in enumerate(zip(got, expected)):
            self.assertEqual(frame.size, png.size)
            self.assertLessEqual(rms_error(frame, png), GIF_MAX_RMS, f"frame {i}")
            self.assertEqual(duration, 30)  # 1000/30 ms as whole 1/100 s: 3 cs
        self.assertEqual(info.get("loop"), 0)  # default: forever

    def test_gif_has_one_global_palette_and_no_local_ones(self):
        path = self.capture("anim.gif", "--frames", "3")
        with open(path, "rb") as file:
            data = file.read()
        self.assertEqual(data[:6], b"GIF89a")
        self.assertTrue(data[10] & 0x80, "no global colour table")
        # Every image descriptor (0x2C) has its local-colour-table bit clear.
        offset = 13 + 3 * (2 << (data[10] & 0x07))
        descriptors = 0
        while offset < len(data) and data[offset] != 0x3B:
            block = data[offset]
            if block == 0x21:  # extension: label, then sub-blocks
                offset += 2
                while data[offset] != 0:
                    offset += data[offset] + 1
                offset += 1
            elif block == 0x2C:
                descriptors += 1
                self.assertFalse(data[offset + 9] & 0x80, "a local colour table")
                offset += 10 + 1  # descriptor, LZW minimum code size
                while data[offset] != 0:
                    offset += data[offset] + 1
                offset += 1
            else:
                self.fail(f"unexpected GIF block 0x{block:02x}")
        self.assertEqual(descriptors, 3)

    def test_gif_loop_count_is_what_was_asked(self):
        # GIF's NETSCAPE2.0 block stores the repeats after the first play: K plays → K − 1.
        _, info = frames(self.capture("twice.gif", "--frames", "2", "--loop", "2"))
        self.assertEqual(info.get("loop"), 1)
        _, info = frames(self.capture("once.gif", "--frames", "2", "--loop", "1"))
        self.assertNotIn("loop", info)  # no block: played once

    def test_fps_sets_the_stored_duration_as_each_format_rounds_it(self):
        for fps, webp_ms, gif_ms in [("24", 42, 40), ("7", 143, 140)]:  # 30: the other tests
            got, _ = frames(self.capture(f"r{fps}.webp", "--frames", "2", "--fps", fps))
            self.assertEqual([d for _, d in got], [webp_ms, webp_ms])
            got, _ = frames(self.capture(f"r{fps}.gif", "--frames", "2", "--fps", fps))
            self.assertEqual([d for _, d in got], [gif_ms, gif_ms])

    def test_webp_played_out_is_the_sequence_even_when_frames_repeat(self):
        # WebPAnimEncoder stores a run of identical frames as one frame of their summed
        # duration (and frames all alike as one still image): played out at 1000/fps ms a
        # frame, the WebP is still the PNG sequence. At 320x180 the quaternion pane shows no
        # numbers, so --from = --to repeats every frame; at 960x540 its α marker moves.
        for size, stored in [("960x540", 4), ("320x180", 1)]:
            args = ["--frames", "4", "--to", "1,0,0,0", "--size", size]
            expected = [png.tobytes() for png in self.sequence(*args)]
            got, _ = frames(self.capture(f"still{size}.webp", *args))
            self.assertEqual(len(got), stored, size)
            if stored == 1:
                self.assertTrue(all(png == got[0][0].tobytes() for png in expected), size)
            else:
                played = []
                for frame, duration in got:
                    self.assertEqual(duration % 33, 0)
                    played += [frame.tobytes()] * (duration // 33)
                self.assertTrue(played == expected, size)  # (no byte dump on failure)
            for name in os.listdir(self.folder):
                if name.startswith("seq_"):
                    os.remove(self.path(name))

    def test_a_still_stretch_longer_than_a_webp_frame_plays_its_whole_time(self):
        # Four keys, the last three equal: at --fps 0.01 (100 s a frame) the still stretch
        # T = 1 .. 3 lasts about 173 frames, 17.3e6 ms, past WebP's 24-bit frame duration
        # (16777215 ms). Held over several frames it plays its whole time, the sequence's
        # pictures in order; a GIF (16-bit delays in 1/100 s, never merged) stores 10000 cs each.
        keys = self.path("keys.csv")
        turned = "0.96592582628906831,0,0.25881904510252074,0\n"
        with open(keys, "w") as f:
            f.write("1,0,0,0\n" + turned * 3)
        args = ["--keys", keys, "--frames", "260", "--size", "320x180"]
        expected = [png.tobytes() for png in self.sequence(*args)]
        args += ["--fps", "0.01"]
        got, _ = frames(self.capture("long.webp", *args))
        self.assertLess(len(got), 260)  # equal pictures still merge
        self.assertLessEqual(max(d for _, d in got), (1 << 24) - 1)
        played = []
        for frame, duration in got:
            self.assertEqual(duration % 100000, 0)
            played += [frame.tobytes()] * (duration // 100000)
        self.assertTrue(played == expected)  # (no byte dump on failure)
        got, _ = frames(self.capture("long.gif", *args))
        self.assertEqual([d for _, d in got], [100000] * 260)

    def test_same_command_gives_byte_identical_files(self):
        for extension in ["webp", "gif"]:
            args = ["--frames", "3", "--caption", "again"]
            with open(self.capture("a." + extension, *args), "rb") as a, \
                    open(self.capture("b." + extension, *args), "rb") as b:
                self.assertTrue(a.read() == b.read(), extension + " files differ")

    def test_imagemagick_identify_reads_the_frames(self):
        path = self.capture("anim.gif", "--frames", "3")
        out = subprocess.run(["identify", "-format", "%W %H %T\n", path], capture_output=True,
                             text=True, check=True).stdout.split("\n")
        width, height = Image.open(path).size
        self.assertEqual([line for line in out if line], [f"{width} {height} 3"] * 3)  # 3 cs

    def test_mp4_has_the_frames_and_rate_asked(self):
        path = self.capture("anim.mp4", "--frames", "4", "--fps", "25")
        probe = subprocess.run(
            ["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0",
             "-show_entries", "stream=codec_name,nb_read_frames,r_frame_rate,width,height",
             "-of", "default=noprint_wrappers=1", path],
            capture_output=True, text=True, check=True).stdout.split()
        fields = dict(line.split("=") for line in probe)
        self.assertEqual(fields["codec_name"], "h264")
        self.assertEqual(fields["nb_read_frames"], "4")
        self.assertEqual(fields["r_frame_rate"], "25/1")
        png = self.sequence("--frames", "1")[0]
        self.assertEqual(int(fields["width"]), png.size[0] + png.size[0] % 2)
        self.assertEqual(int(fields["height"]), png.size[1] + png.size[1] % 2)
        self.assertEqual([n for n in os.listdir(self.folder) if n.startswith(".")], [])


class BadInput(Folder):
    def expect_bad(self, phrase, args, env=None, kept=(), preexec_fn=None):
        done = run(args + small_unless_given(args), env, preexec_fn)
        self.assertEqual(done.returncode, 2, done.stderr)
        self.assertIn(phrase, done.stderr)
        self.assertEqual(done.stderr.count("\n"), 1, done.stderr)
        self.assertEqual(sorted(os.listdir(self.folder)), sorted(kept), "a file was left behind")

    def test_every_bad_animation_option_is_one_line_exit_2_and_no_file(self):
        out = self.path("anim.webp")
        self.expect_bad("unknown extension", ["-o", self.path("anim.avi"), "--frames", "2"])
        self.expect_bad("unknown extension", ["-o", self.path("anim"), "--frames", "2"])
        for fps in ["0", "-5", "1000", "nan", "inf", "x"]:
            self.expect_bad("--fps", ["-o", out, "--frames", "2", "--fps", fps])
        for loop in ["-1", "65536", "1.5"]:
            self.expect_bad("--loop", ["-o", out, "--frames", "2", "--loop", loop])
        self.expect_bad("--frames", ["-o", out, "--frames", "10001"])
        self.expect_bad("needs --frames", ["-o", out])
        self.expect_bad("--loop: only", ["-o", self.path("a.png"), "--frames", "2", "--loop", "1"])
        self.expect_bad("--loop: only", ["-o", self.path("a.mp4"), "--frames", "2", "--loop", "1"])
        self.expect_bad("--fps: only", ["-o", self.path("a.png"), "--fps", "10"])
        self.expect_bad("--ping-pong", ["-o", self.path("a.png"), "--ping-pong"])
        self.expect_bad("--caption", ["-o", out, "--frames", "2", "--caption", "two\nlines"])
        self.expect_bad("--caption", ["-o", out, "--frames", "2", "--caption", "x" * 201])
        self.expect_bad("--sheet", ["-o", self.path("s.gif"), "--sheet", "2x1"])

    def test_unwritable_path(self):
        self.expect_bad("no folder", ["-o", self.path("missing/anim.gif"), "--frames", "2"])
        open(self.path("file"), "w").close()
        self.expect_bad("-o", ["-o", self.path("file/anim.webp"), "--frames", "2"], kept=["file"])
        os.mkdir(self.path("dir.gif"))
        self.expect_bad("is a folder", ["-o", self.path("dir.gif"), "--frames", "2"],
                        kept=["file", "dir.gif"])

    def test_gif_beyond_its_memory_maximum_is_refused_before_rendering(self):
        # 400 frames of 1600x900 RGBA are 2.3 GB: over the GIF's 2 GiB of kept frames.
        done = run(["-o", self.path("big.gif"), "--size", "1600x900", "--frames", "400"])
        self.assertEqual(done.returncode, 2, done.stderr)
        self.assertIn("exceed 2 GiB", done.stderr)
        self.assertEqual(done.stderr.count("\n"), 1, done.stderr)
        self.assertEqual(os.listdir(self.folder), [])

    def test_a_failing_or_vanishing_ffmpeg_is_one_line_and_no_file(self):
        # A fake ffmpeg first on PATH: one writes half a file and fails, one exits at once
        # without reading a frame. Either way: exit 2, one line, nothing left in the folder.
        bin_folder = tempfile.mkdtemp(prefix="rotlab-fake-ffmpeg-")
        try:
            fake = os.path.join(bin_folder, "ffmpeg")
            for body, phrase in [('cat > /dev/null; for a; do out=$a; done; echo half > "$out"; '
                                  'exit 1', "ffmpeg failed"),
                                 ("exit 0", "ffmpeg stopped early")]:
                with open(fake, "w") as script:
                    script.write("#!/bin/sh\n" + body + "\n")
                os.chmod(fake, 0o755)
                self.expect_bad(phrase, ["-o", self.path("anim.mp4"), "--frames", "3"],
                                env={"PATH": bin_folder + ":" + os.environ.get("PATH", "")})
        finally:
            shutil.rmtree(bin_folder)

    def test_mp4_onto_a_full_disk_is_rotlabs_one_line_naming_the_path(self):
        # A file-size limit (RLIMIT_FSIZE, inherited by ffmpeg) fails ffmpeg's writes as a
        # full disk does; ffmpeg then prints its own lines naming /dev/fd/3 (and exits 0).
        path = self.path("full.mp4")
        limit = lambda: resource.setrlimit(resource.RLIMIT_FSIZE, (4096, 4096))
        self.expect_bad("capture: cannot write '" + path + "' as MP4: ffmpeg failed: ",
                        ["-o", path, "--frames", "30"], preexec_fn=limit)
        done = run(["-o", path, "--frames", "30"] + SMALL, preexec_fn=limit)
        self.assertNotIn("/dev/fd/3", done.stderr)

    def test_mp4_without_ffmpeg_names_it(self):
        self.expect_bad("ffmpeg", ["-o", self.path("anim.mp4"), "--frames", "2"],
                        env={"PATH": "/nonexistent"})


if __name__ == "__main__":
    ROTLAB = sys.argv[1]
    unittest.main(argv=[sys.argv[0]] + sys.argv[2:], verbosity=2)
