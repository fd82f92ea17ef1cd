#!/usr/bin/env python3
"""The hybrid tracker (edges + KLT face points, vs-track --features hybrid) at least as accurate as
edge-only on a synthetic sequence of sim/scene: median and worst translation and rotation errors
no larger than edge-only's (within TOL_MM and TOL_DEG), and no more frames lost.
Usage: hybrid_sequence_accuracy_test.py BIN_DIR SEQUENCE_DIR PARAMS.yaml TOL_MM TOL_DEG"""
import csv
import math
import os
import statistics
import subprocess
import sys
import tempfile

from sequence_accuracy_test import errors


def track(bin_dir, seq, params, features):
    with tempfile.TemporaryDirectory() as d:
        args = [os.path.join(bin_dir, "vs-track"), "--model", f"{seq}/model.cao", "--camera", f"{seq}/camera.yaml",
                "--images", f"{seq}/image%04d.png", "--init-pose", f"{seq}/init.pos", "--out", f"{d}/poses.csv",
                "--config", params, "--features", features]
        run = subprocess.run(args, capture_output=True, text=True)
        if run.returncode != 0:
            raise RuntimeError(f"vs-track --features {features} failed: {run.stderr.strip()}")
        with open(f"{d}/poses.csv") as f:
            return list(csv.DictReader(f))


def summary(rows, truth):
    t, r = errors(rows, truth)
    lost = sum(1 for row in rows if row["status"] != "ok")
    return {"median_mm": statistics.median(t) * 1e3, "worst_mm": max(t) * 1e3,
            "median_deg": math.degrees(statistics.median(r)), "worst_deg": math.degrees(max(r)), "lost": lost}


def main():
    bin_dir, seq, params = sys.argv[1], sys.argv[2], sys.argv[3]
    tol_mm, tol_deg = float(sys.argv[4]), float(sys.argv[5])
    with open(f"{seq}/ground_truth.csv") as f:
        truth = list(csv.DictReader(f))
    edge = summary(track(bin_dir, seq, params, "edge"), truth)
    hybrid = summary(track(bin_dir, seq, params, "hybrid"), truth)
    for name, s in (("edge", edge), ("hybrid", hybrid)):
        print(f"{os.path.basename(seq)} {name}: median {s['median_mm']:.3f} mm {s['median_deg']:.3f} deg, "
              f"worst {s['worst_mm']:.3f} mm {s['worst_deg']:.3f} deg, lost {s['lost']}")
    ok = hybrid["lost"] <= edge["lost"]
    for key in ("median_mm", "worst_mm"):
        ok = ok and hybrid[key] <= edge[key] + tol_mm
    for key in ("median_deg", "worst_deg"):
        ok = ok and hybrid[key] <= edge[key] + tol_deg
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
