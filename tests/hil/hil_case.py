#!/usr/bin/env python3
"""One HIL case, run where vcan0 exists (natively or inside the QEMU VM, by tests/hil/with_vcan.sh):
the controller (vs-controller) and the tracker as two processes on vcan0 — vs-sim --can, the simulated
camera at the pose of the controller's telemetry, or vs-tracker on image files — a `candump -L`
capture of the bus, and whatever the case does to them (kill, inject). Writes everything into OUT; hil_test.py checks it.

Usage: hil_case.py CASE BIN_DIR SCENARIO OUT
  CASE: lockstep | free | kill | inject | images | pose_lockstep | pose_free | pose_images | points_images
"""
import os
import random
import shutil
import signal
import socket
import struct
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
from dbc_check import crc8_sae_j1850  # noqa: E402

PERIOD_MS = 20  # the free-running cases' period: 50 Hz, as the issue asks
# The controller's configuration: the shipped defaults (the simulated Viper 850 at its ready
# configuration, 20 ms), as the SIL loop runs the scenarios.
CONTROLLER_CONFIG = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "firmware", "ports", "linux",
                                 "sitl.yaml")
# The tests' bus key (docs/protocol.md, "Authentication"): both processes need the same one.
TEST_KEY = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "keys", "test.key")
INJECTION_ROUNDS = 30


def start(args, out, name):
    err = open(os.path.join(out, name + ".err"), "w")
    return subprocess.Popen(args, stdout=err, stderr=subprocess.STDOUT, text=True), err


