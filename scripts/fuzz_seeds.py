#!/usr/bin/env python3
"""Writes the fuzzers' seed corpora (tests/fuzz/corpus/<target>/) from the project's real inputs.

Usage: scripts/fuzz_seeds.py [EXAMPLE_LOG]
EXAMPLE_LOG is the output of `build/bin/vs-dbc --example-log` (one sample of every message; default:
run build/bin/vs-dbc). The file-reading targets take files as they are (scenarios, sitl.yaml, the
Viper 850 parameters, camera files), the candump target candump logs, and the frame-level targets
their own record format (tests/fuzz/byte_reader.hpp: one byte per choice, integers little-endian),
written here from the same frames or as short scripted sessions (a pose servo, a moment servo in
either law), so that every seed is a real input; and the controller's regression inputs
(tests/fuzz/regressions/). Deterministic: running it again writes the same files.
"""
import os
import re
import struct
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CORPUS = os.path.join(ROOT, "tests", "fuzz", "corpus")
LINE = re.compile(r"^\((\d+)\.(\d{6})\) (\S+) ([0-9A-Fa-f]{3})#([0-9A-Fa-f]*)\s*$")

# The catalogue's identifiers in the order of protocol::MessageIndex (message_catalogue.hpp).
MESSAGE_IDS = [0x010, 0x020, 0x100, 0x110, 0x120, 0x180, 0x190, 0x200, 0x201, 0x202, 0x203, 0x210, 0x220,
               0x300, 0x310, 0x011, 0x021, 0x012, 0x022, 0x191]
# The controller fuzzer's kInputs (controller_input_fuzz.cpp), same order.
INPUT_IDS = [0x010, 0x200, 0x201, 0x202, 0x203, 0x210, 0x220, 0x100, 0x110, 0x120, 0x011, 0x012]
SESSION_ANNOUNCE_ID = 0x021


def frames_of(path):
    out = []
    with open(path) as f:
        for line in f:
            m = LINE.match(line)
            if m:
                out.append((int(m.group(4), 16), bytes.fromhex(m.group(5))))
    return out


def lines_of(path, count, start=0):
    with open(path) as f:
        lines = [l for l in f if LINE.match(l)]
    return "".join(lines[start:start + count])


def write(target, name, data):
    os.makedirs(os.path.join(CORPUS, target), exist_ok=True)
    mode = "wb" if isinstance(data, bytes) else "w"
    with open(os.path.join(CORPUS, target, name), mode) as f:
        f.write(data)


def session_of(frames):
    """The last session a controller announced in these frames (0 if none): SessionLow and
    SessionHigh, bytes 2-5 of the announcement's frame 0."""
    session = 0
    for can_id, data in frames:
        if can_id == SESSION_ANNOUNCE_ID and len(data) == 8 and data[1] & 0x0F == 0:
            session = struct.unpack("<I", data[2:6])[0]
    return session


# --- sample_assembler: the receivers' MaxDeltaCounter choice and session (the frames' own, so that
# their authenticators verify: the harness's key is the tests' key), then (message, kind 0 = raw,
# flag 0 = the message's id, length, bytes) records ---
def assembler_records(frames, max_delta_choice=1):
    out = bytearray([max_delta_choice]) + struct.pack("<Q", session_of(frames))
    for can_id, data in frames:
        if can_id not in MESSAGE_IDS:
            continue
        out += bytes([MESSAGE_IDS.index(can_id), 0, 0, len(data)]) + data
    return bytes(out)


# --- controller_input: Harness::run's records ---
def header(max_delta=2, watchdog=3):
    # The random source's seed, the configuration (counter tolerance, watchdog, frames per step,
    # filters), the link's session nonce, then a step: the controller announces the session.
    return struct.pack("<Q", 0x5EED) + bytes([max_delta - 1, watchdog - 1, 0, 0]) + struct.pack("<Q", 0xA11CE5) + step()


def step(timing=0):
    return bytes([0, timing])


def next_counter():
    # counter_for: the next one; freshness: the next one; not forged; send: the whole sample
    return bytes([0, 0, 0, 1])


def fuzzed_sample(input_index, short_codes):
    out = bytes([3, input_index])
    for code in short_codes:
        out += bytes([1, code])
    return out + next_counter()


def select_mode(mode, moment_law=0):
    # ServoMode, ObjectSymmetry, InteractionModel, FirstInvariant, SecondInvariant, FeedForward, MomentLaw
    return fuzzed_sample(1, [mode, 0, 2, 0, 0, 0, moment_law])


def command(code):
    return bytes([4, code]) + next_counter()


def pose(translation, theta_u, desired):
    out = bytes([6])
    for t, r in zip(translation, theta_u):
        out += bytes([t, r])
    return out + bytes([250, 5]) + struct.pack("<H", 300) + bytes([1 if desired else 0]) + next_counter()


def polygon(points, desired):
    out = bytes([5, len(points) - 3])
    for x, y in points:
        out += bytes([x, y])
    return out + bytes([1 if desired else 0]) + next_counter()


