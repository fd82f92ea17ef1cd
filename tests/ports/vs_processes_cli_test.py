"""vs-controller, vs-tracker and vs-sim --can as a user starts them, on a machine without CAN (this one): --help,
usage errors (exit 2, the message names the option), bad files named (exit 1), and an interface
that cannot be opened reported as such (exit 1) — after every file was read and checked, so a user
learns of a bad file before a missing bus. With CAN, tests/hil runs them for real."""
import os
import struct
import sys
import tempfile
import zlib

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "tools"))
from cli_checks import CliChecks  # noqa: E402

bin_dir, scenario_dir = sys.argv[1], sys.argv[2]
scenario = os.path.join(scenario_dir, "paper_2_2_1_complex_object.yaml")
sitl = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "firmware", "ports", "linux", "sitl.yaml")
key = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "keys", "test.key")


def write_png(path, width, height, pixel):
    """An 8-bit grey PNG, written with zlib alone (no imaging library here)."""
    rows = b"".join(b"\0" + bytes(pixel(x, y) for x in range(width)) for y in range(height))
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0)) +
                chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b""))


c = CliChecks(bin_dir, "vs-controller")
r = c.run("--help")
c.check(r.returncode == 0 and "--mode" in r.stdout and "--replay" in r.stdout and "--config FILE" in r.stdout
        and "--scenario" not in r.stdout, "vs-controller --help: exit 0, options, --config explained")
for args, what in ((["--bogus"], "'--bogus'"), (["--mode", "sometimes"], "--mode"), (["--period-ms", "0"], "--period-ms"),
                   (["--idle-timeout", "-1"], "--idle-timeout"), (["--can"], "--can needs a value"),
                   (["--config"], "--config needs a value"),
                   (["--scenario", scenario], "unknown argument '--scenario'")):
    r = c.run(*args)
    c.check(r.returncode == 2 and what in r.stderr, f"vs-controller {' '.join(args)}: exit 2 naming {what}")
r = c.run("--config", "/nonexistent/controller.yaml", "--can", "vcan0")
c.check(r.returncode == 1 and "/nonexistent/controller.yaml" in r.stderr,
        "vs-controller: a missing configuration file named, exit 1")
with tempfile.TemporaryDirectory() as d:
    for text, where in (("period_ms: 20\nwatchdog_periods: 0\n", "bad.yaml:2: watchdog_periods: "),
                        ("arm: simulated\nhome_deg: [0, -90, 180, 0, 130, 0]\n", "bad.yaml:2: home_deg[4]: "),
                        ("period_ms: 20\nperiod: 10\n", "bad.yaml:2: period: unknown field"),
                        ("arm: [simulated\n", "bad.yaml:1: unterminated '['")):
        bad_config = os.path.join(d, "bad.yaml")
        with open(bad_config, "w") as f:
            f.write(text)
        r = c.run("--config", bad_config, "--can", "nosuchcan0")
        c.check(r.returncode == 1 and where in r.stderr and "nosuchcan0" not in r.stderr,
                f"vs-controller: a bad configuration named with its line and field ({where.strip()}), "
                "before the interface, exit 1")
r = c.run("--config", sitl, "--key", key, "--can", "nosuchcan0")
c.check(r.returncode == 1 and "cannot open CAN interface nosuchcan0" in r.stderr,
        "vs-controller: the configuration read, then an interface that cannot be opened reported, exit 1")
r = c.run("--key", key, "--can", "nosuchcan0")
c.check(r.returncode == 1 and "cannot open CAN interface nosuchcan0" in r.stderr,
        "vs-controller: without --config (the defaults), an interface that cannot be opened reported, exit 1")
# A period the simulated arm's command watchdog would fire in between steps is refused.
r = c.run("--config", sitl, "--key", key, "--period-ms", "300", "--can", "nosuchcan0")
c.check(r.returncode == 1 and "command_timeout" in r.stderr and "nosuchcan0" not in r.stderr,
        "vs-controller --period-ms 300: refused, the simulated arm's command watchdog named, exit 1")
