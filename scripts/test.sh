#!/usr/bin/env bash
# Every test: set up a fresh Debian 12 machine, build the release preset and run all its tests,
# then build the Debug preset with AddressSanitizer + UndefinedBehaviorSanitizer and run every test
# but the benchmark smoke run (timings mean nothing there) and the fuzzer (it has its own sanitizers) under it. Run as root (or it asks sudo for the setup). Exit status non-zero on any failure.
set -euo pipefail
cd "$(dirname "$0")/.."
start=$(date +%s)
./scripts/setup.sh
echo "== release build"
./scripts/build.sh release
echo "== release tests"
ctest --preset release
echo "== debug build (ASan + UBSan)"
./scripts/build.sh debug
echo "== debug tests (ASan + UBSan)"
ctest --preset debug -LE "bench|fuzz"
echo "== all tests passed in $(( $(date +%s) - start )) s"
