#!/usr/bin/env python3
"""The Cortex-M lockstep image as the controller of a closed loop over a real Linux CAN stack (label
hil_target; docs/hil.md, "The Cortex-M image in the loop").

The lockstep image (vservo_controller_lockstep.elf) runs in qemu-system-arm with its UART0 on a
Unix socket; the HIL VM (with_vcan.sh --vm --serial-socket) gets that socket as its /dev/ttyS3,
where slcand and the kernel's slcan driver make slcan0; vs-arm and vs-sim --can slcan0 run
against the image there (target_loop_case.py). Checked here, on the host:
  - §2.2.1 converges, in the SIL run's image count within 5 (a float image against the SIL's
    double controller: the image's float rounding moves the last images of the convergence at
    most; a fixed-point image, the Cortex-M3's, against the SIL's fixed-point one, vs-sim --scalar
    fixed: the same arithmetic, the arm in process rather than vs-arm on the bus, which moves the
    last images at most likewise);
  - the capture (candump -L of slcan0) decodes completely with the DBC, CRCs and counters right,
    one MomentSample per image;
  - the image's velocities are the host's controller's in the image's scalar on the same inputs
    (lockstep_replay: the capture's frames from the other nodes fed to the host build of
    app::Controller<float> or <FixedScalar>), sample by sample. Float: |Δ|∞ ≤ 1e-4 + 1e3 ε_float
    κ ‖v‖∞ with κ ≤ 30, as tests/target/slcan_replay.py states it, but both sides on the wire:
    each is its float rounded to the wire's step of 1e-4, and two values a rounding apart can
    straddle a step boundary, so one whole step rather than half. Fixed point: identical wire
    values, since the image's integer arithmetic is the host's operation for operation and the
    inputs reach it without libm (the wire's moments decode from integers to raw values, the
    default configuration converts by IEEE basic operations, Fixed's raw_from_double, which
    libgcc's soft-float rounds as the host's SSE does); slcan_replay.py's half step is this, on
    the wire's integers;
  - figures for docs/hil.md: the images' pace, the round trip from the tracker's last frame of an
    image to the image's first velocity frame through slcand, the frames a second on the line.

Free-running (--free PERIOD_MS): the free-running image (vservo_controller.elf), its installation
page programmed with that control period (a copy, by objcopy, as an installer programs a board),
steps on its own SysTick; vs-sim images at the same rate and vs-arm integrates on the real clock,
publishing its joints every TELEMETRY_MS. Checked: §2.2.1 converges; the capture decodes
completely, one MomentSample per image; the image's CameraVelocity samples come at the programmed
period (their median spacing within PERIOD_TOLERANCE of it: the line delays each by its queue, which
moves single spacings but not their median), every heartbeat servoing or converged, never a fault;
the final pose error at the goal: both loops stop by the same rule (|s - s*| under the threshold
for 10 steps), where the error left is the image noise's floor, which differs from seed to seed
(the in-process SIL's over NOISE_SEEDS); a first-order loop e' = (1 - lambda T) e + lambda T n
leaves a variance lambda T / (2 - lambda T) of the noise's, so the free loop's longer period
raises the floor by the square root of that ratio. The check: within the SIL's worst over the
seeds times that ratio. (The SIL itself cannot run at the longer period: the simulated arm's
command watchdog, 0.25 s, would stop it between commands, and vs-sim refuses such a scenario.)

Usage: target_loop_test.py [--scalar float|fixed] [--free PERIOD_MS TELEMETRY_MS] HOST_BIN_DIR
       SOURCE_DIR OUT_DIR TIMEOUT_S QEMU-COMMAND... (the image last; --scalar: the image's, float by
       default)
"""
import json
import math
import os
import re
import shutil
import signal
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import capture_check  # noqa: E402

