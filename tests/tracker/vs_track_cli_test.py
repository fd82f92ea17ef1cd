#!/usr/bin/env python3
"""vs-track as a user runs it, on a short rendered box sequence: the CSV (header, one row per frame,
status ok, poses within the issue's bounds of the ground truth), the video, the summary line, and
the one-line errors and exit codes for bad input. Usage: vs_track_cli_test.py BIN_DIR"""
import csv
import math
import os
import subprocess
import sys
import tempfile

bin_dir = sys.argv[1]
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
from cli_checks import CliChecks  # noqa: E402

cli = CliChecks(bin_dir, "vs-track")
check, run = cli.check, cli.run


def rotation_matrix(r):
    t = math.sqrt(sum(x * x for x in r))
    if t < 1e-12:
        return [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
    k = [x / t for x in r]
    c, s, v = math.cos(t), math.sin(t), 1 - math.cos(t)
    x, y, z = k
    return [[c + x * x * v, x * y * v - z * s, x * z * v + y * s],
            [y * x * v + z * s, c + y * y * v, y * z * v - x * s],
            [z * x * v - y * s, z * y * v + x * s, c + z * z * v]]


def angle_between(r1, r2):
    a, b = rotation_matrix(r1), rotation_matrix(r2)
    trace = sum(a[i][k] * b[i][k] for i in range(3) for k in range(3))  # trace(aᵀ b)
    return math.acos(max(-1.0, min(1.0, (trace - 1) / 2)))


frames = 30
with tempfile.TemporaryDirectory() as d:
    subprocess.run([os.path.join(bin_dir, "write_box_sequence"), d, str(frames)], check=True)
    base = ["--model", f"{d}/model.cao", "--camera", f"{d}/camera.yaml", "--images", f"{d}/image%04d.png",
            "--init-pose", f"{d}/init.pos"]
    with open(f"{d}/params.yaml", "w") as f:
        f.write("%YAML:1.0\n---\nsample_step: 4\nrange: 7\n")
    r = run(*base, "--config", f"{d}/params.yaml", "--out", f"{d}/poses.csv", "--video", f"{d}/track.mp4")
    check(r.returncode == 0, "tracking run exits 0: " + r.stderr.strip())
    check(r.stdout.startswith(f"vs-track: {frames} frames, 0 lost, median "), "summary line: " + r.stdout.strip())
    with open(f"{d}/poses.csv") as f:
        rows = list(csv.DictReader(f))
    with open(f"{d}/ground_truth.csv") as f:
        truth = list(csv.DictReader(f))
    check(list(rows[0].keys()) == "frame,tx,ty,tz,tux,tuy,tuz,time_ms,sites,inliers,status".split(","), "CSV header")
    check(len(rows) == frames, "one row per frame")
    check(all(row["status"] == "ok" for row in rows), "status ok on every frame")
    check(all(int(row["sites"]) > 50 and int(row["inliers"]) <= int(row["sites"]) for row in rows), "sites and inliers")
    t_err = [math.dist([float(a[k]) for k in ("tx", "ty", "tz")], [float(b[k]) for k in ("tx", "ty", "tz")])
             for a, b in zip(rows, truth)]
    r_err = [angle_between([float(a[k]) for k in ("tux", "tuy", "tuz")], [float(b[k]) for k in ("tux", "tuy", "tuz")])
             for a, b in zip(rows, truth)]
    # The worst-frame bounds (5 mm, 1.5°); the rendered box tracks to about 1 mm, 0.2°.
    check(max(t_err) < 0.005, f"worst translation error {max(t_err) * 1e3:.2f} mm < 5 mm")
    check(max(r_err) < math.radians(1.5), f"worst rotation error {math.degrees(max(r_err)):.3f} deg < 1.5 deg")
    check(os.path.getsize(f"{d}/track.mp4") > 1000, "video written")

    with open(f"{d}/bad.yaml", "w") as f:
        f.write("%YAML:1.0\n---\nrang: 7\n")
    r = run(*base, "--config", f"{d}/bad.yaml")
    check(r.returncode == 1 and "unknown key 'rang'" in r.stderr and r.stderr.count("\n") == 1,
          "unknown config key: one-line error, exit 1")
    r = run("--model", f"{d}/model.cao")
    check(r.returncode == 2 and "required" in r.stderr, "missing options: usage error, exit 2")
    # The image pattern is parsed, not used as a printf format: a conversion other than one integer
    # is refused (it once read a missing argument), and so is a pattern naming one file (it once
    # tracked that file forever).
    images = base.index("--images") + 1
    for pattern, why in ((f"{d}/image%s.png", "other than %d"), (f"{d}/image0000.png", "no conversion"),
                         (f"{d}/image%04d%04d.png", "more than one conversion")):
        args = list(base)
        args[images] = pattern
        r = run(*args)
        check(r.returncode == 2 and why in r.stderr and r.stderr.count("\n") == 1,
              f"--images {os.path.basename(pattern)}: one-line usage error ({why}), exit 2: {r.stderr.strip()}")
    r = run(*base[:-1], f"{d}/missing.pos")
    check(r.returncode == 1 and "missing.pos" in r.stderr, "missing pose file named, exit 1")
    env = dict(os.environ)
    env.pop("DISPLAY", None)
    r = subprocess.run([os.path.join(bin_dir, "vs-track"), *base, "--display"], capture_output=True, text=True, env=env)
    check(r.returncode == 0 and "no DISPLAY" in r.stderr, "--display without a DISPLAY says so and still tracks")

cli.finish()
