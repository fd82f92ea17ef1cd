"""vs-basin as a user runs it: --help, usage errors naming the option (exit 2), bad input (exit 1),
the fixed-point controller refused where it cannot serve (the plane-pose law), and short runs
(one in fixed point): the JSON's shape (settings, distribution, one entry per start, the summary), the
picture, the same draws and outcomes for the same seed whatever the number of workers, other draws
for another seed, and the 16 runs of the calibration sweep."""
import json
import os
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "tools"))
from cli_checks import CliChecks  # noqa: E402

bin_dir, scenario_dir = sys.argv[1], sys.argv[2]
c = CliChecks(bin_dir, "vs-basin")
complex_object = os.path.join(scenario_dir, "paper_2_2_1_complex_object.yaml")

r = c.run("--help")
c.check(r.returncode == 0 and "usage: vs-basin" in r.stdout, "--help prints the usage and exits 0")
r = c.run()
c.check(r.returncode == 2 and r.stderr.count("\n") == 1, "no scenario: one-line usage error, exit 2")
r = c.run(complex_object, "--starts", "zero")
c.check(r.returncode == 2 and "--starts" in r.stderr, "bad --starts: exit 2 naming the option")
r = c.run(complex_object, "--distance-min", "0.7", "--distance-max", "0.5")
c.check(r.returncode == 2 and "--distance-min" in r.stderr, "distance range reversed: exit 2 naming the options")
r = c.run(complex_object, "--tracker-principal-offset", "20")
c.check(r.returncode == 2 and "--tracker-principal-offset" in r.stderr, "bad principal offset: exit 2 naming it")
r = c.run(complex_object, "--shape", "blob")
c.check(r.returncode == 2 and "--shape" in r.stderr and "lbracket" in r.stderr,
        "unknown shape: exit 2 naming --shape and the known ones")
r = c.run(os.path.join(scenario_dir, "missing.yaml"))
c.check(r.returncode == 1 and "missing.yaml" in r.stderr, "missing scenario file: exit 1 naming it")
r = c.run(os.path.join(scenario_dir, "paper_3_pose_positioning.yaml"))
c.check(r.returncode == 1 and "measurement" in r.stderr, "a pose scenario: exit 1 naming the measurement")
r = c.run(complex_object, "--scalar", "half")
c.check(r.returncode == 2 and "--scalar" in r.stderr, "unknown --scalar: exit 2 naming it")
r = c.run(os.path.join(scenario_dir, "paper_2_2_1_plane_pose.yaml"), "--scalar", "fixed")
c.check(r.returncode == 1 and "plane-pose" in r.stderr, "fixed point with a plane-pose scenario: exit 1 naming the law")
r = c.run(complex_object, "--scalar", "fixed", "--defaults")
c.check(r.returncode == 1 and "--defaults" in r.stderr, "fixed point with --defaults (the plane-pose law): exit 1 naming it")
r = c.run(complex_object, "--distance-min", "0.1", "--distance-max", "0.11", "--starts", "1")
c.check(r.returncode == 1 and "narrow" in r.stderr, "a distribution that never shows the object: exit 1")


def runs_without_timing(report):
    return [{k: v for k, v in run.items() if k != "wall_s"} for run in report.get("runs", [])]


with tempfile.TemporaryDirectory() as tmp:
    short = ["--starts", "3", "--max-iterations", "15", "--seed", "5"]
    out_a = os.path.join(tmp, "a")
    r = c.run(complex_object, *short, "--jobs", "2", "--out", out_a)
    c.check(r.returncode == 0, f"a short run exits 0 whatever its success rate (got {r.returncode}: {r.stderr[-200:]})")
    c.check("vs-basin: 3/3 runs" in r.stderr, "a progress line per run on stderr")
    report = json.load(open(os.path.join(out_a, "basin.json"))) if os.path.exists(os.path.join(out_a, "basin.json")) else {}
    for key in ["scenario", "controller", "max_iterations", "desired_pose", "tolerance", "distribution", "runs", "summary"]:
        c.check(key in report, f"basin.json has {key}")
    runs = report.get("runs", [])
    c.check(len(runs) == 3 and [run["index"] for run in runs] == [0, 1, 2], "one entry per start, in order")
    for key in ["tilt_deg", "azimuth_deg", "roll_deg", "distance_m", "look_at_m", "initial_pose", "outcome", "cause",
                "iterations", "final_translation_error_mm", "final_rotation_error_deg"]:
        c.check(all(key in run for run in runs), f"every start has {key}")
    c.check(all(run["iterations"] <= 15 and run["cause"] != "none" for run in runs),
            "15 iterations: no start reaches the pose, each with its cause")
    summary = report.get("summary", {})
    c.check(summary.get("runs") == 3 and summary.get("successes") == 0 and sum(summary.get("causes", {}).values()) == 3,
            "the summary counts the runs and the causes")
    c.check(report.get("distribution", {}).get("tilt_max_deg") == 30 and report.get("max_iterations") == 15,
            "the distribution's defaults and the iteration limit are reported")
    png = os.path.join(out_a, "basin.png")
    c.check(os.path.exists(png) and os.path.getsize(png) > 1000, "basin.png written")

    r = c.run(complex_object, *short, "--jobs", "1", "--quiet")
    c.check(r.returncode == 0 and r.stderr == "", "--quiet: nothing on stderr; the JSON on stdout without --out")
    again = json.loads(r.stdout) if r.returncode == 0 else {}
    c.check(runs_without_timing(again) == runs_without_timing(report),
            "the same seed: the same starts and outcomes with 1 worker as with 2")
    c.check(report.get("controller_scalar") == "double", "the scenario's controller scalar (double) is reported")
    r = c.run(complex_object, *short, "--scalar", "fixed", "--quiet")
    fixed = json.loads(r.stdout) if r.returncode == 0 else {}
    c.check(fixed.get("controller_scalar") == "fixed" and len(fixed.get("runs", [])) == 3,
            "--scalar fixed: the fixed-point controller's runs, reported as such")
    c.check([run["initial_pose"] for run in fixed.get("runs", [])] == [run["initial_pose"] for run in runs],
            "--scalar changes the controller, not the starts")
    r = c.run(complex_object, "--starts", "3", "--max-iterations", "1", "--seed", "6", "--quiet")
    other = json.loads(r.stdout) if r.returncode == 0 else {}
    c.check([run["initial_pose"] for run in other.get("runs", [])] != [run["initial_pose"] for run in runs],
            "another seed: other starts")

    out_s = os.path.join(tmp, "sweep")
    r = c.run(complex_object, "--calibration-sweep", "--max-iterations", "3", "--out", out_s, "--quiet")
    sweep = json.load(open(os.path.join(out_s, "basin.json"))) if r.returncode == 0 else {}
    cases = {(run["focal_scale"], tuple(run["principal_point_shift_px"])) for run in sweep.get("runs", [])}
    c.check(len(sweep.get("runs", [])) == 16 and len(cases) == 16, "the calibration sweep: 16 distinct combinations")
    c.check(all(run.get("desired_depth_told_m") == 0.8 for run in sweep.get("runs", [])), "the sweep tells Z* = 0.8 m")
c.finish()
