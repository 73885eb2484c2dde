#!/usr/bin/env bash
# Runs each fuzzer of build/asan (the asan preset, PHONG_FUZZ=ON) for SECONDS on its seed
# corpus (fuzz/corpus/NAME, and build/asan/fuzz/seeds/NAME written at build time by
# fuzz_seeds; both read only: new inputs go to build/asan/fuzz/corpus/NAME, crashes
# to build/asan/fuzz/artifacts/). Fails on the first crash, leak, sanitizer report or timeout.
#   fuzz/run.sh SECONDS [NAME...]        (default: every fuzzer)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
names=("$@")
build=build/asan/fuzz # the executables, and the scratch corpora, artifacts and logs
if [[ ${#names[@]} -eq 0 ]]; then names=(obj image light gltf scene soft ply stl tga bmp webp); fi
mkdir -p "$build/artifacts"
for name in "${names[@]}"; do
  mkdir -p "$build/corpus/$name"
  echo "fuzz: $name for ${seconds}s"
  start=$(date +%s)
  seeds=()
  for d in "fuzz/corpus/$name" "$build/seeds/$name"; do if [[ -d $d ]]; then seeds+=("$d"); fi; done
  # -rss_limit_mb: a 1 GiB file limit plus ASan's shadow fits; more is a leak or a missed limit.
  # -timeout: one input taking over 10 s is a hang. -close_fd_mask=1: quiet stdout.
  $build/fuzz_"$name" -max_total_time="$seconds" -rss_limit_mb=2560 -timeout=10 -close_fd_mask=1 \
    -print_final_stats=1 -artifact_prefix="$build/artifacts/$name-" \
    "$build/corpus/$name" "${seeds[@]}" 2>"$build/$name.log" || {
    tail -n 60 "$build/$name.log"
    echo "fuzz: $name FAILED (log: $build/$name.log, input: $build/artifacts/$name-*)"
    exit 1
  }
  grep -aE "stat::number_of_executed_units|stat::peak_rss_mb" "$build/$name.log" | tr '\n' ' '
  echo "($(($(date +%s) - start))s)"
done
