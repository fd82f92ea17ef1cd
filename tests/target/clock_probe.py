#!/usr/bin/env python3
"""How fast a free-running controller image steps by the host's clock (docs/target.md, "The
clock"): runs the image in qemu-system-arm for DURATION seconds of host time, opens its SLCAN
channel over UART0 (a Unix socket) and counts its heartbeats' StepCount. Run it beside a load
(`yes > /dev/null &` a few times) to see whether the image's clock keeps the host's time.

usage: clock_probe.py MACHINE IMAGE DURATION_S   (e.g. mps2-an500 build-m7/bin/vservo_controller.elf 20)"""
import os
import socket
import subprocess
import sys
import tempfile
import time

HEARTBEAT = b"t0208"  # ControllerHeartbeat 0x020, 8 bytes, as SLCAN writes it


def main():
    if len(sys.argv) != 4:
        raise SystemExit(__doc__)
    machine, image, duration = sys.argv[1], sys.argv[2], float(sys.argv[3])
    sock_dir = tempfile.mkdtemp(prefix="vservo-probe-")
    path = os.path.join(sock_dir, "uart0")
    qemu = subprocess.Popen(["qemu-system-arm", "-M", machine, "-nographic", "-monitor", "none",
                             "-semihosting-config", "enable=on,target=native", "-kernel", image,
                             "-serial", f"unix:{path},server=on,wait=off"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        while not os.path.exists(path):
            time.sleep(0.05)
        line = socket.socket(socket.AF_UNIX)
        line.connect(path)
        line.sendall(b"C\rS6\rO\r")
        line.settimeout(0.2)
        buffer, first, last = b"", None, None
        end = time.monotonic() + duration
        while time.monotonic() < end:
            try:
                buffer += line.recv(65536)
            except socket.timeout:
                continue
            *lines, buffer = buffer.split(b"\r")
            for frame in lines:
                if frame.startswith(HEARTBEAT):
                    data = bytes.fromhex(frame[5:21].decode())
                    sample = (time.monotonic(), data[4] | data[5] << 8)  # StepCount, bits 32-47
                    first = first or sample
                    last = sample
    finally:
        qemu.terminate()
        qemu.wait()
    if first is None or last is first:
        raise SystemExit("clock_probe: no heartbeats from the image")
    steps = (last[1] - first[1]) % 65536
    print(f"{steps} steps in {last[0] - first[0]:.2f} s of host time: {steps / (last[0] - first[0]):.2f} steps/s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
