#!/usr/bin/env bash
# The static analysis's result cache never hides a change (docs/static-analysis.md): in a scratch
# tree with its own compile_commands.json and cache, a clean source is analysed and recorded, then
# reused; a finding put into its header, then into the source, must fail the run although the
# clean state is cached; a changed command line is analysed again; the clean state restored is
# reused again; a copy of the tree at another path (on the other side of /usr/include, whose
# headers the source reads, in sorted order) has the same key: it does not depend on where the
# checkout is. A finding is never recorded.
# Usage: lint_cache_test.sh SOURCE_DIR
set -uo pipefail
src=$1
work=$(mktemp -d)
moved=$(mktemp -d -p /var/tmp)
trap 'rm -rf "$work" "$moved"' EXIT
# clang-tidy reads the nearest .clang-tidy above a source: the project's, as in the tree. The
# header lives under common/, which the configuration's header filter selects.
cp "$src/.clang-tidy" "$work/"
mkdir -p "$work/common/include" "$work/build" "$work/cache"
clean_header='#pragma once
namespace probe {
inline double half(int value) { return static_cast<double>(value) / 2.0; }
}  // namespace probe'
finding_header='#pragma once
namespace probe {
inline double half(int value) { return value / 2 + 0.0; }
}  // namespace probe'
clean_source='#include <cstddef>
#include "probe.hpp"
double probe_value() { return probe::half(static_cast<int>(sizeof(std::size_t))); }'
finding_source='#include <cstddef>
#include "probe.hpp"
double probe_value() { const int three = 3; return three / 2 + probe::half(3); }'
database() {  # database EXTRA_FLAG [TREE]: the scratch compile_commands.json
  local tree=${2:-$work}
  cat >"$tree/build/compile_commands.json" <<JSON
[{"directory": "$tree/build", "file": "$tree/common/probe.cpp",
  "command": "c++ -std=c++17 $1 -I$tree/common/include -o probe.o -c $tree/common/probe.cpp"}]
JSON
}
fail=0
step=0
# run EXPECTED_STATUS EXPECTED_CACHED [CHECK]: the script on the scratch source; its status, the
# number of sources it took from the cache and, if given, the check it must name.
run() {
  step=$((step + 1))
  out=$(VSERVO_LINT_CACHE="$work/cache" "$src/scripts/static-analysis.sh" --build "$work/build" \
    "$work/common/probe.cpp" 2>&1)
  rc=$?
  echo "-- step $step"
  echo "$out"
  [ $rc -eq "$1" ] || { echo "lint_cache step $step: expected exit status $1, got $rc"; fail=1; }
  grep -q "($2 more clean in the result cache" <<<"$out" ||
    { echo "lint_cache step $step: expected $2 sources from the cache"; fail=1; }
  if [ $# -ge 3 ]; then
    grep -q "probe.[ch]pp:[0-9]*:[0-9]*: .*\[$3" <<<"$out" || { echo "lint_cache step $step: $3 not reported"; fail=1; }
  fi
}
database ""
echo "$clean_header" >"$work/common/include/probe.hpp"
echo "$clean_source" >"$work/common/probe.cpp"
run 0 0                                  # 1: clean, analysed, recorded
run 0 1                                  # 2: unchanged: the recorded result
echo "$finding_header" >"$work/common/include/probe.hpp"
run 1 0 bugprone-integer-division        # 3: a finding in the header only
echo "$clean_header" >"$work/common/include/probe.hpp"
echo "$finding_source" >"$work/common/probe.cpp"
run 1 0 bugprone-integer-division        # 4: a finding in the source
echo "$clean_source" >"$work/common/probe.cpp"
run 0 1                                  # 5: the clean state again: the recorded result
database "-DPROBE=1"
run 0 0                                  # 6: another command line: analysed again
# 7: the same tree at another path, each key taken with its tree as the root: the same key.
cp -r "$work/.clang-tidy" "$work/common" "$work/build" "$moved/"
database "-DPROBE=1" "$moved"
key_of() { python3 "$src/scripts/lint_sources.py" --keys salt "$1/build/compile_commands.json" "$1" "$1/common/probe.cpp" | cut -f1; }
here=$(key_of "$work")
there=$(key_of "$moved")
echo "-- step 7: key $here at $work, $there at $moved"
[ -n "$here" ] && [ "$here" = "$there" ] || { echo "lint_cache step 7: the key changed with the tree's path"; fail=1; }
entries=$(find "$work/cache" -type f | wc -l)
[ "$entries" -eq 2 ] || { echo "lint_cache: expected 2 clean results recorded, found $entries"; fail=1; }
exit $fail
