#!/usr/bin/env python3
"""The HIL fault campaign (docs/safety.md, "Fault campaign"): the point set servoed free-running at
50 Hz by vs-controller and vs-sim --can, two processes over the kernel's CAN stack, once per fault:
frame loss, delay and jitter, duplicated and reordered frames (through fault_relay.py, between
vcan0, the controller's, and vcan1, the tracker's), the controller's interface down (what a
bus-off and its restart look like to a socket), floods, forged frames, stops from a second sender,
the tracker frozen or killed, the controller killed and restarted. Each fault starts once the
controller is servoing. Run where vcan0 exists (tests/hil/with_vcan.sh: natively or in the VM);
writes OUT/<case>/ (capture, logs) and OUT/campaign.json, one record per case, which
fault_campaign_test.py checks and tabulates.

usage: fault_campaign.py BIN_DIR SOURCE_DIR OUT [CASE...]"""
import collections
import json
import os
import random
import re
import shutil
import signal
import socket
import struct
import subprocess
import sys
import tempfile
import threading
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "tools"))
import capture_check  # noqa: E402
from fault_relay import FRAME, MOMENT_FRAMES, forged_copy  # noqa: E402
from hil_case import stop as stop_process, wait_for_line as wait_for_text  # noqa: E402
from dbc_check import crc8_sae_j1850  # noqa: E402
import sample_authentication  # noqa: E402

PERIOD_MS = 20
# The measurement watchdog as users run it (vs-sim's default, W = 3): a measurement is stale W + ½
# periods after its arrival and the fault is raised at the next step, so a watchdog stop is due
# within W + 1½ periods of the last measurement; a stop or a bus fault within 3 periods of its cause.
# (W = 1, whose watchdog stop is due within 3 periods too, faulted on timing alone under TCG with
# another job on the machine: hil_tracker_killed uses it on purpose.)
WATCHDOG_PERIODS = 3
STOP_CODE, COMMAND_ID, MOMENT_ID = 3, 0x010, 0x100
ANNOUNCE_FRAMES = 3  # SessionAnnounce's

# name: (relay fault or None, action after the servo started, what it shows)
CASES = {
    "baseline": ("none", None, "no fault, through the relay: the reference"),
    "loss_1": ("loss:0.01", None, "1 % of the frames lost, both ways"),
    "loss_5": ("loss:0.05", None, "5 % lost"),
    "loss_20": ("loss:0.2", None, "20 % lost"),
    "loss_50": ("loss:0.5", None, "50 % lost"),
    "delay_1": ("delay:0.02", None, "every frame 1 period late"),
    "jitter_3": ("jitter:0.06", None, "each frame 0-3 periods late, order kept"),
    "duplicates": ("duplicate:0.02", None, "2 % of the tracker's frames twice"),
    "reorder": ("reorder", None, "every sample's frames in random order"),
    "bus_off": ("none", "interface_down", "the controller's interface down for 0.2 s"),
    "flood_high_priority": (None, "flood_unlistened", "identifier 0x001 flooded for 2 s"),
    "flood_listened": (None, "flood_listened", "MomentSample's identifier flooded with bad-CRC frames for 2 s"),
    "forged": ("forge", None, "a forged MomentSample (valid CRC and next counter, wrong MAC) after each real one"),
    "forged_interleaved": (None, "forged_interleaved",
                           "half a forged MomentSample (the next counter) after each real one: the next real "
                           "sample repeats its frame indices (a sender that jams)"),
    "stop_second_sender": (None, "stop", "a one-frame stop from another node"),
    "stop_under_load": (None, "stop_under_flood",
                        "the same stop during a flood of bad-CRC frames on MomentSample's identifier at 1000/s"),
    "tracker_sigstop": (None, "sigstop", "the tracker frozen (SIGSTOP) for 1 s, then continued"),
    "tracker_sigkill": (None, "sigkill", "the tracker killed (SIGKILL)"),
    "controller_restart": (None, "controller_restart", "the controller killed (SIGKILL) and started again"),
    "arm_node": (None, None, "no fault, the arm a node of its own on the bus (vs-arm; the controller's arm bus-only)"),
    "arm_node_controller_killed": (None, "controller_restart",
                                   "the arm on the bus, the controller killed (SIGKILL) and started again"),
}
# The cases whose arm is vs-arm, a process of its own that moves by the controller's authenticated
# CameraVelocity; vs-controller runs sitl.yaml with "arm: bus_only".
ARM_NODE_CASES = ("arm_node", "arm_node_controller_killed")