# There is no default key: without one the controller does not start, saying how to give it; a bad
# key file is named with what is wrong, before the interface.
r = c.run("--config", sitl, "--can", "nosuchcan0")
c.check(r.returncode == 1 and "no bus key" in r.stderr and "--key FILE" in r.stderr and "nosuchcan0" not in r.stderr,
        "vs-controller: without a key, refused before the interface, exit 1")
with tempfile.TemporaryDirectory() as d:
    for text, why, mode in (("00112233445566778899aabbccddeeff00\n", "expected 32 hex digits", 0o600),
                            ("00000000 00000000 00000000 00000000\n", "all-zero key", 0o600),
                            ("0011223344556677889gaabbccddeeff\n", "'g' is not a hex digit", 0o600),
                            ("00112233445566778899aabbccddeeff\n", "others may write it", 0o666)):
        bad_key = os.path.join(d, "bad.key")
        with open(bad_key, "w") as f:
            f.write(text)
        os.chmod(bad_key, mode)
        r = c.run("--key", bad_key, "--config", sitl, "--can", "nosuchcan0")
        c.check(r.returncode == 1 and "bad.key: " in r.stderr and why in r.stderr and "nosuchcan0" not in r.stderr,
                f"vs-controller: a key file refused ({why}), naming it, exit 1")
    r = c.run("--key", os.path.join(d, "missing.key"), "--can", "nosuchcan0")
    c.check(r.returncode == 1 and "missing.key: cannot read the key file" in r.stderr,
            "vs-controller: a missing key file named, exit 1")
with tempfile.TemporaryDirectory() as d:
    bad = os.path.join(d, "capture.log")
    with open(bad, "w") as f:
        f.write("(1.000000) vcan0 123#00\nthis is not a candump line\n")
    r = c.run("--replay", bad, "--config", sitl, "--key", key)
    c.check(r.returncode == 1 and "capture.log:2" in r.stderr, "vs-controller --replay: a malformed capture names its line")
    # A capture that is not there, a directory, a device and a line without end: each refused with
    # one line naming it (a missing file or a directory once replayed to "identical").
    long_line = os.path.join(d, "long.log")
    with open(long_line, "w") as f:
        f.write("(1.000000) vcan0 123#00\n" + "(" * 100000 + "\n")
    for path, why in ((os.path.join(d, "missing.log"), "no such file"), (d, "not a regular file"),
                      ("/dev/zero", "not a regular file"), (long_line, "long.log:2: a line longer than 256")):
        r = c.run("--replay", path, "--config", sitl, "--key", key, "--quiet")
        c.check(r.returncode == 1 and why in r.stderr and "identical" not in r.stderr and r.stderr.count("\n") == 1,
                f"vs-controller --replay {os.path.basename(path)}: refused ({why}), exit 1: {r.stderr.strip()}")
    empty = os.path.join(d, "empty.log")
    open(empty, "w").close()
    r = c.run("--replay", empty, "--config", sitl, "--key", key, "--quiet")
    c.check(r.returncode == 0 and "0 frames captured from the controller, 0 sent now: identical" in r.stderr,
            "vs-controller --replay: an empty capture replays to nothing")

t = CliChecks(bin_dir, "vs-tracker")
t.passed, t.failures = c.passed, c.failures
r = t.run("--help")
t.check(r.returncode == 0 and "--images" in r.stdout and "--desired-image" in r.stdout and "--settings" in r.stdout,
        "vs-tracker --help: exit 0")