def controller_pose_servo():
    seed = header() + select_mode(2) + pose((128, 128, 90), (128, 128, 128), True)
    seed += pose((140, 120, 100), (135, 125, 128), False) + command(1) + step()
    for k in range(12):
        seed += pose((140 - k, 120 + k, 100 - k), (135 - k // 2, 125 + k // 2, 128), False) + step()
    return seed + command(2) + step()


def controller_moment_servo(moment_law):
    # A non-symmetric pentagon: a symmetric object has no invariants to servo its rotation on.
    shape = [(80, 90), (170, 80), (160, 150), (120, 175), (85, 160)]
    seed = header() + select_mode(1, moment_law) + polygon(shape, True)
    for k in range(12):
        moved = [(x + 6 - k // 2, y + 4 - k // 3) for x, y in shape]
        seed += polygon(moved, False) + (command(1) if k == 0 else b"") + step()
    return seed + command(3) + step() + command(4) + step()


def controller_limits_lowered_while_servoing():
    # Pose servo, then SetLimits to 1 mm/s and 1 mrad/s (codes 10) while servoing, then a step with
    # no new measurement: the twist held from the previous step is above the new limits.
    seed = header() + select_mode(2) + pose((128, 128, 90), (128, 128, 128), True)
    seed += pose((160, 110, 100), (140, 120, 128), False) + command(1) + step()
    seed += pose((160, 110, 100), (140, 120, 128), False) + step()
    return seed + fuzzed_sample(3, [10, 10, 200]) + step()


def controller_raw(frames):
    # Frames of another session: the controller counts them as authentication failures.
    seed = bytearray(header())
    for can_id, data in frames:
        if can_id in INPUT_IDS:
            seed += bytes([2, 0, INPUT_IDS.index(can_id), len(data)]) + data
        if can_id == 0x120:  # the tracker's status ends an image: a step
            seed += step()
    return bytes(seed)


# --- slcan: a filter choice (0: none), then the bytes a host writes to the adapter ---
def slcan_stream(frames):
    text = "\0S8\rO\r"
    for can_id, data in frames:
        text += "t%03X%d%s\r" % (can_id, len(data), data.hex().upper())
    return text + "V\rF\rC\r"


def main():
    if len(sys.argv) > 1:
        with open(sys.argv[1]) as f:
            example_text = f.read()
    else:
        example_text = subprocess.run([os.path.join(ROOT, "build", "bin", "vs-dbc"), "--example-log"],
                                      check=True, capture_output=True, text=True).stdout
    example_path = os.path.join(CORPUS, "candump", "example.log")
    write("candump", "example.log", example_text)
    replay = os.path.join(ROOT, "tests", "data", "replay")
    lockstep = os.path.join(replay, "lockstep_paper_2_2_1.log")
    float_log = os.path.join(replay, "moment_servo_float.log")
    write("candump", "lockstep_head.log", lines_of(lockstep, 40))
    write("candump", "moment_servo_float_head.log", lines_of(float_log, 40))

    example = frames_of(example_path)
    lockstep_frames = frames_of(lockstep)
    write("sample_assembler", "example", assembler_records(example))
    write("sample_assembler", "lockstep_head", assembler_records(lockstep_frames[:60]))
    write("sample_assembler", "moment_servo_float_head", assembler_records(frames_of(float_log)[:60], 0))

    write("controller_input", "pose_servo", controller_pose_servo())
    write("controller_input", "moment_servo_decoupled", controller_moment_servo(0))
    write("controller_input", "moment_servo_plane_pose", controller_moment_servo(1))
    write("controller_input", "lockstep_head", controller_raw(lockstep_frames[:120]))
    regressions = os.path.join(ROOT, "tests", "fuzz", "regressions", "controller_input")
    os.makedirs(regressions, exist_ok=True)
    with open(os.path.join(regressions, "held_twist_above_lowered_limits"), "wb") as f:
        f.write(controller_limits_lowered_while_servoing())

    write("slcan", "example", slcan_stream(example[:20]))
    write("slcan", "lockstep_head", slcan_stream(lockstep_frames[:20]))
    write("slcan", "commands", "\x01S6\rO\rV\rF\rT123456784DEADBEEF\rr1230\rC\rC\rX\r\n")

    for name in ("paper_2_2_1_complex_object.yaml", "paper_3_pose_positioning.yaml", "point_set.yaml",
                 "plate_with_holes.yaml", "paper_3_pose_occlusion_lighting.yaml"):
        with open(os.path.join(ROOT, "scenarios", name)) as f:
            write("scenario", name, f.read())
    with open(os.path.join(ROOT, "firmware", "ports", "linux", "sitl.yaml")) as f:
        write("controller_settings", "sitl.yaml", f.read())
    with open(os.path.join(ROOT, "hal", "simulated_arm", "viper850.yaml")) as f:
        write("controller_settings", "viper850.yaml", f.read())
    # The camera file of OpenCV's calibration sample that the camera test reads, and the same camera
    # as save_camera_intrinsics writes it (8 coefficients, a row matrix).
    with open(os.path.join(ROOT, "tests", "unit", "camera_intrinsics_test.cpp")) as f:
        good = re.search(r'kGood = R"\((.*?)\)";', f.read(), re.S).group(1)
    write("camera", "opencv_calibration.yaml", good)
    write("camera", "saved.yml", "%YAML:1.0\n---\nimage_width: 1280\nimage_height: 960\n"
          "camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
          "   data: [ 1200., 0., 640., 0., 1190., 480., 0., 0., 1. ]\n"
          "distortion_coefficients: !!opencv-matrix\n   rows: 1\n   cols: 8\n   dt: d\n"
          "   data: [ -0.2, 0.05, 1.e-3, -2.e-3, 0., 0.01, 0., 0. ]\n")
    write("controller_settings", "bus_only.yaml",
          "period_ms: 10\narm: bus_only\nhome_deg: [0, -90, 180, 0, 60, 0]\ncontrol_law: { gain: 0.5 }\n")


if __name__ == "__main__":
    main()
