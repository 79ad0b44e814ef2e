#!/usr/bin/env bash
# Runs fuzz targets with the repository's settings, two at a time, on the
# stable toolchain (RUSTC_BOOTSTRAP=1 lets cargo-fuzz pass its -Z flags).
# Usage: fuzz/run.sh SECONDS TARGET...   (logs in fuzz/logs/TARGET.log)
# The final "stat::number_of_executed_units" line of each log is the number
# of executions. Seeds come from make_corpus.py.
set -u
cd "$(dirname "$0")"
secs=$1; shift
python3 make_corpus.py
mkdir -p logs
RUSTC_BOOTSTRAP=1 cargo fuzz build >/dev/null 2>&1 || { echo "cargo fuzz build failed"; exit 1; }
run() {
  [ -n "${FUZZ_NOBUILD:-}" ] || true
  RUSTC_BOOTSTRAP=1 nice cargo fuzz run "$1" "corpus/$1" -- \
    -max_total_time="$secs" -rss_limit_mb=2048 -timeout=20 -print_final_stats=1 \
    >"logs/$1.log" 2>&1
  echo "$1: exit $? executions $(grep -o 'number_of_executed_units: [0-9]*' "logs/$1.log" | tail -1)"
}
set -- "$@"
while [ $# -gt 0 ]; do
  run "$1" & a=$!
  if [ $# -gt 1 ]; then run "$2" & b=$!; wait $b; shift; fi
  wait $a; shift
done