with tempfile.TemporaryDirectory() as d:
    settings = os.path.join(d, "tracker.yaml")
    with open(settings, "w") as f:
        f.write("%YAML:1.0\n---\ncamera: { px: 600, py: 600, u0: 319.5, v0: 239.5, width: 640, height: 480 }\n"
                "measurement: dense\ncontroller: { desired_depth: 0.5, first_invariant: c6, second_invariant: c7 }\n")
    images = os.path.join(d, "image%04d.png")
    for args, what in (([], "--settings"), (["--settings", settings], "image source"),
                       (["--settings", settings, "--images", images, "--mode", "x"], "--mode"),
                       (["--settings", settings, "--images", images, "--rate", "-3"], "--rate"),
                       (["--settings", settings, "--images", images], "--desired-image"),
                       (["--settings", settings, "--images", "a%d.png", "--video", "b.mp4"], "one image source"),
                       (["--settings", settings, "--images", images, "--watchdog-periods", "0"], "--watchdog-periods"),
                       # The pattern is parsed, never a printf format: one integer conversion.
                       (["--settings", settings, "--images", os.path.join(d, "image%s.png")], "other than %d"),
                       (["--settings", settings, "--images", os.path.join(d, "image0000.png")], "no conversion"),
                       (["--scenario", settings], "'--scenario'")):
        r = t.run(*args)
        t.check(r.returncode == 2 and what in r.stderr, f"vs-tracker {' '.join(args)}: exit 2 naming {what}")
    missing = os.path.join(d, "desired.png")
    r = t.run("--settings", "/nonexistent/tracker.yaml", "--images", images, "--desired-image", missing)
    t.check(r.returncode == 1 and "/nonexistent/tracker.yaml" in r.stderr, "vs-tracker: a missing settings file named, exit 1")
    for text, field in (("controller: { desired_depth: 0.5, gain: -1 }\n", "controller.gain"),
                        ("controller: { gain: 1 }\n", "controller.desired_depth"),
                        ("measurement: points\ncontroller: { desired_depth: 0.5 }\n", "measurement"),
                        ("measurement: pose\n", "pose.model"),
                        ("controller: { desired_depth: 0.5 }\ncolour: red\n", "colour")):
        bad = os.path.join(d, "bad.yaml")
        with open(bad, "w") as f:
            f.write("%YAML:1.0\n---\n" + text)
        r = t.run("--settings", bad, "--images", images, "--desired-image", missing)
        t.check(r.returncode == 1 and "bad.yaml: " + field in r.stderr, f"vs-tracker: a bad settings file names {field}, exit 1")
    r = t.run("--settings", settings, "--images", images, "--desired-image", missing)
    t.check(r.returncode == 1 and "desired.png" in r.stderr, "vs-tracker: an unreadable desired image named, exit 1")
    write_png(missing, 640, 480, lambda x, y: 220 if 250 < x < 390 and 180 < y < 300 else 30)
    r = t.run("--settings", settings, "--images", images, "--desired-image", missing)
    t.check(r.returncode == 1 and "cannot open images" in r.stderr, "vs-tracker: an image sequence that is not there, exit 1")
    write_png(os.path.join(d, "image0000.png"), 640, 480, lambda x, y: 220 if 260 < x < 400 and 170 < y < 290 else 30)
    r = t.run("--settings", settings, "--images", images, "--desired-image", missing, "--can", "nosuchcan0",
              "--key", key)
    t.check(r.returncode == 1 and "cannot open CAN interface nosuchcan0" in r.stderr,
            "vs-tracker: files read and checked, then the interface reported, exit 1")
    r = t.run("--settings", settings, "--images", images, "--desired-image", missing, "--can", "nosuchcan0")
    t.check(r.returncode == 1 and "no bus key" in r.stderr and "nosuchcan0" not in r.stderr,
            "vs-tracker: without --key, refused before the interface, exit 1")

s = CliChecks(bin_dir, "vs-sim")
s.passed, s.failures = t.passed, t.failures
with tempfile.TemporaryDirectory() as d:
    r = s.run(scenario, "--can", "nosuchcan0", "--key", key, "--quiet", "--out", d)
    s.check(r.returncode == 1 and "cannot open CAN interface nosuchcan0" in r.stderr,
            "vs-sim --can: the scenario read, then the interface reported, exit 1")
r = s.run(scenario, "--mode", "sometimes")
s.check(r.returncode == 2 and "--mode" in r.stderr, "vs-sim --mode sometimes: exit 2 naming --mode")
s.finish()
