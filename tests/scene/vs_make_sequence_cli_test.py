#!/usr/bin/env python3
"""vs-make-sequence as a user runs it: the files it writes, the same bytes for the same seed, and
one-line errors with exit code 2 for bad arguments. Usage: vs_make_sequence_cli_test.py BIN_DIR"""
import filecmp
import os
import subprocess
import sys
import tempfile

bin_dir = sys.argv[1]
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
from cli_checks import CliChecks  # noqa: E402

cli = CliChecks(bin_dir, "vs-make-sequence")
check, run = cli.check, cli.run


def png_header(path):
    with open(path, "rb") as f:
        h = f.read(26)
    return h[:8] == b"\x89PNG\r\n\x1a\n", int.from_bytes(h[16:20], "big"), int.from_bytes(h[20:24], "big"), h[24], h[25]


with tempfile.TemporaryDirectory() as d:
    small = ["--frames", "4", "--width", "320", "--height", "240", "--seed", "7"]
    r = run(f"{d}/a", "--object", "nonconvex", *small)
    check(r.returncode == 0 and "wrote 4 frames" in r.stdout, f"small sequence exits 0 ({r.stderr.strip()})")
    names = sorted(os.listdir(f"{d}/a"))
    expected = ["camera.yaml", "ground_truth.csv", "image0000.png", "image0001.png", "image0002.png", "image0003.png",
                "init.pos", "model.cao"]
    check(names == expected, f"writes frames 0..N-1 and the four side files (got {names})")
    is_png, w, h, depth, colour = png_header(f"{d}/a/image0002.png")
    check(is_png and (w, h, depth, colour) == (320, 240, 8, 0), "frames are 8-bit grey PNGs of the asked size")
    with open(f"{d}/a/ground_truth.csv") as f:
        rows = f.read().splitlines()
    check(rows[0] == "frame,tx,ty,tz,tux,tuy,tuz,occluded_fraction", "ground truth header")
    check(len(rows) == 5 and all(len(r.split(",")) == 8 for r in rows[1:]), "one ground-truth row per frame")
    check([r.split(",")[0] for r in rows[1:]] == ["0", "1", "2", "3"], "rows numbered by frame")
    with open(f"{d}/a/init.pos") as f:
        init = [float(x) for x in f.read().split()]
    first = [float(x) for x in rows[1].split(",")[1:7]]
    check(len(init) == 6 and max(abs(a - b) for a, b in zip(init, first)) < 1e-8, "init.pos is the frame-0 pose")
    check(0.3 < first[2] < 0.7, "the object starts between 0.3 and 0.7 m")
    with open(f"{d}/a/model.cao") as f:
        cao = f.read().splitlines()
    check(cao[0] == "V1", "model.cao is a V1 .cao file")
    with open(f"{d}/a/camera.yaml") as f:
        camera = f.read()
    check("image_width: 320" in camera and "image_height: 240" in camera, "camera.yaml has the image size")

    r = run(f"{d}/b", "--object", "nonconvex", *small)
    same = r.returncode == 0 and all(filecmp.cmp(f"{d}/a/{n}", f"{d}/b/{n}", shallow=False) for n in expected)
    check(same, "the same options give the same bytes")
    r = run(f"{d}/c", "--object", "nonconvex", *small[:-1], "8")
    check(r.returncode == 0 and not filecmp.cmp(f"{d}/a/image0000.png", f"{d}/c/image0000.png", shallow=False),
          "another seed gives another image")

    r = run(f"{d}/e", "--object", "box", "--frames", "2", "--noise", "0", "--no-occlusion", "--no-lighting")
    check(r.returncode == 0 and len(os.listdir(f"{d}/e")) == 6, "--noise 0 --no-occlusion --no-lighting")

    with open(f"{d}/file", "w") as f:
        f.write("not a directory")
    r = run(f"{d}/file/sub", "--object", "box", "--frames", "1")
    check(r.returncode == 1 and len(r.stderr.strip().splitlines()) == 1, "an OUTDIR that cannot be made: exit 1")

    for args, words in [
        ([], "missing OUTDIR"),
        ([f"{d}/x"], "missing --object"),
        ([f"{d}/x", "--object", "sphere"], "--object"),
        ([f"{d}/x", "--object"], "needs a value"),
        ([f"{d}/x", "--object", "box", "--frames", "0"], "--frames"),
        ([f"{d}/x", "--object", "box", "--frames", "ten"], "--frames"),
        ([f"{d}/x", "--object", "box", "--seed", "-1"], "--seed"),
        ([f"{d}/x", "--object", "box", "--width", "10"], "--width"),
        ([f"{d}/x", "--object", "box", "--noise", "-2"], "--noise"),
        ([f"{d}/x", "--object", "box", "--bogus"], "unexpected argument"),
        ([f"{d}/x", f"{d}/y", "--object", "box"], "unexpected argument"),
    ]:
        r = run(*args)
        lines = r.stderr.strip().splitlines()
        check(r.returncode == 2 and len(lines) == 1 and words in lines[0] and r.stdout == "",
              f"{' '.join(args[-2:])}: exit 2, one line naming '{words}' (got {r.returncode}: {r.stderr.strip()})")
    check(not os.path.exists(f"{d}/x"), "usage errors write nothing")

    r = run("--help")
    check(r.returncode == 0 and "usage: vs-make-sequence" in r.stdout and "ground_truth.csv" in r.stdout, "--help")

cli.finish()