SCENARIO = "paper_2_2_1_complex_object.yaml"
TEST_KEY = os.path.join(HERE, "..", "data", "keys", "test.key")
CAMERA_VELOCITY = "CameraVelocity"
VELOCITY_SIGNALS = ("Vx", "Vy", "Vz", "Wx", "Wy", "Wz")
WIRE_STEP = 1e-4
FLOAT_EPSILON = 2.0 ** -23
CONDITION_BOUND = 30.0
ITERATION_SLACK = 5
TRACKING_STATUS_ID = 0x120
CAMERA_VELOCITY_ID = 0x180
PERIOD_MS = 20  # the catalogue's control period, the image's as built (VSERVO_IMAGE_PERIOD_MS)
HEARTBEAT = "ControllerHeartbeat"
FAULT_STATE = 3
PERIOD_TOLERANCE = 0.02
NOISE_SEEDS = (1, 2, 3, 4)  # run.seed: the scenario's image noise, and three more
PERIOD_OFFSET = 16  # the control period's place in the installation page (mps2.ld)
failures = []


def check(condition, what):
    print(("ok   " if condition else "FAIL ") + what, flush=True)
    if not condition:
        failures.append(what)


def velocities(decoded):
    """The complete CameraVelocity samples' counters and six values, in order."""
    return [(s["counter"], [s["values"][n] for n in VELOCITY_SIGNALS])
            for s in decoded.samples.get(CAMERA_VELOCITY, []) if all(n in s["values"] for n in VELOCITY_SIGNALS)]


def start_image(qemu_command, socket_path, log):
    """The image in QEMU, its UART0 a listening Unix socket (wait=off: it runs at once, and
    nothing leaves the line before slcand opens the channel)."""
    return subprocess.Popen(qemu_command + ["-serial", f"unix:{socket_path},server=on,wait=off"],
                            stdout=log, stderr=subprocess.STDOUT)


def with_period(image, period_ms, out):
    """A copy of the image whose installation page holds this control period (the page's key
    kept), and the period the image was built with."""
    objcopy = shutil.which("arm-none-eabi-objcopy")
    if objcopy is None:
        raise SystemExit("target_loop_test: no arm-none-eabi-objcopy (scripts/setup.sh installs it)")
    page_path = os.path.join(out, "installation.bin")
    subprocess.run([objcopy, "-O", "binary", "--only-section=.installation", image, page_path], check=True)
    page = bytearray(open(page_path, "rb").read())
    if len(page) != PERIOD_OFFSET + 4:
        raise SystemExit(f"target_loop_test: {image}: an installation page of {len(page)} bytes, expected "
                         f"{PERIOD_OFFSET + 4} (the key, the period)")
    built_us = int.from_bytes(page[PERIOD_OFFSET:], "little")
    page[PERIOD_OFFSET:] = (1000 * period_ms).to_bytes(4, "little")
    open(page_path, "wb").write(page)
    patched = os.path.join(out, "controller_image.elf")
    subprocess.run([objcopy, f"--update-section=.installation={page_path}", image, patched], check=True)
    return patched, built_us


def scenario_number(text, field):
    m = re.search(rf"(?m)^\s+{field}:\s*([0-9.eE+-]+)", text)
    if m is None:
        raise SystemExit(f"target_loop_test: the scenario has no {field}")
    return float(m.group(1))


def noise_floor_ratio(gain, sil_period_s, free_period_s):
    """How much larger the free loop's steady error is than the SIL's under the same image noise:
    e' = (1 - a) e + a n, a = lambda T, keeps a variance a / (2 - a) of the noise's."""
    def share(a):
        return a / (2.0 - a)
    return math.sqrt(share(gain * free_period_s) / share(gain * sil_period_s))


def run_sil(bin_dir, scenario, out, sil_scalar):
    """The in-process SIL run of a scenario file: its summary."""
    subprocess.run([f"{bin_dir}/vs-sim", scenario, "--out", out, "--no-plots", "--quiet"] + sil_scalar, check=False)
    with open(f"{out}/summary.json") as f:
        return json.load(f)


