#!/usr/bin/env bash
# make lint: the habits that keep the code base readable and its layering true (issue 13).
#   1. clang-format: every C++ file of lib/, apps/, python/, tests/ and bench/ is formatted by
#      .clang-format (a dry run; `clang-format -i FILE` fixes one).
#   2. the layer order of docs/architecture.md (scripts/check_layers.py).
#   3. clang-tidy with .clang-tidy's checks on every source of lib/, apps/ and python/src, warnings as
#      errors, from a clang compile database in $LINT_BUILD (configured, not built).
# Exit status non-zero on the first step that finds anything; each prints what it found.
set -euo pipefail
cd "$(dirname "$0")/.."
LINT_BUILD=${LINT_BUILD:-build-lint}
JOBS=${JOBS:-$(nproc)}
PY=${PYTHON:-$(command -v python3)}

mapfile -t files < <(git ls-files '*.h' '*.cpp' | grep -E '^(lib|apps|python|tests|bench)/')
echo "lint: clang-format on ${#files[@]} files"
clang-format --dry-run --Werror "${files[@]}"

echo "lint: layers"
"$PY" scripts/check_layers.py

echo "lint: clang-tidy on lib/, apps/ and python/src"
mkdir -p "$LINT_BUILD"
CC=clang CXX=clang++ cmake -S . -B "$LINT_BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_EXPORT_COMPILE_COMMANDS=ON -DSPECTRAD_BUILD_TESTS=OFF >"$LINT_BUILD/configure.log" 2>&1 ||
  { cat "$LINT_BUILD/configure.log"; exit 1; }
out=$(mktemp)
trap 'rm -f "$out"' EXIT
status=0
run-clang-tidy -p "$LINT_BUILD" -j "$JOBS" -quiet '/((lib|apps)/spectrad|python/src)/.*\.cpp$' >"$out" 2>&1 || status=$?
# run-clang-tidy prints each file's command and the count of suppressed (non-project)
# warnings; keep the diagnostics.
findings=$(sed 's/\x1b\[[0-9;]*m//g' "$out" | grep -E ': (warning|error): ' | sort -u || true)
if [ -n "$findings" ] || [ "$status" -ne 0 ]; then
  echo "$findings"
  [ -n "$findings" ] || cat "$out"
  echo "lint: clang-tidy found $(printf '%s' "$findings" | grep -c . || true) problem(s)"
  exit 1
fi
echo "lint: clean"
