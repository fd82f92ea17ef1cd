#!/usr/bin/env python3
"""What the capture analysis takes as a complete sample must be what the controller's assembler
(common/include/vservo/protocol/sample_assembler.hpp) takes: a frame index seen twice before the
sample is complete discards it; a frame that repeats an index after the sample completed does not
undo it (the receiver has already taken it), it starts another sample with the same counter.

usage: capture_check_test.py DBC"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import capture_check  # noqa: E402
from capture_check import crc8_sae_j1850, parse_dbc  # noqa: E402

MOMENT_ID, MOMENT_FRAMES = 0x100, 16
failures = []


def check(condition, what):
    print(("ok   " if condition else "FAIL ") + what)
    if not condition:
        failures.append(what)


def frame(t, counter, index):
    body = [counter | index << 4] + [0] * 6
    return (t, MOMENT_ID, bytes([crc8_sae_j1850([MOMENT_ID & 0xFF, MOMENT_ID >> 8] + body)] + body))


def sample_frames(t, counter, indices):
    return [frame(t + 1e-4 * k, counter, i) for k, i in enumerate(indices)]


def complete_samples(messages, frames):
    samples = capture_check.Decoded(frames, messages).samples["MomentSample"]
    return [s["counter"] for s in samples if len(s["frames"]) == MOMENT_FRAMES and not s.get("twice")]


def main():
    messages, _ = parse_dbc(open(sys.argv[1]).read())
    every = list(range(MOMENT_FRAMES))
    clean = sample_frames(0.0, 1, every) + sample_frames(0.01, 2, every)
    check(complete_samples(messages, clean) == [1, 2], "two whole samples are both complete")
    late = sample_frames(0.0, 1, every) + [frame(0.005, 1, 15)] + sample_frames(0.01, 2, every)
    check(complete_samples(messages, late) == [1, 2],
          "a frame repeated after its sample completed leaves the sample taken")
    early = sample_frames(0.0, 1, every[:8] + [3] + every[8:]) + sample_frames(0.01, 2, every)
    check(complete_samples(messages, early) == [2], "a frame index twice within a sample discards it")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
