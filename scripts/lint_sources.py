#!/usr/bin/env python3
"""The sources scripts/static-analysis.sh gives clang-tidy, and a check that they reach every header.

Usage: lint_sources.py [--keys SALT] COMPILE_COMMANDS ROOT [FILE...]
Prints the project's sources under common/, firmware/, hal/, host/ and sim/ found in
COMPILE_COMMANDS, one per line. Exits 1, naming them on stderr, if a project header under those
directories is included by none of them: clang-tidy analyses a header only through a source that
includes it, so such a header needs a source (an instantiation TU) before it can be checked.
With FILE...: those files only, and no header check.

--keys SALT: each line is "KEY<TAB>SOURCE", KEY the clang-tidy result cache key of the source
(docs/static-analysis.md, "The result cache"): a SHA-256 of SALT (the script gives the tool's
version and its configuration), every compile_commands entry of the source, every .clang-tidy in
its directory and above, and every file the compiler reads for it (-M: the project's headers and
the system's, Eigen, OpenCV and the C++ library) by path, content and whether the header filter
selects it. Paths under ROOT count relative to it, so that a clone at another path has the same
keys. KEY is "-" (never cached) for a FILE that COMPILE_COMMANDS does not compile.
"""
import concurrent.futures
import hashlib
import json
import os
import re
import shlex
import subprocess
import sys

DIRS = ("common", "firmware", "hal", "host", "sim")
# Target-specific code (register maps, semihosting, startup) is compiled only by the cross builds,
# with the same warnings as errors; the host build that clang-tidy reads cannot include it. So is
# the Mbed TLS configuration of the cross builds' AES (a C header of that library's, read by its
# aes.c only; the host links Debian's libmbedcrypto).
HEADER_CHECK_EXCLUDED = ("firmware/ports/cortex_m", "common/mbedtls")


def included_files(entry):
    """The files the compiler reads for one compile_commands entry (its -M dependency list: the
    project's headers and the system's), as absolute paths spelled as the compiler found them."""
    args = entry["arguments"] if "arguments" in entry else shlex.split(entry["command"])
    kept, skip = [], False
    for a in args:
        if skip:
            skip = False
        elif a in ("-o", "-MF", "-MT", "-MQ"):
            skip = True
        elif a not in ("-c", "-MD", "-MMD"):
            kept.append(a)
    out = subprocess.run(kept + ["-M", "-MT", "x"], cwd=entry["directory"], check=True,
                         capture_output=True, text=True).stdout
    return {os.path.normpath(os.path.join(entry["directory"], p))
            for p in out.replace("\\\n", " ").split()[1:]}


class Keys:
    """The clang-tidy result cache keys (see the module's description)."""

    def __init__(self, salt, root):
        self.salt, self.root = salt, root
        self.root_re = re.compile(re.escape(root) + r"(?=[/=\"]|$)")
        self.contents = {}

    def norm(self, text):
        return self.root_re.sub("<root>", text)

    def content(self, path):
        if path not in self.contents:
            with open(path, "rb") as f:
                self.contents[path] = hashlib.sha256(f.read()).hexdigest()
        return self.contents[path]

    def configs(self, source):
        """The .clang-tidy files clang-tidy may read for SOURCE, nearest first, and the nearest's
        HeaderFilterRegex."""
        found, d = [], os.path.dirname(source)
        while True:
            if os.path.isfile(os.path.join(d, ".clang-tidy")):
                found.append(os.path.join(d, ".clang-tidy"))
            if d == os.path.dirname(d):
                break
            d = os.path.dirname(d)
        header_filter = None
        if found:
            with open(found[0], encoding="utf-8") as f:
                m = re.search(r"^HeaderFilterRegex:\s*'(.*)'\s*$", f.read(), re.M)
            header_filter = re.compile(m.group(1)) if m else None
        return found, header_filter

    def key(self, source, entries, files):
        h = hashlib.sha256()
        def add(*parts):
            for part in parts:
                h.update(part.encode() + b"\0")
        add(self.salt, self.norm(source))
        for e in entries:
            args = e["arguments"] if "arguments" in e else shlex.split(e["command"])
            add("entry", self.norm(e["directory"]), self.norm(e["file"]), *map(self.norm, args))
        found, header_filter = self.configs(source)
        for c in found:
            add("config", self.norm(c), self.content(c))
        # In the order of the paths as keyed (<root>/…): sorting the absolute paths would put the
        # project's files before or after the system's as the checkout's path sorts.
        for f in sorted(files, key=self.norm):
            selected = bool(header_filter and header_filter.search(f))
            add("file", self.norm(f), self.content(f), str(selected))
        return h.hexdigest()


def main():
    argv = sys.argv[1:]
    salt = None
    if argv[:1] == ["--keys"] and len(argv) >= 2:
        salt, argv = argv[1], argv[2:]
    if len(argv) < 2:
        sys.exit("usage: lint_sources.py [--keys SALT] COMPILE_COMMANDS ROOT [FILE...]")
    db_path, root, only = argv[0], os.path.realpath(argv[1]), [os.path.realpath(f) for f in argv[2:]]
    try:
        with open(db_path, encoding="utf-8") as f:
            db = json.load(f)
    except (OSError, ValueError) as e:
        sys.exit(f"lint_sources: {db_path}: {e}")
    prefixes = tuple(os.path.join(root, d) + os.sep for d in DIRS)
    entries = {}
    for e in db:
        path = os.path.realpath(os.path.join(e["directory"], e["file"]))
        if (path in only) if only else path.startswith(prefixes):
            entries.setdefault(path, []).append(e)
    sources = only or sorted(entries)

    jobs = int(os.environ.get("JOBS", "2"))
    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        # The header check needs one entry per source; a key, every entry (clang-tidy runs on each).
        todo = [(p, e) for p in sorted(entries) for e in (entries[p] if salt else entries[p][:1])]
        read = {}
        for (path, _), files in zip(todo, pool.map(lambda t: included_files(t[1]), todo)):
            read.setdefault(path, set()).update(files)
    if salt is None:
        for path in sources:
            print(path)
    else:
        keys = Keys(salt, root)
        for path in sources:
            key = keys.key(path, entries[path], read[path]) if path in entries else "-"
            print(f"{key}\t{path}")
    if only:
        return 0

    headers = set()
    for d in DIRS:
        for dirpath, _, names in os.walk(os.path.join(root, d)):
            if os.path.relpath(dirpath, root).startswith(HEADER_CHECK_EXCLUDED):
                continue
            headers.update(os.path.join(dirpath, n) for n in names if n.endswith((".hpp", ".h")))
    reached = {os.path.realpath(f) for files in read.values() for f in files}
    missed = sorted(h for h in headers if os.path.realpath(h) not in reached)
    for h in missed:
        print(f"lint_sources: {os.path.relpath(h, root)} is included by no analysed source", file=sys.stderr)
    return 1 if missed else 0


if __name__ == "__main__":
    sys.exit(main())
