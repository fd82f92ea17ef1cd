"""vs-sim as a user runs it: --help, usage errors (exit 2), a bad scenario naming the field
(exit 1, nothing written), and a short run that stops at its iteration limit (exit 3) with every
output file and the summary keys the issue asks for."""
import json
import os
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "tools"))
from cli_checks import CliChecks  # noqa: E402

bin_dir, scenario_dir = sys.argv[1], sys.argv[2]
c = CliChecks(bin_dir, "vs-sim")

r = c.run("--help")
c.check(r.returncode == 0 and "usage: vs-sim" in r.stdout, "--help prints the usage and exits 0")
r = c.run()
c.check(r.returncode == 2 and r.stderr.count("\n") == 1, "no scenario: one-line usage error, exit 2")
r = c.run("a.yaml", "--max-iterations", "zero")
c.check(r.returncode == 2 and "--max-iterations" in r.stderr, "bad --max-iterations: exit 2 naming the option")
r = c.run("a.yaml", "--frobnicate")
c.check(r.returncode == 2 and "--frobnicate" in r.stderr, "unknown option: exit 2 naming it")
c.check("--scalar" in c.run("--help").stdout, "--help lists --scalar")
r = c.run("a.yaml", "--scalar", "quad")
c.check(r.returncode == 2 and "--scalar" in r.stderr and "quad" in r.stderr, "bad --scalar: exit 2 naming it")
r = c.run("a.yaml", "--scalar", "fixed", "--can", "vcan0")
c.check(r.returncode == 2 and "--scalar" in r.stderr, "--scalar with --can: exit 2 (vs-controller's own scalar)")
r = c.run(os.path.join(scenario_dir, "paper_2_2_1_plane_pose.yaml"), "--scalar", "fixed", "--no-plots", "--quiet",
          "--out", os.path.join(tempfile.gettempdir(), "vs_sim_cli_plane_pose_fixed"))
c.check(r.returncode == 1 and "plane-pose" in r.stderr and r.stderr.count("\n") == 1,
        f"the plane-pose law in fixed point: exit 1, one line saying so: {r.stderr.strip()}")

