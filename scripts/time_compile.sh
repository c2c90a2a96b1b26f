#!/usr/bin/env bash
# A compiler launcher that logs how long each compile (or link) takes:
#   cmake -DCMAKE_CXX_COMPILER_LAUNCHER=scripts/time_compile.sh ... with PHONGLAB_COMPILE_LOG=FILE
# Each line of FILE: seconds, the source file (or the output, for a link), the folder it ran in.
# Used by scripts/measure_make_test.sh to say where make test's build time goes.
start=$(date +%s.%N)
"$@"
rc=$?
end=$(date +%s.%N)
src=""
prev=""
for a in "$@"; do
  case "$a" in *.cpp|*.cc|*.cxx|*.c) src=$a ;; esac
  [ "$prev" = "-o" ] && out=$a
  prev=$a
done
[ -n "$src" ] || src="link:${out:-?}"
if [ -n "${PHONGLAB_COMPILE_LOG:-}" ]; then
  awk -v a="$start" -v b="$end" -v s="$src" -v d="$PWD" 'BEGIN { printf "%.2f %s %s\n", b - a, s, d }' >> "$PHONGLAB_COMPILE_LOG"
fi
exit $rc
