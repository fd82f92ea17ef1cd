#!/usr/bin/env python3
"""The Cortex-M image's closed loop, the part inside the HIL VM (tests/hil/with_vcan.sh --vm
--serial-socket): the image's UART is the guest's /dev/ttyS3; the kernel's slcan driver and
can-utils' slcand make it the CAN interface slcan0, as a USB-CAN adapter would be; vs-arm (the
simulated arm as a bus node) and vs-sim --can slcan0 (the simulated camera, rendered at vs-arm's
joints) run against the image as the controller, with a candump -L capture of slcan0.
Writes everything into OUT; target_loop_test.py checks it on the host.

Lockstep (the lockstep image, one step per tracker image): vs-arm and vs-sim in lockstep at the
catalogue's 20 ms. Free-running (--free PERIOD_MS, the free-running image at that period on its
SysTick): vs-sim images at the same rate on the real clock, vs-arm integrates on it and publishes
its joints every TELEMETRY_MS; its command watchdog (ARM_COMMAND_PERIODS periods) and rejoin delay
scaled to the period, as an installation on that line would set them.

Usage: target_loop_case.py BIN_DIR SCENARIO OUT [--free PERIOD_MS TELEMETRY_MS]
"""
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
TEST_KEY = os.path.join(HERE, "..", "data", "keys", "test.key")
TTY = "/dev/ttyS3"  # with_vcan.sh's --serial-socket port
IFACE = "slcan0"
PERIOD_MS = 20  # the image's control period (protocol::kControlPeriodMs): vs-arm's lockstep step
# The line's speed for slcand: the 16550's highest (its 1.8432 MHz clock / 16). QEMU carries the
# bytes at its own pace whatever is set (docs/hil.md measures it); the setting only has to be one
# the UART accepts.
BAUD = "115200"
# Free-running: the arm stops by its own watchdog after this many of the controller's periods
# without a command, and asks to join again after twice that (the Viper 850's 0.25 s is 12½ of the
# catalogue's 20 ms periods; on a line whose frames come up to a period late, 4 still tolerate a
# lost CameraVelocity and its successor's lateness).
ARM_COMMAND_PERIODS = 4


def wait_for(predicate, timeout_s):
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if predicate():
            return True
        time.sleep(0.05)
    return False


def text_in(path, text):
    return lambda: os.path.exists(path) and text in open(path).read()


def stop(process, sig=signal.SIGTERM, timeout_s=30):
    if process.poll() is None:
        process.send_signal(sig)
    try:
        return process.wait(timeout_s)
    except subprocess.TimeoutExpired:
        process.kill()
        return process.wait()


def start(args, out, name):
    err = open(os.path.join(out, name + ".err"), "w")
    return subprocess.Popen(args, stdout=err, stderr=subprocess.STDOUT, text=True), err


def candump_listening(pid):
    """Whether the process `pid` (candump) holds a socket: it binds it right after opening it; a
    moment's grace covers the bind."""
    fd_dir = f"/proc/{pid}/fd"
    try:
        has_socket = any(os.readlink(os.path.join(fd_dir, fd)).startswith("socket:") for fd in os.listdir(fd_dir))
    except OSError:
        return False
    if has_socket:
        time.sleep(0.5)
    return has_socket


def arm_parameters_with_timeout(out, timeout_s):
    """The built-in arm's parameters (the source tree's hal/simulated_arm/viper850.yaml) with
    another command timeout."""
    source = os.path.join(HERE, "..", "..", "hal", "simulated_arm", "viper850.yaml")
    path = os.path.join(out, "arm_parameters.yaml")
    with open(path, "w") as f:
        f.write(open(source).read().rstrip("\n") + f"\ncommand_timeout: {timeout_s}\n")
    return path