with tempfile.TemporaryDirectory() as tmp:
    bad = os.path.join(tmp, "bad.yaml")
    with open(bad, "w") as f:
        f.write("%YAML:1.0\n---\ndesired_pose: [0, 0, 0.5, 0, 0, 0]\ninitial_pose: [0, 0, 0.6, 0, 0, 5]\n"
                "controller:\n  gain: -2\n")
    out = os.path.join(tmp, "bad-out")
    r = c.run(bad, "--out", out, "--quiet")
    c.check(r.returncode == 1 and "controller.gain" in r.stderr and r.stderr.count("\n") == 1,
            "bad scenario: exit 1, one line naming controller.gain")
    c.check(not os.path.exists(os.path.join(out, "summary.json")), "bad scenario: no summary written")

    r = c.run(os.path.join(tmp, "missing.yaml"), "--out", out)
    c.check(r.returncode == 1 and "missing.yaml" in r.stderr, "missing scenario file: exit 1 naming it")
    # Nested two hundred thousand levels deep, a scenario once crashed OpenCV's parser (SIGSEGV).
    nested = os.path.join(tmp, "nested.yaml")
    with open(nested, "w") as f:
        f.write("%YAML:1.0\n---\nname: x\ninitial_pose: " + "[" * 200000 + "]" * 200000 + "\n")
    r = c.run(nested, "--out", out, "--quiet")
    c.check(r.returncode == 1 and "nested.yaml:4: collections nested deeper than 64 levels" in r.stderr
            and r.stderr.count("\n") == 1, f"deeply nested scenario: exit 1, one line naming its line: {r.stderr.strip()}")
    # Absurd but finite: a principal point far outside the image, a 1 px focal length (through the
    # deliberate calibration error's scale), an object a kilometre away — each blamed on its field.
    near, far = "initial_pose: [0, 0, 0.6, 0, 0, 5]\n", "initial_pose: [0, 0, 1000, 0, 0, 5]\n"
    for pose, text, field in ((near, "camera: { u0: 5000 }\n", "camera.u0: principal point (5000"),
                              (near, "camera: { px: 10, py: 10, focal_scale: 0.1 }\n", "camera.focal_scale: px 1 px"),
                              (near, "camera: { principal_point_shift: [0, -900] }\n", "camera.principal_point_shift"),
                              (far, "", "initial_pose: the object must be within 10 m of the camera, got 1000")):
        absurd = os.path.join(tmp, "absurd.yaml")
        with open(absurd, "w") as f:
            f.write("%YAML:1.0\n---\ndesired_pose: [0, 0, 0.5, 0, 0, 0]\n" + pose + text)
        r = c.run(absurd, "--out", out, "--quiet")
        c.check(r.returncode == 1 and field in r.stderr and r.stderr.count("\n") == 1,
                f"absurd scenario: exit 1, one line naming {field}: {r.stderr.strip()}")
    # An iteration limit of 2³² + 30 once ran 30 iterations (OpenCV wraps it to an int).
    wrapped = os.path.join(tmp, "wrapped.yaml")
    with open(wrapped, "w") as f:
        f.write("%YAML:1.0\n---\ndesired_pose: [0, 0, 0.5, 0, 0, 0]\ninitial_pose: [0, 0, 0.6, 0, 0, 5]\n"
                "run:\n  max_iterations: 4294967326\n")
    r = c.run(wrapped, "--out", out, "--quiet")
    c.check(r.returncode == 1 and "wrapped.yaml:6: an integer beyond 32 bits" in r.stderr and "max_iterations" in r.stderr
            and r.stderr.count("\n") == 1, f"an integer that would wrap: exit 1, one line naming it: {r.stderr.strip()}")

    out = os.path.join(tmp, "short")
    r = c.run(os.path.join(scenario_dir, "paper_2_2_1_complex_object.yaml"), "--out", out, "--max-iterations", "30")
    c.check(r.returncode == 3, f"30 iterations do not converge: exit 3 (got {r.returncode}: {r.stderr.strip()[-200:]})")
    c.check("iteration 25/30" in r.stderr, "progress lines on stderr")
    for name in ["log.csv", "summary.json", "feature_errors.png", "camera_velocity.png", "trajectory.png",
                 "desired.png", "initial.png", "final.png"]:
        c.check(os.path.getsize(os.path.join(out, name)) > 0 if os.path.exists(os.path.join(out, name)) else False,
                f"{name} written")
    summary = {}
    if os.path.exists(os.path.join(out, "summary.json")):
        with open(os.path.join(out, "summary.json")) as f:
            summary = json.load(f)
    for key in ["converged", "iterations", "final_translation_error_mm", "final_rotation_error_deg",
                "peak_translation_speed_m_s", "peak_rotation_speed_deg_s"]:
        c.check(key in summary, f"summary.json has {key}")
    c.check(summary.get("converged") is False and summary.get("iterations") == 30,
            "summary: not converged after the 30 iterations run")
    if os.path.exists(os.path.join(out, "log.csv")):
        with open(os.path.join(out, "log.csv")) as f:
            lines = f.read().splitlines()
        c.check(len(lines) == 31 and lines[0].startswith("iteration,time_s,state,fault,e_xn"),
                "log.csv: a header and one line per iteration")

    # A pose scenario (paper §3): the pose plots, the overlay, and vs-tracker's files beside its settings.
    out = os.path.join(tmp, "pose")
    r = c.run(os.path.join(scenario_dir, "paper_3_pose_positioning.yaml"), "--out", out, "--max-iterations", "10",
              "--quiet")
    c.check(r.returncode == 3, f"10 iterations of the pose positioning do not converge: exit 3 (got {r.returncode}: "
                               f"{r.stderr.strip()[-200:]})")
    for name in ["pose_translation.png", "pose_rotation.png", "overlay.avi", "overlay_strip.png", "tracker.yaml",
                 "model.cao", "initial.pos", "desired.pos"]:
        path = os.path.join(out, name)
        c.check(os.path.exists(path) and os.path.getsize(path) > 0, f"pose scenario: {name} written")
    if os.path.exists(os.path.join(out, "tracker.yaml")):
        settings = open(os.path.join(out, "tracker.yaml")).read()
        c.check("measurement: pose" in settings and "model.cao" in settings,
                "pose scenario: tracker.yaml names the pose measurement and its model")
    if os.path.exists(os.path.join(out, "log.csv")):
        with open(os.path.join(out, "log.csv")) as f:
            header = f.readline().strip().split(",")
        c.check(header[4:10] == ["e_x", "e_y", "e_log_z", "e_tux", "e_tuy", "e_tuz"] and "inlier_ratio" in header,
                "pose scenario: log.csv names the 2½D features and the tracker's quality")
c.finish()