def sil_worst_over_seeds(bin_dir, scenario, out, sil_scalar, own):
    """The in-process SIL's largest final (translation mm, rotation deg) over NOISE_SEEDS; `own`
    is the run at the scenario's own seed, not run again."""
    text = open(scenario).read()
    own_seed = int(scenario_number(text, "seed"))
    worst = (0.0, 0.0)
    for seed in NOISE_SEEDS:
        sil = own
        if seed != own_seed:
            seeded, count = re.subn(r"(?m)^(\s+seed:)\s*\d+", rf"\g<1> {seed}", text)
            if count != 1:
                raise SystemExit(f"target_loop_test: {scenario}: no run.seed to change")
            path = os.path.join(out, f"scenario_seed_{seed}.yaml")
            with open(path, "w") as f:
                f.write(seeded)
            sil = run_sil(bin_dir, path, os.path.join(out, f"sil_seed_{seed}"), sil_scalar)
        worst = (max(worst[0], sil["final_translation_error_mm"]), max(worst[1], sil["final_rotation_error_deg"]))
    return worst


def main():
    args = sys.argv[1:]
    scalar, free = "float", None
    while args[:1] in (["--scalar"], ["--free"]):
        if args[0] == "--scalar" and len(args) > 1:
            scalar, args = args[1], args[2:]
        elif args[0] == "--free" and len(args) > 2:
            free, args = (int(args[1]), int(args[2])), args[3:]
        else:
            raise SystemExit(__doc__)
    if len(args) < 6 or scalar not in ("float", "fixed"):
        raise SystemExit(__doc__)
    fixed = scalar == "fixed"
    bin_dir, src, out, timeout_s = args[:4]
    qemu_command, image = args[4:-1], args[-1]
    scenario = os.path.join(src, "scenarios", SCENARIO)
    dbc = os.path.join(src, "docs", "vservo.dbc")
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    for tool in ("vs-sim", "vs-arm", "lockstep_replay"):
        if not os.access(os.path.join(bin_dir, tool), os.X_OK):
            raise SystemExit(f"target_loop_test: no {tool} in {bin_dir}: build the release preset first")
    if not os.path.exists(image):
        raise SystemExit(f"target_loop_test: no image {image}")
    case_options = []
    if free is not None:
        image, built_us = with_period(image, free[0], out)
        check(built_us == 1000 * PERIOD_MS, f"the image's installation page holds its built period "
              f"({built_us} us), programmed to {1000 * free[0]} us for this run")
        case_options = ["--free", str(free[0]), str(free[1])]

    sil_out = os.path.join(out, "sil")
    sil_scalar = ["--scalar", "fixed"] if fixed else []
    sil_name = "fixed" if fixed else "double"

    run, image_alive = run_loop(qemu_command + [image], bin_dir, scenario, out, timeout_s, case_options)
    check(image_alive, "the image ran throughout (no fault handler, no semihosting exit)")
    check(run.returncode == 0, f"the tracker converged in the VM (exit status {run.returncode})")
    if run.returncode != 0 or not os.path.exists(f"{out}/tracker/summary.json"):
        return 1

    sil = run_sil(bin_dir, scenario, sil_out, sil_scalar)
    with open(f"{out}/tracker/summary.json") as f:
        hil = json.load(f)
    errors = (f"final error {hil['final_translation_error_mm']:.4f} mm {hil['final_rotation_error_deg']:.4f} deg, "
              f"SIL {sil['final_translation_error_mm']:.4f} mm {sil['final_rotation_error_deg']:.4f} deg")
    if free is None:
        check(hil["converged"] and abs(hil["iterations"] - sil["iterations"]) <= ITERATION_SLACK,
              f"converged after {hil['iterations']} images, SIL ({sil_name}) {sil['iterations']} (within {ITERATION_SLACK}); "
              + errors)
    else:
        text = open(scenario).read()
        ratio = noise_floor_ratio(scenario_number(text, "gain"), scenario_number(text, "period_ms") / 1000,
                                  free[0] / 1000)
        worst_mm, worst_deg = sil_worst_over_seeds(bin_dir, scenario, out, sil_scalar, sil)
        check(hil["converged"] and hil["final_translation_error_mm"] <= ratio * worst_mm and
              hil["final_rotation_error_deg"] <= ratio * worst_deg,
              f"converged after {hil['iterations']} images (SIL, {sil_name}, at the scenario's period: "
              f"{sil['iterations']}); " + errors + f"; within the SIL's worst over seeds {NOISE_SEEDS} "
              f"({worst_mm:.3f} mm, {worst_deg:.4f} deg) times the noise floor's ratio {ratio:.2f}")

    capture = os.path.join(out, "capture.log")
    frames, decoded = capture_check.decode(capture, dbc)
    problems = decoded.problems()
    check(not any(problems.values()), f"capture: {len(frames)} frames all decode, CRC and counters right: {problems}")
    moments = len(decoded.samples.get("MomentSample", []))
    check(moments == hil["iterations"], f"one MomentSample per image on the bus ({moments})")
    if free is None:
        if not check_replay(bin_dir, out, scalar, capture, dbc, decoded, hil):
            return 1
    else:
        check_free_running(decoded, free[0])
    print_figures(frames)
    if failures:
        print(f"{len(failures)} check(s) failed")
        return 1
    return 0


