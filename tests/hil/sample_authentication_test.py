#!/usr/bin/env python3
"""The captures' analysis takes the measurements the controller takes, forgeries included
(sample_authentication.py against the controller's own authenticated frames):
  - every MomentSample of a capture the controller's protocol code wrote (the lockstep replay's
    recorded stream) checks out under the tests' key and the session it announced, in order;
  - the same sample with one data bit changed, or its authenticator replayed under a later counter
    (the fault relay's and the campaign injector's forgery), does not;
  - the fault campaign's accepted measurements: a forgery that completes before the real sample of
    the same counter is refused and changes nothing, so the real one after it is the one taken (the
    analysis had taken the forgery and refused the real sample as a repeat, which moved the
    reference of a watchdog stop's reaction by up to a period).

usage: sample_authentication_test.py DBC CAPTURE KEY"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import capture_check  # noqa: E402
import fault_campaign  # noqa: E402
import sample_authentication  # noqa: E402
from fault_relay import FRAME, forged_copy  # noqa: E402

MOMENT_ID, MOMENT_FRAMES = 0x100, 16
failures = []


def check(condition, what):
    print(("ok   " if condition else "FAIL ") + what)
    if not condition:
        failures.append(what)


def moment_frames(decoded_sample, t):
    """The capture frames (t, id, data) of a decoded complete MomentSample, in frame order."""
    return [(t + 1e-4 * k, MOMENT_ID, decoded_sample["payloads"][k]) for k in range(MOMENT_FRAMES)]


def forged_frames(real, t):
    """forged_copy of a sample given as capture frames, as capture frames."""
    packed = [FRAME.pack(MOMENT_ID, 8, data) for _, _, data in real]
    return [(t + 1e-4 * k, MOMENT_ID, FRAME.unpack(f)[2]) for k, f in enumerate(forged_copy(packed))]


def main():
    dbc, capture, key_path = sys.argv[1:4]
    key = sample_authentication.read_key(key_path)
    frames, decoded = capture_check.decode(capture, dbc)
    announced = fault_campaign.sessions(decoded.samples.get("SessionAnnounce", []))
    complete = [s for s in decoded.samples["MomentSample"] if len(s["frames"]) == MOMENT_FRAMES and not s.get("twice")]
    check(len(announced) >= 1 and len(complete) >= 10, f"the capture holds {len(announced)} session announcements "
          f"and {len(complete)} complete MomentSamples")
    taken = fault_campaign.accepted_measurements(complete, announced, key)
    check(len(taken) == len(complete), f"all {len(complete)} of the controller's stream's samples check out "
          f"({len(taken)} taken)")

    session = [value for t, value in announced if t <= complete[0]["t"]][-1]
    window = sample_authentication.FreshnessWindow()
    first = [complete[0]["payloads"][k] for k in range(MOMENT_FRAMES)]
    check(sample_authentication.verified_freshness(key, MOMENT_ID, session, first, window) is not None,
          "the first sample verifies in a fresh window")
    flipped = list(first)
    flipped[3] = flipped[3][:5] + bytes([flipped[3][5] ^ 0x10]) + flipped[3][6:]
    check(sample_authentication.verified_freshness(key, MOMENT_ID, session, flipped, window) is None,
          "one data bit changed: refused")
    check(sample_authentication.verified_freshness(key, MOMENT_ID, session ^ 1, first, window) is None,
          "another session's sample: refused")
    freshness = sample_authentication.verified_freshness(key, MOMENT_ID, session, first, window)
    window.accept(freshness)
    check(sample_authentication.verified_freshness(key, MOMENT_ID, session, first, window) is None,
          "the same sample again once taken (a replay, checked 65536 values later): refused")

    # A forgery of sample 0 with sample 1's counter, complete before the real sample 1 arrives.
    t0 = complete[0]["t"]
    real_0, real_1 = moment_frames(complete[0], t0), moment_frames(complete[1], t0 + 0.02)
    forged = forged_frames(real_0, t0 + 0.005)
    stream = capture_check.Decoded(real_0 + forged + real_1, capture_check.parse_dbc(open(dbc).read())[0])
    samples = stream.samples["MomentSample"]
    check(len(samples) == 3 and samples[1]["counter"] == samples[2]["counter"],
          "the forgery carries the counter of the real sample after it")
    taken = fault_campaign.accepted_measurements(samples, announced, key)
    check([s["t"] for s in taken] == [samples[0]["t"], samples[2]["t"]],
          "the forgery refused, the real sample of the same counter after it taken")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
