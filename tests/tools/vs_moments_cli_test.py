#!/usr/bin/env python3
"""vs-moments as a user runs it: the JSON it prints for an image and for points, and the one-line
errors and exit codes for bad input. Usage: vs_moments_cli_test.py BIN_DIR"""
import json
import os
import subprocess
import sys
import tempfile

bin_dir = sys.argv[1]
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cli_checks import CliChecks  # noqa: E402

cli = CliChecks(bin_dir, "vs-moments")
check, run = cli.check, cli.run


with tempfile.TemporaryDirectory() as d:
    subprocess.run([os.path.join(bin_dir, "vs-make-sample"), d], check=True, capture_output=True)
    cam, img, pts = f"{d}/camera.yaml", f"{d}/object.png", f"{d}/object_points.txt"

    r = run(img, "--camera", cam)
    check(r.returncode == 0, "image run exits 0")
    out = json.loads(r.stdout)
    moment_keys = [f"m{i}{n - i}" for n in range(7) for i in range(n, -1, -1)]
    check(sorted(out["moments"]) == sorted(moment_keys), "28 moments m00 ... m06")
    check("mu20" in out["centered"] and "mu06" in out["centered"], "centred moments")
    keys = list(out["features"])
    check(keys[:3] == ["xn", "yn", "an"] and keys[5] == "alpha" and len(keys) == 6, "feature keys in order")
    check(abs(out["features"]["an"] - 0.5) < 1e-12, "an = Z* when a* = a (default)")
    L = out["interaction_matrix"]
    check(len(L) == 6 and all(len(row) == 6 for row in L), "6x6 interaction matrix")
    check(out["condition_number"] >= 1.0, "condition number reported")
    check(out["kind"] == "dense", "dense kind for an image")

    r = run("--points", pts, "--camera", cam, "--invariants", "c4,c6", "--desired-depth", "0.6")
    check(r.returncode == 0, "points run exits 0")
    out = json.loads(r.stdout)
    check(out["kind"] == "discrete" and list(out["features"])[3:5] == ["c4", "c6"], "discrete with forced invariants")
    check(abs(out["features"]["an"] - 0.6) < 1e-12, "desired depth used")

    r = run(img, "--camera", cam, "--dark-object", "--threshold", "10")
    check(r.returncode == 0 and json.loads(r.stdout)["moments"]["m00"] > json.loads(run(img, "--camera", cam).stdout)["moments"]["m00"],
          "dark object: the background becomes the region")

    with open(f"{d}/bad_points.txt", "w") as f:
        f.write("1 2\n3 x\n")
    # Nested two hundred thousand levels deep, a camera file once crashed OpenCV's parser.
    with open(f"{d}/nested.yaml", "w") as f:
        f.write("%YAML:1.0\n---\nimage_width: " + "[" * 200000 + "]" * 200000 + "\n")
    for args, code, words in [
        ([img], 2, "--camera is required"),
        ([img, "--camera", cam, "--threshold", "300"], 2, "--threshold"),
        ([img, "--camera", cam, "--bogus"], 2, "unknown option"),
        ([img, "--camera", cam, "--plane", "1,2"], 2, "--plane"),
        ([f"{d}/missing.png", "--camera", cam], 1, "cannot read image"),
        ([img, "--camera", f"{d}/missing.yaml"], 1, "missing.yaml: no such file"),
        ([img, "--camera", f"{d}/nested.yaml"], 1, "nested.yaml:3: collections nested deeper than 64 levels"),
        ([img, "--camera", d], 1, "not a regular file"),
        (["--points", f"{d}/bad_points.txt", "--camera", cam], 1, "bad_points.txt:2"),
        ([img, "--camera", cam, "--threshold", "255"], 1, "no object pixels"),
    ]:
        r = run(*args)
        lines = r.stderr.strip().splitlines()
        check(r.returncode == code and len(lines) == 1 and words in lines[0] and r.stdout == "",
              f"{' '.join(args[-2:])}: exit {code}, one line naming '{words}' (got {r.returncode}: {r.stderr.strip()})")
    # One control step against a desired image: the sample's pose turned back to fronto-parallel.
    subprocess.run([os.path.join(bin_dir, "vs-make-sample"), d, "--pose", "0,0,0.5,0,0,0", "--name", "desired"],
                   check=True, capture_output=True)
    r = run(img, "--desired", f"{d}/desired.png", "--camera", cam)
    out = json.loads(r.stdout)
    check(r.returncode == 0 and out["control"]["status"] == "ok", "control step against a desired image")
    err = out["error"]
    check(all(abs(err[k] - (out["features"][k] - out["desired_features"][k])) < 1e-12 for k in list(err)[:5]),
          "error = s - s* (but alpha)")
    # The sample is the desired view turned by 0.3 rad about the optical axis (plus a small tilt).
    check(abs(err["alpha"] - 0.3) < 0.03, f"alpha error is the 0.3 rad turn (got {err['alpha']:.4f})")
    check(out["control"]["velocity"]["wz"] > 0.1, "the law turns the camera back about its axis")
    r = run(img, "--desired", img, "--camera", cam, "--interaction", "desired")
    out = json.loads(r.stdout)
    check(r.returncode == 0 and max(abs(v) for v in out["control"]["velocity"].values()) == 0.0,
          "zero velocity at the desired image")
    r = run("--points", pts, "--desired-points", f"{d}/desired_points.txt", "--camera", cam)
    check(r.returncode == 0 and json.loads(r.stdout)["control"]["status"] == "ok", "control step for points")
    r = run(img, "--desired-points", pts, "--camera", cam)
    check(r.returncode == 2 and "one kind" in r.stderr, "mixing dense and discrete is a usage error")

    r = run(img, "--camera", cam, "--overlay", f"{d}/overlay.png")
    with open(f"{d}/overlay.png", "rb") as f:
        header = f.read(24)
    check(r.returncode == 0 and header[:8] == b"\x89PNG\r\n\x1a\n" and
          int.from_bytes(header[16:20], "big") == 640 and int.from_bytes(header[20:24], "big") == 480,
          "--overlay writes a 640x480 PNG")
    r = run(img, "--camera", cam, "--overlay", f"{d}/no/such/dir/overlay.png")
    check(r.returncode == 1 and "cannot write overlay" in r.stderr, "unwritable overlay is an error")

    r = run("--help")
    check(r.returncode == 0 and "usage: vs-moments" in r.stdout, "--help")

cli.finish()
