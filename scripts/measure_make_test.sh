#!/usr/bin/env bash
# Where `make test`'s time goes on a fresh clone: clones the committed HEAD of this checkout into
# a new folder and runs `make test` there as CI does, with ccache off, every output line stamped
# with the seconds since the start. Prints the wall time of each phase, the slowest compiles and
# links of each build tree and the slowest tests of each suite.
#   scripts/measure_make_test.sh [WORKDIR]      (default: a new folder under /tmp)
# Takes as long as a CI run (the point). The logs stay in WORKDIR.
set -euo pipefail
src=$(cd "$(dirname "$0")/.." && pwd)
work=${1:-$(mktemp -d /tmp/phonglab-measure.XXXXXX)}
mkdir -p "$work"
rm -rf "$work/clone"
git clone -q "$src" "$work/clone"
cd "$work/clone"
export CCACHE_DISABLE=1
export PHONGLAB_COMPILE_LOG="$work/compiles.txt"
: > "$PHONGLAB_COMPILE_LOG"
launcher="$work/clone/scripts/time_compile.sh"
start=$(date +%s.%N)
status=0
make test CMAKE_ARGS="-DCMAKE_CXX_COMPILER_LAUNCHER=$launcher -DCMAKE_C_COMPILER_LAUNCHER=$launcher" 2>&1 |
  while IFS= read -r line; do
    printf '%s %s\n' "$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')" "$line"
  done > "$work/make-test.log" || status=$?
end=$(date +%s.%N)
log="$work/make-test.log"
sanitize_log="$work/clone/build-sanitize/build.log"
# Phase marks: the first line of each step as the Makefile prints it.
mark() { grep -m1 -E "$1" "$log" | cut -d' ' -f1; }
t_configure=$(mark 'make test: building build-sanitize' || true)
t_normal_tests=$(grep -E ' Test project ' "$log" | sed -n 1p | cut -d' ' -f1 || true)
t_normal_done=$(grep -E 'Total Test time' "$log" | head -1 | cut -d' ' -f1 || true)
t_sanitize_tests=$(grep -E ' Test project ' "$log" | sed -n 2p | cut -d' ' -f1 || true)
sanitize_end=$(stat -c %Y "$sanitize_log" 2>/dev/null || echo 0)
{
  echo "make test on a fresh clone: $(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.0f", b - a }') s (exit $status)"
  echo "  install check and configure of both trees: until ${t_configure:-?} s"
  echo "  normal build (sanitizer tree building beside it at nice 19): until ${t_normal_tests:-?} s"
  echo "  normal suite (the same): ${t_normal_tests:-?} s to ${t_normal_done:-?} s;" \
       "the sanitizer build ended at $(awk -v a="$start" -v b="$sanitize_end" 'BEGIN { printf "%.0f", b - a }') s"
  echo "  sanitizer suite: from ${t_sanitize_tests:-?} s to the end"
  grep -E 'tests passed|Total Test time' "$log" | sed 's/^/  /'
  for tree in build build-sanitize; do
    f="$work/$tree.compiles"
    grep -E " $work/clone/$tree(/|\$)" "$PHONGLAB_COMPILE_LOG" > "$f" || true
    echo "== $tree/: $(wc -l < "$f") compiles and links, $(awk '{ s += $1 } END { printf "%.0f", s }' "$f") s summed; slowest:"
    sort -rn "$f" | head -10 | awk -v w="$work/clone/" '{ sub(w, "", $2); printf "  %7.1f s  %s\n", $1, $2 }'
  done
  echo "== slowest tests (both suites):"
  grep -E 'Test +#[0-9]+: ' "$log" | sed -E 's/.*Test +#[0-9]+: ([^ ]+) .* ([0-9.]+) sec$/\2 \1/' | sort -rn | head -12 |
    awk '{ printf "  %7.1f s  %s\n", $1, $2 }'
} | tee "$work/summary.txt"
echo "measure: logs in $work"
exit "$status"
