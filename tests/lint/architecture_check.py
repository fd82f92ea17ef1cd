#!/usr/bin/env python3
"""The architecture's rules, checked on the source tree (docs/architecture.md, "Dependency rule"):

1. Dependencies point one way. common/ reaches nothing of the project; hal/ only common/;
   firmware/ neither host/ nor sim/; host/ not sim/; sim/ may use everything. "Reach" is either an #include of a
   header that lives in the other folder or a target_link_libraries on a library defined there.
   OpenCV stays out of common/, firmware/ and hal/ (includes and link libraries alike).
2. One namespace per include folder: every header of an include folder (a folder under some
   `include/`) opens the same `namespace vservo…`.
3. With a build folder: the executables that must not link OpenCV (vs-controller) do not.

usage: architecture_check.py SOURCE_DIR [--build BUILD_DIR]
       architecture_check.py --self-test     (each rule, broken on purpose in a scratch tree, fails)
Exit 0 when every rule holds; 1 with one line per violation.
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile

LAYERS = ("common", "firmware", "hal", "host", "sim")
# What each top folder may not reach.
FORBIDDEN = {
    "common": {"firmware", "hal", "host", "sim"},
    "firmware": {"host", "sim"},
    "hal": {"firmware", "host", "sim"},
    "host": {"sim"},
    "sim": set(),
}
NO_OPENCV = {"common", "firmware", "hal"}
# Executables that are firmware composition roots: no OpenCV in their dynamic dependencies.
NO_OPENCV_BINARIES = ("vs-controller",)
SOURCE_SUFFIXES = (".hpp", ".cpp", ".h", ".cc")

INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([^">]+)[">]', re.M)
NAMESPACE = re.compile(r"^namespace (vservo[A-Za-z0-9_:]*)", re.M)
ALIAS = re.compile(r"add_library\(\s*(vservo::\w+)\s+ALIAS\s+(\w+)\s*\)")
LINK = re.compile(r"target_link_libraries\(\s*([\w-]+)([^)]*)\)", re.S)
TARGET = re.compile(r"add_(?:library|executable)\(\s*([\w-]+)")


def top_folder(root, path):
    first = os.path.relpath(path, root).split(os.sep)[0]
    return first if first in LAYERS else None


def source_files(root):
    for layer in LAYERS:
        for dirpath, dirnames, filenames in os.walk(os.path.join(root, layer)):
            dirnames[:] = [d for d in dirnames if not d.startswith("build")]
            for name in filenames:
                yield os.path.join(dirpath, name)


def header_owners(root):
    """'vservo/sil/closed_loop.hpp' -> the top folder whose include/ holds it."""
    owners = {}
    for path in source_files(root):
        rel = os.path.relpath(path, root).split(os.sep)
        if "include" in rel and path.endswith(SOURCE_SUFFIXES):
            key = "/".join(rel[rel.index("include") + 1:])
            owners[key] = rel[0]
    return owners


def check_includes(root, owners, problems):
    for path in source_files(root):
        if not path.endswith(SOURCE_SUFFIXES):
            continue
        layer = top_folder(root, path)
        text = open(path, encoding="utf-8", errors="replace").read()
        for included in INCLUDE.findall(text):
            owner = owners.get(included)
            if owner in FORBIDDEN[layer]:
                problems.append(f"{os.path.relpath(path, root)}: includes {included} from {owner}/")
            if layer in NO_OPENCV and included.startswith("opencv2/"):
                problems.append(f"{os.path.relpath(path, root)}: includes OpenCV ({included})")


def cmake_files(root):
    for path in source_files(root):
        if os.path.basename(path) == "CMakeLists.txt":
            yield path


def check_links(root, problems):
    library_folder = {}  # vservo::name or vservo_name -> top folder defining it
    for path in cmake_files(root):
        text = open(path).read()
        layer = top_folder(root, path)
        for alias, target in ALIAS.findall(text):
            library_folder[alias] = layer
            library_folder[target] = layer
    for path in cmake_files(root):
        layer = top_folder(root, path)
        text = re.sub(r"#.*", "", open(path).read())
        for target, libraries in LINK.findall(text):
            for library in libraries.split():
                owner = library_folder.get(library)
                if owner in FORBIDDEN[layer]:
                    problems.append(f"{os.path.relpath(path, root)}: {target} links {library} from {owner}/")
                if layer in NO_OPENCV and library.startswith("opencv_"):
                    problems.append(f"{os.path.relpath(path, root)}: {target} links OpenCV ({library})")


def check_namespaces(root, problems):
    folders = {}
    for path in source_files(root):
        rel = os.path.relpath(path, root).split(os.sep)
        if "include" not in rel or not path.endswith((".hpp", ".h")):
            continue
        match = NAMESPACE.search(open(path, encoding="utf-8", errors="replace").read())
        if match:
            folder = "/".join(rel[rel.index("include") + 1:-1])
            folders.setdefault(folder, {}).setdefault(match.group(1), []).append("/".join(rel))
    for folder, namespaces in sorted(folders.items()):
        if len(namespaces) > 1:
            listed = "; ".join(f"{ns} ({', '.join(sorted(files)[:3])})" for ns, files in sorted(namespaces.items()))
            problems.append(f"include folder {folder}: {len(namespaces)} namespaces: {listed}")


def check_binaries(build, problems):
    for name in NO_OPENCV_BINARIES:
        path = os.path.join(build, "bin", name)
        if not os.path.exists(path):
            problems.append(f"{path}: not built")
            continue
        needed = subprocess.run(["readelf", "-d", path], capture_output=True, text=True).stdout
        for line in needed.splitlines():
            if "(NEEDED)" in line and "opencv" in line:
                problems.append(f"{name} links OpenCV: {line.split('[')[-1].rstrip(']')}")


def check(root, build=None):
    problems = []
    check_includes(root, header_owners(root), problems)
    check_links(root, problems)
    check_namespaces(root, problems)
    if build:
        check_binaries(build, problems)
    return problems


def self_test():
    """Each rule on a scratch tree: clean first, then broken on purpose, which must be reported."""
    failures = 0

    def write(root, rel, text):
        path = os.path.join(root, rel)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "w") as f:
            f.write(text)

    breakages = {
        "firmware includes sim": ("firmware/app/src/x.cpp", '#include "vservo/sil/world.hpp"\n'),
        "host includes sim": ("host/src/y.cpp", '#include "vservo/sil/world.hpp"\n'),
        "hal includes opencv": ("hal/src/z.cpp", "#include <opencv2/core.hpp>\n"),
        "firmware links a sim library": ("firmware/ports/linux/CMakeLists.txt",
                                         "add_executable(vs-controller main.cpp)\n"
                                         "target_link_libraries(vs-controller PRIVATE vservo::app vservo::sil)\n"),
        "host links a sim library": ("host/process/CMakeLists.txt",
                                     "add_library(vservo_process STATIC a.cpp)\n"
                                     "target_link_libraries(vservo_process PUBLIC vservo::sil)\n"),
        "two namespaces in one include folder": ("host/include/vservo/host/other.hpp",
                                                  "#pragma once\nnamespace vservo::elsewhere {\n}\n"),
    }
    for what, (rel, text) in breakages.items():
        root = tempfile.mkdtemp()
        try:
            write(root, "sim/sil/include/vservo/sil/world.hpp", "#pragma once\nnamespace vservo::sil {\n}\n")
            write(root, "sim/sil/CMakeLists.txt", "add_library(vservo_sil STATIC w.cpp)\n"
                                                  "add_library(vservo::sil ALIAS vservo_sil)\n")
            write(root, "firmware/app/CMakeLists.txt", "add_library(vservo_app INTERFACE)\n"
                                                        "add_library(vservo::app ALIAS vservo_app)\n")
            write(root, "host/include/vservo/host/thing.hpp", "#pragma once\nnamespace vservo {\n}\n")
            clean = check(root)
            write(root, rel, text)
            broken = check(root)
            ok = not clean and len(broken) > 0
            print(("ok   " if ok else "FAIL ") + f"{what}: clean tree {len(clean)} problems, broken tree {broken}")
            failures += 0 if ok else 1
        finally:
            shutil.rmtree(root)
    return failures


def main():
    if sys.argv[1:] == ["--self-test"]:
        failures = self_test()
        print(f"{6 - failures} passed, {failures} failed")
        return 1 if failures else 0
    root = sys.argv[1]
    build = sys.argv[sys.argv.index("--build") + 1] if "--build" in sys.argv else None
    problems = check(root, build)
    for p in problems:
        print("FAIL " + p)
    print(f"architecture: {len(problems)} violations")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
