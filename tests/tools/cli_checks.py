"""What every command-line test of vservo's tools needs: run a tool of BIN_DIR, record named
checks as they pass or fail (one line each, as a user reads a log), and exit non-zero if any
failed."""
import os
import subprocess
import sys


class CliChecks:
    def __init__(self, bin_dir, tool):
        self.bin_dir = bin_dir
        self.tool = tool
        self.passed = []
        self.failures = []

    def check(self, condition, what):
        print(("ok   " if condition else "FAIL ") + what)
        (self.passed if condition else self.failures).append(what)

    def run(self, *args, env=None):
        return subprocess.run([os.path.join(self.bin_dir, self.tool), *args], capture_output=True, text=True, env=env)

    def finish(self):
        print(f"{len(self.passed)} passed, {len(self.failures)} failed")
        sys.exit(1 if self.failures else 0)
