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

Usage: target_loop_test.py [--scalar float|fixed] HOST_BIN_DIR SOURCE_DIR OUT_DIR TIMEOUT_S
       QEMU-COMMAND... (the image last; --scalar: the image's, float by default)
"""
import json
import os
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


def main():
    args = sys.argv[1:]
    scalar = "float"
    if args[:1] == ["--scalar"] and len(args) > 1:
        scalar, args = args[1], args[2:]
    if len(args) < 6 or scalar not in ("float", "fixed"):
        raise SystemExit(__doc__)
    fixed = scalar == "fixed"
    bin_dir, src, out, timeout_s = args[:4]
    qemu_command, image = args[4:], args[-1]
    scenario = os.path.join(src, "scenarios", SCENARIO)
    dbc = os.path.join(src, "docs", "vservo.dbc")
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    for tool in ("vs-sim", "vs-arm", "lockstep_replay"):
        if not os.access(os.path.join(bin_dir, tool), os.X_OK):
            raise SystemExit(f"target_loop_test: no {tool} in {bin_dir}: build the release preset first")
    if not os.path.exists(image):
        raise SystemExit(f"target_loop_test: no image {image}")

    sil_out = os.path.join(out, "sil")
    sil_scalar = ["--scalar", "fixed"] if fixed else []
    sil_name = "fixed" if fixed else "double"
    subprocess.run([f"{bin_dir}/vs-sim", scenario, "--out", sil_out, "--no-plots", "--quiet"] + sil_scalar, check=False)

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
                              sys.executable, os.path.join(HERE, "target_loop_case.py"), bin_dir, scenario, out])
        image_alive = qemu.poll() is None
    finally:
        if qemu.poll() is None:
            qemu.send_signal(signal.SIGTERM)
        qemu.wait(30)
        image_log.close()
        shutil.rmtree(sock_dir, ignore_errors=True)
    print(f"closed loop: {time.monotonic() - started:.0f} s with the VM's boot")
    check(image_alive, "the image ran throughout (no fault handler, no semihosting exit)")
    check(run.returncode == 0, f"the tracker converged in the VM (exit status {run.returncode})")
    if run.returncode != 0 or not os.path.exists(f"{out}/tracker/summary.json"):
        return 1

    with open(f"{sil_out}/summary.json") as f:
        sil = json.load(f)
    with open(f"{out}/tracker/summary.json") as f:
        hil = json.load(f)
    check(hil["converged"] and abs(hil["iterations"] - sil["iterations"]) <= ITERATION_SLACK,
          f"converged after {hil['iterations']} images, SIL ({sil_name}) {sil['iterations']} (within {ITERATION_SLACK}); "
          f"final error {hil['final_translation_error_mm']:.4f} mm {hil['final_rotation_error_deg']:.4f} deg, "
          f"SIL {sil['final_translation_error_mm']:.4f} mm {sil['final_rotation_error_deg']:.4f} deg")

    capture = os.path.join(out, "capture.log")
    frames, decoded = capture_check.decode(capture, dbc)
    problems = decoded.problems()
    check(not any(problems.values()), f"capture: {len(frames)} frames all decode, CRC and counters right: {problems}")
    moments = len(decoded.samples.get("MomentSample", []))
    check(moments == hil["iterations"], f"one MomentSample per image on the bus ({moments})")

    replay_log = os.path.join(out, f"{scalar}_replay.log")
    replay = subprocess.run([f"{bin_dir}/lockstep_replay", "--scalar", scalar, capture, TEST_KEY, replay_log])
    host_name = "fixed-point" if fixed else "float"
    check(replay.returncode == 0, f"the host's {host_name} controller replayed the capture")
    if replay.returncode != 0:
        return 1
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

    # Figures: the pace of the images and the round trip through slcand (the tracker's
    # TrackingStatus authenticator leaving slcan0, to the image's first CameraVelocity frame
    # arriving on it: the rest of the image's frames down the line, the step, three frames up).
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
    if failures:
        print(f"{len(failures)} check(s) failed")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
