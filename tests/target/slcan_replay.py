#!/usr/bin/python3
"""The controller image fed a recorded stream over its UART, as a host would through an SLCAN
adapter: it must command the same velocities as the host build of the application on the same
stream (tests/data/replay/, made and checked by tests/app/slcan_replay_reference_test.cpp).

QEMU runs the image with UART0 on a Unix socket. This driver opens the SLCAN channel ("O"),
then, period by period, writes that period's frames (the candump log's frames sharing a
timestamp) as `t` lines, waits for the image's acknowledgement of each ("z"), and reads the
CameraVelocity message (its two data frames; the third, its authenticator, is not needed
here) the image publishes in the step that consumed the
last of them. Lockstep: the image's own clock keeps running, so the stream sets the protocol's
longest watchdog (2.55 s) and any stall beyond it shows as a fault, never as a silent pass.

Tolerance, per period: |Δ|∞ ≤ 0.5e-4 + 1e3 · ε_float · κ · ‖v_host‖. The wire carries velocities
in steps of 1e-4 (DBC: CameraVelocity, factor 0.0001), so the image's value is its float rounded to
half a step. Its float differs from the host's float by rounding — FMA contraction on the M7, a
different libm — amplified as tests/unit/float_pipeline_test.cpp bounds the float pipeline against
double: 1e3 ε κ ‖v‖, κ the condition number of L̂ (below 30 for this object and these poses:
desired_interaction_test.cpp finds 14.8 at the desired pose).

A fixed-point image (the Cortex-M3's) is checked against the host's fixed-point velocities
(--fixed): its integer arithmetic is the host's, so the tolerance is the wire's rounding alone,
half a step.

Usage: slcan_replay.py [--fixed] LOG VELOCITIES QEMU-COMMAND... (the image last); exit 0 when every
period matches.
"""
import os
import socket
import subprocess
import sys
import tempfile
import time

CAMERA_VELOCITY = 0x180
WIRE_STEP = 1e-4
FLOAT_EPSILON = 2.0 ** -23
CONDITION_BOUND = 30.0
TIMEOUT_S = 30.0


def read_log(path):
    """Frames grouped by timestamp, in order: [(timestamp_us, ["tIIILDD…", …]), …]."""
    batches = []
    with open(path, encoding="ascii") as f:
        for number, line in enumerate(f, 1):
            parts = line.split()
            if len(parts) != 3 or "#" not in parts[2]:
                raise SystemExit(f"{path}:{number}: not a candump line: {line.strip()}")
            t = round(float(parts[0].strip("()")) * 1e6)
            ident, data = parts[2].split("#")
            frame = f"t{int(ident, 16):03X}{len(data) // 2:X}{data.upper()}"
            if batches and batches[-1][0] == t:
                batches[-1][1].append(frame)
            else:
                batches.append((t, [frame]))
    return batches


def read_velocities(path):
    rows = {}
    with open(path, encoding="ascii") as f:
        for line in f:
            values = line.split()
            rows[int(values[0])] = [float(v) for v in values[1:7]]
    return rows


def signed16(data, offset):
    v = int.from_bytes(data[offset:offset + 2], "little")
    return v - 0x10000 if v >= 0x8000 else v


class Image:
    def __init__(self, command, socket_path):
        self.process = subprocess.Popen(command + ["-serial", f"unix:{socket_path},server=on,wait=on"],
                                        stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
        deadline = time.monotonic() + TIMEOUT_S
        self.sock = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        while True:
            try:
                self.sock.connect(socket_path)
                break
            except (FileNotFoundError, ConnectionRefusedError):
                if self.process.poll() is not None or time.monotonic() > deadline:
                    raise SystemExit("qemu did not open the serial socket: " + self.output())
                time.sleep(0.05)
        self.sock.settimeout(TIMEOUT_S)
        self.pending = b""

    def output(self):
        if self.process.poll() is None:
            self.process.kill()
        return self.process.communicate()[0].decode(errors="replace")

    def send(self, text):
        self.sock.sendall(text.encode("ascii"))

    def reply(self):
        """The next CR-terminated reply, without the CR; BEL answers are returned as "\\a"."""
        while True:
            if self.pending[:1] == b"\a":
                self.pending = self.pending[1:]
                return "\a"
            end = self.pending.find(b"\r")
            if end >= 0:
                line, self.pending = self.pending[:end], self.pending[end + 1:]
                return line.decode("ascii")
            try:
                chunk = self.sock.recv(4096)
            except socket.timeout:
                raise SystemExit(f"no reply from the image within {TIMEOUT_S} s")
            if not chunk:
                raise SystemExit("the image closed the serial line: " + self.output())
            self.pending += chunk


def velocity_after(image, acks_expected):
    """Waits for `acks_expected` "z", then for the two CameraVelocity data frames that follow."""
    acks, parts = 0, {}
    while len(parts) < 2:
        line = image.reply()
        if line == "\a":
            raise SystemExit("the image refused a line of the stream")
        if line == "z":
            acks += 1
            continue
        if acks < acks_expected or not line.startswith("t") or int(line[1:4], 16) != CAMERA_VELOCITY:
            continue
        data = bytes.fromhex(line[5:])
        mux = data[1] >> 4
        parts[mux] = [signed16(data, o) * WIRE_STEP for o in (2, 4, 6)]
    return parts[0] + parts[1]


def main():
    fixed = len(sys.argv) > 1 and sys.argv[1] == "--fixed"
    if fixed:
        del sys.argv[1]
    if len(sys.argv) < 4:
        raise SystemExit(__doc__)
    batches = read_log(sys.argv[1])
    expected = read_velocities(sys.argv[2])
    with tempfile.TemporaryDirectory() as tmp:
        image = Image(sys.argv[3:], os.path.join(tmp, "uart0"))
        try:
            image.send("O\r")
            if image.reply() != "":
                raise SystemExit("the image did not open the SLCAN channel")
            worst, worst_abs = 0.0, 0.0
            for t, frames in batches:
                image.send("".join(f + "\r" for f in frames))
                got = velocity_after(image, len(frames))
                want = expected.get(t)
                if want is None:
                    raise SystemExit(f"{sys.argv[2]}: no host velocity for the period at {t} us")
                error = max(abs(a - b) for a, b in zip(got, want))
                norm = sum(v * v for v in want) ** 0.5
                tolerance = WIRE_STEP / 2 + (1e-9 if fixed else 1e3 * FLOAT_EPSILON * CONDITION_BOUND * norm)
                worst = max(worst, error / tolerance)
                worst_abs = max(worst_abs, error)
                if error > tolerance:
                    raise SystemExit(f"period at {t} us: image commanded {got}, host {want} "
                                     f"(|Δ| {error:.2e} > {tolerance:.2e})")
            print(f"{len(batches)} periods, {sum(len(f) for _, f in batches)} frames: image and host agree; "
                  f"worst |Δ| {worst_abs:.2e}, {worst:.2f} of the tolerance")
        finally:
            output = image.output()
            if output.strip():
                print("image console:\n" + output)
    return 0


if __name__ == "__main__":
    sys.exit(main())
