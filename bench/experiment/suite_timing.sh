#!/usr/bin/env bash
# Wall time of whole experiments with 1 and 2 jobs, measured side by side in one run (alternating,
# each repeated), reported as medians, trials per second and the 1 -> 2 jobs speed-up.
#
#   bench/experiment/suite_timing.sh [RPD] [REPEATS] [CONFIG ...]
#   (defaults: build/release/framework/cli/rpd, 3, experiments/paper_case.yaml)
set -euo pipefail
rpd="${1:-build/release/framework/cli/rpd}"
repeats="${2:-3}"
shift 2 2>/dev/null || shift $#
configs=("$@")
[ ${#configs[@]} -gt 0 ] || configs=(experiments/paper_case.yaml)
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT

median() { sort -g | awk '{a[NR]=$1} END {print (NR%2) ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2}'; }

for config in "${configs[@]}"; do
  name="$(basename "$config" .yaml)"
  : > "$scratch/j1"; : > "$scratch/j2"
  for ((r = 0; r < repeats; r++)); do
    for jobs in 1 2; do
      start=$(date +%s.%N)
      "$rpd" run "$config" --fresh --jobs "$jobs" --results "$scratch/results-$jobs" > /dev/null 2> "$scratch/log"
      end=$(date +%s.%N)
      echo "$end - $start" | bc -l >> "$scratch/j$jobs"
    done
  done
  trials=$(sqlite3 "$scratch/results-1/$name/results.sqlite" "select count(*) from trials")
  m1=$(median < "$scratch/j1"); m2=$(median < "$scratch/j2")
  printf '%s: %s trials; median wall 1 job %.2f s (%.2f trials/s), 2 jobs %.2f s (%.2f trials/s); speed-up %.2fx\n' \
    "$name" "$trials" "$m1" "$(echo "$trials / $m1" | bc -l)" "$m2" "$(echo "$trials / $m2" | bc -l)" \
    "$(echo "$m1 / $m2" | bc -l)"
done
