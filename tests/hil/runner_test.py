#!/usr/bin/env python3
"""The HIL runner's own tests (tests/hil/with_vcan.sh, docs/hil.md), one behaviour per subcommand.

usage: runner_test.py can_exchange|exit_status|infrastructure_retry RUNNER OUT_DIR [RUNNER_OPTION...]

can_exchange  frames sent with cansend on the runner's vcan0 reach candump, exactly and in order,
              and the log candump writes into OUT_DIR is visible on the host.
exit_status   a failing command's exit status (7) comes back; its stdout and stderr reach the
              caller's stdout and stderr separately; it runs in the caller's working directory,
              with the caller's variables, even when paths contain spaces and dots.
infrastructure_retry  QEMU dying of a signal before the job starts (a wrapper that crashes on its
              first call, VSERVO_VM_QEMU) is reported as an infrastructure failure and the boot
              retried once: the job runs exactly once and its exit status comes back.
"""
import os
import pathlib
import re
import subprocess
import sys

HERE = pathlib.Path(__file__).resolve().parent
# can_exchange.sh sends these after its marker frame 7FF#, in this order.
EXPECTED_FRAMES = ["123#DEADBEEF", "1F334455#0011223344556677", "000#", "321#R"]
MARKER = "7FF#"


def fail(message):
    print(f"FAIL: {message}", file=sys.stderr)
    sys.exit(1)


def run(runner, options, command, cwd=None, env=None):
    result = subprocess.run([runner, *options, "--", *command], cwd=cwd, env=env, capture_output=True, text=True)
    sys.stdout.write(result.stdout)
    sys.stderr.write(result.stderr)
    return result


def can_exchange(runner, out_dir, options):
    result = run(runner, ["--out", str(out_dir), *options], [str(HERE / "can_exchange.sh"), str(out_dir)])
    if result.returncode != 0:
        fail(f"can_exchange.sh exited with {result.returncode}")
    log = out_dir / "candump.log"
    if not log.is_file():
        fail(f"{log} does not exist on the host")
    # candump -L: "(seconds.micros) vcan0 ID#DATA" per frame.
    frames = []
    for line in log.read_text().splitlines():
        match = re.fullmatch(r"\(\d+\.\d{6}\) (\S+) (\S+)", line)
        if not match:
            fail(f"{log}: not a candump -L line: {line!r}")
        if match.group(1) != "vcan0":
            fail(f"{log}: frame on {match.group(1)}, not vcan0: {line!r}")
        frames.append(match.group(2))
    # The marker is sent until candump shows it, so it may appear more than once, and only first.
    payload = [f for f in frames if f != MARKER]
    if not frames or frames[0] != MARKER or payload != EXPECTED_FRAMES:
        fail(f"candump logged {frames}, expected {MARKER} (one or more times) then {EXPECTED_FRAMES}")
    print(f"ok: candump received {EXPECTED_FRAMES} after {len(frames) - len(payload)} marker frame(s)")


def exit_status(runner, out_dir, options):
    # Spaces and dots in both the output and the working directory: these reach the VM through the
    # job script, never the kernel command line.
    out = out_dir / "out dir.with dots"
    cwd = out_dir / "work dir.d"
    cwd.mkdir(parents=True, exist_ok=True)
    env = dict(os.environ, VSERVO_RUNNER_PROBE="a value with spaces; and $dollars")
    script = 'echo "to stdout"; echo "to stderr" >&2; pwd; echo "probe=$VSERVO_RUNNER_PROBE"; ' \
             'echo written > "$1/file"; exit 7'
    result = run(runner, ["--out", str(out), *options], ["sh", "-c", script, "sh", str(out)], cwd=cwd, env=env)
    if result.returncode != 7:
        fail(f"exit status {result.returncode}, expected the command's 7")
    stdout_lines = result.stdout.splitlines()
    expected_stdout = ["to stdout", str(cwd.resolve()), "probe=" + env["VSERVO_RUNNER_PROBE"]]
    if stdout_lines != expected_stdout:
        fail(f"stdout {stdout_lines}, expected exactly {expected_stdout}")
    if "to stderr" not in result.stderr.splitlines():
        fail("the command's stderr line did not reach stderr")
    written = out / "file"
    if not written.is_file() or written.read_text() != "written\n":
        fail(f"{written}, written by the command, is not on the host with its content")
    print("ok: exit status 7, stdout and stderr apart, working directory and variables passed")


def infrastructure_retry(runner, out_dir, options):
    wrapper = out_dir / "qemu-crashing-once.sh"
    marker = out_dir / "qemu-crashed"
    marker.unlink(missing_ok=True)
    wrapper.write_text("#!/bin/sh\n"
                       f"if [ ! -e '{marker}' ]; then : > '{marker}'; kill -SEGV $$; fi\n"
                       'exec qemu-system-x86_64 "$@"\n')
    wrapper.chmod(0o755)
    runs = out_dir / "job-runs"
    runs.unlink(missing_ok=True)
    env = dict(os.environ, VSERVO_VM_QEMU=str(wrapper))
    result = run(runner, ["--out", str(out_dir), *options], ["sh", "-c", f"echo run >> '{runs}'; exit 5"], env=env)
    if result.returncode != 5:
        fail(f"exit status {result.returncode}, expected the job's 5 after one retried boot")
    if "INFRASTRUCTURE FAILURE: QEMU died (exit status 139) before the job started" not in result.stderr:
        fail("the crashed boot was not reported as an infrastructure failure")
    if not runs.is_file() or runs.read_text() != "run\n":
        fail(f"the job ran {runs.read_text().count('run') if runs.is_file() else 0} times, expected once")
    print("ok: QEMU's crash before the job reported as an infrastructure failure, the boot retried, the job run once")


def main():
    if len(sys.argv) < 4 or sys.argv[1] not in ("can_exchange", "exit_status", "infrastructure_retry"):
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    test, options = sys.argv[1], sys.argv[4:]
    runner, out_dir = str(pathlib.Path(sys.argv[2]).resolve()), pathlib.Path(sys.argv[3]).resolve()
    out_dir.mkdir(parents=True, exist_ok=True)
    {"can_exchange": can_exchange, "exit_status": exit_status,
     "infrastructure_retry": infrastructure_retry}[test](runner, out_dir, options)


if __name__ == "__main__":
    main()
