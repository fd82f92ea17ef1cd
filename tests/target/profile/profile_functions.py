#!/usr/bin/env python3
"""Instructions per function of a target image, from QEMU's translation and execution logs.

QEMU (-d in_asm,exec,nochain) logs each translated block's instructions once and each execution
of a block; a block's instructions are charged to the function (from the image's symbols, nm)
that holds its first instruction. With --inclusive a block is also charged to every function
below it on the call stack, which the trace gives: a block at a function's first instruction is a
call, a block back in a function lower on the stack is a return to it. With --baseline, a second image's counts are subtracted and
the difference divided by --steps: instructions per profiled step, per function.

  profile_functions.py --qemu "qemu-system-arm -M mps2-an385 ..." --nm arm-none-eabi-nm \
      --steps 20 profile.elf --baseline profile0.elf
"""
import argparse
import bisect
import collections
import re
import shlex
import subprocess
import tempfile

BLOCK = re.compile(r"^IN: ")
INSN = re.compile(r"^0x([0-9a-f]+):")
TRACE = re.compile(r"^Trace \d+: 0x[0-9a-f]+ \[[0-9a-f]+/([0-9a-f]+)/")


def symbols(nm, elf):
    out = subprocess.run([nm, "-C", "-n", "--defined-only", elf], check=True, capture_output=True, text=True).stdout
    starts, names = [], []
    for line in out.splitlines():
        parts = line.split(" ", 2)
        if len(parts) == 3 and parts[1] in "tTwW":
            starts.append(int(parts[0], 16) & ~1)
            names.append(parts[2])
    return starts, names


class CallStack:
    """The functions a trace of blocks is inside, innermost last (--inclusive)."""

    def __init__(self):
        self.frames = []

    def enter(self, function, at_entry):
        if at_entry:
            self.frames.append(function)
        elif function in self.frames:
            while self.frames[-1] != function:
                self.frames.pop()
        elif self.frames:
            self.frames[-1] = function  # a jump into a function's body: a tail call
        else:
            self.frames.append(function)
        return set(self.frames)


def per_function(qemu, nm, elf, inclusive=False):
    starts, names = symbols(nm, elf)
    sizes, counts = {}, collections.Counter()
    trace = []
    with tempfile.NamedTemporaryFile(suffix=".log") as log:
        cmd = shlex.split(qemu) + ["-d", "in_asm,exec,nochain", "-D", log.name, "-kernel", elf]
        subprocess.run(cmd, check=False, stdout=subprocess.DEVNULL)
        block, n = None, 0
        with open(log.name, errors="replace") as f:
            for line in f:
                m = INSN.match(line)
                if m:
                    if block is None:
                        block = int(m.group(1), 16)
                    n += 1
                    continue
                if block is not None and n:
                    sizes[block] = n
                block, n = None, 0
                t = TRACE.match(line)
                if t:
                    pc = int(t.group(1), 16)
                    counts[pc] += 1
                    if inclusive:
                        trace.append(pc)
    by_function = collections.Counter()
    if inclusive:
        stack = CallStack()
        for pc in trace:
            i = bisect.bisect_right(starts, pc) - 1
            for function in stack.enter(i, i >= 0 and starts[i] == pc):
                by_function[names[function] if function >= 0 else hex(pc)] += sizes.get(pc, 1)
        return by_function
    for pc, times in counts.items():
        i = bisect.bisect_right(starts, pc) - 1
        by_function[names[i] if i >= 0 else hex(pc)] += times * sizes.get(pc, 1)
    return by_function


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--qemu", required=True, help="QEMU command line without -kernel")
    p.add_argument("--nm", required=True)
    p.add_argument("--steps", type=int, default=1)
    p.add_argument("--baseline", help="image with no profiled steps, subtracted")
    p.add_argument("--top", type=int, default=40)
    p.add_argument("--inclusive", action="store_true", help="charge callees' instructions to their callers too")
    p.add_argument("elf")
    a = p.parse_args()
    counts = per_function(a.qemu, a.nm, a.elf, a.inclusive)
    if a.baseline:
        counts.subtract(per_function(a.qemu, a.nm, a.baseline, a.inclusive))
    steps_counts = per_function(a.qemu, a.nm, a.elf) if a.inclusive else counts
    if a.inclusive and a.baseline:
        steps_counts.subtract(per_function(a.qemu, a.nm, a.baseline))
    total = sum(steps_counts.values()) / a.steps
    print(f"total {total:.0f} instructions per step")
    for name, n in sorted(counts.items(), key=lambda kv: -kv[1])[: a.top]:
        print(f"{n / a.steps:10.0f} {100 * n / a.steps / total:5.1f}%  {name[:150]}")


if __name__ == "__main__":
    main()
