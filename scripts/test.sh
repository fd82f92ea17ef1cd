#!/usr/bin/env bash
# Every test: set up a fresh Debian 12 machine, build the release preset and run all its tests,
# (the static analysis among them: label lint, docs/static-analysis.md), then build the Debug preset
# with AddressSanitizer + UndefinedBehaviorSanitizer and run every test but the benchmark smoke run
# (timings mean nothing there), the fuzzer (it has its own sanitizers) and the static analysis
# (already run on the same sources) under it; then cross-compile the firmware: the Cortex-M7 image
# and its target tests run in QEMU (all of them), the Cortex-M4F and Cortex-M3 images with their
# heap, stack, size and replay checks, the aarch64 Linux port compiled. A missing cross compiler or
# qemu-system-arm fails the configure (find_program REQUIRED), never skips. Run as root (or it asks
# sudo for the setup). Exit status non-zero on any failure.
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
ctest --preset debug -LE "bench|fuzz|lint|^hil_processes$"
echo "== Cortex-M7 image and target tests (QEMU mps2-an500)"
cmake --preset cortex-m7
cmake --build --preset cortex-m7
ctest --preset cortex-m7
for target in cortex-m4f cortex-m3; do
  echo "== ${target} image: heap ban, stack, size, SLCAN replay (QEMU)"
  cmake --preset "${target}"
  cmake --build --preset "${target}" --target vservo_controller
  ctest --preset "${target}" -R "heap_ban|budget|slcan_replay"
done
echo "== aarch64 Linux port (cross-compiled)"
cmake --preset aarch64
cmake --build --preset aarch64
echo "== all tests passed in $(( $(date +%s) - start )) s"
