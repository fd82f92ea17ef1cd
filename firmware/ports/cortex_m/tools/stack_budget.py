#!/usr/bin/python3
"""Worst-case stack of a Cortex-M image: of thread mode (reset → main → the control step) and of
every exception handler in its vector table, and their sum at the deepest preemption, against a
budget in bytes. Standard library only.

Frames and calls of the project's code come from GCC's -fcallgraph-info=su files (*.ci, VCG: one
node per function with "N bytes (static)", one edge per call site). The C and C++ libraries are not
compiled with it: their functions' frames and calls are read from the image's disassembly
(prologue pushes, vpush, `sub sp`; `bl`/`b.w` to a symbol). An indirect call (virtual function,
function pointer) is charged the deepest of the functions that can be called there, a bound that
needs no knowledge of which object is behind a pointer: refined per call site: the .ci edge names the call's source position, and the function
called there (a `do_…` hook of a HAL interface, say) is charged the deepest virtual function of
that name. A dynamic frame (alloca, VLA) or recursion is an error: no bound exists.

Exception entry stacks 8 words, 26 with the FP context (ARM DDI 0403, B1.5.7), plus 4 bytes of
alignment: 108 bytes per preemption level. Levels: thread; the configurable-priority handlers (all
at the reset priority 0, so none preempts another); HardFault (−1); NMI (−2).

Usage: stack_budget.py --elf IMAGE.elf --objdump arm-none-eabi-objdump --budget BYTES CI_DIR...
Exit status 0 within budget, 1 above it, 2 for bad input (named).
"""
import argparse
import os
import re
import subprocess
import sys

EXCEPTION_FRAME = 26 * 4 + 4
NODE = re.compile(r'node: \{ title: "([^"]*)" label: "([^"]*)"')
EDGE = re.compile(r'edge: \{ sourcename: "([^"]*)" targetname: "([^"]*)"(?: label: "([^"]*)")?')
FRAME = re.compile(r'\\n(\d+) bytes \(([a-z,]+)\)')
INDIRECT = "__indirect_call"


class StackError(Exception):
    pass


def symbol(title):
    # Functions defined in a translation unit are titled "path:mangled", external ones "mangled",
    # functions with an assembler name (asm("main")) "*name".
    name = title.rsplit(":", 1)[-1] if title.startswith("/") else title
    return name.lstrip("*")


def read_callgraphs(directories):
    frames, calls, virtual = {}, {}, set()
    files = [os.path.join(root, f) for d in directories for root, _, names in os.walk(d) for f in names
             if f.endswith(".ci")]
    if not files:
        raise StackError("no .ci files under " + ", ".join(directories) + " (built with -fcallgraph-info=su?)")
    for path in files:
        with open(path, encoding="utf-8") as f:
            text = f.read()
        for title, label in NODE.findall(text):
            name = symbol(title)
            m = FRAME.search(label)
            if m is None:
                continue  # declared here, defined elsewhere
            if m.group(2) not in ("static", "dynamic,bounded"):
                raise StackError(f"{path}: {name} has a {m.group(2)} frame: no bound")
            frames[name] = max(frames.get(name, 0), int(m.group(1)))
            calls.setdefault(name, set())
            if label.startswith("virtual "):
                virtual.add(name)
        for source, target, site in EDGE.findall(text):
            if target == INDIRECT and site:
                target = INDIRECT + "@" + site
            calls.setdefault(symbol(source), set()).add(symbol(target))
    return frames, calls, virtual, labels_of(files)


def labels_of(files):
    labels = {}
    for path in files:
        with open(path, encoding="utf-8") as f:
            for title, label in NODE.findall(f.read()):
                labels.setdefault(symbol(title), label.split("\\n")[0])
    return labels


def called_name(site):
    """The name of the function called at "file:line:col"; None for a call through a function pointer."""
    path, line, col = site.rsplit(":", 2)
    try:
        with open(path, encoding="utf-8") as f:
            text = f.read().splitlines()[int(line) - 1]
    except (OSError, IndexError, ValueError):
        raise StackError(f"indirect call at {site}: cannot read the call site")
    before = text[: int(col) - 1]  # GCC places the call at its argument list's '('
    if re.search(r"\(\*\w+\)\s*$", before):
        return None  # through a plain function pointer
    m = re.search(r"(\w+)\s*$", before)
    if m is None:
        raise StackError(f"indirect call at {site}: no function name at the call site: {text.strip()}")
    return m.group(1)


