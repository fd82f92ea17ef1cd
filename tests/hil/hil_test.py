#!/usr/bin/env python3
"""A HIL test (label hil): one case of hil_case.py run where vcan0 exists (tests/hil/with_vcan.sh:
natively, or inside the QEMU VM), then its outputs checked here, on the host.

usage: hil_test.py CASE BIN_DIR SOURCE_DIR OUT_DIR
  lockstep  §2.2.1 through vcan in lockstep: converges with the SIL run's final error; the capture
            decodes completely against docs/vservo.dbc; replayed into the controller it gives
            the captured frames bit for bit (and a capture with one frame removed does not)
  free      the point set free-running at 50 Hz converges; the capture decodes completely
  kill      the tracker is SIGKILLed mid-run: zero velocity and the stale-measurement fault on the
            bus within 3 periods of its last frame
  images    the tracker with a real image source (an image sequence and a desired image, written
            here from the SIL run's pictures): every image measured and sent, and the velocity
            the controller commands from the initial image is the SIL's first velocity (1 %)
  inject    frames with bad CRCs, wrong lengths and a replayed command injected during a free run
            are counted exactly and ignored, and the run converges
  pose_lockstep  paper §3's positioning (the edge tracker's pose, ObjectPose, the 2½D servo) through
            vcan in lockstep: converges in the SIL run's images (within a few) to its final pose;
            the capture decodes and replays bit for bit
  pose_free a positioning on the tracked pose free-running converges, at the image rate the VM
            renders (about 4 Hz under TCG: gain, speeds and start for that rate, a watchdog of 50
            periods)
  points_images  vs-tracker's tracked points (paper §2.3: corners of the desired image found by
            matching in the first image, tracked by KLT) on image files, the SIL run's: every image
            measured and sent, and the first velocity the controller commands is the SIL's
  pose_images  vs-tracker's pose measurement on image files (the SIL run's initial image, its model,
            camera and poses from the tracker.yaml vs-sim wrote): every image tracked and sent, and
            the first velocity the controller commands is the SIL's
"""
import json
import os
import re
import shutil
import statistics
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import capture_check  # noqa: E402

PERIOD_S = 0.020  # hil_case.py's free-running period
# The controller's configuration hil_case.py starts it with, for the replays.
CONTROLLER_CONFIG = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "firmware", "ports", "linux",
                                 "sitl.yaml")
# The tests' bus key (docs/protocol.md, "Authentication"): both processes need the same one.
TEST_KEY = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "keys", "test.key")
SCENARIOS = {"lockstep": "paper_2_2_1_complex_object.yaml", "free": "point_set.yaml", "kill": "point_set.yaml",
             "inject": "point_set.yaml", "images": "paper_2_2_1_complex_object.yaml",
             "pose_lockstep": "paper_3_pose_positioning.yaml", "pose_free": "paper_3_pose_positioning.yaml",
             "pose_images": "paper_3_pose_positioning.yaml", "points_images": "paper_2_3_points_klt.yaml"}
IMAGES = 10
failures = []


def check(condition, what):
    print(("ok   " if condition else "FAIL ") + what)
    if not condition:
        failures.append(what)


def load_json(path):
    with open(path) as f:
        return json.load(f)


def controller_counters(out):
    """The counters vs-controller prints when it stops."""
    text = open(os.path.join(out, "controller.err")).read()
    line = [l for l in text.splitlines() if "arm stopped after" in l][-1]
    return {k.strip(): int(v) for v, k in ((m.group(2), m.group(1)) for m in re.finditer(r"([a-zA-Z ]+) (\d+)", line))
            if k.strip()}


def check_capture(out, dbc, complete=True):
    frames, decoded = capture_check.decode(os.path.join(out, "capture.log"), dbc)
    problems = decoded.problems()
    if complete:
        check(not any(problems.values()), f"capture: {len(frames)} frames all decode, CRC and counters right: {problems}")
    return frames, decoded


