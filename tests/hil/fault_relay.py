#!/usr/bin/env python3
"""A faulty stretch of bus between two SocketCAN interfaces, for the HIL fault campaign
(fault_campaign.py, docs/safety.md): every frame one side sends is forwarded to the other, or
dropped, delayed, duplicated or reordered, as the fault asks. The controller is on one interface,
the tracker on the other; what the relay does to each frame is counted and written at the end.

usage: fault_relay.py CONTROLLER_IFACE TRACKER_IFACE FAULT SEED OUT_JSON
  FAULT: none | loss:P (each frame dropped with probability P, both ways) | delay:D (every frame
  held D seconds, order kept) | jitter:J (each frame held a uniform 0…J s, order kept: a late
  frame holds back the ones after it, as a queue does) | duplicate:P (each frame of the tracker's
  sent twice with probability P) | reorder (the frames of each MomentSample sent in random order,
  once its image's TrackingStatus came; the other frames as they come) | forge (after each complete
  MomentSample, a forged copy: one value byte changed, the counter the next real sample will carry,
  CRCs re-stamped, the MAC left wrong: what a node without the key can build from the DBC; the relay
  sends it before any later frame, so it never interleaves with a real sample)
The fault starts at SIGUSR1 (until then every frame is forwarded as it comes: the campaign lets the
handshake and the settings through clean); runs until SIGTERM or SIGINT."""
import heapq
import json
import os
import random
import select
import signal
import socket
import struct
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
from dbc_check import crc8_sae_j1850  # noqa: E402

FRAME = struct.Struct("=IB3x8s")
MOMENT_SAMPLE = 0x100
MOMENT_FRAMES = 16  # 15 data frames and the authenticator


def forged_copy(frames):
    """A MomentSample's frames (struct FRAME, 16 bytes each) with the next counter, one value byte of
    frame 1 changed and the CRCs re-stamped over the identifier and bytes 1-7."""
    out = []
    counter = ((FRAME.unpack(frames[0])[2][1] & 0x0F) + 1) % 16
    for k, frame in enumerate(frames):
        can_id, length, data = FRAME.unpack(frame)
        data = bytearray(data)
        data[1] = counter | (k << 4)
        if k == 1:
            data[4] ^= 0x01
        data[0] = crc8_sae_j1850([can_id & 0xFF, can_id >> 8] + list(data[1:length]))
        out.append(FRAME.pack(can_id, length, bytes(data)))
    return out
TRACKING_STATUS = 0x120  # the tracker's last frame of every image


def open_socket(iface):
    s = socket.socket(socket.AF_CAN, socket.SOCK_RAW, socket.CAN_RAW)
    s.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4 << 20)
    s.bind((iface,))
    s.setblocking(False)
    return s


class Relay:
    def __init__(self, controller, tracker, fault, seed):
        self.sockets = {"to_controller": open_socket(controller), "to_tracker": open_socket(tracker)}
        self.kind, _, value = fault.partition(":")
        self.value = float(value) if value else 0.0
        self.rng = random.Random(seed)
        self.queue = []  # (release time, sequence, direction, frame)
        self.sequence = 0
        self.last_release = {"to_controller": 0.0, "to_tracker": 0.0}
        self.held = []  # reorder: the tracker's frames of the sample in progress
        self.active = False
        self.counts = {"forwarded": 0, "dropped": 0, "duplicated": 0, "reordered_samples": 0, "forged_samples": 0,
                       "send_errors": 0}

    def release_at(self, direction, now):
        if self.kind == "delay":
            return now + self.value
        if self.kind == "jitter":
            at = max(now + self.rng.uniform(0.0, self.value), self.last_release[direction])
            self.last_release[direction] = at
            return at
        return now

    def schedule(self, direction, frame, at):
        heapq.heappush(self.queue, (at, self.sequence, direction, frame))
        self.sequence += 1

    def send(self, direction, frame):
        try:
            self.sockets[direction].send(frame)
            self.counts["forwarded"] += 1
        except OSError:  # the interface down (the campaign's bus-off) or its queue full
            self.counts["send_errors"] += 1

    def on_frame(self, direction, frame, now):
        if not self.active:
            self.schedule(direction, frame, now)
            return
        if self.kind == "loss" and self.rng.random() < self.value:
            self.counts["dropped"] += 1
            return
        from_tracker = direction == "to_controller"
        if self.kind == "forge" and from_tracker and FRAME.unpack(frame)[0] == MOMENT_SAMPLE:
            self.held = [frame] if FRAME.unpack(frame)[2][1] >> 4 == 0 else self.held + [frame]
            self.schedule(direction, frame, now)
            if len(self.held) == MOMENT_FRAMES:
                for forged in forged_copy(self.held):
                    self.schedule(direction, forged, now)
                self.counts["forged_samples"] += 1
                self.held = []
            return
        if self.kind == "reorder" and from_tracker:
            can_id = FRAME.unpack(frame)[0]
            if can_id == MOMENT_SAMPLE:
                self.held.append(frame)
                return
            if can_id == TRACKING_STATUS and self.held:
                # The image's sample shuffled, then its TrackingStatus.
                self.rng.shuffle(self.held)
                self.counts["reordered_samples"] += 1
                for f in self.held:
                    self.schedule(direction, f, now)
                self.held = []
        at = self.release_at(direction, now)
        self.schedule(direction, frame, at)
        if self.kind == "duplicate" and from_tracker and self.rng.random() < self.value:
            self.counts["duplicated"] += 1
            self.schedule(direction, frame, at)

    def run(self, stop):
        sources = {self.sockets["to_tracker"]: "to_controller", self.sockets["to_controller"]: "to_tracker"}
        while not stop():
            now = time.monotonic()
            while self.queue and self.queue[0][0] <= now:
                _, _, direction, frame = heapq.heappop(self.queue)
                self.send(direction, frame)
            timeout = max(0.0, self.queue[0][0] - now) if self.queue else 0.05
            ready, _, _ = select.select(list(sources), [], [], min(timeout, 0.05))
            now = time.monotonic()
            for s in ready:
                while True:
                    try:
                        frame = s.recv(FRAME.size)
                    except BlockingIOError:
                        break
                    except OSError:  # ENETDOWN while an interface is down
                        break
                    self.on_frame(sources[s], frame, now)


def main():
    controller, tracker, fault, seed, out = sys.argv[1:6]
    relay = Relay(controller, tracker, fault, int(seed))
    stopping = []
    signal.signal(signal.SIGTERM, lambda *_: stopping.append(1))
    signal.signal(signal.SIGINT, lambda *_: stopping.append(1))
    signal.signal(signal.SIGUSR1, lambda *_: setattr(relay, "active", True))
    print("relay ready", flush=True)
    relay.run(lambda: bool(stopping))
    with open(out, "w") as f:
        json.dump(relay.counts, f)
    return 0


if __name__ == "__main__":
    sys.exit(main())