def wait_for_line(path, text, timeout_s):
    """Waits until `text` appears in the file `path` (a process's log)."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if os.path.exists(path) and text in open(path).read():
            return True
        time.sleep(0.05)
    return False


def wait_for_line_file(path, timeout_s):
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline and not os.path.exists(path):
        time.sleep(0.05)
    return os.path.exists(path)


def stop(process, sig=signal.SIGTERM, timeout_s=30):
    if process.poll() is None:
        process.send_signal(sig)
    try:
        return process.wait(timeout_s)
    except subprocess.TimeoutExpired:
        process.kill()
        return process.wait()


def can_socket():
    s = socket.socket(socket.AF_CAN, socket.SOCK_RAW, socket.CAN_RAW)
    s.bind(("vcan0",))
    return s


def send(s, can_id, data):
    s.send(struct.pack("=IB3x8s", can_id, len(data), bytes(data)))


def inject(out):
    """Frames a controller must count and ignore, sent while the run goes on, from a raw CAN
    socket (cansend would fork a process per frame): MomentSample and TrackingStatus frames with a
    CRC that is certainly wrong, MomentSample frames of the wrong length, frames on an identifier
    nobody listens to (the kernel filter drops them), and the tracker's own enable command sent
    again, both its frames (captured at the start: an authentic sample once, stale now — its
    freshness value was used — so its MAC fails and it is counted as an authentication failure). Stops when OUT/stop-injecting
    exists; writes what it sent into OUT/injected.txt."""
    rng = random.Random(5)
    s = can_socket()
    # The filter is set before the bind: a socket bound first receives everything (the controller's
    # heartbeats) until the filter is in place, and one such frame replayed as the "enable" would
    # be counted as a wrong length, not as a repeat. The identifier is checked all the same.
    listen = socket.socket(socket.AF_CAN, socket.SOCK_RAW, socket.CAN_RAW)
    listen.setsockopt(socket.SOL_CAN_RAW, socket.CAN_RAW_FILTER, struct.pack("=II", 0x010, 0x7FF))
    listen.bind(("vcan0",))
    listen.settimeout(120)
    open(os.path.join(out, "injector.ready"), "w").close()
    enable = []  # its data frame (frame index 0), then its authenticator (frame index 1)
    while len(enable) < 2:
        can_id, length, data = struct.unpack("=IB3x8s", listen.recv(16))
        if can_id == 0x010 and length == 8 and data[1] >> 4 == len(enable) and (enable or data[2] == 1):
            enable.append(data[:length])
    sent = {"bad_crc": 0, "wrong_length": 0, "replayed_enable": 0, "unlistened": 0, "cansend": 0}
    # 30 rounds of 0.1 s: well inside the servo phase (~7 s for the point set at 50 Hz), so every
    # replayed enable is a repeat of the last accepted command (the tracker's disable comes later).
    for round_index in range(INJECTION_ROUNDS):
        if os.path.exists(os.path.join(out, "stop-injecting")):
            break
        for frame_id, n in ((0x100, 8), (0x120, 8)):
            frame = [rng.randrange(256) for _ in range(n)]
            frame[1] = rng.randrange(16) | (rng.randrange(15) << 4 if frame_id == 0x100 else 0)
            frame[0] = crc8_sae_j1850([frame_id & 0xFF, frame_id >> 8] + frame[1:]) ^ 0x5A
            send(s, frame_id, frame)
            sent["bad_crc"] += 1
        send(s, 0x100, [rng.randrange(256) for _ in range(5)])
        sent["wrong_length"] += 1
        send(s, 0x7AB, [rng.randrange(256) for _ in range(8)])
        sent["unlistened"] += 1
        for frame in enable:
            send(s, 0x010, frame)
        sent["replayed_enable"] += 1
        if round_index % 6 == 0:
            # Every sixth round one more bad-CRC TrackingStatus, from can-utils' cansend as an operator
            # would type it (one process each: ~50 ms in the VM, so not for the bulk of the frames).
            frame = [0x00, rng.randrange(16), 1, 0, 0, 0, 0, 0]
            frame[0] = crc8_sae_j1850([0x20, 0x01] + frame[1:]) ^ 0xA5
            subprocess.run(["cansend", "vcan0", "120#" + bytes(frame).hex().upper()], check=True)
            sent["bad_crc"] += 1
            sent["cansend"] += 1
        time.sleep(0.1)
    with open(os.path.join(out, "injected.txt"), "w") as f:
        for k, v in sent.items():
            f.write(f"{k} {v}\n")


def main():
    case, bin_dir, scenario, out = sys.argv[1:5]
    os.makedirs(out, exist_ok=True)
    # The capture goes to a local file first, in /dev/shm (in the VM, OUT and /tmp are 9p shares:
    # each flush a round trip)
    # from a candump with an 8 MiB socket buffer at a higher priority, so that it loses no frame
    # when the guest's CPUs are busy; it is copied into OUT at the end.
    local_capture = os.path.join(tempfile.mkdtemp(dir="/dev/shm" if os.path.isdir("/dev/shm") else None), "capture.log")
    capture = open(local_capture, "w")
    candump = subprocess.Popen(["nice", "-n", "-10", "candump", "-L", "-r", str(8 << 20), "vcan0"], stdout=capture)
    lockstep = case in ("lockstep", "images", "pose_lockstep", "pose_images", "points_images")
    mode = ["--mode", "lockstep"] if lockstep else ["--mode", "free", "--period-ms", str(PERIOD_MS)]
    controller, cerr = start([f"{bin_dir}/vs-controller", "--config", CONTROLLER_CONFIG, "--key", TEST_KEY, "--log", f"{out}/controller.csv"] +
                             mode, out, "controller")
    if not wait_for_line(f"{out}/controller.err", "listening on", 60):
        print("hil_case: the controller did not start", file=sys.stderr)
        return 1
    timing = ["--mode", "lockstep"] if lockstep else ["--mode", "free", "--rate", str(1000 // PERIOD_MS)]
    if case in ("images", "pose_images", "points_images"):
        # A real image source: the sequence hil_test.py wrote into OUT, with the tracker settings
        # vs-sim wrote for the scenario (a pose scenario's name its model and poses), recorded.
        tracker_args = [f"{bin_dir}/vs-tracker", "--settings", f"{out}/sil/tracker.yaml", "--images",
                        f"{out}/seq/image%04d.png", "--record", f"{out}/tracker.mp4"]
        if case in ("images", "points_images"):
            tracker_args += ["--desired-image", f"{out}/desired.png"]
    else:
        # The simulated camera, rendered at the pose of the controller's joint telemetry.
        tracker_args = [f"{bin_dir}/vs-sim", scenario, "--can", "vcan0", "--no-plots"]
    tracker_args += ["--out", f"{out}/tracker", "--timeout", "60", "--key", TEST_KEY] + timing
    if case == "kill":
        tracker_args += ["--watchdog-periods", "1"]
    if case == "pose_free":
        # Rendering the 3D scene takes ~0.25 s an image under TCG: as fast as that, a second of grace.
        tracker_args += ["--watchdog-periods", "50"]
    injector = None
    if case == "inject":
        injector = subprocess.Popen([sys.executable, __file__, "--inject", out])
        if not wait_for_line_file(f"{out}/injector.ready", 60):
            print("hil_case: the injector did not start", file=sys.stderr)
            return 1
    tracker, terr = start(tracker_args, out, "tracker")
    status = 0
    if case == "kill":
        # Kill the tracker mid-run, once the controller has been servoing for a second.
        if not wait_for_line(f"{out}/tracker.err", "servoing", 60):
            print("hil_case: the tracker never saw the controller servoing", file=sys.stderr)
            status = 1
        time.sleep(1.0)
        tracker.send_signal(signal.SIGKILL)
        tracker.wait()
        time.sleep(1.0)
    else:
        try:
            status = tracker.wait(1800)
        except subprocess.TimeoutExpired:
            tracker.kill()
            status = 124
    if injector:
        open(os.path.join(out, "stop-injecting"), "w").close()
        injector.wait(60)
    time.sleep(0.2)
    controller_status = stop(controller)
    stop(candump, signal.SIGINT)
    capture.close()
    shutil.copyfile(local_capture, os.path.join(out, "capture.log"))
    cerr.close()
    terr.close()
    with open(os.path.join(out, "status.txt"), "w") as f:
        f.write(f"tracker {status}\ncontroller {controller_status}\n")
    print(open(f"{out}/controller.err").read(), open(f"{out}/tracker.err").read(), sep="\n")
    # images: ends with its files, unconverged.
    expected = {"kill": (0, -9), "images": (3,), "pose_images": (3,), "points_images": (3,)}.get(case, (0,))
    return 0 if controller_status == 0 and status in expected else 1


if __name__ == "__main__":
    if len(sys.argv) == 3 and sys.argv[1] == "--inject":
        inject(sys.argv[2])
        sys.exit(0)
    sys.exit(main())
