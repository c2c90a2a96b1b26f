#!/usr/bin/env bash
# run_fuzzer.sh FUZZER SECONDS WORK_CORPUS REGRESSIONS SEED_DIR...
# Replays every regression input, then fuzzes for SECONDS from a fresh corpus seeded with the
# SEED_DIRs. Prints the executions; exits non-zero on a crash, a leak or a hang.
set -euo pipefail
fuzzer=$1 seconds=$2 work=$3 regressions=$4
shift 4
rm -rf "$work" && mkdir -p "$work" "$regressions"
for dir in "$@"; do
  [ -d "$dir" ] && find "$dir" -maxdepth 2 -type f -size -64k -exec cp {} "$work"/ \; || true
done
mapfile -t replay < <(find "$regressions" -type f ! -name .keep | sort)
if [ ${#replay[@]} -gt 0 ]; then
  "$fuzzer" "${replay[@]}" 2>&1 | tail -n 1
  echo "replayed ${#replay[@]} regression inputs"
fi
cd "$(dirname "$work")"
log="$work.log"
status=0
"$fuzzer" -seed=1 -max_total_time="$seconds" -timeout=5 -rss_limit_mb=2048 -max_len=8192 \
  -print_final_stats=1 "$work" >"$log" 2>&1 || status=$?
grep -E "stat::number_of_executed_units|stat::peak_rss_mb|^Done|ERROR|SUMMARY|crash-|timeout-|leak-" "$log" || true
if [ "$status" -ne 0 ]; then
  echo "run_fuzzer: $fuzzer failed with status $status; the input is saved beside $work (crash-*, timeout-*);"
  echo "add it to $regressions once fixed. Last lines of the log:"
  tail -n 30 "$log"
fi
exit "$status"
