#!/bin/bash
# run_fuzzer.sh FUZZER CORPUS SECONDS SEED_DIR...: runs a libFuzzer binary for SECONDS on its
# corpus folder (kept between runs) seeded from SEED_DIRs; fails on any crash, leak or timeout,
# leaving the reproducer (crash-*, leak-*, timeout-*) in the corpus folder's parent.
set -euo pipefail
fuzzer=$1 corpus=$2 seconds=$3
shift 3
mkdir -p "$corpus"
cd "$(dirname "$corpus")"
exec "$fuzzer" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=4096 -max_len=16384 \
  -print_final_stats=1 "$corpus" "$@"