def run_loop(qemu_command, bin_dir, scenario, out, timeout_s, case_options):
    """The image in QEMU and the VM's nodes against it; (the VM job's result, whether the image ran
    throughout)."""
    # A short socket path: sun_path holds 108 bytes, a build directory's path may not fit.
    sock_dir = tempfile.mkdtemp(prefix="vservo-uart-")
    socket_path = os.path.join(sock_dir, "uart0")
    image_log = open(os.path.join(out, "image.log"), "w")
    qemu = start_image(qemu_command, socket_path, image_log)
    started = time.monotonic()
    try:
        deadline = time.monotonic() + 30
        while not os.path.exists(socket_path):
            if qemu.poll() is not None or time.monotonic() > deadline:
                raise SystemExit("target_loop_test: qemu-system-arm did not open the UART socket")
            time.sleep(0.05)
        run = subprocess.run([os.path.join(HERE, "with_vcan.sh"), "--vm", "--timeout", timeout_s,
                              "--serial-socket", socket_path, "--out", out, "--",
                              sys.executable, os.path.join(HERE, "target_loop_case.py"), bin_dir, scenario, out]
                             + case_options)
        image_alive = qemu.poll() is None
    finally:
        if qemu.poll() is None:
            qemu.send_signal(signal.SIGTERM)
        qemu.wait(30)
        image_log.close()
        shutil.rmtree(sock_dir, ignore_errors=True)
    print(f"closed loop: {time.monotonic() - started:.0f} s with the VM's boot")
    return run, image_alive


def check_free_running(decoded, period_ms):
    """The image steps at the programmed period on its own clock, and never faults."""
    starts = [s["t"] for s in decoded.samples.get(CAMERA_VELOCITY, []) if len(s["frames"]) == 3]
    spacing = statistics.median([b - a for a, b in zip(starts, starts[1:])]) if len(starts) > 2 else 0.0
    check(abs(spacing - period_ms / 1000) <= PERIOD_TOLERANCE * period_ms / 1000,
          f"CameraVelocity every {spacing * 1e3:.1f} ms (median of {len(starts) - 1}), the programmed {period_ms} ms "
          f"within {PERIOD_TOLERANCE:.0%}")
    states = [int(s["values"]["SupervisorState"]) for s in decoded.samples.get(HEARTBEAT, [])
              if "SupervisorState" in s["values"]]
    check(states and FAULT_STATE not in states,
          f"{len(states)} heartbeats, none in fault (states seen: {sorted(set(states))})")


