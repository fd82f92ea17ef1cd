#!/usr/bin/env python3
"""The tracker on a synthetic sequence of sim/scene (tests/scene, fixture tracker_sequences) against
its ground_truth.csv: median error ≤ 2 mm and ≤ 0.5° (the issue's bounds), worst frame within
WORST_MM and WORST_DEG and at most MAX_LOST frames lost (the issue asks 5 mm, 1.5° and none; see
tests/tracker/CMakeLists.txt for the bounds each sequence is held to and why).
Usage: sequence_accuracy_test.py BIN_DIR SEQUENCE_DIR PARAMS.yaml WORST_MM WORST_DEG MAX_LOST"""
import csv
import math
import os
import statistics
import subprocess
import sys
import tempfile


def rotation_matrix(r):
    t = math.sqrt(sum(x * x for x in r))
    if t < 1e-12:
        return [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
    x, y, z = (c / t for c in r)
    c, s, v = math.cos(t), math.sin(t), 1 - math.cos(t)
    return [[c + x * x * v, x * y * v - z * s, x * z * v + y * s],
            [y * x * v + z * s, c + y * y * v, y * z * v - x * s],
            [z * x * v - y * s, z * y * v + x * s, c + z * z * v]]


def angle_between(r1, r2):
    a, b = rotation_matrix(r1), rotation_matrix(r2)
    trace = sum(a[i][k] * b[i][k] for i in range(3) for k in range(3))  # trace(aᵀ b)
    return math.acos(max(-1.0, min(1.0, (trace - 1) / 2)))


def errors(rows, truth):
    keys_t, keys_r = ("tx", "ty", "tz"), ("tux", "tuy", "tuz")
    t = [math.dist([float(a[k]) for k in keys_t], [float(b[k]) for k in keys_t]) for a, b in zip(rows, truth)]
    r = [angle_between([float(a[k]) for k in keys_r], [float(b[k]) for k in keys_r]) for a, b in zip(rows, truth)]
    return t, r


def main():
    bin_dir, seq = sys.argv[1], sys.argv[2]
    with tempfile.TemporaryDirectory() as d:
        args = [os.path.join(bin_dir, "vs-track"), "--model", f"{seq}/model.cao", "--camera", f"{seq}/camera.yaml",
                "--images", f"{seq}/image%04d.png", "--init-pose", f"{seq}/init.pos", "--out", f"{d}/poses.csv"]
        args += ["--config", sys.argv[3]]
        run = subprocess.run(args, capture_output=True, text=True)
        print(run.stdout.strip(), run.stderr.strip())
        if run.returncode != 0:
            return 1
        with open(f"{d}/poses.csv") as f:
            rows = list(csv.DictReader(f))
    with open(f"{seq}/ground_truth.csv") as f:
        truth = list(csv.DictReader(f))
    t, r = errors(rows, truth)
    lost = [int(row["frame"]) for row in rows if row["status"] != "ok"]
    worst = max(range(len(t)), key=lambda k: t[k])
    print(f"{os.path.basename(seq)}: {len(rows)} frames, lost {len(lost)}, median {statistics.median(t) * 1e3:.3f} mm "
          f"{math.degrees(statistics.median(r)):.3f} deg, worst {max(t) * 1e3:.3f} mm (frame {worst}) "
          f"{math.degrees(max(r)):.3f} deg")
    worst_m, worst_rad = float(sys.argv[4]) * 1e-3, math.radians(float(sys.argv[5]))
    ok = (len(rows) == len(truth) and len(lost) <= int(sys.argv[6]) and statistics.median(t) <= 0.002 and
          statistics.median(r) <= math.radians(0.5) and max(t) <= worst_m and max(r) <= worst_rad)
    if lost:
        print("lost frames:", lost[:20])
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
