#!/usr/bin/env python3
"""The HIL fault campaign as a test (CTest hil_fault_campaign, label hil_campaign): runs
fault_campaign.py where vcan0 exists (with_vcan.sh), then checks every case here and writes the
table docs/safety.md quotes into OUT/campaign.md.

Each case passes when the run converged, or ended in a latched safe stop: the fault on the bus, zero
velocity within the bound after its cause, and no motion after it (a restarted controller: no motion
at all, and the tracker stopped; with the arm a node of its own, the arm stopped by its own watchdog and
never moved again); and when nothing was acted on that was not authentic (the
controller took no more measurements than the tracker sent; a forgery is counted, never taken).
Bounds: a watchdog stop within W + 2½ periods of the last measurement (stale W + ½ periods after its
arrival, raised at the next step, published in it, which may start late on a loaded machine), or
within the first measurement's grace (0.5 s) + 2½ periods of the enable when none came since; a
stop command within 3 periods of the stop
frame; with the controller's interface down, the stop on the bus within 3 periods of its coming up
(nothing the controller sends reaches the bus before). The reference, the attacks and a stop must end their way: the reference and the
forged and unlistened floods converge, a stop stops.

usage: fault_campaign_test.py BIN_DIR SOURCE_DIR OUT [CASE...]"""
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import fault_campaign  # noqa: E402

PERIOD_MS = fault_campaign.PERIOD_MS
# Stale W + ½ periods after the last measurement's arrival, raised at the next step (at most one
# period later), published by it; that step may itself start late on a loaded machine (measured up
# to 11 ms with another job running): W + 2½ periods in all.
WATCHDOG_BOUND_MS = (fault_campaign.WATCHDOG_PERIODS + 2.5) * PERIOD_MS
FIRST_MEASUREMENT_GRACE_MS = 500  # ControllerConfig::first_measurement_grace_us
DIRECT_BOUND_MS = 3 * PERIOD_MS
# The arm node's command watchdog (the Viper 850's command_timeout, 0.25 s, in the arm's own
# integration time: exact to a sub-step), then its next ArmJointPosition (every 20 ms) shows the
# final joints; 4 periods of margin for that frame's scheduling on a loaded machine (measured: 276 ms).
ARM_STOP_BOUND_MS = 250 + 20 + 4 * PERIOD_MS
# And not before: the arm goes on for its command_timeout after the last command it took (it took
# it after the frame was on the bus; its integration step, 2 ms, is the only earlier slack).
ARM_STOP_MIN_MS = 250 - 5
STALE, EMERGENCY_STOP = 1, 7
FAULT_NAMES = {1: "stale measurement", 2: "invalid measurement", 3: "ill-conditioned", 4: "joint limit",
               5: "arm fault", 6: "bus off", 7: "emergency stop", 8: "not configured", 9: "tracking lost"}
MUST_CONVERGE = ("baseline", "forged", "flood_high_priority", "arm_node")
MUST_STOP = ("stop_second_sender", "stop_under_load")
failures = []


def check(condition, what):
    print(("ok   " if condition else "FAIL ") + what)
    if not condition:
        failures.append(what)


def outcome(name, r):
    """(passed, outcome text, reaction text) of one case."""
    if "error" in r or not r.get("servoing"):
        return False, "did not run: " + r.get("error", "never servoing"), ""
    if name == "arm_node_controller_killed":
        # The arm, a process of its own, must stop by its own command watchdog: its joints still
        # from command_timeout after the killed controller's last command on (plus one of its
        # telemetry periods to show it and the bound's scheduling margin), never moving again.
        stopped_ms = r.get("arm_stopped_after_ms")
        watchdog = r.get("arm", {}).get("watchdog stops", 0)
        ok = (stopped_ms is not None and ARM_STOP_MIN_MS <= stopped_ms <= ARM_STOP_BOUND_MS and watchdog >= 1
              and r.get("arm_moved")
              and not r.get("arm_moved_after_restart", True) and not r.get("moved_after_restart", True))
        return ok, (f"the arm stopped by its own watchdog ({watchdog}); restarted controller idle, no motion"
                    if ok else f"arm watchdog stops {watchdog}, moved after restart: {r.get('arm_moved_after_restart')}"), \
            f"arm still {stopped_ms} ms after the last command (bounds {ARM_STOP_MIN_MS}–{ARM_STOP_BOUND_MS:.0f} ms)"
    if name == "controller_restart":
        stopped = r["tracker_status"] == 3 and not r.get("moved_after_restart", True)
        return stopped, (f"tracker stopped: {r['stop_reason']}; restarted controller idle, no motion"
                         if stopped else f"tracker {r['stop_reason']}, moved after restart: {r.get('moved_after_restart')}"), \
            f"last measurement {r.get('tracker_stopped_after_ms')} ms after the kill"
    if r["converged"] and r.get("fault_code") is None:
        return True, f"converged ({r['iterations']} images, {r['final_translation_error_mm']:.2f} mm)", ""
    code = r.get("fault_code")
    if code is None:
        return False, f"neither converged nor stopped ({r['stop_reason']})", ""
    reference = r.get("reference", "its cause")
    bound = {"the last measurement": WATCHDOG_BOUND_MS,
             "the enable (no measurement since)": FIRST_MEASUREMENT_GRACE_MS + 2.5 * PERIOD_MS}.get(reference, DIRECT_BOUND_MS)
    zero, fault = r.get("zero_after_ms"), r.get("fault_after_ms")
    latched = not r.get("moved_after_fault", True)
    # The stop is on the bus once both the fault and a zero velocity are.
    ok = zero is not None and fault is not None and max(zero, fault) <= bound and latched
    return ok, f"safe stop: {FAULT_NAMES.get(code, code)}" + ("" if latched else ", MOVED AFTER IT"), \
        f"{max(fault or 0.0, zero or 0.0):.1f} ms after {reference} (bound {bound:.0f} ms)"