def raw_socket(iface="vcan0", filters=None):
    s = socket.socket(socket.AF_CAN, socket.SOCK_RAW, socket.CAN_RAW)
    if filters is not None:
        s.setsockopt(socket.SOL_CAN_RAW, socket.CAN_RAW_FILTER, b"".join(struct.pack("=II", i, 0x7FF) for i in filters))
    s.bind((iface,))
    return s


def stamped(can_id, data):
    data = bytearray(data)
    data[0] = crc8_sae_j1850([can_id & 0xFF, can_id >> 8] + list(data[1:]))
    return FRAME.pack(can_id, len(data), bytes(data))


def send_quietly(s, frame):
    try:
        s.send(frame)
        return True
    except OSError:  # the queue full under a flood: the frame is not on the bus
        return False


class Run:
    """One case: the processes, the capture and what the action did (`events`, times on
    CLOCK_REALTIME as the capture's)."""

    def __init__(self, bin_dir, src, out, name):
        self.bin_dir, self.src, self.out, self.name = bin_dir, src, out, name
        self.key = os.path.join(src, "tests", "data", "keys", "test.key")
        self.config = os.path.join(src, "firmware", "ports", "linux", "sitl.yaml")
        self.events = {}
        self.injected = {}

    def bus_only_config(self):
        """sitl.yaml with the arm reached over the bus only."""
        path = os.path.join(self.out, "bus_only.yaml")
        text = open(self.config).read()
        with open(path, "w") as f:
            f.write(re.sub(r"(?m)^arm: simulated$", "arm: bus_only", text))
        return path

    def start_arm_node(self):
        err = open(os.path.join(self.out, "arm.err"), "w")
        process = subprocess.Popen([f"{self.bin_dir}/vs-arm", "--can", "vcan0", "--key", self.key, "--mode", "free"],
                                   stdout=err, stderr=subprocess.STDOUT)
        if not wait_for_text(err.name, "on vcan0", 30):
            raise RuntimeError("the arm node did not start")
        return process, err

    def start_controller(self, log_name="controller"):
        err = open(os.path.join(self.out, log_name + ".err"), "w")
        process = subprocess.Popen([f"{self.bin_dir}/vs-controller", "--config", self.config, "--key", self.key,
                                    "--can", "vcan0", "--mode", "free", "--period-ms", str(PERIOD_MS)],
                                   stdout=err, stderr=subprocess.STDOUT)
        if not wait_for_text(err.name, "listening on", 60):
            raise RuntimeError("the controller did not start")
        return process, err

    # --- actions, each run in a thread once the controller is servoing ---
    def interface_down(self, stop):
        time.sleep(0.5)
        self.events["cause"] = time.time()
        subprocess.run(["ip", "link", "set", "vcan0", "down"], check=True)
        time.sleep(0.2)
        subprocess.run(["ip", "link", "set", "vcan0", "up"], check=True)
        self.events["up"] = time.time()

    def flood(self, stop, can_id, seconds=2.0, bad_crc=False, then=None, rate_hz=None):
        """Frames on `can_id` as fast as the socket takes them, or at `rate_hz`; `then` is called
        half a second into the flood."""
        s = raw_socket(filters=[])
        s.setblocking(False)
        time.sleep(0.5)
        self.events["cause"] = time.time()
        rng = random.Random(7)
        sent = tried = 0
        start = time.monotonic()
        end = start + seconds
        while time.monotonic() < end and not stop.is_set():
            if rate_hz is not None:
                time.sleep(max(0.0, start + tried / rate_hz - time.monotonic()))
            data = bytes([0, rng.randrange(16)] + [rng.randrange(256) for _ in range(6)])
            frame = stamped(can_id, data)
            if bad_crc:
                frame = FRAME.pack(can_id, 8, bytes([frame[8] ^ 0x5A]) + frame[9:16])
            tried += 1
            if send_quietly(s, frame):
                sent += 1
            if then is not None and time.monotonic() >= start + 0.5:
                then()
                then = None
        self.injected.update({"flood_sent": sent, "flood_tried": tried})

    def flood_unlistened(self, stop):
        self.flood(stop, 0x001)

    def flood_listened(self, stop):
        self.flood(stop, MOMENT_ID, bad_crc=True)

    def send_stop(self):
        s = raw_socket(filters=[])
        s.send(stamped(COMMAND_ID, bytes([0, 0x05, STOP_CODE, 0, 0, 0, 0, 0])))
        self.events["cause"] = self.events["stop"] = time.time()

    def stop(self, stop):
        time.sleep(0.5)
        self.send_stop()

    def stop_under_flood(self, stop):
        # 20 frames a period beside the tracker's 18: within what a step drains (64), so the servo
        # runs on until the stop (an unpaced flood starves it into a watchdog stop first).
        self.flood(stop, MOMENT_ID, bad_crc=True, then=self.send_stop, rate_hz=1000)

    def forged_interleaved(self, stop):
        """After each complete real MomentSample as the injector sees it, the first half of its
        forged copy (the relay's `forge`: one value byte changed, the next counter, CRCs re-stamped):
        the next real sample's frames then repeat indices of a sample in progress, and the receiver
        discards it. A sender that jams the measurements with a frame for each of theirs, whatever
        its lag within a period; it changes no state a real sample would not (no MAC is involved: no
        forged sample is ever complete). Its own frames come back to its listening socket (the bus's
        loopback to every other socket, before the next real sample's); it skips each once (a real
        frame may have the same bytes as one of them), so it answers real samples only."""
        listen = raw_socket(filters=[MOMENT_ID])
        listen.settimeout(0.2)
        s = raw_socket(filters=[])
        sample, count, sent = [], 0, collections.Counter()
        self.events["cause"] = time.time()
        end = time.monotonic() + 3.0
        while time.monotonic() < end and not stop.is_set():
            try:
                frame = listen.recv(FRAME.size)
            except socket.timeout:
                continue
            can_id, length, data = FRAME.unpack(frame)
            if sent[(can_id, data[:length])] > 0:
                sent[(can_id, data[:length])] -= 1
                continue
            sample = [frame] if data[1] >> 4 == 0 else sample + [frame]
            if len(sample) == MOMENT_FRAMES:
                for forged in forged_copy(sample)[:MOMENT_FRAMES // 2]:
                    forged_id, forged_length, forged_data = FRAME.unpack(forged)
                    if send_quietly(s, forged):
                        sent[(forged_id, forged_data[:forged_length])] += 1
                count += 1
                sample = []
        self.injected["jamming_half_samples"] = count

    def sigstop(self, stop):
        time.sleep(0.5)
        self.events["cause"] = time.time()
        self.tracker.send_signal(signal.SIGSTOP)
        time.sleep(1.0)
        self.tracker.send_signal(signal.SIGCONT)

    def sigkill(self, stop):
        time.sleep(0.5)
        self.events["cause"] = time.time()
        self.tracker.send_signal(signal.SIGKILL)

    def controller_restart(self, stop):
        time.sleep(0.5)
        self.events["cause"] = time.time()
        self.controller.send_signal(signal.SIGKILL)
        self.controller.wait()
        time.sleep(0.5)
        self.events["restart"] = time.time()
        self.restarted, self.restarted_err = self.start_controller("controller_restarted")

    def run(self, fault, action):
        os.makedirs(self.out, exist_ok=True)
        scenario = os.path.join(self.src, "scenarios", "point_set.yaml")
        capture_path = os.path.join(tempfile.mkdtemp(dir="/dev/shm" if os.path.isdir("/dev/shm") else None), "capture.log")
        capture = open(capture_path, "w")
        # The capture is the controller's side of the bus, but for the interface-down case: candump
        # ends when its interface goes down, so that one records the tracker's side of the relay.
        capture_iface = "vcan1" if action == "interface_down" else "vcan0"
        candump = subprocess.Popen(["nice", "-n", "-10", "candump", "-L", "-r", str(8 << 20), capture_iface], stdout=capture)
        arm = None
        if self.name in ARM_NODE_CASES:
            self.config = self.bus_only_config()
            arm, arm_err = self.start_arm_node()
        self.controller, cerr = self.start_controller()
        self.restarted = None
        relay = None
        tracker_iface = "vcan0"
        if fault is not None:
            tracker_iface = "vcan1"
            relay_log = open(os.path.join(self.out, "relay.err"), "w")
            # Pass-through until the servo runs; SIGUSR1 then starts the fault.
            relay = subprocess.Popen(["nice", "-n", "-5", sys.executable, os.path.join(HERE, "fault_relay.py"), "vcan0", "vcan1", fault,
                                      "5", os.path.join(self.out, "relay.json")], stdout=relay_log, stderr=subprocess.STDOUT)
            wait_for_text(relay_log.name, "relay ready", 30)
        terr = open(os.path.join(self.out, "tracker.err"), "w")
        self.tracker = subprocess.Popen([f"{self.bin_dir}/vs-sim", scenario, "--can", tracker_iface, "--mode", "free",
                                         "--rate", str(1000 // PERIOD_MS), "--no-plots", "--out",
                                         os.path.join(self.out, "tracker"), "--timeout", "30", "--key", self.key,
                                         "--watchdog-periods", str(WATCHDOG_PERIODS)], stdout=terr, stderr=subprocess.STDOUT)
        servoing = wait_for_text(terr.name, "servoing", 90)
        self.events["servoing"] = time.time()
        stop_action = threading.Event()
        worker = None
        if servoing and fault is not None:
            relay.send_signal(signal.SIGUSR1)
            self.events["cause"] = time.time()
        if servoing and action is not None:
            worker = threading.Thread(target=getattr(self, action), args=(stop_action,))
            worker.start()
        try:
            tracker_status = self.tracker.wait(120)
        except subprocess.TimeoutExpired:
            self.tracker.kill()
            tracker_status = 124
        stop_action.set()
        if worker is not None:
            worker.join(60)
        time.sleep(0.3)
        controller_status = stop_process(self.restarted or self.controller)
        if self.restarted is not None:
            self.restarted_err.close()
        if arm is not None:
            stop_process(arm)
            arm_err.close()
        if relay is not None:
            stop_process(relay)
            relay_log.close()
        stop_process(candump, signal.SIGINT)
        capture.close()
        shutil.copyfile(capture_path, os.path.join(self.out, "capture.log"))
        cerr.close()
        terr.close()
        return {"servoing": servoing, "tracker_status": tracker_status, "controller_status": controller_status}


def controller_counters(path):
    """The counters vs-controller prints when it stops (hil_test.py reads them the same way)."""
    lines = [l for l in open(path, errors="replace").read().splitlines() if "arm stopped after" in l]
    if not lines:
        return {}
    return {k.strip(): int(v) for k, v in re.findall(r"([a-zA-Z ]+) (\d+)", lines[-1]) if k.strip()}


def sessions(announces):
    """(time, session value) of each complete SessionAnnounce: the session in force from then on."""
    return [(s["t_end"], int(s["values"]["SessionLow"]) | int(s["values"]["SessionHigh"]) << 16)
            for s in announces if len(s["frames"]) == ANNOUNCE_FRAMES and not s.get("twice")]


def accepted_measurements(samples, announced, key, max_counter_delta=2):
    """The complete MomentSamples the controller's assembler takes (sample_assembler.hpp): its MAC
    checked against the freshness window of the session in force (a forgery is refused and changes
    nothing), then its counter against the previous sample taken (sitl.yaml's MaxDeltaCounter 2: a
    step of 1 or 2; a larger step is refused and becomes the reference of the next one). A new
    session starts both afresh."""
    out, last, window, session = [], None, sample_authentication.FreshnessWindow(), None
    for s in samples:
        if len(s["frames"]) != MOMENT_FRAMES or s.get("twice"):
            continue
        in_force = [value for t, value in announced if t <= s["t"]]
        if not in_force:
            continue
        if in_force[-1] != session:
            session, last = in_force[-1], None
            window.reset()
        payloads = [s["payloads"][k] for k in range(MOMENT_FRAMES)]
        freshness = sample_authentication.verified_freshness(key, MOMENT_ID, session, payloads, window)
        if freshness is None:
            continue
        window.accept(freshness)
        delta = None if last is None else (s["counter"] - last) % 16
        last = s["counter"]
        if delta is None or 1 <= delta <= max_counter_delta:
            out.append(s)
    return out


def arm_node_counters(path):
    """The counters vs-arm prints when it stops: {"commands": n, "watchdog stops": n, …}."""
    lines = [l for l in open(path, errors="replace").read().splitlines() if " commands, " in l]
    return {k.strip(): int(v) for v, k in re.findall(r"(\d+) ([a-z ]+)", lines[-1])} if lines else {}


def arm_node_outcome(out, arm_joints, velocities, events):
    """What the arm node did: whether it moved, and after the controller was killed when it stopped
    (its joints at their final values) from the last CameraVelocity the killed controller sent."""
    joints = [tuple(s["values"][f"ArmQ{k}"] for k in range(1, 7)) for s in arm_joints]
    result = {"arm_moved": len(set(joints)) > 1, "arm": arm_node_counters(os.path.join(out, "arm.err"))}
    if "cause" in events and "restart" in events:
        # Complete samples wholly before the restart only: the kill may cut one short, which the arm
        # never took, and the restarted controller's first frames (its counters start again) can
        # complete it in the decoder.
        last_command = max((s["t_end"] for s in velocities if s["t_end"] < events["restart"] and len(s["frames"]) == 3),
                           default=None)
        still = len(joints)
        while still > 0 and joints[still - 1] == joints[-1]:
            still -= 1
        # The first sample at the final joints, the arm stopped by then.
        stopped_at = arm_joints[still]["t_end"] if still < len(arm_joints) else None
        result["arm_stopped_after_ms"] = (round(1e3 * (stopped_at - last_command), 1)
                                          if stopped_at is not None and last_command is not None else None)
        result["arm_moved_after_restart"] = any(j != joints[-1] for j, s in zip(joints, arm_joints)
                                                if s["t"] > events["restart"])
    return result


def analyse(out, dbc, key, events, started):
    """The outcome of a case from its capture, the tracker's summary and the controller's counters."""
    frames, decoded = capture_check.decode(os.path.join(out, "capture.log"), dbc)
    result = dict(started)
    summary_path = os.path.join(out, "tracker", "summary.json")
    summary = json.load(open(summary_path)) if os.path.exists(summary_path) else {}
    result["converged"] = bool(summary.get("converged"))
    result["iterations"] = summary.get("iterations")
    result["stop_reason"] = summary.get("stop_reason")
    result["final_translation_error_mm"] = summary.get("final_translation_error_mm")
    heartbeats = decoded.samples.get("ControllerHeartbeat", [])
    velocities = decoded.samples.get("CameraVelocity", [])
    fault = next((s for s in heartbeats if s["values"].get("SupervisorState") == 3), None)
    result["fault_code"] = int(fault["values"]["FaultCode"]) if fault else None
    measurements = decoded.samples.get("MomentSample", [])
    if fault is not None:
        # The reference of the reaction: the last complete measurement the controller received
        # before the fault (a stop: the stop frame, when it was later).
        taken = accepted_measurements(measurements, sessions(decoded.samples.get("SessionAnnounce", [])), key)
        before = [s for s in taken if s["t_end"] < fault["t"]]
        # None since the enable: the first measurement's grace ran out.
        reference = before[-1]["t_end"] if before else events["servoing"]
        result["reference"] = "the last measurement" if before else "the enable (no measurement since)"
        stop_frames = [t for t, can_id, d in frames if can_id == COMMAND_ID and len(d) == 8 and d[1] >> 4 == 0
                       and d[2] == STOP_CODE and t <= fault["t_end"]]
        if stop_frames and "stop" in events:
            reference = stop_frames[-1]
            result["reference"] = "the stop frame"
        if "up" in events:
            # The controller's interface was down: nothing it sent reached the bus until it came up.
            reference = events["up"]
            result["reference"] = "the interface came up"
        zero = next((s for s in velocities if s["t"] >= reference and capture_check.velocity_is_zero(s)), None)
        result["fault_after_ms"] = round(1e3 * (fault["t_end"] - reference), 1)
        result["zero_after_ms"] = round(1e3 * (zero["t_end"] - reference), 1) if zero else None
        result["moved_after_fault"] = any(not capture_check.velocity_is_zero(s) for s in velocities if s["t"] > fault["t_end"])
    result["moved"] = any(not capture_check.velocity_is_zero(s) for s in velocities)
    if "restart" in events:
        # The restarted controller must never move by itself; the tracker must notice and stop.
        result["moved_after_restart"] = any(not capture_check.velocity_is_zero(s) for s in velocities
                                            if s["t"] > events["restart"])
        last = [s["t_end"] for s in measurements if s["t_end"] > events["cause"]]
        result["tracker_stopped_after_ms"] = round(1e3 * (max(last) - events["cause"]), 1) if last else 0.0
    arm_joints = decoded.samples.get("ArmJointPosition", [])
    if arm_joints:
        result.update(arm_node_outcome(out, arm_joints, velocities, events))
    counters = {}
    for name in ("controller.err", "controller_restarted.err"):
        path = os.path.join(out, name)
        if os.path.exists(path):
            counters[name.split(".")[0]] = controller_counters(path)
    result["counters"] = counters
    relay_path = os.path.join(out, "relay.json")
    if os.path.exists(relay_path):
        result["relay"] = json.load(open(relay_path))
    result["problems"] = decoded.problems()
    result["frames"] = len(frames)
    return result


def main():
    bin_dir, src, out = sys.argv[1:4]
    names = sys.argv[4:] or list(CASES)
    dbc = os.path.join(src, "docs", "vservo.dbc")
    subprocess.run(["ip", "link", "add", "dev", "vcan1", "type", "vcan"], check=False)
    subprocess.run(["ip", "link", "set", "up", "vcan1"], check=True)
    results = {}
    for k, name in enumerate(names):
        fault, action, what = CASES[name]
        case_out = os.path.join(out, name)
        shutil.rmtree(case_out, ignore_errors=True)
        t0 = time.monotonic()
        print(f"campaign: [{k + 1}/{len(names)}] {name}: {what}", flush=True)
        run = Run(bin_dir, src, case_out, name)
        try:
            started = run.run(fault, action)
            result = analyse(case_out, dbc, sample_authentication.read_key(run.key), run.events, started)
        except Exception as error:  # noqa: BLE001 - a case that cannot run is reported, the others go on
            result = {"error": f"{type(error).__name__}: {error}"}
        result.update({"what": what, "injected": run.injected, "seconds": round(time.monotonic() - t0, 1)})
        results[name] = result
        print(f"campaign: {name}: " + json.dumps({k: v for k, v in result.items() if k not in ("counters", "what")}), flush=True)
        with open(os.path.join(out, "campaign.json"), "w") as f:
            json.dump(results, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