def lockstep(bin_dir, src, out, scenario, dbc, measurement="MomentSample", measurement_id="100"):
    sil_out = os.path.join(out, "sil")
    subprocess.run([f"{bin_dir}/vs-sim", scenario, "--out", sil_out, "--no-plots", "--quiet"], check=False)
    sil, hil = load_json(f"{sil_out}/summary.json"), load_json(f"{out}/tracker/summary.json")
    check(hil["converged"], f"converged through vcan after {hil['iterations']} images ({hil['stop_reason']})")
    # The two runs differ only by the wire's joint-position resolution (2^-20 rad per joint), through
    # which the tracker computes its camera pose: a few µm per image against a final error of
    # 0.2 mm set by the image noise. Measured: 0.004 mm, 0.0006°, the same iteration count; the
    # bounds are ten times that.
    dt = abs(hil["final_translation_error_mm"] - sil["final_translation_error_mm"])
    dr = abs(hil["final_rotation_error_deg"] - sil["final_rotation_error_deg"])
    check(dt <= 0.05 and dr <= 0.01 and abs(hil["iterations"] - sil["iterations"]) <= 5,
          f"final error {hil['final_translation_error_mm']:.4f} mm {hil['final_rotation_error_deg']:.4f} deg "
          f"against SIL {sil['final_translation_error_mm']:.4f} mm {sil['final_rotation_error_deg']:.4f} deg "
          f"(|dt| {dt:.4f} <= 0.05 mm, |dr| {dr:.5f} <= 0.01 deg), {hil['iterations']} vs {sil['iterations']} iterations")
    frames, decoded = check_capture(out, dbc)
    check(len(decoded.samples.get(measurement, [])) == hil["iterations"],
          f"one {measurement} per image on the bus ({len(decoded.samples.get(measurement, []))})")
    capture = os.path.join(out, "capture.log")
    replay = subprocess.run([f"{bin_dir}/vs-controller", "--replay", capture, "--config", CONTROLLER_CONFIG, "--key", TEST_KEY, "--quiet"],
                            capture_output=True, text=True)
    print(replay.stderr.strip())
    check(replay.returncode == 0, "replayed into the controller, the capture gives the captured frames bit for bit")
    # The negative control: the replay check can fail. One measurement frame less changes the run.
    lines = open(capture).read().splitlines()
    cut = next(k for k, l in enumerate(lines) if f" {measurement_id}#" in l and k > len(lines) // 2)
    altered = os.path.join(out, "capture_one_frame_removed.log")
    with open(altered, "w") as f:
        f.write("\n".join(lines[:cut] + lines[cut + 1:]) + "\n")
    replay = subprocess.run([f"{bin_dir}/vs-controller", "--replay", altered, "--config", CONTROLLER_CONFIG, "--key", TEST_KEY, "--quiet"],
                            capture_output=True, text=True)
    check(replay.returncode == 3, f"a capture with one {measurement} frame removed does not replay identically")


def pose_lockstep(bin_dir, src, out, scenario, dbc):
    # The images differ from the SIL's only through the wire's joint-position resolution (2^-20 rad):
    # the tracker's pose by far less than its own noise (~0.1 mm), so the same bounds as §2.2.1.
    lockstep(bin_dir, src, out, scenario, dbc, "ObjectPose", "110")


def pose_free(bin_dir, src, out, scenario, dbc):
    free(bin_dir, src, out, scenario, dbc, "at the VM's rendering rate")


def free(bin_dir, src, out, scenario, dbc, rate="at 50 Hz"):
    hil = load_json(f"{out}/tracker/summary.json")
    check(hil["converged"], f"free-running {rate}: converged after {hil['iterations']} images, "
                            f"{hil['final_translation_error_mm']:.3f} mm {hil['final_rotation_error_deg']:.4f} deg")
    frames, decoded = check_capture(out, dbc)
    times = []
    with open(f"{out}/tracker/log.csv") as f:
        header = f.readline().strip().split(",")
        column = header.index("image_time_s")
        times = [float(line.split(",")[column]) for line in f]
    latency = capture_check.servo_latencies(decoded, times)
    if latency:
        print(f"figure: image ready -> velocity on the bus: median {1e3 * statistics.median(latency):.1f} ms, "
              f"p99 {1e3 * capture_check.percentile(latency, 99):.1f} ms over {len(latency)} images; "
              f"bus load in the servo phase {100 * capture_check.servo_phase_load(frames, decoded):.1f} % "
              f"(worst-case stuffing, 1 Mbit/s)")


def kill(bin_dir, src, out, scenario, dbc):
    frames, decoded = check_capture(out, dbc)
    fault, zero, moving = capture_check.watchdog_reaction(frames, decoded)
    check(moving, "the arm was commanded to move before the tracker was killed")
    # W = 1 (vs-tracker --watchdog-periods 1): stale 1½ periods after the last measurement's
    # arrival, raised at the next step, so at most 2½ periods + the step's own latency.
    check(zero is not None and zero <= 3 * PERIOD_S,
          f"zero velocity on the bus {1e3 * zero if zero is not None else float('nan'):.1f} ms after the tracker's "
          f"last frame (<= {3e3 * PERIOD_S:.0f} ms, 3 periods)")
    check(fault is not None and fault <= 3 * PERIOD_S,
          f"stale-measurement fault on the bus {1e3 * fault if fault is not None else float('nan'):.1f} ms after it")


def inject(bin_dir, src, out, scenario, dbc):
    hil = load_json(f"{out}/tracker/summary.json")
    check(hil["converged"], f"converged with injected frames after {hil['iterations']} images")
    sent = dict(line.split() for line in open(f"{out}/injected.txt"))
    counters = controller_counters(out)
    print("injected", sent, "counted", counters)
    check(int(sent["cansend"]) > 0, f"{sent['cansend']} of the frames sent with cansend")
    check(counters.get("CRC errors") == int(sent["bad_crc"]), "every bad-CRC frame counted as a CRC error")
    check(counters.get("wrong length") == int(sent["wrong_length"]), "every short frame counted as wrong length")
    check(counters.get("authentication failures") == int(sent["replayed_enable"]),
          "every replayed enable (both frames, its freshness used) counted as an authentication failure")
    check(counters.get("refused") == 0 and counters.get("unknown ids") == 0,
          "no replayed command acted on (none refused), the unlistened identifier filtered")


def prepare_images(bin_dir, out, scenario):
    """The SIL run's initial and desired images as a sequence for VideoCapture (CAP_IMAGES)."""
    sil_out = os.path.join(out, "sil")
    subprocess.run([f"{bin_dir}/vs-sim", scenario, "--out", sil_out, "--quiet", "--max-iterations", "1"], check=False)
    os.makedirs(os.path.join(out, "seq"))
    for k in range(IMAGES):
        shutil.copyfile(os.path.join(sil_out, "initial.png"), os.path.join(out, "seq", f"image{k:04d}.png"))
    shutil.copyfile(os.path.join(sil_out, "desired.png"), os.path.join(out, "desired.png"))


def free_running_pose_scenario(scenario, out):
    """A positioning at the image rate the VM can render (TCG: ~4 images/s, not 50): the edge
    tracker follows a motion of about 6 mm and 1.7° an image (the 50 Hz positioning's), so the
    speeds are capped to that at a quarter-second interval (2 cm/s, 0.1 rad/s) and the start is
    3.5 cm and 9° away; a constant gain of 1.5/s keeps λ·(interval + latency) ≈ 0.5, where the
    50 Hz gains would be unstable with a quarter-second hold. The rest is the shipped scenario."""
    text = open(scenario).read()
    changes = (("gain_at_zero", "1.5"), ("gain_at_infinity", "1.5"), ("gain_slope", "0.0"),
               ("max_linear_speed", "0.02"), ("max_angular_speed", "0.1"),
               ("initial_pose", "[0.0, 0.0, 0.4390, -13.205, 171.419, 50.316]"))
    for key, value in changes:
        text, count = re.subn(rf"^(\s*){key}: .*$", rf"\g<1>{key}: {value}", text, flags=re.M)
        if count == 0 and key != "initial_pose":  # a controller field left at its default: set it
            text, count = re.subn(r"^controller:\n", f"controller:\n  {key}: {value}\n", text, flags=re.M)
        assert count == 1, f"{scenario}: cannot set {key}"
    derived = os.path.join(out, "pose_free.yaml")
    with open(derived, "w") as f:
        f.write(text)
    return derived


def pose_images(bin_dir, src, out, scenario, dbc):
    images(bin_dir, src, out, scenario, dbc)


def points_images(bin_dir, src, out, scenario, dbc):
    images(bin_dir, src, out, scenario, dbc)


def images(bin_dir, src, out, scenario, dbc):
    hil = load_json(f"{out}/tracker/summary.json")
    check(hil["iterations"] == IMAGES and hil["stop_reason"].startswith("end of images"),
          f"all {IMAGES} images measured and sent ({hil['iterations']}, {hil['stop_reason']})")
    frames, decoded = check_capture(out, dbc)
    check(controller_counters(out).get("measurements") == IMAGES, f"the controller took {IMAGES} measurements")
    # --record: an MP4 (ISO base media file: an 'ftyp' box first) holding the frames drawn.
    video = os.path.join(out, "tracker.mp4")
    head = open(video, "rb").read(12) if os.path.exists(video) else b""
    check(head[4:8] == b"ftyp" and os.path.getsize(video) > 10000,
          f"--record wrote an MP4 of the images ({os.path.getsize(video) if head else 0} bytes)")
    with open(os.path.join(out, "sil", "log.csv")) as f:
        header = f.readline().strip().split(",")
        first = dict(zip(header, f.readline().strip().split(",")))
    v_sil = [float(first[k]) for k in ("vx", "vy", "vz", "wx", "wy", "wz")]
    keys = ("Vx", "Vy", "Vz", "Wx", "Wy", "Wz")
    moving = [s for s in decoded.samples.get("CameraVelocity", []) if any(s["values"].get(k, 0.0) != 0.0 for k in keys)]
    check(len(moving) == IMAGES, f"one velocity per image ({len(moving)})")
    if moving:
        v = [moving[0]["values"][k] for k in keys]
        # The initial image is the SIL's own, so the moments (or the tracked pose) are too; s* differs
        # by the noise of one desired image against the SIL's average of 10 (about 1e-4 on each
        # feature, against an initial error of 0.7), or for a pose by the scenario's desired pose
        # against the SIL's tracked one (~0.1 mm against 16 cm). Tracked points: desired.png is the
        # image the SIL chose its points in, so vs-tracker chooses the same 22 corners and finds them
        # in the same initial image; s* is its one desired image's moments against the SIL's average
        # of the 10 it tracked them through. Measured 0.04–0.13 % of the velocity (moments), 0.16 %
        # (tracked points; 0.06 % without the sensor noise); the bound is 1 %.
        diff = max(abs(a - b) for a, b in zip(v, v_sil))
        scale = max(abs(b) for b in v_sil)
        check(diff <= 0.01 * scale, f"the first velocity from the image file {['%.4f' % x for x in v]} is the SIL's "
                                    f"{['%.4f' % x for x in v_sil]} within 1 % ({diff:.2e})")


def main():
    case, bin_dir, src, out = sys.argv[1:5]
    scenario = os.path.join(src, "scenarios", SCENARIOS[case])
    dbc = os.path.join(src, "docs", "vservo.dbc")
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    if case in ("images", "pose_images", "points_images"):
        prepare_images(bin_dir, out, scenario)
    if case == "pose_free":
        scenario = free_running_pose_scenario(scenario, out)
    runner = os.path.join(src, "tests", "hil", "with_vcan.sh")
    run = subprocess.run([runner, "--timeout", "900", "--out", out, "--", sys.executable,
                          os.path.join(src, "tests", "hil", "hil_case.py"), case, bin_dir, scenario, out])
    if run.returncode == 125:
        print("no CAN environment (with_vcan.sh exit 125)")
        return 1
    check(run.returncode == 0, f"hil_case.py {case} ran (exit {run.returncode})")
    if run.returncode == 0:
        globals()[case](bin_dir, src, out, scenario, dbc)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
