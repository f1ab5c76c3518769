#!/usr/bin/python3
"""safetrack's GIFs through decoders that are not ours: Pillow (Debian's
python3-pil) and ffmpeg's GIF decoder, frame by frame against the frames
safetrack draws (its PNG frames of the same run), every pixel of every
frame. Each frame after the first is a sub-rectangle with transparent
pixels left from the frame before it (disposal "do not dispose"), so a
decoder that composes them as the format says sees the drawn frame. Both
the top view and the 3D view (dithered: ordered dithering is on there).

Needs SAFETRACK (the binary). A missing decoder is a skip (exit 77), a
failure under SAFETRACK_REQUIRE_ALL (CI).
"""
import os
import shutil
import subprocess
import sys
import tempfile

SAFETRACK = os.environ.get("SAFETRACK", "build/safetrack")
REQUIRE_ALL = os.environ.get("SAFETRACK_REQUIRE_ALL", "0") not in ("", "0")


def skip_or_fail(reason):
    if REQUIRE_ALL:
        print(f"FAIL: gif_decoders_test: {reason} (a failure: "
              "SAFETRACK_REQUIRE_ALL is set)")
        sys.exit(1)
    print(f"gif_decoders_test: skipped: {reason}")
    sys.exit(77)


try:
    import numpy as np
    from PIL import Image
except ImportError as error:
    skip_or_fail(f"{error.name} is missing (Debian's python3-numpy and "
                 "python3-pil; ./dev.sh installs them)")
FFMPEG = shutil.which("ffmpeg")
if FFMPEG is None:
    skip_or_fail("ffmpeg is missing (Debian's ffmpeg; ./dev.sh installs it)")

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)


def run(*args):
    subprocess.run([SAFETRACK, *map(str, args), "-q"], check=True)


def png_frames(folder):
    names = sorted(n for n in os.listdir(folder) if n.endswith(".png"))
    return [np.asarray(Image.open(os.path.join(folder, n)).convert("RGBA"))
            for n in names]


def pillow_frames(path):
    image = Image.open(path)
    frames = []
    for index in range(image.n_frames):
        image.seek(index)
        frames.append(np.asarray(image.convert("RGBA")))
    return frames


def ffmpeg_frames(path, width, height):
    raw = subprocess.run([FFMPEG, "-v", "error", "-i", path, "-fps_mode",
                          "passthrough", "-f", "rawvideo", "-pix_fmt", "rgba",
                          "-"], check=True, capture_output=True).stdout
    frame = width * height * 4
    check(len(raw) % frame == 0, f"ffmpeg: {len(raw)} bytes is not whole frames")
    return [np.frombuffer(raw[i:i + frame], np.uint8).reshape(height, width, 4)
            for i in range(0, len(raw), frame)]


def compare(name, decoder, drawn, decoded, largest_allowed, rms_allowed):
    check(len(decoded) == len(drawn),
          f"{name}, {decoder}: {len(decoded)} frames, drawn {len(drawn)}")
    worst, worst_rms = 0, 0.0
    for k, (a, b) in enumerate(zip(drawn, decoded)):
        check(a.shape == b.shape, f"{name}, {decoder}: frame {k} is {b.shape}")
        if a.shape != b.shape:
            continue
        check(bool(np.all(b[..., 3] == 255)),
              f"{name}, {decoder}: frame {k} has transparent pixels")
        d = np.abs(a[..., :3].astype(int) - b[..., :3].astype(int))
        rms = float(np.sqrt(np.mean(d.astype(float) ** 2)))
        worst, worst_rms = max(worst, int(d.max())), max(worst_rms, rms)
    check(worst <= largest_allowed,
          f"{name}, {decoder}: a channel {worst} levels off (at most "
          f"{largest_allowed})")
    check(worst_rms <= rms_allowed,
          f"{name}, {decoder}: RMS {worst_rms:.3f} (at most {rms_allowed})")
    print(f"{name}, {decoder}: {len(decoded)} frames, largest difference "
          f"{worst}, worst RMS {worst_rms:.3f}")


def main():
    work = tempfile.mkdtemp(prefix="safetrack-gif-decoders-")
    try:
        run("run", "--seed", "4", "--steps", "60", "--no-timing", "--no-gif",
            "--no-report", "--out", f"{work}/run")
        csv = f"{work}/run/trajectory.csv"
        for name, extra, largest, rms in (
                ("top view", [], 48, 1.0),
                ("3d view", ["--view", "3d", "--msaa", "1"], 48, 1.0)):
            run("render", csv, "--size", "240x200", *extra, "--out",
                f"{work}/{name}.gif")
            run("render", csv, "--size", "240x200", *extra, "--out",
                f"{work}/{name} frames")
            drawn = png_frames(f"{work}/{name} frames")
            gif = f"{work}/{name}.gif"
            compare(name, "Pillow", drawn, pillow_frames(gif), largest, rms)
            compare(name, "ffmpeg", drawn, ffmpeg_frames(gif, 240, 200),
                    largest, rms)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    for failure in failures:
        print("FAIL:", failure)
    print(f"gif_decoders_test: {'all checks passed' if not failures else f'{len(failures)} check(s) failed'}")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