PUSH = re.compile(r"\t(?:push(?:\.w)?|stmdb(?:\.w)?\tsp!,)\s*\{([^}]*)\}")
VPUSH = re.compile(r"\tvpush\s*\{([^}]*)\}")
SUB_SP = re.compile(r"\tsub(?:\.w|w)?\tsp, (?:sp, )?#(\d+)")
CALL = re.compile(r"\t(?:bl|b\.w|b)\t[0-9a-f]+ <([^>+]+)>")
BLX_REG = re.compile(r"\tblx\tr\d+")
FUNCTION = re.compile(r"^[0-9a-f]+ <([^>]+)>:$")


def register_count(registers):
    count = 0
    for part in registers.split(","):
        part = part.strip()
        if "-" in part:
            lo, hi = (int(re.sub(r"\D", "", r)) for r in part.split("-"))
            count += hi - lo + 1
        elif part:
            count += 1
    return count


def read_disassembly(elf, objdump):
    """Frames and calls of every function of the image, from its disassembly."""
    try:
        text = subprocess.run([objdump, "-d", elf], check=True, capture_output=True, text=True).stdout
    except (OSError, subprocess.CalledProcessError) as e:
        raise StackError(f"{elf}: cannot disassemble with {objdump}: {e}")
    frames, calls, current = {}, {}, None
    for line in text.splitlines():
        m = FUNCTION.match(line)
        if m:
            current = m.group(1)
            frames[current], calls[current] = 0, set()
            continue
        if current is None:
            continue
        if (m := PUSH.search(line)):
            frames[current] += 4 * register_count(m.group(1))
        elif (m := VPUSH.search(line)):
            size = 8 if "d" in m.group(1) else 4
            frames[current] += size * register_count(m.group(1))
        elif (m := SUB_SP.search(line)):
            frames[current] += int(m.group(1))
        elif (m := CALL.search(line)):
            if m.group(1) != current:
                calls[current].add(m.group(1))
        elif BLX_REG.search(line):
            calls[current].add(INDIRECT)
    return frames, calls


def add_aliases(disassembly, symbols):
    """The disassembly labels an address with one of its symbols; libgcc gives several of its
    functions a second name at the same address (ARMv6-M's __aeabi_uidiv is __udivsi3, called by the
    compiler under the first name, labelled by objdump with the second). Every function symbol at a
    labelled address gets that label's frame and calls."""
    frames, calls = disassembly
    for group in symbols.values():
        label = next((name for name in group if name in frames), None)
        if label is None:
            continue
        for name in group:
            if name not in frames:
                frames[name], calls[name] = frames[label], calls[label]
    return frames, calls


def section_words(elf, objdump, section):
    text = subprocess.run([objdump, "-s", "-j", section, elf], capture_output=True, text=True).stdout
    words = []
    for line in text.splitlines():
        m = re.match(r"^ [0-9a-f]{4,8} ((?:[0-9a-f]{8} ?){1,4})", line)
        if m:
            words += [int.from_bytes(bytes.fromhex(w), "little") for w in m.group(1).split()]
    return words


def vector_table(elf, objdump):
    words = section_words(elf, objdump, ".vectors")
    if len(words) < 16:
        raise StackError(f"{elf}: no vector table in section .vectors")
    return words


def function_symbols(elf, objdump):
    """Every function symbol's names by address (the Thumb bit cleared), in the symbol table's order."""
    text = subprocess.run([objdump, "-t", elf], check=True, capture_output=True, text=True).stdout
    out = {}
    for line in text.splitlines():
        parts = line.split()
        if len(parts) >= 6 and "F" in parts[2:4]:
            out.setdefault(int(parts[0], 16) & ~1, []).append(parts[-1])
    return out


class Graph:
    def __init__(self, ci, disassembly):
        self.frames, self.calls, virtual, self.labels = ci
        asm_frames, asm_calls = disassembly
        for name, frame in asm_frames.items():  # library code: only what the .ci files lack
            if name not in self.frames:
                self.frames[name] = frame
                self.calls[name] = asm_calls[name]
        self.linked = set(asm_frames)
        self.indirect_targets = sorted(v for v in virtual if v in self.linked)
        self.memo = {}
        self.constructors = []
        self.unlinked = set()

    # The port calls one kind of plain function pointer: the static constructors of .init_array
    # (startup.cpp). Any other pointer call has no bound here.
    def pointer_call(self, site, path):
        if "/startup.cpp:" not in site:
            raise StackError(f"call through a function pointer at {site}: no bound")
        deepest, deepest_path = 0, ()
        for constructor in self.constructors:
            size, sub = self.worst(constructor, path + (site,))
            if size > deepest:
                deepest, deepest_path = size, sub
        return deepest, deepest_path

    def worst(self, name, path=()):
        """(bytes, deepest path) from entering `name`."""
        if name in self.memo:
            return self.memo[name]
        if name in path:
            raise StackError("recursion: " + " → ".join(path[path.index(name):] + (name,)))
        if name.startswith(INDIRECT + "@"):
            called = called_name(name[len(INDIRECT) + 1:])
            if called is None:
                return self.pointer_call(name[len(INDIRECT) + 1:], path)
            callees = [v for v in self.indirect_targets if "::" + called + "(" in self.labels.get(v, "")]
            if not callees:
                raise StackError(f"indirect call at {name[len(INDIRECT) + 1:]}: no linked virtual function {called}")
            frame = 0
        elif name == INDIRECT:
            callees, frame = self.indirect_targets, 0
        elif name not in self.frames:
            if name not in self.linked:
                # Called only from a copy of an inline function that the image does not contain
                # (another translation unit's, inlined differently): not reachable.
                self.unlinked.add(name)
                return 0, (name + " (not linked)",)
            raise StackError(f"{name}: no frame size")
        else:
            callees, frame = self.calls.get(name, ()), self.frames[name]
        deepest, deepest_path = 0, ()
        for callee in callees:
            size, sub = self.worst(callee, path + (name,))
            if size > deepest:
                deepest, deepest_path = size, sub
        self.memo[name] = (frame + deepest, (name,) + deepest_path)
        return self.memo[name]


