#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + UBSan), each from only the sources it needs, and
# runs each from its seed corpus for a bounded time; any crash, sanitizer report, uncaught exception
# or broken invariant fails (docs/fuzzing.md lists the targets and what each asserts).
# Usage: scripts/fuzz.sh [BUILD_DIR [SECONDS [TARGET...]]]   (defaults: build-fuzz, 30, every target)
#        scripts/fuzz.sh --list                              (the targets' names)
# Targets: cao sample_assembler controller_input candump slcan scenario camera controller_settings.
# Exit 77 (reported as skipped by CTest) when clang or its libFuzzer runtime is missing.
# Environment: CXX_FUZZ (default clang++); FUZZ_ARGS, more libFuzzer options (a long run that keeps
# going after a finding: FUZZ_ARGS="-fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1").
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
all_targets=(cao sample_assembler controller_input candump slcan scenario camera controller_settings)
if [ "${1:-}" = --list ]; then
  printf '%s\n' "${all_targets[@]}"
  exit 0
fi
out=$(mkdir -p "${1:-$root/build-fuzz}" && cd "${1:-$root/build-fuzz}" && pwd)
seconds=${2:-30}
shift $(($# < 2 ? $# : 2))
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=("${all_targets[@]}")
cxx=${CXX_FUZZ:-clang++}
read -r -a extra_args <<<"${FUZZ_ARGS:-}"

if ! command -v "$cxx" >/dev/null; then
  echo "fuzz: $cxx not found (Debian: apt-get install clang libclang-rt-14-dev); skipped"
  exit 77
fi

# Each target: its harness and the project sources it links (never a whole library: a one-reader
# target compiles in seconds), include folders, libraries, seed directories and the longest input.
define_target() {
  local t=$1
  sources=("tests/fuzz/${t}_fuzz.cpp")
  includes=(common/include)
  libs=()
  ldlibs=()  # libraries given to the linker as they are
  defines=()
  seeds=("tests/fuzz/corpus/$t")
  max_len=4096
  timeout=10  # seconds an input may take before libFuzzer reports it
  case "$t" in
    cao)
      sources+=(host/tracker/src/cao_model.cpp host/tracker/src/text_fields.cpp)
      includes+=(host/tracker/include)
      seeds=(tests/data/models) ;;
    sample_assembler)
      sources+=(common/src/aes128_cmac.cpp common/src/sample_authentication.cpp)
      ldlibs=(-lmbedcrypto)
      max_len=2048 ;;
    controller_input)
      sources+=(host/link/src/controller_link.cpp common/src/aes128_cmac.cpp common/src/sample_authentication.cpp)
      ldlibs=(-lmbedcrypto)
      includes+=(firmware/core/include firmware/app/include hal/include hal/loopback/include hal/simulated/include
        host/link/include tests/fuzz)
      # Under the sanitizers the plane-pose law's global start takes 2 s (4 per input: the harness).
      timeout=60
      max_len=8192 ;;
    candump)
      sources+=(hal/candump/src/candump_log.cpp)
      includes+=(hal/include hal/candump/include tests/fuzz) ;;
    slcan)
      includes+=(hal/include hal/slcan/include hal/simulated/include)
      max_len=2048 ;;
    scenario)
      sources+=(sim/sil/src/scenario_file.cpp host/src/field_reader.cpp host/src/camera_section.cpp
        host/src/camera_intrinsics.cpp host/src/yaml_file_check.cpp host/runner/src/servo_settings.cpp
        host/measurement/src/binarization_settings.cpp sim/scene/src/object_catalogue.cpp host/src/opencv_log.cpp
        sim/sil/src/scenario.cpp sim/scene/src/object_model.cpp host/measurement/src/tracked_point_settings.cpp
        host/points/src/corner_detection_parameters.cpp host/points/src/point_set_tracker_parameters.cpp
        host/points/src/frame_tracking.cpp host/points/src/ssd_tracking.cpp host/points/src/klt_tracking.cpp)
      includes+=(firmware/core/include hal/include host/include host/runner/include host/measurement/include host/points/include
        host/link/include host/source/include host/tracker/include sim/include sim/scene/include sim/sil/include
        tests/fuzz)
      libs=(opencv)
      # The YAML check without its forked, time-bounded parse (yaml_file_check.hpp): a parser
      # loop is then a timeout, a finding.
      defines=(-DVSERVO_YAML_CHECK_RULES_ONLY)
      max_len=8192 ;;
    camera)
      sources+=(host/src/camera_intrinsics.cpp host/src/yaml_file_check.cpp host/src/opencv_log.cpp)
      includes+=(host/include tests/fuzz)
      defines=(-DVSERVO_YAML_CHECK_RULES_ONLY)
      libs=(opencv) ;;
    controller_settings)
      sources+=(firmware/ports/linux/src/controller_settings_file.cpp hal/posix/src/yaml_document.cpp
        hal/posix/src/yaml_field_reader.cpp hal/posix/src/yaml_node.cpp hal/posix/src/key_file.cpp
        hal/simulated_arm/src/arm_parameters.cpp)
      includes+=(firmware/core/include firmware/app/include firmware/ports/linux/include hal/include
        hal/posix/include hal/simulated_arm/include tests/fuzz) ;;
    *) echo "fuzz: unknown target '$t' (scripts/fuzz.sh --list)" >&2; exit 2 ;;
  esac
}