def counted(r):
    c = r.get("counters", {}).get("controller", {})
    parts = [f"{c.get(k, 0)} {k}" for k in ("CRC errors", "authentication failures", "counter jumps", "partial samples")
             if c.get(k, 0)]
    relay = r.get("relay", {})
    for k in ("dropped", "duplicated", "reordered_samples", "forged_samples"):
        if relay.get(k):
            parts.append(f"relay {k.replace('_', ' ')} {relay[k]}")
    for k, v in r.get("injected", {}).items():
        parts.append(f"{k.replace('_', ' ')} {v}")
    return ", ".join(parts) or "-"


def main():
    bin_dir, src, out = sys.argv[1:4]
    names = sys.argv[4:] or list(fault_campaign.CASES)
    os.makedirs(out, exist_ok=True)
    runner = os.path.join(src, "tests", "hil", "with_vcan.sh")
    run = subprocess.run([runner, "--timeout", "1800", "--out", out, "--", sys.executable,
                          os.path.join(HERE, "fault_campaign.py"), bin_dir, src, out] + names)
    if run.returncode == 125:
        print("no CAN environment (with_vcan.sh exit 125)")
        return 1
    check(run.returncode == 0, f"fault_campaign.py ran (exit {run.returncode})")
    results = json.load(open(os.path.join(out, "campaign.json")))
    rows = ["| case | fault | outcome | stop on the bus | counted |", "|---|---|---|---|---|"]
    for name in names:
        r = results.get(name, {"error": "no result"})
        passed, text, reaction = outcome(name, r)
        check(passed, f"{name}: {text} {reaction}")
        if name in MUST_CONVERGE:
            check(r.get("converged", False), f"{name}: converged")
        if name in MUST_STOP:
            check(r.get("fault_code") == EMERGENCY_STOP, f"{name}: the stop from another node was honoured")
        c = r.get("counters", {}).get("controller", {})
        if r.get("iterations") is not None and "measurements" in c:
            check(c["measurements"] <= r["iterations"],
                  f"{name}: the controller took {c['measurements']} measurements, no more than the {r['iterations']} "
                  f"images the tracker sent")
        if name == "forged":
            forged = r.get("relay", {}).get("forged_samples", 0)
            failures_counted = c.get("authentication failures", 0)
            check(forged > 0 and 0 < failures_counted <= forged,
                  f"{name}: {forged} forged samples sent, {failures_counted} counted as authentication failures")
        if name == "forged_interleaved":
            # Each jam discards the real sample after it: no measurement from the first on, the
            # watchdog's stop.
            jams = r.get("injected", {}).get("jamming_half_samples", 0)
            partial = c.get("partial samples", 0)
            check(jams > 0 and 0 < partial and r.get("fault_code") == STALE,
                  f"{name}: {jams} half samples sent, {partial} real samples discarded as partial, "
                  f"the watchdog's stop (fault {r.get('fault_code')})")
        rows.append(f"| `{name}` | {r.get('what', '')} | {text} | {reaction or '-'} | {counted(r)} |")
    with open(os.path.join(out, "campaign.md"), "w") as f:
        f.write("\n".join(rows) + "\n")
    print("\n".join(rows))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