def demangler(names, cxxfilt):
    names = sorted(set(names))
    try:
        out = subprocess.run([cxxfilt], input="\n".join(names), check=True, capture_output=True, text=True).stdout
    except (OSError, subprocess.CalledProcessError):
        return lambda n: n
    table = dict(zip(names, out.splitlines()))
    return lambda n: table.get(n, n)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--elf", required=True)
    parser.add_argument("--objdump", default="arm-none-eabi-objdump")
    parser.add_argument("--cxxfilt", default="arm-none-eabi-c++filt")
    parser.add_argument("--budget", type=int, required=True, help="bytes the worst case must not exceed")
    parser.add_argument("--function", action="append", default=[],
                        help="also report the worst stack from this function (demangled name prefix)")
    parser.add_argument("ci_dirs", nargs="+", help="directories holding the image's objects' .ci files")
    args = parser.parse_args()
    try:
        symbols = function_symbols(args.elf, args.objdump)
        graph = Graph(read_callgraphs(args.ci_dirs), add_aliases(read_disassembly(args.elf, args.objdump), symbols))
        names = {address: group[0] for address, group in symbols.items()}
        vectors = vector_table(args.elf, args.objdump)
        graph.constructors = [names[w & ~1] for w in section_words(args.elf, args.objdump, ".init_array")]
        def handler(index):
            address = vectors[index] & ~1
            return names.get(address) if vectors[index] else None
        thread = handler(1)
        levels = {"thread (reset)": [thread], "configurable-priority handlers": [], "HardFault": [handler(3)],
                  "NMI": [handler(2)]}
        for index in [4, 5, 6, 11, 12, 14, 15] + list(range(16, len(vectors))):
            h = handler(index)
            if h is not None and h not in levels["configurable-priority handlers"]:
                levels["configurable-priority handlers"].append(h)
        total = 0
        results_by_level = {level: sorted(((graph.worst(h), h) for h in handlers if h), reverse=True)
                            for level, handlers in levels.items()}
        shown = [h for r in results_by_level.values() for (_, path), h in r for h in (h,) + path]
        pretty = demangler(shown, args.cxxfilt)
        for level, handlers in levels.items():
            results = results_by_level[level]
            if not results:
                continue
            (size, path), name = results[0]
            entry = 0 if level.startswith("thread") else EXCEPTION_FRAME
            total += size + entry
            print(f"{level}: {size + entry} bytes (deepest {pretty(name)}, {size} + exception entry {entry})")
            print("  path:\n    " + "\n    ".join(f"{graph.frames.get(p, 0):5d}  {pretty(p)}" for p in path))
            for (s, _), h in results[1:]:
                print(f"  {pretty(h)}: {s} bytes")
        if args.function:
            everything = demangler(set(graph.frames) | graph.linked, args.cxxfilt)
            for wanted in args.function:
                found = sorted(n for n in graph.linked if everything(n).startswith(wanted) and n in graph.frames)
                if not found:
                    raise StackError(f"--function {wanted}: no linked function of that name")
                for name in found:
                    size, path = graph.worst(name)
                    print(f"from {everything(name)}: {size} bytes, through "
                          + " → ".join(everything(p).split("(")[0] for p in path[1:]))
        print(f"{len(graph.indirect_targets)} virtual functions linked; callees not in the image: "
              + (", ".join(sorted(graph.unlinked)) or "none"))
        print(f"worst case, every level preempting the one below: {total} bytes; budget {args.budget} bytes")
    except StackError as e:
        print(f"stack_budget: {e}", file=sys.stderr)
        return 2
    if total > args.budget:
        print(f"stack_budget: FAILED: {total} bytes exceed the budget of {args.budget}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