# ccache as the project's build uses it (CMakeLists.txt): the shared cache directory when it is
# writable, paths relative to the tree so that another clone hits the same entries.
launcher=()
if command -v ccache >/dev/null; then
  if [ -z "${CCACHE_DIR:-}" ] && [ -d /var/cache/vservo/ccache ] && [ -w /var/cache/vservo/ccache ]; then
    export CCACHE_DIR=/var/cache/vservo/ccache
  fi
  if [ -z "${CCACHE_DIR:-}" ] || [ -w "$CCACHE_DIR" ]; then
    export CCACHE_BASEDIR=$root CCACHE_DEPEND=1
    launcher=(ccache)
  fi
fi

flags=(-std=c++17 -O1 -g -fno-omit-frame-pointer -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
  -DEIGEN_NO_MALLOC "-DEIGEN_ALLOCA=__builtin_alloca" -isystem /usr/include/eigen3 "-ffile-prefix-map=$root/=")

# An object is rebuilt when it is missing, was compiled with another command, or is older than a
# file of its dependency list (-MMD): the project's headers are tracked, the system's are not (an
# OpenCV or Eigen upgrade: delete BUILD_DIR).
stale() {
  local object=$1 command=$2 dep=$1.d
  [ -f "$object" ] && [ -f "$dep" ] && [ -f "$object.cmd" ] || return 0
  [ "$(cat "$object.cmd")" = "$command" ] || return 0
  local f
  while read -r f; do
    if [ -n "$f" ] && [ "$f" -nt "$object" ]; then return 0; fi
  done < <(sed -e 's/^[^:]*://' -e 's/\\$//' "$dep" | tr ' ' '\n')
  return 1
}

# Writes BUILD_DIR/compile_commands.json with every command compiled so far, so that
# scripts/static-analysis.sh --build BUILD_DIR can analyse the harnesses.
record_command() {
  local file=$1
  shift
  # Under a lock: the CTest tests of several targets may compile at the same time.
  flock "$out/compile_commands.lock" python3 - "$out/compile_commands.json" "$root" "$file" "$@" <<'EOF'
import json, os, sys
db_path, root, source, args = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
db = []
if os.path.exists(db_path):
    with open(db_path) as f:
        db = json.load(f)
db = [e for e in db if e["file"] != source or e["arguments"][-1] != args[-1]]
db.append({"directory": root, "file": source, "arguments": args})
with open(db_path + ".tmp", "w") as f:
    json.dump(db, f, indent=1)
os.replace(db_path + ".tmp", db_path)
EOF
}