def check_replay(bin_dir, out, scalar, capture, dbc, decoded, hil):
    """Lockstep: the image's velocities are the host controller's on the same inputs."""
    fixed = scalar == "fixed"
    replay_log = os.path.join(out, f"{scalar}_replay.log")
    replay = subprocess.run([f"{bin_dir}/lockstep_replay", "--scalar", scalar, capture, TEST_KEY, replay_log])
    host_name = "fixed-point" if fixed else "float"
    check(replay.returncode == 0, f"the host's {host_name} controller replayed the capture")
    if replay.returncode != 0:
        return False
    _, replayed = capture_check.decode(replay_log, dbc)
    image_v, host_v = velocities(decoded), velocities(replayed)
    check(len(image_v) == len(host_v) and len(image_v) > hil["iterations"],
          f"as many CameraVelocity samples from the image as from the host's {host_name} controller "
          f"({len(image_v)}, {len(host_v)})")
    # In wire steps: both sides are integers of 1e-4, so the comparison is of integers (a difference
    # of one step at a zero velocity is exactly the bound, which a float comparison would get wrong).
    worst_steps, worst_float_share, identical, one_step, beyond = 0, 0.0, 0, 0, []
    for (ci, a), (ch, b) in zip(image_v, host_v):
        steps = max(round(abs(x - y) / WIRE_STEP) for x, y in zip(a, b))
        float_bound_steps = 1e3 * FLOAT_EPSILON * CONDITION_BOUND * max(abs(y) for y in b) / WIRE_STEP
        worst_steps = max(worst_steps, steps)
        if steps > 1 and not fixed:
            worst_float_share = max(worst_float_share, (steps - 1) / float_bound_steps)
        if steps > (0 if fixed else 1 + float_bound_steps):
            beyond.append(f"counter {ci}: image {a}, host {host_name} {b}, {steps} steps apart")
        identical += steps == 0 and ci == ch
        one_step += steps == 1
    bound = "none apart (fixed point)" if fixed else \
        f"beyond the first step, {worst_float_share:.2f} of the float bound 1e3 eps kappa |v|"
    check(len(image_v) > 0 and not beyond,
          f"the image's velocities are the host {host_name} controller's: {identical} of {len(image_v)} samples "
          f"identical, {one_step} one wire step apart, the worst {worst_steps} steps "
          f"({bound}){': ' + '; '.join(beyond[:3]) if beyond else ''}")
    return True


def print_figures(frames):
    """Figures: the pace of the images and the round trip through slcand (the tracker's
    TrackingStatus authenticator leaving slcan0, to the image's first CameraVelocity frame
    arriving on it: the rest of the image's frames down the line, the step — free-running, the wait
    for it — and three frames up)."""
    ends = [t for t, i, d in frames if i == TRACKING_STATUS_ID and d[1] >> 4 == 1]
    round_trips = []
    for t in ends:
        answer = next((u for u, i, _ in frames if i == CAMERA_VELOCITY_ID and u >= t), None)
        if answer is not None:
            round_trips.append(answer - t)
    span = frames[-1][0] - frames[0][0]
    if len(ends) > 1 and round_trips:
        pace = statistics.median([b - a for a, b in zip(ends, ends[1:])])
        round_trips.sort()
        print(f"figures: {len(frames)} frames in {span:.1f} s on slcan0 ({len(frames) / span:.0f} frames/s both ways); "
              f"an image every {pace * 1e3:.0f} ms (median); TrackingStatus to CameraVelocity through slcand and the "
              f"image's step: median {statistics.median(round_trips) * 1e3:.1f} ms, "
              f"95 % {round_trips[int(0.95 * (len(round_trips) - 1))] * 1e3:.1f} ms")


if __name__ == "__main__":
    sys.exit(main())
