#!/usr/bin/env bash
# Static analysis at zero findings (docs/static-analysis.md): clang-tidy with the top-level
# .clang-tidy over every project source of the release build's compile_commands.json under
# common/, firmware/, hal/, host/ and sim/ (headers through the sources that include them), then
# cppcheck over common/, firmware/ and hal/. Exit status 1 on any finding, 2 on a usage error.
# A source whose clang-tidy run was clean is recorded in the result cache under a key of everything
# that run read (scripts/lint_sources.py --keys); a later run with the same key reuses the clean
# result, any other runs clang-tidy again (docs/static-analysis.md, "The result cache").
#
# Usage: scripts/static-analysis.sh [--build DIR] [FILE...]
#   --build DIR  build directory with compile_commands.json (default: build, configured with the
#                release preset if it has none)
#   FILE...      analyse only these files, with both tools (used by the lint probe test)
# Environment: JOBS (parallel clang-tidy processes, default 2), CLANG_TIDY, CPPCHECK,
#   VSERVO_LINT_CACHE (the result cache's directory, default /var/cache/vservo/lint, used when it
#   is a writable directory; empty: no cache).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
build=build
files=()
while [ $# -gt 0 ]; do
  case "$1" in
    --build) [ $# -ge 2 ] || { echo "static-analysis: --build needs a directory" >&2; exit 2; }; build=$2; shift 2 ;;
    -h|--help) sed -n '2,16p' "$0"; exit 0 ;;
    -*) echo "static-analysis: unknown option '$1'" >&2; exit 2 ;;
    *) files+=("$(realpath "$1")"); shift ;;
  esac
done
jobs=${JOBS:-2}
clang_tidy=${CLANG_TIDY:-clang-tidy-14}
cppcheck=${CPPCHECK:-cppcheck}
start=$(date +%s)

if [ ! -f "$build/compile_commands.json" ]; then
  [ "$build" = build ] || { echo "static-analysis: no $build/compile_commands.json" >&2; exit 2; }
  cmake --preset release >/dev/null
fi
build=$(realpath "$build")

# The result cache: clean results only, so a finding is always reported by a fresh run. The salt
# holds what the per-source key does not: the tool, the invocation (this script) and the key's code.
cache=${VSERVO_LINT_CACHE-/var/cache/vservo/lint}
if [ -n "$cache" ] && [ -d "$cache" ] && [ -w "$cache" ]; then
  cache=$cache/clang-tidy
  mkdir -p "$cache"
else
  cache=
fi
salt=$({ "$clang_tidy" --version; cat "$root/scripts/static-analysis.sh" "$root/scripts/lint_sources.py"; } | sha256sum | cut -d' ' -f1)

# The project's own sources, by directory: new files are picked up as soon as CMake knows them.
status=0
log=$(mktemp)
keyed=$(mktemp)
trap 'rm -f "$log" "$keyed"' EXIT
if [ ${#files[@]} -eq 0 ]; then
  # Also fails (after listing the sources) if a project header is included by no source.
  python3 "$root/scripts/lint_sources.py" --keys "$salt" "$build/compile_commands.json" "$root" >"$keyed" || status=1
  cppcheck_paths=(common firmware hal)
else
  python3 "$root/scripts/lint_sources.py" --keys "$salt" "$build/compile_commands.json" "$root" "${files[@]}" >"$keyed"
  cppcheck_paths=("${files[@]}")
fi
tidy_files=()
tidy_keys=()
cached=0
while IFS=$'\t' read -r key file; do
  if [ -n "$cache" ] && [ "$key" != - ] && [ -f "$cache/$key" ]; then
    cached=$((cached + 1))
  else
    tidy_files+=("$file")
    tidy_keys+=("$key")
  fi
done <"$keyed"

echo "== clang-tidy: ${#tidy_files[@]} sources, $jobs jobs ($cached more clean in the result cache${cache:+ $cache})"
# clang-tidy exits non-zero on any finding (WarningsAsErrors: '*'); xargs then exits 123. A clean
# source is recorded as soon as its run ends (an interrupted run keeps what it finished), and only
# if its key computed again equals the one computed before: a file edited while clang-tidy ran was
# perhaps analysed in another state, and is left to the next run.
worker='build=$1 clang_tidy=$2 cache=$3 root=$4 salt=$5 key=$6 file=$7
  "$clang_tidy" -p "$build" --quiet "$file" || exit 1
  [ -n "$cache" ] && [ "$key" != - ] || exit 0
  after=$(python3 "$root/scripts/lint_sources.py" --keys "$salt" "$build/compile_commands.json" "$root" "$file" | cut -f1)
  [ "$after" != "$key" ] || : >"$cache/$key"'
tidy_status=0
if [ ${#tidy_files[@]} -gt 0 ]; then
  for i in "${!tidy_files[@]}"; do printf '%s\n%s\n' "${tidy_keys[$i]}" "${tidy_files[$i]}"; done |
    xargs -d '\n' -n 2 -P "$jobs" sh -c "$worker" sh "$build" "$clang_tidy" "$cache" "$root" "$salt" \
      >"$log" 2>&1 || tidy_status=1
fi
# Each header finding is reported once per source that includes it: show each once.
finding='^[^ ]+:[0-9]+:[0-9]+: (warning|error):'
distinct=$(grep -E "$finding" "$log" | sort -u || true)
[ -z "$distinct" ] || echo "$distinct"
echo "== clang-tidy: $(grep -cE "$finding" <<<"$distinct" || true) distinct findings ($(grep -cE "$finding" "$log" || true) reports)"
if [ $tidy_status -ne 0 ]; then
  status=1
  # A failure without a finding (a broken configuration, a source that does not parse): show why.
  [ -n "$distinct" ] || grep -vE 'warnings? generated|^Suppressed|^Use -header-filter|treated as error' "$log" || true
fi

echo "== cppcheck: ${cppcheck_paths[*]}"
mapfile -t includes < <(find common firmware hal -type d -name include | sort | sed 's/^/-I/')
# Eigen and the C++ library are not given: cppcheck analyses the project's code, not theirs.
"$cppcheck" --quiet --enable=warning,style,performance,portability --inline-suppr --error-exitcode=1 \
  --std=c++17 --language=c++ -j "$jobs" --suppress=missingIncludeSystem "${includes[@]}" \
  --template='{file}:{line}:{column}: {severity}: {message} [{id}]' "${cppcheck_paths[@]}" || status=1

echo "== static analysis: $([ $status -eq 0 ] && echo 'no findings' || echo 'FINDINGS') in $(( $(date +%s) - start )) s"
exit $status