def node_commands(bin_dir, scenario, out, free):
    """vs-arm's and vs-sim's command lines, lockstep or free-running (free: (period, telemetry) ms)."""
    arm = [f"{bin_dir}/vs-arm", "--can", IFACE, "--key", TEST_KEY]
    tracker = [f"{bin_dir}/vs-sim", scenario, "--can", IFACE, "--no-plots", "--out", f"{out}/tracker",
               "--timeout", "60", "--key", TEST_KEY]
    if free is None:
        return arm + ["--mode", "lockstep", "--period-ms", str(PERIOD_MS)], tracker + ["--mode", "lockstep"]
    period_ms, telemetry_ms = free
    timeout_s = ARM_COMMAND_PERIODS * period_ms / 1000
    arm += ["--mode", "free", "--telemetry-ms", str(telemetry_ms), "--rejoin-ms", str(2 * ARM_COMMAND_PERIODS * period_ms),
            "--arm-parameters", arm_parameters_with_timeout(out, timeout_s)]
    return arm, tracker + ["--mode", "free", "--rate", f"{1000 / period_ms:g}"]


def main():
    bin_dir, scenario, out = sys.argv[1:4]
    free = None
    if sys.argv[4:5] == ["--free"]:
        free = int(sys.argv[5]), int(sys.argv[6])
    os.makedirs(out, exist_ok=True)
    # slcand sends C, S6 and O down the line and attaches the slcan line discipline; the image
    # answers them as an adapter does. Its streams go to /dev/null: left running on the job's
    # streams, it once kept the VM from powering off until the runner's timeout.
    subprocess.run(["slcand", "-o", "-s6", "-S", BAUD, TTY, IFACE], check=True, stdin=subprocess.DEVNULL,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    if not wait_for(lambda: os.path.exists(f"/sys/class/net/{IFACE}"), 30):
        print(f"target_loop_case: slcand made no {IFACE}", file=sys.stderr)
        return 1
    # The default queue of 10 frames is less than one image's burst: the senders would see ENOBUFS.
    subprocess.run(["ip", "link", "set", IFACE, "txqueuelen", "1000"], check=True)
    subprocess.run(["ip", "link", "set", "up", IFACE], check=True)
    # The capture goes to /dev/shm first (OUT is a 9p share: each flush a round trip), from a
    # candump with an 8 MiB socket buffer at a higher priority, as hil_case.py's.
    local_capture = os.path.join(tempfile.mkdtemp(dir="/dev/shm"), "capture.log")
    capture = open(local_capture, "w")
    candump = subprocess.Popen(["nice", "-n", "-10", "candump", "-L", "-r", str(8 << 20), IFACE], stdout=capture)
    # The capture must hold every frame from the first: the float controller on the host replays
    # it (target_loop_test.py), and the arm's first join request already makes the image step.
    # Starting candump takes a moment in the VM, so the others wait until it holds its socket.
    if not wait_for(lambda: candump_listening(candump.pid), 60):
        print("target_loop_case: candump did not open its socket", file=sys.stderr)
        return 1
    status = 1
    arm = tracker = None
    try:
        arm_command, tracker_command = node_commands(bin_dir, scenario, out, free)
        arm, arm_err = start(arm_command, out, "arm")
        if not wait_for(text_in(arm_err.name, f"on {IFACE}"), 60):
            print("target_loop_case: the arm node did not start", file=sys.stderr)
            return 1
        tracker, terr = start(tracker_command, out, "tracker")
        try:
            status = tracker.wait(1800)
        except subprocess.TimeoutExpired:
            tracker.kill()
            status = 124
        time.sleep(0.2)
    finally:
        arm_status = stop(arm) if arm else None
        stop(candump, signal.SIGINT)
        capture.close()
        shutil.copyfile(local_capture, os.path.join(out, "capture.log"))
        # slcand closes the channel (C) and detaches the line discipline on SIGTERM.
        subprocess.run(["ip", "link", "set", "down", IFACE], check=False)
        subprocess.run(["pkill", "-TERM", "-x", "slcand"], check=False)
        wait_for(lambda: subprocess.run(["pgrep", "-x", "slcand"], stdout=subprocess.DEVNULL).returncode != 0, 10)
    with open(os.path.join(out, "status.txt"), "w") as f:
        f.write(f"tracker {status}\narm {arm_status}\n")
    print(open(f"{out}/arm.err").read(), open(f"{out}/tracker.err").read(), sep="\n")
    return 0 if status == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
