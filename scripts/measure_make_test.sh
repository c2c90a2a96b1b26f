#!/usr/bin/env bash
# Where `make test`'s time goes on a fresh clone: clones the committed HEAD of this checkout into
# a new folder, runs the phases of `make test` one by one with ccache off, and prints the wall
# time of each phase, the slowest compiles and links, and ctest's time per label.
#   scripts/measure_make_test.sh [WORKDIR]      (default: a new folder under /tmp)
# Takes as long as a CI run (the point). The log of every phase stays in WORKDIR.
set -euo pipefail
src=$(cd "$(dirname "$0")/.." && pwd)
work=${1:-$(mktemp -d /tmp/phonglab-measure.XXXXXX)}
mkdir -p "$work"
git clone -q "$src" "$work/clone"
cd "$work/clone"
export CCACHE_DISABLE=1
launcher="$work/clone/scripts/time_compile.sh"
args="-DCMAKE_CXX_COMPILER_LAUNCHER=$launcher -DCMAKE_C_COMPILER_LAUNCHER=$launcher"
summary="$work/summary.txt"
: > "$summary"
phase() {
  local name=$1; shift
  local log="$work/$name.log"
  local t0 t1
  t0=$(date +%s.%N)
  if ! PHONGLAB_COMPILE_LOG="$work/$name.compiles" "$@" > "$log" 2>&1; then
    echo "measure: phase $name failed, see $log" >&2
    tail -30 "$log" >&2
    exit 1
  fi
  t1=$(date +%s.%N)
  awk -v n="$name" -v a="$t0" -v b="$t1" 'BEGIN { printf "%-20s %7.1f s\n", n, b - a }' | tee -a "$summary"
}
total0=$(date +%s.%N)
phase configure          make configure CMAKE_ARGS="$args"
phase build              make build CMAKE_ARGS="$args"
phase ctest              make test-normal CMAKE_ARGS="$args"
phase configure-sanitize make configure-sanitize CMAKE_ARGS="$args"
phase build-sanitize     make build-sanitize CMAKE_ARGS="$args"
phase ctest-sanitize     make test-sanitize CMAKE_ARGS="$args"
total1=$(date +%s.%N)
awk -v a="$total0" -v b="$total1" 'BEGIN { printf "%-20s %7.1f s\n", "total", b - a }' | tee -a "$summary"
for b in build build-sanitize; do
  f="$work/$b.compiles"
  [ -s "$f" ] || continue
  echo "== $b: $(wc -l < "$f") compiles and links, $(awk '{ s += $1 } END { printf "%.0f", s }' "$f") s of CPU in all; slowest:" | tee -a "$summary"
  sort -rn "$f" | head -12 | sed 's|'"$work/clone/"'||' | tee -a "$summary"
done
for c in ctest ctest-sanitize; do
  echo "== $c: time per label (summed over tests)" | tee -a "$summary"
  sed -n '/Label Time Summary/,/^$/p' "$work/$c.log" | tee -a "$summary"
  grep -E 'tests passed|Total Test time' "$work/$c.log" | tee -a "$summary"
done
echo "measure: logs in $work"
