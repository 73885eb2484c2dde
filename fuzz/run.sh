#!/usr/bin/env bash
# Runs each fuzzer of build/fuzz for SECONDS on its seed corpus (fuzz/corpus/NAME, read only:
# new inputs go to build/fuzz/corpus/NAME, crashes to build/fuzz/artifacts/). Fails on the
# first crash, leak, sanitizer report or timeout.
#   fuzz/run.sh SECONDS [NAME...]        (default: every fuzzer)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
names=("$@")
if [[ ${#names[@]} -eq 0 ]]; then names=(obj image light gltf scene soft); fi
mkdir -p build/fuzz/artifacts
for name in "${names[@]}"; do
  mkdir -p "build/fuzz/corpus/$name"
  echo "fuzz: $name for ${seconds}s"
  start=$(date +%s)
  # -rss_limit_mb: a 1 GiB file limit plus ASan's shadow fits; more is a leak or a missed limit.
  # -timeout: one input taking over 10 s is a hang. -close_fd_mask=1: quiet stdout.
  build/fuzz/fuzz/fuzz_"$name" -max_total_time="$seconds" -rss_limit_mb=2560 -timeout=10 -close_fd_mask=1 \
    -print_final_stats=1 -artifact_prefix="build/fuzz/artifacts/$name-" \
    "build/fuzz/corpus/$name" "fuzz/corpus/$name" 2>"build/fuzz/$name.log" || {
    tail -n 60 "build/fuzz/$name.log"
    echo "fuzz: $name FAILED (log: build/fuzz/$name.log, input: build/fuzz/artifacts/$name-*)"
    exit 1
  }
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "build/fuzz/$name.log" | tr '\n' ' '
  echo "($(($(date +%s) - start))s)"
done