build_target() {
  local t=$1
  define_target "$t"
  local include_flags=() link_flags=() objects=() relink=0
  local i
  for i in "${includes[@]}"; do include_flags+=("-I$root/$i"); done
  link_flags+=("${ldlibs[@]}")
  if [ ${#libs[@]} -gt 0 ]; then
    mapfile -t -d ' ' cv_cflags < <(pkg-config --cflags opencv4 | tr -d '\n')
    mapfile -t -d ' ' cv_libs < <(pkg-config --libs opencv4 | tr -d '\n')
    include_flags+=("${cv_cflags[@]}")
    link_flags+=("${cv_libs[@]}")
  fi
  local binary=$out/${t}_fuzz objdir=$out/obj/$t
  mkdir -p "$objdir"
  local s
  for s in "${sources[@]}"; do
    local object
    object=$objdir/$(basename "${s%.cpp}").o
    objects+=("$object")
    local command=("$cxx" "${flags[@]}" "${defines[@]}" "${include_flags[@]}" -MMD -MF "$object.d" -c "$root/$s" -o "$object")
    if stale "$object" "${command[*]}"; then
      echo "fuzz: compiling $s"
      record_command "$root/$s" "${command[@]}"
      (cd "$root" && "${launcher[@]}" "${command[@]}") || return 1
      printf '%s' "${command[*]}" >"$object.cmd"
      relink=1
    fi
  done
  [ -x "$binary" ] || relink=1
  if [ $relink -eq 1 ]; then
    echo "fuzz: linking $binary"
    "$cxx" -fsanitize=fuzzer,address,undefined "${objects[@]}" "${link_flags[@]}" -o "$binary.tmp" || return 1
    mv "$binary.tmp" "$binary"
  fi
}

# libFuzzer adds what it finds to the first corpus directory: a scratch copy, never the seeds (kept
# between runs in the same BUILD_DIR, so that a run starts from what the previous ones found). The
# whole log is BUILD_DIR/logs/TARGET.log; the summary shows the last status line (coverage "cov",
# features "ft", corpus, executions per second) and the final statistics.
run_target() {
  local t=$1
  define_target "$t"
  local binary=$out/${t}_fuzz corpus=$out/corpus/$t artifacts=$out/artifacts/$t/ work=$out/work/$t
  local log=$out/logs/$t.log
  rm -rf "$work"
  mkdir -p "$corpus" "$artifacts" "$work" "$out/logs"
  local d
  for d in "${seeds[@]}"; do cp "$root/$d"/* "$corpus"/; done
  # Every input a finding was reproduced with runs first, once each (tests/fuzz/regressions/).
  local regressions=$root/tests/fuzz/regressions/$t
  if [ -d "$regressions" ]; then
    echo "fuzz: $t: running its regression inputs"
    if ! (cd "$work" && exec "$binary" -timeout="$timeout" -rss_limit_mb=2048 "$regressions"/*) >"$out/logs/$t.regressions.log" 2>&1; then
      tail -n 40 "$out/logs/$t.regressions.log"
      echo "fuzz: $t FAILED on a regression input of $regressions; the log in $out/logs/$t.regressions.log"
      return 1
    fi
  fi
  echo "fuzz: running $t for $seconds s"
  # The file-reading targets write their input to a file in the working directory; a loader that
  # follows a relative path in a file (the controller's arm_parameters) finds only that directory.
  local status=0
  (cd "$work" && exec "$binary" -max_total_time="$seconds" -max_len="$max_len" -timeout="$timeout" \
    -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$artifacts" "${extra_args[@]}" "$corpus") >"$log" 2>&1 ||
    status=$?
  if [ "$status" -ne 0 ]; then
    tail -n 60 "$log"
    echo "fuzz: $t FAILED (exit $status); the input is in $artifacts, the log in $log"
    return 1
  fi
  grep -E '^#[0-9]+' "$log" | tail -n 1
  grep -E '^stat::' "$log"
  echo "fuzz: $t: no crash in $seconds s"
}

failed=()
for t in "${targets[@]}"; do
  define_target "$t"  # an unknown name fails before anything is built
done
for t in "${targets[@]}"; do
  if ! build_target "$t"; then
    if ! echo 'extern "C" int LLVMFuzzerTestOneInput(const char*, unsigned long) { return 0; }' |
        "$cxx" -x c++ -fsanitize=fuzzer - -o "$out/probe-$t" 2>/dev/null; then
      echo "fuzz: $cxx cannot link libFuzzer (Debian: apt-get install libclang-rt-14-dev); skipped"
      exit 77
    fi
    echo "fuzz: $t: build FAILED"
    exit 1
  fi
  run_target "$t" || failed+=("$t")
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: FAILED: ${failed[*]}"
  exit 1
fi
[ ${#targets[@]} -eq 1 ] || echo "fuzz: ${targets[*]}: no crash in $seconds s each"
