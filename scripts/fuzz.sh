#!/usr/bin/env bash
# Builds the libFuzzer target of the .cao loader with clang (ASan + UBSan) and runs it from the
# seed models for a bounded time; any crash, sanitizer report or broken invariant fails.
# Usage: scripts/fuzz.sh [BUILD_DIR [SECONDS]]   (defaults: build-fuzz, 30)
# Exit 77 (reported as skipped by CTest) when clang or its libFuzzer runtime is missing.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=$(mkdir -p "${1:-$root/build-fuzz}" && cd "${1:-$root/build-fuzz}" && pwd)
seconds=${2:-30}
cxx=${CXX_FUZZ:-clang++}

if ! command -v "$cxx" >/dev/null; then
  echo "fuzz: $cxx not found (Debian: apt-get install clang libclang-rt-14-dev); skipped"
  exit 77
fi

# Only the loader and Eigen's headers: the fuzzer needs nothing of OpenCV.
sources=("$root/tests/fuzz/cao_fuzz.cpp" "$root/host/tracker/src/cao_model.cpp")
headers=("$root/host/tracker/include/vservo/tracker/cao_model.hpp" "$root/common/include/vservo/common/se3.hpp")
binary=$out/cao_fuzz
if [ ! -x "$binary" ] || [ -n "$(find "${sources[@]}" "${headers[@]}" "$0" -newer "$binary" 2>/dev/null)" ]; then
  echo "fuzz: building $binary"
  if ! "$cxx" -std=c++17 -O1 -g -fno-omit-frame-pointer -fsanitize=fuzzer,address,undefined \
      -fno-sanitize-recover=all -I"$root/host/tracker/include" -I"$root/common/include" \
      -isystem /usr/include/eigen3 "${sources[@]}" -o "$binary.tmp"; then
    if ! echo 'extern "C" int LLVMFuzzerTestOneInput(const char*, unsigned long) { return 0; }' |
        "$cxx" -x c++ -fsanitize=fuzzer - -o "$out/probe" 2>/dev/null; then
      echo "fuzz: $cxx cannot link libFuzzer (Debian: apt-get install libclang-rt-14-dev); skipped"
      exit 77
    fi
    exit 1
  fi
  mv "$binary.tmp" "$binary"
fi

# libFuzzer adds what it finds to the first corpus directory: a scratch copy, never the seeds.
corpus=$out/corpus
mkdir -p "$corpus" "$out/artifacts"
cp "$root"/tests/data/models/*.cao "$corpus"/
echo "fuzz: running $binary for $seconds s"
"$binary" -max_total_time="$seconds" -max_len=4096 -timeout=10 -rss_limit_mb=1024 -print_final_stats=1 \
  -artifact_prefix="$out/artifacts/" "$corpus" 2>&1 | tail -n 40
status=${PIPESTATUS[0]}
if [ "$status" -ne 0 ]; then
  echo "fuzz: FAILED (exit $status); the input is in $out/artifacts/"
  exit 1
fi
echo "fuzz: no crash in $seconds s"
