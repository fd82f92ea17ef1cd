#!/usr/bin/env bash
# Every test: set up a fresh Debian 12 machine, build the release preset and run all its tests,
# (the static analysis among them: label lint, docs/static-analysis.md), then build the Debug preset
# with AddressSanitizer + UndefinedBehaviorSanitizer and run every test but the benchmark smoke run
# (timings mean nothing there), the fuzzers (they have their own sanitizers), the static analysis
# (already run on the same sources) and the distributions over draws (label basin: the basin
# rates' 36 closed-loop runs and the SSD point set's 36 seeds in three scalars, whose code the
# shorter closed-loop tests run under the sanitizers) under it, nor the fixed-point scenario
# matrix's cases whose code paths its other cases run (Catch tag [release_only], which the sanitizer
# build does not register: tests/CMakeLists.txt); then cross-compile the
# firmware: the Cortex-M7, Cortex-M4F and Cortex-M3 images and their target tests run in QEMU (all
# of them: the core's unit tests on each core's FPU or soft float, the fixed-point servo on the M3
# among them, heap, stack, size and replay checks), the M7's float and the M3's fixed-point image each
# as the controller of the §2.2.1 closed loop over slcand in the HIL VM, in lockstep and
# free-running at 250 ms (label hil_target, about 1.5 minutes each on a quiet machine, docs/hil.md), the Cortex-M0+ image built and held to the same
# stack and size budgets (its target tests, 6 min more, are `ctest --preset cortex-m0plus`:
# docs/target.md), the aarch64 Linux port compiled
# and its vs-controller run in qemu-aarch64-static (--help and a replay). A missing cross compiler
# or qemu-system-arm fails the configure (find_program REQUIRED), a missing qemu-aarch64-static the
# stage, never skips. Run as root (or it asks sudo for the setup). Exit status non-zero on any
# failure.
set -euo pipefail
cd "$(dirname "$0")/.."
start=$(date +%s)
# Each stage's heading, and when the next begins (and at the end) how long it took: the table at
# the end is what docs/benchmarks.md's CI figures are read from.
stage_name=
stage_start=${start}
stage_times=()
stage() {
  local now
  now=$(date +%s)
  if [ -n "${stage_name}" ]; then
    stage_times+=("$(printf '%6d s  %s' $((now - stage_start)) "${stage_name}")")
  fi
  stage_name=$1
  stage_start=${now}
  [ -z "${stage_name}" ] || echo "== ${stage_name}"
}
print_stage_times() {
  stage ""
  echo "== stage times"
  [ "${#stage_times[@]}" -eq 0 ] || printf '%s\n' "${stage_times[@]}"
}
# A failing stage ends the run: its time, and those before it, are printed on the way out.
trap 'exit_status=$?; [ "${exit_status}" -eq 0 ] || print_stage_times' EXIT
stage "setup (scripts/setup.sh)"
./scripts/setup.sh
stage "release build"
./scripts/build.sh release
stage "release tests"
ctest --preset release
stage "debug build (ASan + UBSan)"
./scripts/build.sh debug
stage "debug tests (ASan + UBSan)"
ctest --preset debug -LE "bench|fuzz|lint|basin|^hil_processes$"
stage "Cortex-M7 image and target tests (QEMU mps2-an500)"
cmake --preset cortex-m7
cmake --build --preset cortex-m7
ctest --preset cortex-m7
stage "Cortex-M7 image as the controller in the closed loop over slcand in the HIL VM (lockstep and free-running, float)"
ctest --test-dir build-m7 -L hil_target --no-tests=error --output-on-failure
for target in cortex-m4f cortex-m3; do
  stage "${target} image and target tests (QEMU): the core's unit tests, heap ban, stack, size, SLCAN replay"
  cmake --preset "${target}"
  cmake --build --preset "${target}"
  ctest --preset "${target}"
done
stage "Cortex-M3 image as the controller in the closed loop over slcand in the HIL VM (lockstep and free-running, fixed point)"
ctest --test-dir build-m3 -L hil_target --no-tests=error --output-on-failure
stage "Cortex-M0+ image (ARMv6-M, fixed point): its stack and size budgets, its catalogue without prose"
cmake --preset cortex-m0plus
cmake --build --preset cortex-m0plus --target vservo_controller vservo_controller_lockstep
ctest --preset cortex-m0plus -R "budget|catalogue_prose"
stage "aarch64 Linux port: cross-compiled, vs-controller run in qemu-aarch64-static"
cmake --preset aarch64
cmake --build --preset aarch64
# The board's vs-controller under QEMU's user-mode emulator: its usage, and a replay of a lockstep
# capture with no CAN (the controller must send the captured frames bit for bit: exit 0).
aarch64_run=(qemu-aarch64-static -L /usr/aarch64-linux-gnu build-aarch64/bin/vs-controller)
"${aarch64_run[@]}" --help >/dev/null
"${aarch64_run[@]}" --replay tests/data/replay/lockstep_paper_2_2_1.log --config firmware/ports/linux/sitl.yaml \
  --key tests/data/keys/test.key --quiet
# The negative control: one MomentSample frame less must not replay identically (exit 3).
altered=$(mktemp)
awk 'NR > 100 && !cut && / 100#/ { cut = 1; next } { print }' tests/data/replay/lockstep_paper_2_2_1.log >"${altered}"
status=0
"${aarch64_run[@]}" --replay "${altered}" --config firmware/ports/linux/sitl.yaml --key tests/data/keys/test.key \
  --quiet 2>/dev/null || status=$?
rm -f "${altered}"
[ "${status}" -eq 3 ] || { echo "aarch64 vs-controller: an altered capture replayed with exit ${status}, not 3" >&2; exit 1; }
print_stage_times
echo "== all tests passed in $(( $(date +%s) - start )) s"
