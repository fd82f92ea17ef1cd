#!/usr/bin/env python3
"""A candump -L capture of a HIL run, read with the project's DBC by an independent decoder
(tests/tools/dbc_check.py's: nothing shared with the C++ code): every frame decoded, its E2E CRC
and alive counter checked, and the figures the HIL tests assert on or docs/benchmarks.md quotes
(watchdog reaction after the tracker dies, latency, bus load).

As a script: capture_check.py CAPTURE.log DBC — prints the decode report and the bus load."""
import os
import re
import statistics
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
from dbc_check import crc8_sae_j1850, parse_dbc, physical  # noqa: E402

LINE = re.compile(r"\((\d+\.\d+)\) (\w+) ([0-9A-Fa-f]{3})#([0-9A-Fa-f]*)$")
# Bits of a classic standard frame of n data bytes on the wire, worst-case bit stuffing
# (docs/protocol.md: 111 nominal and 135 worst case for 8 bytes).
def frame_bits_worst(n):
    nominal = 47 + 8 * n
    stuffable = 34 + 8 * n
    return nominal + (stuffable - 1) // 4


def read_capture(path):
    frames = []
    with open(path) as f:
        for number, line in enumerate(f, 1):
            m = LINE.match(line.strip())
            if not m:
                raise ValueError(f"{path}:{number}: not a candump -L line: {line.strip()!r}")
            frames.append((float(m.group(1)), int(m.group(3), 16), bytes.fromhex(m.group(4))))
    return frames


class Decoded:
    """Every frame of a capture decoded with the DBC, grouped into samples per identifier."""

    def __init__(self, frames, messages):
        self.unknown, self.wrong_length, self.crc_errors, self.out_of_range = [], [], [], []
        self.counter_errors, self.samples = [], {}
        last_counter, open_sample = {}, {}
        for t, can_id, data in frames:
            spec = messages.get(can_id)
            if spec is None:
                self.unknown.append((t, can_id))
                continue
            if len(data) != spec["length"]:
                self.wrong_length.append((t, can_id))
                continue
            if crc8_sae_j1850([can_id & 0xFF, can_id >> 8] + list(data[1:])) != data[0]:
                self.crc_errors.append((t, can_id))
                continue
            counter, frame_index = data[1] & 0x0F, data[1] >> 4
            mux = [n for n, s in spec["signals"].items() if s["mux"] == "M"]
            values = {}
            for name, s in spec["signals"].items():
                if s["mux"] not in (None, "M") and int(s["mux"][1:]) != frame_index:
                    continue
                v = physical(s, data)
                if not (s["min"] - 1e-9 <= v <= s["max"] + 1e-9):
                    self.out_of_range.append((t, can_id, name, v))
                values[name] = v
            frames_per_sample = 1 + max([int(s["mux"][1:]) for s in spec["signals"].values()
                                         if s["mux"] not in (None, "M")] or [0])
            sample = open_sample.get(can_id)
            if sample is None or sample["counter"] != counter:
                if sample is not None and len(sample["frames"]) != frames_per_sample:
                    self.counter_errors.append((t, can_id, "partial sample"))
                if can_id in last_counter and counter != (last_counter[can_id] + 1) % 16:
                    self.counter_errors.append((t, can_id, f"counter {last_counter[can_id]} -> {counter}"))
                last_counter[can_id] = counter
                sample = {"t": t, "counter": counter, "frames": set(), "values": {}, "payloads": {}}
                open_sample[can_id] = sample
                self.samples.setdefault(spec["name"], []).append(sample)
            if mux and frame_index in sample["frames"]:
                self.counter_errors.append((t, can_id, f"frame {frame_index} twice"))
                if len(sample["frames"]) == frames_per_sample and not sample.get("twice"):
                    # The sample was complete, so a receiver has taken it; the frame starts another
                    # with the same counter (which, if it completes, is refused as a repeat).
                    sample = {"t": t, "counter": counter, "frames": set(), "values": {}, "payloads": {}}
                    open_sample[can_id] = sample
                    self.samples.setdefault(spec["name"], []).append(sample)
                else:
                    sample["twice"] = True  # a receiver discards the sample
            sample["frames"].add(frame_index)
            sample["payloads"][frame_index] = data  # for its authenticator (sample_authentication.py)
            sample["values"].update(values)
            sample["t_end"] = t

    def problems(self):
        return {"unknown identifiers": len(self.unknown), "wrong length": len(self.wrong_length),
                "CRC errors": len(self.crc_errors), "out of range": len(self.out_of_range),
                "counter errors": len(self.counter_errors)}


