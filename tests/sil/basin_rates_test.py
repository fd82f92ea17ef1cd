"""The moment servo's basin with the controller's defaults (the plane-pose law), pinned on fixed
seeded starts and on the 16 calibration errors of paper 2.2.2, through vs-basin as a user runs it
(the SIL loop: rendered images with 2 grey levels of noise, the host's dense moments, the firmware
controller, the simulated arm). Every start must end within 3 mm / 0.3 deg of the desired pose,
without a fault: the rate measured over larger draws is 100 % for these shapes
(docs/benchmarks.md, "Basin of convergence"), so one failure here is a regression, not noise.
The runs stop at 400 iterations (8 s of servoing): the defaults settle within 300 from these starts."""
import json
import os
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "tools"))
from cli_checks import CliChecks  # noqa: E402

bin_dir, scenario_dir = sys.argv[1], sys.argv[2]
c = CliChecks(bin_dir, "vs-basin")
complex_object = os.path.join(scenario_dir, "paper_2_2_1_complex_object.yaml")
calibration = os.path.join(scenario_dir, "paper_2_2_2_calibration_errors.yaml")


def basin(tmp, name, *args):
    out = os.path.join(tmp, name)
    r = c.run(*args, "--defaults", "--quiet", "--out", out)
    if r.returncode != 0:
        c.check(False, f"{name}: vs-basin exits 0 (got {r.returncode}: {r.stderr[-300:]})")
        return {}
    return json.load(open(os.path.join(out, "basin.json")))


def check_all_reach(report, name, expected_runs):
    runs = report.get("runs", [])
    failed = [f"start {run['index']}: {run['cause']} ({run['detail']})" for run in runs if run["outcome"] != "success"]
    c.check(len(runs) == expected_runs and not failed,
            f"{name}: all {expected_runs} runs reach the desired pose with the defaults; failed: {failed}")


with tempfile.TemporaryDirectory() as tmp:
    for shape, starts in [("complex", 8), ("lbracket", 4), ("pentagon", 4)]:
        report = basin(tmp, shape, complex_object, "--shape", shape, "--starts", str(starts), "--seed", "11",
                       "--max-iterations", "400")
        check_all_reach(report, f"{shape}, tilt <= 30 deg, roll <= 60 deg, seed 11", starts)
    report = basin(tmp, "wide", complex_object, "--starts", "4", "--seed", "12", "--tilt-max", "45",
                   "--roll-max", "180", "--max-iterations", "400")
    check_all_reach(report, "complex, tilt <= 45 deg, roll <= 180 deg, seed 12", 4)
    report = basin(tmp, "sweep", calibration, "--calibration-sweep", "--max-iterations", "600")
    check_all_reach(report, "paper 2.2.2: focal x0.75 and x1.25, 8 principal point shifts, Z* told 0.8 m", 16)
c.finish()