def decode(capture_path, dbc_path):
    messages, _ = parse_dbc(open(dbc_path).read())
    frames = read_capture(capture_path)
    return frames, Decoded(frames, messages)


def bus_load(frames, bitrate=1_000_000):
    """Worst-case-stuffed bits per second over the capture's span, as a fraction of the bit rate."""
    if len(frames) < 2:
        return 0.0
    span = frames[-1][0] - frames[0][0]
    return sum(frame_bits_worst(len(d)) for _, _, d in frames) / span / bitrate


def percentile(values, p):
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(round(p / 100.0 * (len(ordered) - 1))))]


def velocity_is_zero(sample):
    return all(abs(sample["values"].get(k, 1.0)) == 0.0 for k in ("Vx", "Vy", "Vz", "Wx", "Wy", "Wz"))


def main():
    frames, d = decode(sys.argv[1], sys.argv[2])
    print(f"{len(frames)} frames, {sum(len(v) for v in d.samples.values())} samples: {d.problems()}")
    print(f"bus load (worst-case stuffing, 1 Mbit/s): {100 * bus_load(frames):.1f} %")
    for name, samples in sorted(d.samples.items()):
        print(f"  {name}: {len(samples)}")
    return 0 if not any(d.problems().values()) else 1


if __name__ == "__main__":
    sys.exit(main())


TRACKER_IDS = (0x100, 0x110, 0x120)


def watchdog_reaction(frames, d):
    """After the tracker's last frame: when the controller first reported the stale-measurement
    fault (heartbeat) and first commanded zero velocity (the last frame of a CameraVelocity
    sample, when the command is complete on the bus), in seconds after that frame; and whether the
    velocity was non-zero before it (the arm was really moving)."""
    t_last = max(t for t, can_id, _ in frames if can_id in TRACKER_IDS)
    fault = next((s["t_end"] - t_last for s in d.samples.get("ControllerHeartbeat", [])
                  if s["t"] > t_last and s["values"].get("SupervisorState") == 3 and s["values"].get("FaultCode") == 1),
                 None)
    zero = next((s["t_end"] - t_last for s in d.samples.get("CameraVelocity", [])
                 if s["t"] > t_last and velocity_is_zero(s)), None)
    moving = any(not velocity_is_zero(s) for s in d.samples.get("CameraVelocity", []) if s["t"] < t_last)
    return fault, zero, moving


def servo_latencies(d, image_times):
    """For every image (TrackingStatus.ImageCount = index + 1): from when the image was ready
    (the tracker's log, CLOCK_REALTIME like the capture) to the end of the first CameraVelocity
    sample after its TrackingStatus, i.e. the first velocity computed from it on the bus."""
    velocities = d.samples.get("CameraVelocity", [])
    out, k = [], 0
    for s in d.samples.get("TrackingStatus", []):
        index = int(s["values"]["ImageCount"]) - 1
        while k < len(velocities) and velocities[k]["t"] < s["t_end"]:
            k += 1
        if k < len(velocities) and 0 <= index < len(image_times):
            out.append(velocities[k]["t_end"] - image_times[index])
    return out


def servo_phase_load(frames, d):
    """Bus load between the first and the last measurement (moments or a pose): the servo phase alone."""
    measurements = d.samples.get("MomentSample") or d.samples["ObjectPose"]
    t0, t1 = measurements[0]["t"], measurements[-1]["t_end"]
    return bus_load([f for f in frames if t0 <= f[0] <= t1])
